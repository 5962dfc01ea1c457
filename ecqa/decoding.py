"""Greedy decoding on llama.cpp, shared by the evaluation and the server through ``ecqa.inference.llama``
(``ecqa.serving.engine``), so a GGUF is scored with the very loop that serves it.

llama-cpp-python's ``create_completion`` is not used: it keeps one prompt per ``Llama``, and its
speculative path computes the output layer for every prompt token (``logits_all``), which made
prompt lookup slower than plain decoding here. This loop evaluates what follows the cached
prefix, verifies prompt-lookup drafts in one batch, runs the grammar with llguidance (the
choice under a whole vocabulary's mask in 0.1-0.4 ms a token), and writes the tokens the grammar forces without a
choice, in the next pass. With ``parallel`` decoders (:class:`BatchedContext`) the same loop runs
once per request on its own thread, and the passes of all of them are one pass.
"""

from __future__ import annotations

import ctypes
import re
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from ecqa.pattern import (
    SEPARATOR,
    Attribute,
    Node,
    PatternError,
    Query,
    gbnf,
    parse,
    regex,
    rule_violation,
    validate_steps,
)
from ecqa.prompts import PERCEPTION_CLASSES
from ecqa.words import WORD, one_edit, question_words, said_relations, whole_words

# Draft tokens per pass at most. Whether drafting pays depends on the host: on the AVX-512 hosts
# a pass over 2-4 tokens of SmolLM2 Q4_K_M cost about what a pass over one did (22-29 ms against
# 22); on an AVX2 host a pass over 2 tokens cost 1.4x a pass over one and over 4 tokens 2-3x, and
# drafting was slower than plain decoding. Hence :func:`choose_draft`, timed where it runs.
DEFAULT_DRAFT = 3

# Tokens written per pass with k draft tokens (k=0: one), what the tuned SmolLM2 demo model's
# answers to the regression questions gave with this Drafter (14.3 passes per pattern without
# drafts; 10.5, 9.1 and 8.9 with 1, 2 and 3). Patterns copy the question's words and repeat
# " > V3"-like steps, so a pattern parser of another size should not fall far from these.
DRAFT_YIELD = {0: 1.0, 1: 1.36, 2: 1.57, 3: 1.61}


class GrammarError(RuntimeError):
    """llguidance failed on a grammar: it rejected it, or ran out of its work bound ("fuel") on
    an odd question. The server then decodes under the question-free pattern grammar."""


class GreedyGrammar:
    """Greedy choice under a grammar, with llguidance: ``choose(logits)`` returns the
    highest-logit token the grammar accepts (the lowest id among ties, as llama.cpp's greedy
    sampler), ``accept(token)`` advances the parse, and ``forced()`` gives the tokens that are
    the grammar's only continuation from here (the rest of a word once begun, the "V" that
    starts every pattern), which :func:`greedy_decode` writes without a choice.

    The grammar is a regex (``ecqa.pattern.regex``, the same language as ``ecqa.pattern.gbnf``).
    llguidance computes the mask of the whole vocabulary, and the choice under it takes 0.1-0.4 ms
    a token, where llama.cpp's grammar sampler runs every token's text through the grammar (6 ms
    for SmolLM2's 49k tokens, 19 ms for Qwen2's 151k): ``ecqa bench grammar`` measures both.
    A regex rather than the GBNF converted to Lark: llguidance's lexer is greedy, so a name
    lexeme that may go on with " " then refuses " > " (it did). One per request: it holds the
    parse state.
    """

    # llguidance bounds the lexer's work per token ("fuel"). A 512-character one-word question,
    # the longest the server takes, ran out of the default 200,000 after two tokens ("too many
    # expressions constructed"); ten times that finished its 134 tokens in 58 ms.
    STEP_LEXER_FUEL = 2_000_000

    def __init__(self, tokenizer, grammar: str):
        from llguidance import LLMatcher, LLParserLimits

        limits = LLParserLimits(step_lexer_fuel=self.STEP_LEXER_FUEL, initial_lexer_fuel=5 * self.STEP_LEXER_FUEL)
        self.matcher = LLMatcher(tokenizer, LLMatcher.grammar_from_regex(grammar), log_level=0, limits=limits)
        self._check("llguidance rejected the grammar")

    def _check(self, what: str) -> None:
        if self.matcher.is_error():  # its message ends with the whole grammar: the first line says why
            raise GrammarError(f"{what}: {self.matcher.get_error().splitlines()[0][:200]}")

    def copy(self) -> GreedyGrammar:
        """A chooser at this one's parse state: microseconds, where compiling the grammar again
        takes milliseconds (3.4 ms for a question's grammar on SmolLM2's vocabulary)."""
        other = object.__new__(GreedyGrammar)
        other.matcher = self.matcher.deep_copy()
        return other

    def _bits(self) -> np.ndarray:
        bits = np.frombuffer(self.matcher.compute_bitmask(), dtype=np.uint32)
        self._check("the grammar failed")
        return bits

    def choose(self, logits: np.ndarray) -> int:
        bits = self._bits()
        best = int(np.argmax(logits))  # a tuned model's best token is nearly always legal
        if bits[best >> 5] >> (best & 31) & 1:
            return best
        allowed = np.unpackbits(bits.view(np.uint8), bitorder="little")[:len(logits)].astype(bool)
        if not allowed.any():
            raise GrammarError("the grammar allows no token here")
        return int(np.argmax(np.where(allowed, logits, -np.inf)))

    def allows(self, token: int) -> bool:
        """Whether the grammar accepts ``token`` next."""
        return bool(self._bits()[token >> 5] >> (token & 31) & 1)

    def accept(self, token: int) -> None:
        if not self.matcher.consume_token(token):
            self._check(f"the grammar refused token {token}")
            raise GrammarError(f"the grammar refused token {token}")

    def forced(self) -> list[int]:
        """The tokens the grammar allows alone from here, in order (none: a choice comes next)."""
        return self.matcher.compute_ff_tokens()

    def close(self) -> None:
        pass


def guidance_tokenizer(llm):
    """llguidance's view of the ``Llama``'s vocabulary: each token's bytes, control tokens marked
    as special, every end-of-generation token an end (as llama.cpp's grammar sampler has them),
    and llama.cpp's tokenizer for the bytes a grammar forces. About 1 s for Qwen2's 151,936
    tokens: once per model. (``llguidance.llamacpp.lltokenizer_from_vocab`` does the same through
    a call llama-cpp-python deprecates, which warns once per token.)"""
    import llama_cpp as lc
    from llguidance import LLTokenizer

    vocab = llm._model.vocab
    buf = ctypes.create_string_buffer(1024)
    tokens, eog = [], []
    for t in range(lc.llama_vocab_n_tokens(vocab)):
        n = lc.llama_token_to_piece(vocab, t, buf, len(buf), 0, True)
        if n < 0:
            raise ValueError(f"token {t} is longer than {len(buf)} bytes")
        piece = buf.raw[:n]
        attr = lc.llama_vocab_get_attr(vocab, t)
        if attr & lc.LLAMA_TOKEN_ATTR_CONTROL or (attr & lc.LLAMA_TOKEN_ATTR_USER_DEFINED and piece.startswith(b"<")
                                                  and piece.endswith(b">")):
            piece = b"\xff" + piece  # llguidance's mark of a special token: never text
        tokens.append(piece)
        if lc.llama_vocab_is_eog(vocab, t):
            eog.append(t)
    tokenize = ctypes.cast(lc.llama_cpp._lib.llama_tokenize, ctypes.c_void_p).value
    return LLTokenizer.from_llamacpp(tokens=tokens, vocab_ptr=vocab, tokenize_fptr=tokenize,
                                     eos_token=eog or lc.llama_vocab_eos(vocab), slices=None)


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


def perceive_gbnf() -> str:
    """The perception answer's grammar: one of the classes (GBNF, for an upstream server)."""
    return "root ::= " + " | ".join(f'"{c}"' for c in PERCEPTION_CLASSES) + "\n"


def perceive_regex() -> str:
    """The perception answer's grammar as a regex (:class:`GreedyGrammar`'s)."""
    return "(?:" + "|".join(PERCEPTION_CLASSES) + ")"


