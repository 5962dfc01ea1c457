"""llama.cpp contexts and KV slots: one prompt cached per slot (:class:`KVSlot`), or the sequences of
one batched context whose passes run together (:class:`BatchedContext`, :class:`SeqSlot`); the
pinned llama-cpp-python whose internals they use."""

from __future__ import annotations

import ctypes
import threading
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

# The llama-cpp-python whose internals this module uses (``llm._ctx``, ``_batch``, ``_model``,
# ``_internals.LlamaContext``, the sampler C API): pyproject.toml and the Makefile pin the same one.
LLAMA_CPP_VERSION = "0.3.36"



def check_llama_cpp() -> None:
    """A clear error, not a crash deep in ctypes, on a llama-cpp-python other than the pinned one."""
    import llama_cpp

    if llama_cpp.__version__ != LLAMA_CPP_VERSION:
        raise RuntimeError(f"llama-cpp-python {llama_cpp.__version__} is installed; ecqa's decoding uses the "
                           f"internals of {LLAMA_CPP_VERSION}: pip install 'llama-cpp-python=={LLAMA_CPP_VERSION}' "
                           "(make setup builds it for this CPU)")



def end_of_generation(llm):
    """``is_stop(token)`` for the model of ``llm``: its end-of-generation tokens (eos, eot, ...)."""
    from llama_cpp import llama_vocab_is_eog

    vocab = llm._model.vocab
    return lambda token: llama_vocab_is_eog(vocab, token)



def new_context(llm, n_ctx: int, n_seq: int = 1):
    """A llama.cpp context on the ``Llama``'s model (its LoRA adapter applied, if it has one)
    with room for ``n_seq`` sequences of ``n_ctx`` tokens, and passes of ``n_ctx`` tokens at most.
    With several sequences the KV cache is one buffer for all of them (``kv_unified``): llama.cpp
    splits a pass over separate per-sequence buffers into one micro-batch per run of consecutive
    sequence ids with equal token counts, which would undo the batching of :class:`BatchedContext`
    (104 ms for the next token of 8 sequences against 66 in one buffer, here)."""
    from llama_cpp import _internals

    params = type(llm.context_params).from_buffer_copy(llm.context_params)
    params.n_ctx = n_ctx * n_seq
    params.n_batch = n_ctx
    params.n_ubatch = min(n_ctx, params.n_ubatch)
    params.n_seq_max = n_seq
    params.kv_unified = n_seq > 1
    # (the Llama's flash attention, on by default, comes with its params: in one buffer a token's
    # attention spans every sequence's cells, masked, and that kernel skips the masked ones; a pass
    # over the next token of 8 sequences, 16 holding a prompt, 51.6 ms with it against 65.7)
    ctx = _internals.LlamaContext(model=llm._model, params=params, verbose=False)
    adapter = getattr(llm, "_lora_adapter", None)
    if adapter is not None:  # llama.cpp applies an adapter per context: this one needs it too
        import llama_cpp as lc

        adapters = (lc.llama_adapter_lora_p_ctypes * 1)(adapter)
        scales = (ctypes.c_float * 1)(llm.lora_scale)
        if lc.llama_set_adapters_lora(ctx.ctx, adapters, 1, scales):
            ctx.close()
            raise RuntimeError(f"llama.cpp could not apply the LoRA adapter {llm.lora_path} to a new context")
    return ctx



