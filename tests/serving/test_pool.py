"""ecqa.serving.pool: which instance serves, the queue bound, the deadline while waiting.

The pool is generic over its engines (it hands one to ``fn`` on a worker thread), so these
tests give it plain objects and time nothing."""

import asyncio
import threading
import time

import pytest

from ecqa.serving.engine import DeadlineExceeded
from ecqa.serving.pool import InstancePool, Overloaded


class Instance:
    def __init__(self, name: str):
        self.name, self.closed = name, False

    def close(self):
        self.closed = True


def test_the_instance_freed_last_serves_next():
    """At concurrency 1 one instance does all the work: with parallel decoding the others'
    sequences then stay empty in the shared KV buffer (docs/serving.md)."""
    async def main():
        pool = InstancePool([Instance("a"), Instance("b"), Instance("c")], queue_size=4)
        try:
            return [await pool.run(lambda e: e.name, time.monotonic() + 10) for _ in range(6)]
        finally:
            pool.close()

    served = asyncio.run(main())
    assert len(set(served)) == 1, served


def test_concurrent_requests_use_every_instance():
    async def main():
        instances = [Instance("a"), Instance("b")]
        pool = InstancePool(instances, queue_size=4)
        both = threading.Barrier(2, timeout=10)  # each call waits until the other runs too

        def work(e):
            both.wait()
            return e.name

        try:
            return await asyncio.gather(*(pool.run(work, time.monotonic() + 10) for _ in range(2)))
        finally:
            pool.close()

    assert sorted(asyncio.run(main())) == ["a", "b"]


def test_waiting_requests_are_served_in_arrival_order():
    async def main():
        pool = InstancePool([Instance("a")], queue_size=4)
        release, order = threading.Event(), []
        busy = asyncio.ensure_future(pool.run(lambda e: release.wait(10), time.monotonic() + 10))
        await asyncio.sleep(0.05)
        waiting = []
        for i in range(3):
            waiting.append(asyncio.ensure_future(pool.run(lambda e, i=i: order.append(i), time.monotonic() + 10)))
            await asyncio.sleep(0.01)  # each in its turn
        release.set()
        await asyncio.gather(busy, *waiting)
        pool.close()
        return order

    assert asyncio.run(main()) == [0, 1, 2]


def test_a_full_queue_refuses_and_a_deadline_while_waiting_loses_no_instance():
    async def main():
        instance = Instance("a")
        pool = InstancePool([instance], queue_size=1)
        release = threading.Event()
        busy = asyncio.ensure_future(pool.run(lambda e: release.wait(10), time.monotonic() + 10))
        await asyncio.sleep(0.05)
        waiting = asyncio.ensure_future(pool.run(lambda e: e.name, time.monotonic() + 0.2))
        await asyncio.sleep(0.05)
        with pytest.raises(Overloaded):
            await pool.run(lambda e: e.name, time.monotonic() + 10)
        with pytest.raises(DeadlineExceeded):
            await waiting
        release.set()
        await busy
        after = await pool.run(lambda e: e.name, time.monotonic() + 10)  # the instance came back
        pool.close()
        return after, instance.closed

    assert asyncio.run(main()) == ("a", True)