def tokenizer_words(llm) -> frozenset[str]:
    """The words the ``Llama``'s tokenizer holds whole (``ecqa.words.whole_words``): what
    ``ecqa.words.question_words`` takes for real words."""
    model = llm._model
    return whole_words(model.token_get_text(i) for i in range(llm.n_vocab()))


def parse_words(question: str, names: str, known: frozenset[str] = frozenset()) -> frozenset[str] | None:
    """The words the answer to ``question`` may use in names and qualifiers. ``names``:
    "question" (``ecqa.words.question_words``, with ``known`` as the real words; the served
    default) or "free" (None: any words, the grammar of PATTERNS.md alone)."""
    if names == "free":
        return None
    if names != "question":
        raise ValueError(f"names: {names!r}; one of question, free")
    return question_words(question, is_known=known.__contains__ if known else None)


def parse_relations(question: str, names: str) -> frozenset[str] | None:
    """The relations the answer to ``question`` may use: with ``names: question`` those the
    question says (``ecqa.words.said_relations``; None, all of them, when it says none), with
    ``names: free`` all of them (None)."""
    if names == "free":
        return None
    return said_relations(question) or None


def parse_grammar(question: str, names: str, known: frozenset[str] = frozenset()) -> str:
    """The GBNF that constrains the answer to ``question`` (see :func:`parse_words` and
    :func:`parse_relations`): what an upstream llama.cpp server is sent."""
    return gbnf(parse_words(question, names, known), parse_relations(question, names))


def parse_regex(question: str, names: str, known: frozenset[str] = frozenset()) -> str:
    """The same language as :func:`parse_grammar`, as a regex: what :class:`GreedyGrammar` runs."""
    return regex(parse_words(question, names, known), parse_relations(question, names))


class Greedy:
    """Plain greedy choice (the grammar off): the same interface as GreedyGrammar."""

    @staticmethod
    def choose(logits: np.ndarray) -> int:
        return int(np.argmax(logits))

    @staticmethod
    def allows(token: int) -> bool:
        return True

    def accept(self, token: int) -> None:
        pass

    @staticmethod
    def forced() -> list[int]:
        return []

    def close(self) -> None:
        pass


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


def lookup_draft(sequence: list[int], n_draft: int, min_ngram: int = 1, max_ngram: int = 3) -> list[int]:
    """Prompt lookup: the ``n_draft`` tokens that followed the latest earlier occurrence of the
    sequence's last ``max_ngram`` (down to ``min_ngram``) tokens."""
    n = len(sequence)
    for size in range(min(max_ngram, n - 1), min_ngram - 1, -1):
        tail = sequence[n - size:]
        for start in range(n - size - 1, -1, -1):
            if sequence[start:start + size] == tail:
                return sequence[start + size:start + size + n_draft]
    return []


class Drafter:
    """Draft tokens for speculative decoding, from two sources (llama.cpp's lookup decoding
    uses the same pair): the sequence itself (prompt lookup: a pattern copies the question's
    words), and a table of which token followed which one or two tokens in the answers this
    drafter has learned (a pattern's " > V3" and " > A" steps repeat across requests, not
    within a question). A wrong guess costs little where one pass over 2-4 tokens costs about as
    much as a pass over one (the AVX-512 hosts; not the AVX2 one, hence ``auto_draft``), and
    verification keeps the output exactly greedy."""

    def __init__(self, n_draft: int, max_keys: int = 1 << 16):
        self.n_draft, self.max_keys = n_draft, max_keys
        self.next: dict[tuple[int, ...], dict[int, int]] = {}

    def learn(self, answer: list[int], context: list[int] = ()) -> None:
        """Count what followed what in ``answer``; ``context`` (the prompt's last tokens, the same
        for every request of a task) lets the table guess an answer's first tokens too."""
        if len(self.next) > self.max_keys:  # a bound on memory for a server that runs for weeks
            self.next.clear()
        seq = [*context[-2:], *answer]
        for i in range(max(1, len(seq) - len(answer)), len(seq)):
            for key in (tuple(seq[max(0, i - 2):i]), (seq[i - 1],), ()):
                counts = self.next.setdefault(key, {})
                counts[seq[i]] = counts.get(seq[i], 0) + 1

    def _table(self, sequence: list[int], n: int) -> list[int]:
        out, seq = [], list(sequence[-2:])
        while len(out) < n:
            counts = self.next.get(tuple(seq[-2:])) or self.next.get((seq[-1],))
            if not counts:
                if out or not self.next.get(()):
                    break
                counts = self.next[()]  # an unseen token (a new name, mostly): what follows most tokens
            token = max(counts, key=counts.get)
            out.append(token)
            seq.append(token)
        return out

    def draft(self, sequence: list[int], n: int) -> list[int]:
        n = min(n, self.n_draft)
        if n <= 0:
            return []
        return lookup_draft(sequence, n, min_ngram=2) or self._table(sequence, n)


def _parsed(text: str):
    """(the pattern, the index in ``text`` of each of its steps, the target last), or None when
    ``text`` (as decoded: maybe a leading space) is no valid pattern."""
    try:
        pattern = parse(text.strip())
    except PatternError:
        return None
    starts, at = [], len(text) - len(text.lstrip())
    for part in text.strip().split(SEPARATOR):  # a name never holds ">"
        starts.append(at)
        at += len(part) + len(SEPARATOR)
    return pattern, starts


def misplaced_level(text: str, level_of) -> tuple[int, int] | None:
    """The first node of the pattern ``text`` whose name ``level_of`` knows at another level:
    (the index in ``text`` of the node's level digit, the level its name has). None when every
    known name sits at its level, when ``text`` is no valid pattern, or when that level would
    break rule 2 after the nodes before it (a pattern must stay valid)."""
    if (parsed := _parsed(text)) is None:
        return None
    (pattern, starts), prev = parsed, None
    for step, start in zip(pattern.steps, starts):
        level = level_of(step.name)
        if level is not None and level != step.level:
            if rule_violation(prev, Node(level, step.name)) is not None:
                return None
            return start + 1, level  # "V" then the digit
        prev = step.level
    return None


def question_places(question: str, places_in) -> dict[str, int]:
    """The storeys and rooms a question names (``places_in(text)``: singular -> level, the
    lexicon's :meth:`~ecqa.lexicon.Lexicon.places_in`), up to its first question mark: what
    follows one is an afterthought ("are the children in the basement? I told them it isn't a
    playroom"), which names no node of the pattern."""
    return places_in(question.split("?", 1)[0])


def unnamed_place(text: str, places: dict[str, int]) -> tuple[int, int, str] | None:
    """The first storey or room of ``places`` (:func:`question_places`) that the pattern
    ``text`` leaves out: (the index in ``text`` of the level digit where its node goes, its
    level, 1 or 2, and its name: the first of that level the question names).

    A place counts as named when the pattern has a step at its level (a node, or the query
    ``V1 ?`` of "upstairs or downstairs?"), and a place is named when a name or qualifier holds
    its word (``V3 door (garden)``, ``V4 gym bag``; "the garden hose in the garage" still lacks
    the garage). Its node goes where rule 2 puts its level: before the first node (or query) at
    a finer level. A V1 node whose name holds a storey the question names among other words
    (``V1 open upstairs``) is that storey misnamed: it goes in that node's place. None when every
    place is named, when ``text`` is no valid pattern, or when nothing finer follows (an
    attribute right after the coarser nodes)."""
    if not places or (parsed := _parsed(text)) is None:
        return None
    pattern, starts = parsed
    steps = [*pattern.steps, *([pattern.target] if isinstance(pattern.target, Query) else [])]
    # each name and qualifier apart, so that two side by side cannot spell a two-word place
    named_words = "|".join(f" {w} " for s in pattern.steps for w in (s.name, *s.qualifiers))
    # a storey said inside a longer V1 name ("V1 open upstairs" for "are any of the windows open
    # upstairs"): a V1 node is a storey (rule 7), so that node is the storey, misnamed
    first = pattern.steps[0]
    if first.level == 1 and first.name not in places:
        inside = [p for p, lv in places.items() if lv == 1 and f" {p} " in f" {first.name} "]
        if inside:
            return starts[0] + 1, 1, inside[0]
    for level in (1, 2):
        if any(s.level == level for s in steps):
            continue
        wanted = [p for p, lv in places.items() if lv == level and f" {p} " not in named_words]
        if not wanted:
            continue
        for step, start in zip(steps, starts):
            if step.level > level:
                return start + 1, level, wanted[0]  # "V" then the digit
    return None