class KVSlot:
    """A llama.cpp context serving one task. Its KV cache holds that task's last prompt and
    answer (``tokens``, position by position), so the next request evaluates only what follows
    the common prefix: each task's instruction stays cached, and a perception question does not
    evict the parse instruction. Slots of one engine share the model's weights; each has its
    own KV cache and compute buffers."""

    def __init__(self, ctx, batch, n_ctx: int, n_batch: int, n_vocab: int, owned: bool):
        self.ctx, self.batch, self.n_ctx, self.n_batch, self.n_vocab, self.owned = ctx, batch, n_ctx, n_batch, n_vocab, owned
        self.tokens: list[int] = []
        self.passes = 0  # evaluations so far (ecqa bench serve counts them)

    @classmethod
    def of(cls, llm) -> KVSlot:
        """The ``Llama``'s own context. From now on only the slot may evaluate with it."""
        check_llama_cpp()
        llm.reset()
        return cls(llm._ctx, llm._batch, llm.context_params.n_ctx, llm.n_batch, llm.n_vocab(), owned=False)

    @classmethod
    def new(cls, llm, n_ctx: int) -> KVSlot:
        """Another context on the ``Llama``'s model, with its LoRA adapter if it has one."""
        from llama_cpp import _internals

        return cls(new_context(llm, n_ctx), _internals.LlamaBatch(n_tokens=n_ctx, embd=0, n_seq_max=1, verbose=False),
                   n_ctx, n_ctx, llm.n_vocab(), owned=True)

    def keep(self, n: int) -> None:
        """Drop everything after the first ``n`` tokens from the KV cache."""
        if n < len(self.tokens):
            if self.ctx.kv_cache_seq_rm(0, n, -1):
                del self.tokens[n:]
            else:  # a cache that cannot drop a tail (sliding-window, recurrent): start over
                self.ctx.kv_cache_clear()
                self.tokens.clear()

    def eval(self, tokens: list[int], n_logits: int = 1) -> list[np.ndarray]:
        """Append ``tokens``; the logits after each of the last ``n_logits`` of them."""
        if not 0 < n_logits <= len(tokens) <= self.n_batch or len(self.tokens) + len(tokens) > self.n_ctx:
            raise ValueError(f"cannot evaluate {len(tokens)} tokens ({n_logits} with logits) after {len(self.tokens)}: "
                             f"the batch holds {self.n_batch}, the context {self.n_ctx}")
        self.batch.set_batch(tokens, len(self.tokens), logits_all=False)
        for i in range(len(tokens) - n_logits, len(tokens)):
            self.batch.batch.logits[i] = True
        self.ctx.decode(self.batch)
        self.passes += 1
        self.tokens.extend(tokens)
        return [np.ctypeslib.as_array(self.ctx.get_logits_ith(i), shape=(self.n_vocab,)).copy()
                for i in range(len(tokens) - n_logits, len(tokens))]

    def close(self) -> None:
        """Frees a context made by ``new`` (``of``'s belongs to its ``Llama``); call before the model's close."""
        if self.owned:
            self.batch.close()
            self.ctx.close()



