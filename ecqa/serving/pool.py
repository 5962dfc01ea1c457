"""A bounded queue in front of N engine instances, each run on its own thread.

A request waits for a free instance at most until its deadline, and only ``queue_size``
requests may wait at once: one more is refused at once (:class:`Overloaded`, a 503 with
Retry-After), so that a burst costs the callers a retry rather than the server its memory and
every caller its deadline. Inference runs in a thread pool, never on the event loop.
"""

from __future__ import annotations

import asyncio
import time
from concurrent.futures import ThreadPoolExecutor

from ecqa.serving.engine import DeadlineExceeded


class Overloaded(Exception):
    """Every instance is busy and the queue is full."""


class InstancePool:
    def __init__(self, engines: list, queue_size: int):
        self.engines = list(engines)
        self.queue_size = queue_size
        # Last in, first out: the instance freed last serves next, so at low concurrency one
        # instance does the work and the others stay idle. With parallel=8 (eight decoders whose
        # cached prompts share one KV buffer) round-robin cost 1.17x the default's p50 at
        # concurrency 1 in one run; last in, first out measured 0.97x in the next, within its
        # noise (docs/serving.md). Requests still wait in arrival order: asyncio wakes a queue's
        # waiting getters first come, first served.
        self._free: asyncio.Queue = asyncio.LifoQueue()
        for e in self.engines:
            self._free.put_nowait(e)
        self._executor = ThreadPoolExecutor(len(self.engines), thread_name_prefix="ecqa-engine")
        self.waiting = 0    # requests queued for an instance
        self.in_flight = 0  # requests an instance is working on

    async def run(self, fn, deadline: float):
        """``fn(engine)`` on a free instance, in a worker thread; ``deadline`` is time.monotonic()."""
        if self._free.empty() and self.waiting >= self.queue_size:
            raise Overloaded(f"all {len(self.engines)} model instance(s) are busy and {self.waiting} "
                             "request(s) are waiting")
        self.waiting += 1
        try:
            # asyncio.timeout cancels the get() itself: an instance is never lost to a timeout.
            async with asyncio.timeout(max(0.0, deadline - time.monotonic())):
                engine = await self._free.get()
        except TimeoutError:
            raise DeadlineExceeded("the deadline passed while the request waited for a model instance") from None
        finally:
            self.waiting -= 1
        self.in_flight += 1
        loop = asyncio.get_running_loop()
        fut = loop.run_in_executor(self._executor, fn, engine)

        def release(_):
            # When the thread is done, not when the caller stops waiting: if the request is
            # cancelled (the client went away), the instance is still busy until then.
            self.in_flight -= 1
            self._free.put_nowait(engine)

        fut.add_done_callback(release)
        return await asyncio.shield(fut)

    def close(self) -> None:
        """Wait for the work in flight, then free the models."""
        self._executor.shutdown(wait=True)
        for e in self.engines:
            e.close()