# Where-words (PATTERNS.md rule 6: a query without a relation asks where): a question that says
# none of them, and opens as a yes/no question or asks how many, asks for an attribute. "or"
# offers places ("is the hoover in the kitchen or the hall"); "seen", "spotted", "find", "leave",
# "put" make an indirect where. Checked against the gold of every set we have: no location target
# lacks them. Wide on purpose ("room" in "living room", "left" as a side): a where-word only
# keeps an answer as the model wrote it.
_WHERE = re.compile(r"\b(?:where|wheres|where's|whered|which|room|floor|storey|level|see|saw|seen|spot|spotted|"
                    r"notice|noticed|find|found|lost|located|go|gone|went|or|put|leave|left|keep|kept|anywhere|"
                    r"somewhere)\b")
_YES_NO = re.compile(r"(?:^|[,:;.!] )(?:is|are|was|were|isn't|aren't|has|have|does|do|did)\b")
# the words of a question that asks for an attribute by name, not by testing one of its values
_ASKS_BY_NAME = re.compile(r"\b(?:what|what's|whats|which|where|where's|who|who's|whose|how|tell|describe|know)\b")


@dataclass(frozen=True)
class Redo:
    """A fix of a finished answer (:func:`relevel`): its text before ``pos`` stays, ``text`` is
    written at ``pos``, and the model goes on from there under the grammar."""

    pos: int
    text: str
    fallback: str | None = None  # written instead where ``text`` does not tokenize as written


def place_redo(text: str, places: dict[str, int]) -> Redo | None:
    """:func:`unnamed_place` as a :class:`Redo`: the level digit and the place's name (given only
    "V1", the model wrote "V1 bedroom" for "the bedroom upstairs"), or the digit alone."""
    if (place := unnamed_place(text, places)) is None:
        return None
    pos, level, name = place
    return Redo(pos, f"{level} {name}", str(level))


def level_redo(text: str, level_of) -> Redo | None:
    """:func:`misplaced_level` as a :class:`Redo`: the level digit the lexicon gives the name."""
    if (fix := misplaced_level(text, level_of)) is None:
        return None
    return Redo(fix[0], str(fix[1]))


def plural_name(text: str, singular_of) -> Redo | None:
    """A node named in the plural ("where are the coat hangers" -> ``V4 coat hangers > V3 ?``):
    rule 4 makes names singular, so the first such name is redone as its singular
    (``singular_of(name)``, the lexicon's: None for a singular, a noun that exists only in the
    plural, or a name made with "of"), with what followed it (" >" or " ("), so that the model
    cannot write the plural's ending again, then goes on. Checked against the gold of every set
    we have: no name it makes singular. None when there is nothing to fix."""
    if (parsed := _parsed(text)) is None:
        return None
    pattern, starts = parsed
    for step, start in zip(pattern.steps, starts):
        if (one := singular_of(step.name)) is not None:
            pos = start + len(f"V{step.level}")
            end = pos + 1 + len(step.name)
            return Redo(pos, f" {one}{text[end:end + 2]}")  # the space joins the word after it (" coat")
    return None


# Words that single nothing out (rules 4 and 5 drop articles, prepositions, determiners and
# quantifiers): a qualifier of only these ("V3 bed (may)" for "how mnay beds", "V4 man (in)") is
# none. Not "can", "on", "off", "up": things and states ("the shelf with the can", "the lamp that's on").
_NO_QUALIFIER = frozenset(
    "a an the of in at by to from for with into onto and or is are was were be been may might could would "
    "should do does did many much any some all both most every each my your his her its our their this that "
    "these those it there here what which who where how i me we you they them him".split())
# A relation to the node after it in the chain ("the lead the man is holding" -> ``V4 man > V4
# lead``): the chain says it, as it says "held by the person" (rule 5). Not "held" or "carried":
# "the dog being carried" is singled out by it (``V4 dog (carried) > V4 collar``).
_HOLDING = frozenset({"holding", "carrying"})


def stray_qualifier(text: str) -> Redo | None:
    """A qualifier that singles nothing out (rule 5): one of only articles, prepositions,
    determiners, quantifiers, pronouns, question words, auxiliaries or modals (``_NO_QUALIFIER``:
    ``V3 bed (may)`` for "how mnay beds upstairs", the speller's "may"), or "holding" /
    "carrying" on a node that another node follows (``V4 man (holding) > V4 lead``: the chain
    is the relation). The first node with one is redone from its qualifiers without it, then
    " >". Checked against the gold of every set we have: none holds one. None when there is
    nothing to fix."""
    if (parsed := _parsed(text)) is None:
        return None
    pattern, starts = parsed
    for i, (step, start) in enumerate(zip(pattern.steps, starts)):
        followed = i + 1 < len(pattern.steps)
        kept = [q for q in step.qualifiers if not (set(q.split()) <= _NO_QUALIFIER or (followed and q in _HOLDING))]
        if kept != list(step.qualifiers):
            return _requalified(start, step, kept)
    return None


_DETERMINERS = frozenset({"the", "a", "an", "some", "my", "our", "your", "his", "her", "its", "their"})
_BE = frozenset({"is", "are", "was", "were"})


def _with_phrases(question: str):
    """For each "with" of ``question`` (up to its first "?"): the words before it, and up to four
    words after it less a determiner ("the box with the red lid on top" -> ``red lid on top``)."""
    words = WORD.findall(question.split("?", 1)[0])
    for i, word in enumerate(words):
        if word == "with" and 0 < i < len(words) - 1:
            after = words[i + 1:]
            yield words[:i], after[after[0] in _DETERMINERS:][:4]


def with_qualifier(text: str, question: str, singular_of, level_of, states: frozenset[str]) -> Redo | None:
    """What a thing is "with" is one qualifier of it, as said (rule 5: "the wall with the
    whiteboard" -> ``V3 wall (whiteboard)``, "the cabinet with the glass doors" -> ``V3 cabinet
    (glass doors)``). Redone where the answer cuts it in two (``V3 wardrobe (long, mirror)`` for
    "the wardrobe with the long mirror": one qualifier, ``long mirror``; not a pose after it,
    "the man with the hat sitting": ``(hat, sitting)``) or makes it a node of its own (``V4
    christmas lights > V4 box`` for "the box with the christmas lights": ``V4 box (christmas
    lights)``, the node dropped; where the answer lacks the thing named before "with", as in ``V3
    lid (red)`` for "the box with the red lid", that node becomes the thing, at its lexicon
    level, unless the answer has the thing's word in a qualifier: "the boy in the red hat with
    his dad"). Not where "with" is what the question asks ("is grandma with the kids").
    ``singular_of``, ``level_of``: the lexicon's (a name said in the plural, the level of a
    name); ``states``: its values of ``state`` (poses too). Checked against the gold of every set
    we have: 1,160 questions say "with" before a thing, and every one makes it a qualifier. None
    when there is nothing to fix, or when the pattern redone would break rule 2."""
    if (parsed := _parsed(text)) is None:
        return None
    (pattern, starts), steps = parsed, list(parsed[0].steps)

    def said(name: str, words: list[str]) -> bool:
        phrase = " ".join(words)
        return name == phrase or singular_of(phrase) == name

    qualifier_words = {w for step in steps for q in step.qualifiers for w in q.split()}
    for before, after in _with_phrases(question):
        phrases = [after[:k] for k in range(len(after), 0, -1)]  # the longest first
        owner, n = next(((i, n) for n in (3, 2, 1) for i, s in enumerate(steps) if len(before) >= n
                         and said(s.name, before[-n:])), (None, 0))
        # "is grandma with the kids": the question asks it, it singles grandma out of nothing
        determiner = len(before) > 1 and before[1] in _DETERMINERS
        if owner is not None and before[0] in _BE and len(before) == 1 + determiner + n:
            continue
        if owner is not None:
            quals = steps[owner].qualifiers
            for a in range(len(quals)):
                for b in range(len(quals), a + 1, -1):
                    if quals[b - 1] not in states and any(" ".join(quals[a:b]) == " ".join(p) for p in phrases):
                        return _requalified(starts[owner], steps[owner], [*quals[:a], " ".join(quals[a:b]), *quals[b:]])
        thing = next(((i, p) for p in phrases for i, s in enumerate(steps) if i != owner
                      and said(" ".join((*s.qualifiers, s.name)), p)), None)
        if thing is None:
            continue
        i, phrase = thing
        if owner is not None:
            node = steps[owner]
            steps[owner] = Node(node.level, node.name, (*node.qualifiers, " ".join(phrase)))
            del steps[i]
            first = min(i, owner)
        else:  # the thing before "with" left out: the node written for what it is with is that thing
            if before[-1] in qualifier_words:
                continue
            name = next((name for n in (3, 2, 1) if len(before) >= n
                         and level_of(name := singular_of(" ".join(before[-n:])) or " ".join(before[-n:]))), None)
            if name is None:
                continue
            steps[i], first = Node(level_of(name), name, (" ".join(phrase),)), i
        if validate_steps(tuple(steps), pattern.target) is not None:
            return None
        return _redo_step(text, starts[first], SEPARATOR.join([*(s.to_text() for s in steps[first:]), pattern.target.to_text()]))
    return None