class BatchedContext:
    """One llama.cpp context whose sequences are decoded together (``parallel`` in the server).

    Each decoder owns sequences of it through :class:`SeqSlot`, the :class:`KVSlot` interface,
    so :func:`greedy_decode` runs unchanged, one decoder per thread. A slot's ``eval`` does not
    run a pass of its own: it waits until every decoder inside :meth:`decoding` has asked for
    its next pass (or left), and the last to ask runs one pass over all of them. On a CPU a pass
    costs mostly the reading of the weights, so a pass over the next token of 8 answers costs far
    less than 8 passes over one (``ecqa bench serve``'s rows at concurrency 8).

    The answers are those of one decoder alone up to float rounding: a pass over several
    sequences runs other matrix kernels than a pass over one token.
    """

    def __init__(self, llm, n_seq: int, n_ctx: int):
        from llama_cpp import _internals

        check_llama_cpp()
        self.n_seq, self.n_ctx, self.n_vocab = n_seq, n_ctx, llm.n_vocab()
        self.ctx = new_context(llm, n_ctx, n_seq)
        self.batch = _internals.LlamaBatch(n_tokens=n_ctx, embd=0, n_seq_max=1, verbose=False)
        self.cond = threading.Condition()
        self.active = 0       # decoders inside decoding(): each will ask for a pass or leave
        self.waiting: list[_Ask] = []
        self.running = False  # a pass is on: the KV cache is not to be touched
        self.passes = 0       # passes run (each over one or more sequences)

    def slot(self, seq: int) -> SeqSlot:
        if not 0 <= seq < self.n_seq:
            raise ValueError(f"sequence {seq}: this context holds {self.n_seq}")
        return SeqSlot(self, seq)

    @contextmanager
    def decoding(self):
        """Counts a decoder in while it decodes: a pass waits for every decoder counted in."""
        with self.cond:
            self.active += 1
        try:
            yield
        finally:
            with self.cond:
                self.active -= 1
                self.cond.notify_all()  # those waiting may now be everyone left: one of them runs the pass

    def eval(self, seq: int, pos: int, tokens: list[int], n_logits: int) -> list[np.ndarray]:
        """The logits after the last ``n_logits`` of ``tokens``, appended to sequence ``seq`` at
        ``pos``, from the next pass over all the decoders."""
        if not 0 < n_logits <= len(tokens) <= self.n_ctx:
            raise ValueError(f"cannot evaluate {len(tokens)} tokens ({n_logits} with logits): a pass holds {self.n_ctx}")
        ask = _Ask(seq, pos, tokens, n_logits)
        with self.cond:
            self.waiting.append(ask)
            while ask.rows is None and ask.error is None:
                if self.running or len(self.waiting) < self.active:
                    try:
                        self.cond.wait()
                    except BaseException:  # interrupted: an ask left behind would be decoded later, unasked
                        if ask in self.waiting:
                            self.waiting.remove(ask)
                        raise
                    continue
                asks, self.waiting, self.running = self.waiting, [], True
                self.cond.release()  # the pass runs unlocked, so others can ask for the next one meanwhile
                try:
                    self._run(asks)
                finally:
                    self.cond.acquire()
                    self.running = False
                    self.cond.notify_all()
        if ask.error is not None:
            raise ask.error
        return ask.rows

    def _run(self, asks: list[_Ask]) -> None:
        """One pass per run of asks that fits a batch (one pass, unless many prompts start at once)."""
        b = self.batch.batch
        try:
            i = 0
            while i < len(asks):
                group, n = [], 0
                while i < len(asks) and n + len(asks[i].tokens) <= self.n_ctx:
                    group.append(asks[i])
                    n += len(asks[i].tokens)
                    i += 1
                b.n_tokens = n
                j = 0
                for a in group:
                    for k, t in enumerate(a.tokens):
                        b.token[j], b.pos[j], b.n_seq_id[j] = t, a.pos + k, 1
                        b.seq_id[j][0] = a.seq
                        b.logits[j] = k >= len(a.tokens) - a.n_logits
                        j += 1
                self.ctx.decode(self.batch)
                self.passes += 1
                j = 0
                for a in group:
                    j += len(a.tokens)
                    a.rows = [np.ctypeslib.as_array(self.ctx.get_logits_ith(r), shape=(self.n_vocab,)).copy()
                              for r in range(j - a.n_logits, j)]
        except BaseException as e:  # every decoder of the pass learns of it, not only the one that ran it
            for a in asks:
                if a.rows is None:
                    a.error = e

    def remove(self, seq: int, p0: int) -> bool:
        """Drops positions ``p0`` on of sequence ``seq`` from the KV cache (not during a pass)."""
        with self.cond:
            while self.running:
                self.cond.wait()
            return self.ctx.kv_cache_seq_rm(seq, p0, -1)

    def close(self) -> None:
        self.batch.close()
        self.ctx.close()



@dataclass
class _Ask:
    seq: int
    pos: int
    tokens: list[int]
    n_logits: int
    rows: list[np.ndarray] | None = None
    error: BaseException | None = None



class SeqSlot:
    """One sequence of a :class:`BatchedContext`, with :class:`KVSlot`'s interface: ``tokens``
    (what its KV cache holds), ``keep``, ``eval``, ``passes``."""

    def __init__(self, shared: BatchedContext, seq: int):
        self.shared, self.seq = shared, seq
        self.n_ctx = self.n_batch = shared.n_ctx
        self.n_vocab = shared.n_vocab
        self.tokens: list[int] = []
        self.passes = 0

    def keep(self, n: int) -> None:
        """Drop everything after the first ``n`` tokens from the KV cache."""
        if n < len(self.tokens):
            if self.shared.remove(self.seq, n):
                del self.tokens[n:]
            else:
                self.shared.remove(self.seq, 0)
                self.tokens.clear()

    def eval(self, tokens: list[int], n_logits: int = 1) -> list[np.ndarray]:
        """Append ``tokens`` in the next shared pass; the logits after each of the last ``n_logits``."""
        if not 0 < n_logits <= len(tokens) <= self.n_batch or len(self.tokens) + len(tokens) > self.n_ctx:
            raise ValueError(f"cannot evaluate {len(tokens)} tokens ({n_logits} with logits) after {len(self.tokens)}: "
                             f"the batch holds {self.n_batch}, the context {self.n_ctx}")
        try:
            rows = self.shared.eval(self.seq, len(self.tokens), tokens, n_logits)
        except BaseException:
            self.shared.remove(self.seq, len(self.tokens))  # whatever a failed pass left of these tokens
            raise
        self.passes += 1
        self.tokens.extend(tokens)
        return rows

    def close(self) -> None:
        pass  # the context is the BatchedContext's
