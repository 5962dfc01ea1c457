"""The grammar choosers: llguidance over the whole vocabulary (:class:`GreedyGrammar`), the plain
argmax (:class:`Greedy`), and the grammars they run: the pattern grammar over each question's own
words (``names: question``), the free pattern grammar and the perception grammar."""

from __future__ import annotations

import ctypes
import math

import numpy as np

from ecqa.pattern import gbnf, regex
from ecqa.prompts import PERCEPTION_CLASSES
from ecqa.words import question_words, said_relations, whole_words


class GrammarError(RuntimeError):
    """llguidance failed on a grammar: it rejected it, or ran out of its work bound ("fuel") on
    an odd question. The server then decodes under the question-free pattern grammar."""



NEGLIGIBLE = 20.0  # logits this far under the chosen token's add nothing a confidence can show



class Choices(dict):
    """The model's choices in one answer, by the answer's token position: the log-probability of
    the token chosen there among the tokens the grammar allowed (a softmax over those logits
    alone), the sum of which is how sure the model was of the answer (``ecqa.confidence``). A
    token the grammar allowed alone is no choice and is not noted (with ``fast_forward`` such
    tokens are written without a pass); neither is one a reading forced (``relevel``). The
    softmax is over the allowed tokens within :data:`NEGLIGIBLE` of the chosen one's logit (the
    others add at most 150k * e^-20, 3e-4, to the normaliser), so a choice costs 25-40 us on
    SmolLM2's 49k-token vocabulary however many tokens the grammar allows, against 6-12 ms for
    the pass before it (the whole allowed set cost up to 290 us where the grammar allows half).

    ``runner_ups`` (a dict, where the caller wants alternatives: ``n_best``): also the best token
    the model did not choose at each position, and its log-probability, what the next most
    probable answers begin with (``LlamaModel.complete``)."""

    def __init__(self, *args, runner_ups: dict[int, tuple[int, float]] | None = None):
        super().__init__(*args)
        self.runner_ups = runner_ups

    def note(self, pos: int, logits: np.ndarray, token: int, allowed: np.ndarray | None) -> None:
        if allowed is not None and np.count_nonzero(allowed) < 2:
            return  # the grammar allowed this token alone: no choice
        near = logits > logits[token] - NEGLIGIBLE
        row = logits[near if allowed is None else near & allowed]
        top = float(row.max())
        norm = top + math.log(float(np.exp(row - top).sum()))
        self[pos] = float(logits[token]) - norm
        if self.runner_ups is not None:
            rest = np.where(allowed, logits, -np.inf) if allowed is not None else logits.copy()
            rest[token] = -np.inf
            second = int(np.argmax(rest))
            self.runner_ups[pos] = (second, float(logits[second]) - norm)

    def copy(self) -> Choices:
        return Choices(self, runner_ups=None if self.runner_ups is None else dict(self.runner_ups))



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
        self.n, self.choices = 0, Choices()  # tokens accepted; the model's choices among them

    def _check(self, what: str) -> None:
        if self.matcher.is_error():  # its message ends with the whole grammar: the first line says why
            raise GrammarError(f"{what}: {self.matcher.get_error().splitlines()[0][:200]}")

    def copy(self) -> GreedyGrammar:
        """A chooser at this one's parse state: microseconds, where compiling the grammar again
        takes milliseconds (3.4 ms for a question's grammar on SmolLM2's vocabulary)."""
        other = object.__new__(GreedyGrammar)
        other.matcher = self.matcher.deep_copy()
        other.n, other.choices = self.n, self.choices.copy()
        return other

    def _bits(self) -> np.ndarray:
        bits = np.frombuffer(self.matcher.compute_bitmask(), dtype=np.uint32)
        self._check("the grammar failed")
        return bits

    def choose(self, logits: np.ndarray) -> int:
        allowed = np.unpackbits(self._bits().view(np.uint8), bitorder="little")[:len(logits)].view(bool)
        best = int(np.argmax(logits))  # a tuned model's best token is nearly always legal
        if not allowed[best]:
            if not allowed.any():
                raise GrammarError("the grammar allows no token here")
            best = int(np.argmax(np.where(allowed, logits, -np.inf)))
        self.choices.note(self.n, logits, best, allowed)
        return best

    def allows(self, token: int) -> bool:
        """Whether the grammar accepts ``token`` next."""
        return bool(self._bits()[token >> 5] >> (token & 31) & 1)

    def accept(self, token: int) -> None:
        if not self.matcher.consume_token(token):
            self._check(f"the grammar refused token {token}")
            raise GrammarError(f"the grammar refused token {token}")
        self.n += 1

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
    """Plain greedy choice (the grammar off): the same interface as GreedyGrammar, every token allowed."""

    def __init__(self):
        self.n, self.choices = 0, Choices()

    def choose(self, logits: np.ndarray) -> int:
        best = int(np.argmax(logits))
        self.choices.note(self.n, logits, best, None)
        return best

    @staticmethod
    def allows(token: int) -> bool:
        return True

    def accept(self, token: int) -> None:
        self.n += 1

    @staticmethod
    def forced() -> list[int]:
        return []

    def close(self) -> None:
        pass