_ENDS_A_NAME = _NO_QUALIFIER - {"of"}  # "the chest of drawers" is one name
# where a person is seen rather than placed ("is the baby on the monitor asleep", "is dad on the computer")
_SEEN_ON = frozenset({"tv", "television", "computer", "screen", "monitor", "mirror", "camera", "photo", "picture",
                      "laptop", "tablet", "phone"})
_STOREY_WORDS = frozenset({"first", "second", "third", "fourth", "ground", "top", "upper", "lower", "main", "bottom",
                           "middle"})


def anchor_node(text: str, question: str, relation_words, singular_of, level_of, is_being,
                states: frozenset[str], values: frozenset[str]) -> Redo | None:
    """A thing the question places another by ("the controllers next to the xbox", "the thermos
    in the lunch bag", "my husband asleep in his armchair") is a node, before the thing it
    places (rule 2: coarse to fine, the robot goes to the anchor first). Where the answer holds
    the placed thing (said just before the relation, or before a pose: ``states``) but not the
    anchor, the anchor is put in before it: a thing the lexicon knows at V3 or V4 (``level_of``;
    said in the plural too, ``singular_of``), at its level, with the words said before its name
    as qualifiers (``values``: the lexicon's, so that "light gray" is one), the rest of the
    answer after it (``V4 xbox > V4 controller > A count``). ``relation_words``: what people
    say for each relation (``Lexicon.relation_words``), and "at". Within one clause of the
    question ("the television. sorry, i'm in the car" places nothing) and only with a
    determiner after the relation ("on fire", "at night", "the book on plants" place nothing).
    Not an anchor: a person or a pet (``is_being``), a storey, a room, a value ("on the radiator
    orange?"), one of alternatives ("on the table or the shelf"), a small thing a person or a
    pet is in, on or at (they wear it or use it: "the girl in the red dress", "is mum on the
    phone"), a screen or a mirror a person is seen on (``_SEEN_ON``), "the light" one is in, the
    state a yes/no question tests ("is the kettle on the cups are out"), or a thing whose words
    the answer holds already ("the man in a black shirt", ``V3 nightstand``). Nor where the
    target is a where of a question that says "or", nor where the pattern would break rule 2.
    Checked against the gold of every set we have: no gold pattern leaves such an anchor out.
    None when there is nothing to fix."""
    if (parsed := _parsed(text)) is None:
        return None
    (pattern, starts), steps = parsed, list(parsed[0].steps)
    # places offered as alternatives for where a thing is are what it asks ("on the table, or in the drawer?")
    if isinstance(pattern.target, Query) and pattern.target.relation is None and re.search(r"\bor\b", question):
        return None
    held = {w for step in steps for phrase in (step.name, *step.qualifiers) for w in phrase.split()}
    relations = sorted((*relation_words, "at"), key=lambda r: -len(r.split()))  # "in front of" before "in"
    for clause in re.split(r"[.,;:!]", question.split("?", 1)[0]):
        if (redo := _anchor_in(clause, text, pattern, starts, steps, held, relations, singular_of, level_of,
                               is_being, states, values)) is not None:
            return redo
    return None


def _anchor_in(clause, text, pattern, starts, steps, held, relations, singular_of, level_of, is_being, states,
               values):
    """:func:`anchor_node` on one clause of the question."""
    words = WORD.findall(clause)
    firsts = {r.split()[0] for r in relations}

    def anchor_at(j: int) -> Node | None:
        """The thing named by the phrase from words[j] to the next function word or relation:
        its longest span the lexicon knows, the leftmost of those, outside the values it says
        ("the light brown base cabinet in the hall" -> "base cabinet", "the towel on the
        radiator orange?" -> "radiator"), singular, at its level, the words said before it its
        qualifiers (``V3 base cabinet (light brown)``, ``V3 shelf (bottom, blue)``); None if
        that is no V3 or V4 thing ("the tv room"), nor where it is one of alternatives the
        question asks between."""
        end = next((k for k in range(j, min(j + 6, len(words))) if words[k] in _ENDS_A_NAME or words[k] in firsts),
                   min(j + 6, len(words)))
        valued = [(k, m) for k in range(j, end) for m in range(k + 1, end + 1) if " ".join(words[k:m]) in values]

        def in_a_value(a: int, b: int) -> bool:  # "orange", or the "light" of "light blue"; not "double bed"
            return any((a, b) == (k, m) or (m - k > 1 and a < m and k < b and not (a <= k and m <= b)) for k, m in valued)

        known = [(m - k, -k, name, m) for k in range(j, end) for m in range(k + 1, end + 1) if not in_a_value(k, m)
                 and level_of(name := singular_of(" ".join(words[k:m])) or " ".join(words[k:m])) is not None]
        if not known:
            return None
        _, minus_start, name, stop = max(known)  # the longest, then the leftmost
        start = -minus_start
        if words[stop:stop + 1] == ["or"]:  # alternatives it asks between ("on the table or the shelf")
            return None
        if name == "floor" and start > j and words[start - 1] in _STOREY_WORDS:  # a storey (rule 7)
            return None
        if level_of(name) not in (3, 4) or is_being(name):
            return None
        quals, k = [], j  # the words before the name, each value of several words one qualifier ("light gray")
        while k < start:
            m = max((m for m in range(k + 1, start + 1) if " ".join(words[k:m]) in values), default=k + 1)
            quals.append(" ".join(words[k:m]))
            k = m
        return Node(level_of(name), name, tuple(quals))

    for i in range(1, len(words)):
        relation = next((r for r in relations if words[i:i + len(r.split())] == r.split()), None)
        if relation is None:
            continue
        j = i + len(relation.split())
        # a thing placed is said with its determiner ("in the lunch bag", "in his armchair"), not
        # a state, a time or a topic ("on fire", "at night", "the book on plants")
        if words[j:j + 1] == [] or words[j] not in _DETERMINERS:
            continue
        if (node := anchor_at(j + 1)) is None or not held.isdisjoint(node.name.split()) \
                or node.name.replace(" ", "") in {step.name.replace(" ", "") for step in steps}:  # "night stand"
            continue
        # the thing placed: a node of the answer named just before the relation, a pose between
        placed = next((k for back in (0, 1, 2) if set(words[i - back:i]) <= states for n in (3, 2, 1)
                       for k, step in enumerate(steps) if i - back - n >= 0
                       and step.name in {said := " ".join(words[i - back - n:i - back]), singular_of(said)}), None)
        if placed is None:
            continue
        # a person or a pet "in" or "on" a small thing wears it or uses it ("the girl in the red
        # dress", "is mum on the phone", "the dog on its lead"), and one on a screen is seen there
        if is_being(steps[placed].name) and (node.level == 4 and relation in ("in", "on", "at") or node.name in _SEEN_ON):
            continue
        # "is the kettle on the cups are out": the state it tests, then another sentence
        target = pattern.target
        if isinstance(target, Attribute) and target.name == "state" and relation in states and placed == len(steps) - 1:
            continue
        if node.name == "light" and relation == "in":  # "is the plant in the light"
            continue
        redone = (node, *steps[placed:])
        if validate_steps((*steps[:placed], *redone), pattern.target) is not None:
            return None
        return _redo_step(text, starts[placed], SEPARATOR.join([*(s.to_text() for s in redone), pattern.target.to_text()]))
    return None


def room_node(text: str, places: dict[str, int], level_of) -> Redo | None:
    """A room word and a thing's noun written as one V2 name (``V2 hall table > V3 ? (on)`` for
    "the silver thing on the hall table"): rule 4 makes a room word used as a modifier the room's
    own node, so the name is split into the room and the thing at its lexicon level (``V2 hall >
    V3 table``), the model writing on after it. Checked against the gold of every set we have: no
    V2 name of this kind. None when there is nothing to fix."""
    if (parsed := _parsed(text)) is None:
        return None
    pattern, starts = parsed
    for step, start in zip(pattern.steps, starts):
        if step.level != 2:
            continue
        words = step.name.split()
        for j in range(1, len(words)):
            room, thing = " ".join(words[:j]), " ".join(words[j:])
            if places.get(room) == 2 and (level := level_of(thing)) in (3, 4):
                end = start + len(f"V2 {step.name}")
                return _redo_step(text, start, f"V2 {room} > V{level} {thing}{text[end:end + 2]}")
    return None


def asked_attribute(text: str, question: str, asked: tuple[str, frozenset[str]] | None) -> Redo | None:
    """The attribute a question asks for by name (``asked``, :func:`attribute_asked`: "um so what
    color did we end up painting the accent wall" -> ``V3 accent wall > V3 ? (next to)``): rule 6
    makes the target the attribute the question asks for. A target that is not that attribute in
    either spelling is redone as it, singular and as said (rule 4: "colours" -> ``A colour``).
    A location query stays where the question also asks where ("what colour is it and where did
    I put it"). Checked against the gold of every set we have: 1,870 questions ask an attribute
    so, and every target is that attribute. None when there is nothing to fix."""
    if asked is None or (parsed := _parsed(text)) is None:
        return None
    (pattern, starts), (said, spellings) = parsed, asked
    if isinstance(pattern.target, Attribute) and pattern.target.name in spellings:
        return None
    # a where the question asks too ("what colour is it and where did i put it") keeps its query
    where = isinstance(pattern.target, Query) and pattern.target.relation is None
    if where and _WHERE.search(re.sub(r"\bwhich\b", "", question)):
        return None
    return _redo_step(text, starts[-1], f"A {said}")


# Attributes a "what ..." question does not ask by that name: where something is is a query
# (rule 6: "what location is the fridge in" asks ``V2 ?``), and "what number of people" a count
_NOT_ASKED_BY_NAME = frozenset({"location", "position", "existence", "count", "number of people"})
# what follows "what colour" when it asks for the colour: a verb ("what colour is the sofa", "what
# colour did we paint the wall") or nothing, not a noun ("what label maker is on the desk") nor
# the rest of an aside ("i forgot what colour it is")
_ASKING_VERB = r"(?:is|are|was|were|'s|s|does|do|did|has|have|had|would|should|could|will|can)"


def attribute_asked(question: str, attributes: dict[str, frozenset[str]],
                    is_being=None) -> tuple[str, frozenset[str]] | None:
    """The attribute a question (up to its first "?") asks for by its words, as the pattern
    writes it, and the targets that answer it (``attributes``: each attribute's name -> its
    spellings, ``Lexicon.attribute_spellings``); None if it asks none so:
    - a name after "what" or "which" and before a verb or the end ("what colours are the
      chairs", "which brand is the kettle"), as said and singular;
    - "what time is it" or "what time does ... say" (show, read...): ``time shown``, not "what
      time did the kids go to bed";
    - "how many", or a misspelling of "many" after "how" ("how mnay beds": the speller leaves a
      word two real words are one edit from as typed; not "how mary is doing"), with no unit
      after it ("how many degrees is the oven set to"): ``count`` (rule 6);
    - "what does ... say" in one clause, naming no attribute ("what does the note on the fridge
      say"; not "what does the label of the jar say", "what do they do, the nanny says...", nor
      what someone said, "what did grandma say"): ``writing``, the generator's reading, or what a
      display shows (``time shown``, ``screen content``...: "what does the clock say");
    - "what is ... doing" that opens the question, of a person or a pet ("what are the kids doing
      upstairs", "what is the girl on the sofa doing"; ``is_being``, the lexicon's, or he, she,
      they): ``activity``; not "what is the
      washing machine doing", nor "what are my keys doing in the fridge"."""
    asked = question.split("?", 1)[0]
    names = sorted((a for a in attributes if a not in _NOT_ASKED_BY_NAME), key=len, reverse=True)
    match = re.search(r"\b(?:what|which) (" + "|".join(map(re.escape, names)) + rf")s?(?:'s|\s+{_ASKING_VERB}\b|\s*$)",
                      asked)
    if match is not None:
        return match[1], attributes[match[1]]
    if re.search(rf"\bwhat time (?:is it\b|{_ASKING_VERB}\b[^,;.!]*\b(?:says?|shows?|shown|reads?|displays?)\b)", asked):
        return "time shown", attributes.get("time shown", frozenset({"time shown"}))
    how = re.search(rf"\bhow ([a-z]+) (?!{_ASKING_VERB}\b|{_UNITS}\b)", asked + " ")
    if how and (how[1] == "many" or len(how[1]) >= 4 and one_edit(how[1], "many")):
        return "count", attributes.get("count", frozenset({"count"}))
    if re.search(r"\bwhat (?:does|do)\b[^,;.!]*\bsay\b", asked) and not _said(asked, attributes):
        return "writing", frozenset({"writing", *(a for a in _SHOWN if a in attributes)})
    doing = re.search(r"\bwhat(?:'s|s| is| are| was| were) ([^,;.!]*?) ?\bdoing\b(?! in\b| on\b)", asked)
    if doing and asked.find("what") == doing.start() and (subject := doing[1].split()) and is_being is not None and (
            subject[-1] in ("he", "she", "they")
            or any(is_being(" ".join(subject[k:k + n])) for n in (1, 2) for k in range(len(subject)))):
        return "activity", attributes.get("activity", frozenset({"activity"}))
    return None


# what "how many" counts that is no thing ("how many degrees is the oven set to": a setting)
_UNITS = r"(?:degrees|minutes|hours|seconds|days|weeks|months|years|times|percent|miles|metres|meters|inches|feet)"
# what a thing may say besides its writing: a display's reading ("what does the clock say")
_SHOWN = ("text", "time shown", "number shown", "month shown", "screen content", "temperature")


def offered_places(question: str, places: dict[str, int]) -> tuple[str, str, int] | None:
    """Two storeys or two rooms of ``places`` (:func:`question_places`) that the question offers
    as alternatives ("is the hoover in the kitchen or the hall", "upstairs or downstairs"): the
    first pair and their level, or None."""
    asked = question.split("?", 1)[0]
    for a, level in places.items():
        for b, other in places.items():
            if a != b and level == other and re.search(
                    rf"(?<![\w'-]){re.escape(a)}(?:'s)?,? or (?:in |on |at )?(?:the )?{re.escape(b)}(?![\w'-])", asked):
                return a, b, level
    return None


def offered_place(text: str, offered: tuple[str, str, int] | None) -> Redo | None:
    """Places the question offers as alternatives (:func:`offered_places`) for a thing the
    answer asks about with a query ("is the study upstairs or downstairs" -> ``V1 upstairs > V2
    study > V3 ? (below)``) are what it asks: no node of the pattern, and its target the query
    at their level (``V2 study > V1 ?``). Checked against the gold of every set we have: 360
    such questions, every one so. An answer with an attribute target is left as the model wrote
    it: "are there towels in the bathroom or the kitchen" asks existence. A node named by one of
    the places is dropped (the answer redone from it with the next node's level), then a target
    that is not that query is redone as it. None when there is nothing to fix, when the node is
    followed by the target alone, or when the query would not be coarser than the node before it
    (rule 2)."""
    if offered is None or (parsed := _parsed(text)) is None or not isinstance(parsed[0].target, Query):
        return None
    (pattern, starts), (a, b, level) = parsed, offered
    steps = [*pattern.steps, pattern.target]
    for i, step in enumerate(pattern.steps):
        if step.level == level and step.name in (a, b):
            after = steps[i + 1]
            if not isinstance(after, Node):
                return None
            return _redo_step(text, starts[i], f"V{after.level}")
    if pattern.target == Query(level) or rule_violation(pattern.steps[-1].level, Query(level)) is not None:
        return None
    return _redo_step(text, starts[-1], f"V{level} ?")


def _redo_step(text: str, start: int, written: str) -> Redo:
    """A :class:`Redo` that writes a step anew from ``start``, with the space before it, as a
    tokenizer that joins a space to the word after it (" V") needs."""
    pos = max(start - 1, 0)
    return Redo(pos, text[pos:start] + written)


def asked_value(text: str, question: str, values_of) -> Redo | None:
    """The value a yes/no question tests, written as a qualifier of the node it asks about
    ("did i leave the garage door open" -> ``V2 garage > V3 door (open) > A state``): rule 5
    makes qualifiers the words that single a node out, and rule 6 makes the tested value the
    attribute asked for (``V3 door > A state``), so it is no qualifier. Redone from that node's
    qualifiers without it, then " >". Only where the question (up to its first "?") asks by a
    value, not by name (none of ``_ASKS_BY_NAME``: what, which, how, tell, know..., nor the
    attribute's own word: "what is the activity of the girl sleeping" keeps ``(sleeping)``), says
    exactly one value of the attribute (``values_of(attribute)``, the lexicon's), and ends with
    it: "is the open window locked" tests "locked" and keeps ``(open)``, "is the made bed tidy"
    keeps ``(made)``. None when there is nothing to fix."""
    if (parsed := _parsed(text)) is None:
        return None
    (pattern, starts), asked = parsed, question.split("?", 1)[0]
    target = pattern.target
    if isinstance(target, Query) or _ASKS_BY_NAME.search(asked) or _said(asked, [target.name]):
        return None
    said = _said(asked, values_of(target.name))
    node = pattern.steps[-1]
    # the value a yes/no question tests ends it ("is the door open"); one before the end is a
    # qualifier of a value the lexicon does not know ("is the made bed tidy")
    if len(said) != 1 or said[0] not in node.qualifiers or not _ends_with(asked, said[0]):
        return None
    return _requalified(starts[len(pattern.steps) - 1], node, [q for q in node.qualifiers if q != said[0]])


# a question whose last word is a value it does not test: whether something is there ("is
# there a light on"), how many, what a sign says ("does the sign say closed"), a name ("is the
# dog called honey"), what a thing has on ("does the cat have a collar on"), a setting ("is the
# heating turned up"), what is done to it ("being worn")
_NOT_A_TEST = re.compile(r"\b(?:there|theres|there's|anything|anyone|anybody|something|someone|somebody|count|"
                         r"number of|say|says|said|read|reads|written|name|named|called|have|has|had|got|wear|wears|"
                         r"wearing|being|turn|turned|set)\b")
# values that end a yes/no question in another sense: "is the hallway clear", "is the picture
# straight", "is the milk still fresh" (its freshness)
_OTHER_SENSE = frozenset({"clear", "natural", "straight", "fresh", "stale"})
_BEFORE_A_NOUN = _NO_QUALIFIER | {"last", "first", "other"}  # "did the kids eat the last orange"


def value_tested(text: str, question: str, attribute_of_value, attributes) -> Redo | None:
    """The attribute a yes/no question tests by ending with one of its values ("hob on?", "kettle
    on?", "is the duvet stripy", "are any of the windows open"): rule 6 makes the target the
    attribute tested (``V3 hob > A state``, not ``A existence`` nor a where; "Is the mug red?" ->
    ``A color``). ``attribute_of_value(value)``: that attribute, or None (``Lexicon.attribute_of_value``).
    Only where the question (up to its first "?") asks by a value, not by name (none of
    ``_ASKS_BY_NAME``, a misspelt "where", nor an attribute's name: "the brand of the stove
    that's on"), nor where (``_WHERE``), nor in another sense (``_NOT_A_TEST``: whether
    something is there, what a sign says, a setting...), and ends with the value, not said as a
    noun ("in the flat"), not the end of a name the answer holds ("the wine glass"), not a word
    of ``_OTHER_SENSE`` ("is the hallway clear"). Checked against the gold of every set we have:
    811 questions end so, every one labelled with that attribute. A target in either spelling
    stands ("colour"); any other is redone as the attribute, the model writing on. None when
    there is nothing to fix."""
    if (parsed := _parsed(text)) is None:
        return None
    (pattern, starts), asked = parsed, question.split("?", 1)[0].strip(" .!,")
    words = asked.split()
    if (_ASKS_BY_NAME.search(asked) or _NOT_A_TEST.search(asked) or _WHERE.search(question) or _said(asked, attributes)
            or any(one_edit(w, where) for w in words if len(w) >= 4 for where in ("where", "wheres", "which"))):  # "wheer"
        return None
    # a value said as a noun is none tested ("in the flat", "the last orange"), nor one that ends
    # a name ("is the spoon in the wine glass", "are we out of toilet paper")
    value, tested = next(((v, a) for n in (3, 2, 1) if len(words) > n and words[-n - 1] not in _BEFORE_A_NOUN
                          and (v := " ".join(words[-n:])) not in _OTHER_SENSE and (a := attribute_of_value(v))),
                         (None, None))
    target = pattern.target
    if (tested is None or isinstance(target, Attribute) and target.name in attributes.get(tested, ())
            or any(f" {step.name}".endswith(f" {value}") for step in pattern.steps)):
        return None
    return _redo_step(text, starts[-1], f"A {tested}")


def _requalified(start: int, node: Node, kept: list[str]) -> Redo:
    """A :class:`Redo` of the node at ``start`` from after its name: only the qualifiers
    ``kept``, then " >", the model writing on."""
    return Redo(start + len(f"V{node.level} {node.name}"), (f" ({', '.join(kept)})" if kept else "") + SEPARATOR.rstrip())


def unasked_location(text: str, question: str) -> Redo | None:
    """A location target (``V3 ?``) for a question that asks no where ("is my husband asleep in
    his armchair" -> ``V4 husband > V3 ?``): a yes/no question, or one that asks how many, with
    none of the where-words (``_WHERE``: where, which room, seen, find, or...; after its first
    "?" too), asks for an attribute (rule 6: how many -> ``A count``; a yes/no question, the
    attribute it tests or ``A existence``). Redone from the target as " A" (" A count" for how
    many), the model choosing the rest. None when there is nothing to fix."""
    if (parsed := _parsed(text)) is None:
        return None
    (pattern, starts), asked = parsed, question.split("?", 1)[0]
    # the where-words anywhere: an afterthought may ask it ("are they in a bag? i can't find them")
    if not isinstance(pattern.target, Query) or pattern.target.relation is not None or _WHERE.search(question):
        return None
    how_many = "how many" in asked
    if not how_many and not _YES_NO.search(asked):
        return None
    return _redo_step(text, starts[-1], "A count" if how_many else "A")


# Heads that name no kind of thing ("the round thing", "that white object"): a question that asks
# what such a thing is asks a query (rule 6: "What is the red object on the bed?" is `V3 bed > V4 ?
# (on)`), unless it asks an attribute of it by name ("what is the colour of the thing on the shelf").
GENERIC_HEADS = frozenset({"thing", "object", "item"})
# "what's the round thing hanging on the wall": up to three words before the head, none a
# preposition ("what is the name on the item" asks a name), and after it where it is, or nothing
# ("what are those objects made of", "what's the thing's colour" ask an attribute)
_WHAT_GENERIC = re.compile(r"\bwhat(?:'s| is| are|s)\s+(?:the|that|this|those|these)\s+"
                           r"(?:(?!(?:of|on|in|at|for|from|with|by|to)\b)[a-z'-]+\s+){0,3}?"
                           r"(?:" + "|".join(sorted(GENERIC_HEADS)) + r")s?"
                           r"(?:$|\s+(?:on|in|under|next|by|beside|behind|near|above|below|inside|over|underneath|"
                           r"beneath|around|against|at|to|left|right|hanging|sitting|lying|leaning|standing)\b)")


def generic_node(text: str, question: str) -> Redo | None:
    """A node named by a generic head (``V4 round thing > A title`` for "what's the round thing
    hanging on the wall"), where the question asks what that thing is: rule 6 makes it a query
    that says nothing of the thing, so the answer is redone from that node as ``V4 ?``, the model
    writing the relation (:func:`query_level` then puts a query beside a V3 node at V3). None
    when there is nothing to fix, or no node before it for a query to hang on (rule 1)."""
    if not _WHAT_GENERIC.search(question.split("?", 1)[0]) or (parsed := _parsed(text)) is None:
        return None
    pattern, starts = parsed
    for i, step in enumerate(pattern.steps):
        if i > 0 and step.name.split()[-1] in GENERIC_HEADS:
            return Redo(starts[i] + 1, "4 ?")  # "V" then the digit
    return None


def query_level(text: str) -> Redo | None:
    """A query with a relation at another level than rule 6 gives it: what is on or in a node is
    ``V4 ? (on)``, ``V4 ? (in)``; what is next to, near, under, behind... a V3 node is at V3, around
    a V4 node at V4 (``V3 tv > V4 ? (next to)`` becomes ``V3 tv > V3 ? (next to)``). Redone from the
    query's level digit, the query written whole. None when it is at its level, for a query
    beside a room or a storey (the rule says nothing of those), or for no valid pattern."""
    if (parsed := _parsed(text)) is None:
        return None
    pattern, starts = parsed
    query, anchor = pattern.target, pattern.steps[-1].level
    if not isinstance(query, Query) or query.relation is None or anchor < 3:
        return None
    level = 4 if query.relation in ("on", "in") else anchor
    if query.level == level:
        return None
    return Redo(starts[-1] + 1, f"{level} ? ({query.relation})")  # "V" then the digit


def _ends_with(text: str, phrase: str) -> bool:
    """``text`` (a question up to its "?") ends with the words of ``phrase``."""
    return re.search(rf"(?<![\w'-]){re.escape(phrase)}[\s.!,]*$", text) is not None


def _said(text: str, phrases) -> list[str]:
    """The phrases ``text`` says as whole words, each time it says one (the longest where they overlap)."""
    if not phrases:
        return []
    names = sorted(phrases, key=len, reverse=True)
    return re.findall(r"(?<![\w'-])(" + "|".join(map(re.escape, names)) + r")(?![\w'-])", text)


CHECKS = ("offered", "place", "room", "plural", "level", "qualifier", "with", "anchor", "attribute", "value", "tested", "where",
          "generic", "query level")


def answer_checks(question: str, lexicon) -> dict:
    """The checks ``levels: lexicon`` runs on a finished parse of ``question``, by name
    (:data:`CHECKS`; each ``text -> Redo | None``; :func:`relevel`), coarse to fine: the places
    it offers as alternatives, the storeys and rooms it names, a room misnamed, names in the
    plural, the levels of the names the lexicon knows, qualifiers that single nothing out or
    are cut in two, the things it places others by, then
    the target (the attribute it asks for by name, the value a yes/no question tests as a
    qualifier and as its target, a where it does not ask, a generic thing it asks about, a query's
    level)."""
    places = question_places(question, lexicon.places_in)
    offered = offered_places(question, places)
    # offered places are alternatives, never a node to put in
    named = {p: lv for p, lv in places.items() if offered is None or p not in offered[:2]}
    asked, states = attribute_asked(question, lexicon.attribute_spellings, lexicon.is_being), lexicon.attribute_values("state")
    checks = [lambda t: offered_place(t, offered), lambda t: place_redo(t, named),
              lambda t: room_node(t, places, lexicon.level_of), lambda t: plural_name(t, lexicon.singular_of),
              lambda t: level_redo(t, lexicon.level_of), stray_qualifier,
              lambda t: with_qualifier(t, question, lexicon.singular_of, lexicon.level_of, states),
              lambda t: anchor_node(t, question, lexicon.relation_words, lexicon.singular_of, lexicon.level_of,
                                    lexicon.is_being, states, lexicon.tested_values),
              lambda t: asked_attribute(t, question, asked),
              lambda t: asked_value(t, question, lexicon.attribute_values),
              lambda t: value_tested(t, question, lexicon.attribute_of_value, lexicon.attribute_spellings),
              lambda t: unasked_location(t, question), lambda t: generic_node(t, question), query_level]
    return dict(zip(CHECKS, checks, strict=True))


def relevel(tokens: list[int], reason: str, detokenize, tokenize, redecode, checks: dict,
            max_fixes: int = 6) -> tuple[list[int], str, list[str]]:
    """The answer redone where ``checks`` (:func:`answer_checks`) find it breaks a reading of the
    contract that the lexicon or the question settles (``levels: lexicon``).

    A greedy parser chooses a node's level before its name, and a 135M model sometimes writes a
    name it knows at the wrong level ("V3 speaker"), drops a storey or a room the question names
    ("are the kids awake upstairs" -> ``V4 kid > A state``: rule 3 names what the question
    mentions, a storey is a V1 node by rule 7, a room word a V2 node by rule 4), keeps the value a
    yes/no question tests as a qualifier or asks another attribute ("hob on?" -> ``A existence``),
    makes a node of a place offered as an alternative ("kitchen or hall?"), writes a room and a
    thing as one name (``V2 hall table``) or a name in the plural, keeps a qualifier that singles
    nothing out, cuts what a thing is "with" in two, leaves out the thing another is placed by
    ("the controllers next to the xbox"), answers a yes/no question with a where or a "what colour", "how many" or "what
    does it say" question with another target, names the generic thing a question asks about, or
    puts a query at another level than rule 6. The first check that returns a :class:`Redo` not
    tried before is made: the answer's tokens up to its ``pos``, the tokens of its ``text``
    (``tokenize(text) -> ids``; its ``fallback`` where they do not detokenize as written), then
    ``redecode(forced)`` (greedy again, under the grammar, from the cache), so the model writes
    the rest of the pattern after it rather than having its text patched. ``redecode(forced) -> (tokens after forced, reason)``, or None when the grammar
    refuses the forced tokens. A fix that cannot be made (the tokens do not split at ``pos``, the
    grammar refuses, the redone answer would not end with "stop" or is the answer again) leaves
    the answer as it was, and the other checks go on. ``max_fixes``: six, as one fix can undo
    another that the next pass makes again (a storey put in, the model wrote an offered room
    back as a node). Returns the tokens, the finish reason and the names of the checks whose
    fixes were made, in order.
    """
    made, tried = [], set()
    while len(made) < max_fixes and reason == "stop":
        text = detokenize(tokens)
        for name, check in checks.items():
            redo = check(text)
            if redo is None or (text[:redo.pos], redo.text) in tried:
                continue
            tried.add((text[:redo.pos], redo.text))  # a fix is tried once: if the model undoes it, its answer stands
            j = next((k for k in range(len(tokens) + 1) if len(detokenize(tokens[:k])) >= redo.pos), None)
            if j is None or detokenize(tokens[:j]) != text[:redo.pos]:
                continue  # the tokens do not split there
            forced = None
            for written in (redo.text, redo.fallback):
                ids = tokens[:j] + tokenize(written) if written else None
                # a tokenizer that puts a space of its own before a text would write "V1  upstairs"
                if ids is not None and detokenize(ids) == text[:redo.pos] + written:
                    forced = ids
                    break
            more = redecode(forced) if forced is not None else None
            # refused, cut off, or the same answer again: the answer before it stands
            if more is None or more[1] != "stop" or detokenize(forced + more[0]) == text:
                continue
            tokens, reason = forced + more[0], more[1]
            made.append(name)
            break
        else:
            break
    return tokens, reason, made


def redecoder(slot: KVSlot, prompt: list[int], new_chooser, is_stop, max_tokens: int, deadline: float,
              drafter: Drafter | None = None, fast_forward: bool = True):
    """``redecode(forced)`` for :func:`relevel`: greedy decoding of ``prompt`` + ``forced`` with a
    fresh chooser that has accepted ``forced`` (None if its grammar refuses them); what follows
    the common prefix is all that is evaluated, so redoing a node costs the passes after it."""

    def redecode(forced: list[int]):
        if len(forced) >= max_tokens:
            return None
        chooser = new_chooser()
        try:
            for t in forced:
                if not chooser.allows(t):
                    return None
                chooser.accept(t)
            return greedy_decode(slot, prompt + forced, chooser, is_stop, max_tokens - len(forced), deadline, drafter,
                                 fast_forward=fast_forward)
        finally:
            chooser.close()

    return redecode


def pass_costs(slot: KVSlot, context: list[int], sizes, repeats: int = 7) -> dict[int, float]:
    """Median seconds of one pass over ``n`` tokens for each ``n`` in ``sizes``, appended to
    ``context`` (a real prompt, so the attention spans what a request's does) in ``slot``,
    whose cache is empty afterwards."""
    import statistics

    n_max = max(sizes)
    if len(context) <= n_max or len(context) >= slot.n_ctx:
        raise ValueError(f"a context of {len(context)} tokens cannot time passes over {n_max}")
    head, tail = context[:-n_max], context[-n_max:]
    slot.keep(0)
    slot.eval(head)
    times: dict[int, list[float]] = {n: [] for n in sizes}
    for _ in range(repeats):  # interleaved, so a burst of load on the host falls on every size
        for n in sizes:
            slot.keep(len(head))
            t = time.perf_counter()
            slot.eval(tail[:n], n_logits=n)
            times[n].append(time.perf_counter() - t)
    slot.keep(0)
    return {n: statistics.median(ts) for n, ts in times.items()}


def choose_draft(costs: dict[int, float], yields: dict[int, float] = DRAFT_YIELD, margin: float = 0.05) -> int:
    """The number of draft tokens (0: none) that writes the most tokens per second, given the
    time of a pass over ``n`` tokens (``costs[n]``; k drafts make a pass over k+1) and the
    tokens written per pass with k drafts (``yields[k]``). Drafting must win by ``margin``:
    a tie is noise, and plain decoding is the simpler path."""
    rate = {k: y / costs[k + 1] for k, y in yields.items() if k + 1 in costs}
    best = max(rate, key=rate.get)
    return best if best == 0 or rate[best] > rate[0] * (1 + margin) else 0


def auto_draft(slot: KVSlot, context: list[int], most: int = DEFAULT_DRAFT) -> tuple[int, dict[int, float]]:
    """The draft length for this host (``prompt_lookup: auto``), at most ``most``: passes over 1
    to ``most + 1`` tokens timed after ``context`` in ``slot`` (about half a second), then
    :func:`choose_draft`. Lengths past :data:`DRAFT_YIELD`'s are not tried: nothing says they
    would write more per pass. Returns the length (0: no drafts) and the seconds per pass over n
    tokens."""
    most = min(most, max(DRAFT_YIELD))
    costs = pass_costs(slot, context, range(1, most + 2))
    return choose_draft(costs), costs


def common_prefix(a: list[int], b: list[int]) -> int:
    """The length of the longest common prefix of ``a`` and ``b``."""
    n = 0
    for x, y in zip(a, b):
        if x != y:
            break
        n += 1
    return n


def greedy_decode(slot: KVSlot, prompt: list[int], chooser, is_stop, max_tokens: int, deadline: float,
                  drafter: Drafter | None = None, done=None, fast_forward: bool = True) -> tuple[list[int], str]:
    """Greedy decoding of ``prompt`` in ``slot``: the tokens written and the finish reason
    ("stop": an end-of-generation token, not included; "length"; "deadline").

    Only the prompt after the slot's common prefix is evaluated (its last token at least, for
    the logits). With ``fast_forward``, the tokens the grammar allows alone (``chooser.forced()``: the
    "V" that opens a pattern, the rest of a word once begun) are written without a choice and
    go into the next pass together with the token before them: one pass, and one row of
    logits, for the run. With a ``drafter``, each pass (the prompt's included) also evaluates
    the tokens it guesses come next, and keeps those the model would have written itself,
    checked one by one with ``chooser`` (greedy, under the grammar or not). Either way the output
    is the plain greedy output, in fewer passes (up to float rounding: a batch runs other kernels
    than one token, so a near tie can fall the other way; 1 of 60 regression questions differed
    with drafts on SmolLM2). ``done(tokens)``: true when the answer cannot go on (a perception
    class under its grammar), which saves the pass that would only write the end-of-turn token.
    """
    if not prompt or len(prompt) >= slot.n_ctx:
        raise ValueError(f"the prompt is {len(prompt)} tokens; the context holds {slot.n_ctx}")
    max_tokens = min(max_tokens, slot.n_ctx - len(prompt))
    slot.keep(min(common_prefix(slot.tokens, prompt), len(prompt) - 1))
    out: list[int] = []

    def finish(reason: str, n_cached: int) -> tuple[list[int], str]:
        # the cache past what was written is a void draft (forced tokens write past a draft too)
        slot.keep(min(n_cached, common_prefix(slot.tokens, prompt + out)))
        if drafter and reason == "stop":
            drafter.learn(out, prompt)
        return out, reason

    def write(t: int) -> tuple[list[int], str] | None:
        """Write ``t``; the result if the answer ends with it."""
        chooser.accept(t)
        out.append(t)
        if done is not None and done(out):
            return finish("stop", len(prompt) + len(out) - 1)
        if len(out) >= max_tokens:
            return finish("length", len(prompt) + len(out) - 1)
        return None

    def write_forced() -> tuple[list[int], str] | bool | None:
        """Write what the grammar forces: the result if the answer ends, True if any was written."""
        run = chooser.forced() if fast_forward else []
        for t in run:
            if is_stop(t):
                return finish("stop", len(prompt) + len(out))
            if (end := write(t)) is not None:
                return end
        return bool(run)

    if isinstance(end := write_forced(), tuple):
        return end
    while True:
        # what the cache lacks: the prompt after the common prefix, then the tokens written since
        # the last pass (all of prompt + out if a cache that cannot drop a tail had to start over)
        pending = (prompt + out)[len(slot.tokens):]
        while len(pending) > slot.n_batch:  # longer than a batch: the head in batch-sized passes
            slot.eval(pending[:slot.n_batch])
            pending = pending[slot.n_batch:]
        room = min(max_tokens - len(out) - 1, slot.n_ctx - len(slot.tokens) - len(pending), slot.n_batch - len(pending))
        draft = drafter.draft(prompt + out, room) if drafter and room > 0 else []
        rows = slot.eval(pending + draft, n_logits=1 + len(draft))
        # slot.tokens: prompt, out, then the draft; rows[i] follows the i-th token before the draft's end
        for i, row in enumerate(rows):
            t = chooser.choose(row)
            if is_stop(t):
                return finish("stop", len(prompt) + len(out))
            if (end := write(t)) is not None:
                return end
            if isinstance(end := write_forced(), tuple):
                return end
            if end or (i < len(draft) and t != draft[i]):
                break  # forced tokens follow, or the model disagrees with the draft: the rest of it is void
        if time.monotonic() > deadline:
            return finish("deadline", len(prompt) + len(out) - 1)
        # the cache: what agrees with the prompt and out[:-1], so the next pass has a token to evaluate
        slot.keep(min(len(prompt) + len(out) - 1, common_prefix(slot.tokens, prompt + out)))
