"""A GGUF under llama.cpp (llama-cpp-python): what the edge device runs, what ``ecqa serve``
serves and what ``ecqa eval --model FILE.gguf`` scores, all through :class:`LlamaModel`.

    model = LlamaModel("exports/ecqa-Q8_0.gguf")            # the served defaults
    model.complete("parse", parse_messages("Is the door open?")).text   # 'V3 door > A state'

The prompt is the chat template stored in the GGUF, rendered as transformers renders it
(``ecqa.inference.chat``); the template's own text is tokenized with special tokens parsed and
the user's text without, so a question that contains "<|im_end|>" cannot close its own turn (for
ordinary questions the ids are exactly those of ``apply_chat_template``). Decoding is
``ecqa.decoding.loop.greedy_decode``: greedy, stopping at an end-of-generation token, one KV slot per
task so each task's instruction stays cached, speculative lookup drafts where this host's passes
make them pay (the output is the greedy output). ``grammar``: "question" (the pattern grammar of
PATTERNS.md with names, qualifiers and relations from the question: served), "free" (the grammar
alone) or "none" (the model alone); ``readings``: "all" (the answer is redone from where it
breaks a reading the lexicon or the question settles: a name at another level than the
lexicon's, a storey or room left out, a tested value as a qualifier, the attribute a
question asks, a query's level; ``ecqa.readings`` and
``ecqa.decoding.loop.relevel``; served), "none" (the model's answer as it wrote it) or the names of
some (``ecqa.readings.select``).
"""

from __future__ import annotations

import copy
import logging
import math
import os
import time
from collections import Counter
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext
from pathlib import Path
from queue import Queue
from typing import Literal

from ecqa.confidence import Calibration, load_beside
from ecqa.decoding.contexts import BatchedContext, KVSlot, SeqSlot, end_of_generation
from ecqa.decoding.drafting import DEFAULT_DRAFT, Drafter, auto_draft, choose_fast_forward, pass_costs
from ecqa.decoding.grammars import (
    GrammarError,
    Greedy,
    GreedyGrammar,
    guidance_tokenizer,
    parse_regex,
    perceive_gbnf,
    perceive_regex,
    tokenizer_words,
)
from ecqa.decoding.loop import greedy_decode, redecoder, relevel
from ecqa.inference import PERCEIVE_MAX_TOKENS, Generation, PromptTooLong, Task
from ecqa.inference.chat import ChatTemplate
from ecqa.lexicon import load_lexicon
from ecqa.prompts import PERCEPTION_CLASSES, parse_messages
from ecqa.readings import bind, select

PERCEIVE_GBNF = perceive_gbnf()  # for an upstream server (ecqa.serving.engine.OpenAIEngine)
PERCEIVE_REGEX = perceive_regex()
_USER_SLOT = "\x00ecqa-user-text\x00"  # stands for the user's text while the template renders
CONTEXT_MARGIN = 8  # tokens the answer needs at least after the prompt
MAX_N_BEST = 5  # alternatives cost one redecode each: a robot asks back between a few readings, not dozens
log = logging.getLogger("ecqa.inference")


def complete_all(decoders: list[LlamaModel], conversations: list[list[dict]], task: Task = "parse") -> list[str]:
    """The answers to ``conversations``, as many at a time as there are ``decoders`` (a
    ``parallel`` model and its forks), each decoder on its own thread."""

    free: Queue = Queue()
    for d in decoders:
        free.put(d)

    def answer(messages: list[dict]) -> str:
        d = free.get()
        try:
            return d.complete(task, messages).text
        finally:
            free.put(d)

    with ThreadPoolExecutor(len(decoders)) as pool:
        return list(pool.map(answer, conversations))


def check_gguf(path: str | Path, what: str = "model", fix: str = "`ecqa export` writes one") -> Path:
    """``path`` if it is a GGUF file; else a FileNotFoundError that says what it is instead, and
    ``fix`` (llama.cpp's own error for a file it cannot read is a bare "Failed to load model")."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such GGUF file ({what})")
    with open(path, "rb") as f:
        if f.read(4) != b"GGUF":
            raise FileNotFoundError(f"{path}: not a GGUF file (it does not start with 'GGUF'); {fix}")
    return path


GRAMMARS = ("none", "free", "question")  # the model alone; the pattern grammar; over the question's words


class LlamaModel:
    """A GGUF and its decoding. The defaults are the served ones: ``grammar="question"``,
    ``readings="all"``, drafts where they pay (``draft="auto"``, at most ``draft_max``).
    ``parallel``: how many decoders (this one and its forks, :meth:`fork`, one per thread) share
    one batched context, their passes run together (:class:`ecqa.decoding.contexts.BatchedContext`)."""

    is_fork = False

    def __init__(self, path: str | Path, *, n_ctx: int = 512, n_threads: int | None = None,
                 n_threads_batch: int | None = None, n_gpu_layers: int = 0, lora: str | Path | None = None,
                 grammar: Literal["none", "free", "question"] = "question",
                 readings: str | Sequence[str] = "all", draft: int | Literal["auto"] = "auto",
                 draft_max: int = DEFAULT_DRAFT, max_tokens: int = 64, fast_forward: bool | Literal["auto"] = "auto",
                 parallel: int = 1,
                 flash_attn: bool = True):
        from llama_cpp import Llama

        if grammar not in GRAMMARS:
            raise ValueError(f"grammar: {grammar!r}; one of {', '.join(GRAMMARS)}")
        if parallel < 1:
            raise ValueError(f"parallel: {parallel}; at least 1")
        path = check_gguf(path)
        if lora is not None:
            check_gguf(lora, "LoRA adapter")
        self.name = str(path) if lora is None else f"{path}+{lora}"
        self.path, self.n_ctx, self.max_tokens, self.grammar = path, n_ctx, max_tokens, grammar
        self.readings = select(readings)  # before the model loads: a misspelt name fails at once
        # MODEL.gguf.confidence.json (ecqa calibrate): a confidence that means what it says; it was
        # fitted on this file's answers, so not for it under an adapter
        self.calibration: Calibration | None = load_beside(path) if lora is None else None
        # the tokens the grammar forces, written without a choice in the next pass (greedy_decode);
        # "auto": where this host's passes make it pay (below, once the model is loaded)
        self.fast_forward = fast_forward
        # Default half the cores, for the prompt too (llama-cpp-python would take all of them
        # there). More threads than free cores is far slower, not faster: llama.cpp's threads
        # spin while they wait, and on a busy 2-core machine 2 threads were 40x slower than 1.
        n_threads = n_threads or max(1, (os.cpu_count() or 2) // 2)
        # Flash attention: on this 2-core host a one-token pass 11.5 ms against 13.2, a question
        # 188 against 205 ms (SmolLM2 Q8_0); with parallel decoding its kernel skips the cells of
        # the other sequences, which the plain one computes and masks (docs/serving.md)
        self.llm = Llama(model_path=str(path), n_ctx=n_ctx, n_batch=n_ctx, n_threads=n_threads,
                         n_threads_batch=n_threads_batch or n_threads, n_gpu_layers=n_gpu_layers,
                         lora_path=str(lora) if lora else None, seed=0, verbose=False, flash_attn=flash_attn)
        self.chat = self._chat_of(self.llm, path)
        self.is_stop = end_of_generation(self.llm)
        # the real words of the tokenizer, for telling a misspelling (ecqa.words)
        self.known_words = tokenizer_words(self.llm) if grammar == "question" else frozenset()
        # parallel > 1: one context whose sequences are decoded together, two (parse, perceive)
        # for this model and for each of its forks (fork()), one fork per server thread
        self.shared = BatchedContext(self.llm, 2 * parallel, n_ctx) if parallel > 1 else None
        self.forks_left = parallel - 1
        self.slots = self._new_slots(0)
        self.lexicon = load_lexicon()  # the readings': its levels, storeys, rooms and values
        self.guidance = guidance_tokenizer(self.llm) if grammar != "none" else None
        # the perception grammar is the same for every request: compiled once, copied per request
        self._perceive = GreedyGrammar(self.guidance, PERCEIVE_REGEX) if grammar != "none" else None
        warm = self.prompt_tokens(parse_messages("What color is the vase?"))  # fails now if the template hides the user text
        if grammar != "none":
            self.parse_grammar("What color is the vase?")  # loads the lexicon now, not in a request
        self.pass_ms: dict[int, float] = {}  # draft "auto": what a pass over n tokens took here
        self.fast_forward_ms: dict[int, float] = {}  # fast_forward "auto": the same, one row of logits
        if parallel > 1 and draft == "auto":
            # auto times one sequence's passes; batched, every draft token is paid once per
            # sequence of the pass, so drafts pay less there than the timing says: none
            draft = 0
        self.draft_tokens = self._draft_tokens(draft, draft_max, warm)
        if self.fast_forward == "auto":  # the passes over 1 and 2 tokens as fast forward runs them, about 0.1 s
            costs = pass_costs(self.slots["parse"], warm, (1, 2), all_logits=False)
            self.fast_forward_ms = {k: round(c * 1000, 2) for k, c in costs.items()}
            self.fast_forward = choose_fast_forward(self.fast_forward_ms)
        self.drafters = {task: Drafter(self.draft_tokens) if self.draft_tokens else None for task in self.slots}
        self.finish_reasons: list[str] = []  # generate(): "stop" or "length", one per conversation of the last call
        self.logprobs: list[float] = []  # generate(): each answer's log-probability over its choices (Generation.logprob)
        self.grammar_fallbacks = 0  # parses decoded under the free grammar after the question's failed
        self.fixes: Counter[str] = Counter()  # the fixes the readings made, by name (ecqa.readings.NAMES)

    def _new_slots(self, index: int) -> dict[str, KVSlot | SeqSlot]:
        if self.shared is None:
            return {"parse": KVSlot.of(self.llm), "perceive": KVSlot.new(self.llm, self.n_ctx)}
        return {"parse": self.shared.slot(2 * index), "perceive": self.shared.slot(2 * index + 1)}

    def fork(self) -> LlamaModel:
        """Another decoder on this model's weights and batched context (``parallel``), with its
        own sequences, drafter and counters: one per thread, and each thread's passes are run
        together with the others'. ``parallel - 1`` forks at most; a fork's ``close`` frees nothing."""
        if self.shared is None or self.forks_left < 1:
            raise RuntimeError(f"no fork left: this model was made with parallel={self.shared.n_seq // 2 if self.shared else 1}")
        index = self.shared.n_seq // 2 - self.forks_left
        self.forks_left -= 1
        other = copy.copy(self)
        other.slots = self._new_slots(index)
        other.drafters = {task: Drafter(self.draft_tokens) if self.draft_tokens else None for task in other.slots}
        other._perceive = self._perceive.copy() if self._perceive is not None else None
        other.finish_reasons, other.logprobs, other.grammar_fallbacks, other.forks_left = [], [], 0, 0
        other.is_fork = True
        other.fixes = Counter()
        return other

    @staticmethod
    def _chat_of(llm, path: Path) -> ChatTemplate:
        meta = llm.metadata

        def text(token_id: str | None) -> str | None:
            return None if token_id is None else llm.detokenize([int(token_id)], special=True).decode("utf-8", "replace")

        return ChatTemplate.of(meta.get("tokenizer.chat_template"), text(meta.get("tokenizer.ggml.bos_token_id")),
                               text(meta.get("tokenizer.ggml.eos_token_id")), str(path))

    def _draft_tokens(self, draft: int | str, draft_max: int, context: list[int]) -> int:
        """Draft tokens per pass: ``draft``, or with "auto" what :func:`auto_draft` picks, up to
        ``draft_max``, from passes timed on this host now (kernels and cores decide it more than
        the model: drafting paid on the AVX-512 hosts and lost on an AVX2 one)."""
        if draft != "auto":
            return int(draft)
        n, costs = auto_draft(self.slots["parse"], context, draft_max)
        self.pass_ms = {k: round(c * 1000, 2) for k, c in costs.items()}
        return n

    def render(self, messages: list[dict]) -> str:
        return self.chat.render(messages)

    def prompt_tokens(self, messages: list[dict]) -> list[int]:
        *head_msgs, user = messages
        text = self.render([*head_msgs, {**user, "content": _USER_SLOT}])
        if text.count(_USER_SLOT) != 1:
            raise ValueError("the chat template does not place the user's text verbatim once")
        head, tail = text.split(_USER_SLOT)

        def tok(s: str, special: bool) -> list[int]:
            return self.llm.tokenize(s.encode("utf-8"), add_bos=False, special=special) if s else []

        return tok(head, True) + tok(user["content"], False) + tok(tail, True)

    def complete(self, task: Task, messages: list[dict], deadline: float = math.inf,
                 max_tokens: int | None = None, n_best: int = 1) -> Generation:
        """The answer to one conversation of ``task`` ("parse" or "perceive"); with ``n_best`` > 1
        (parse, under a grammar) also up to ``n_best - 1`` alternatives (:meth:`_alternatives`)."""
        if not 1 <= n_best <= MAX_N_BEST:
            raise ValueError(f"n_best: {n_best}; 1 to {MAX_N_BEST}")
        t0 = time.perf_counter()
        tokens = self.prompt_tokens(messages)
        if len(tokens) >= self.n_ctx - CONTEXT_MARGIN:
            raise PromptTooLong(f"the text makes a prompt of {len(tokens)} tokens; the context (n_ctx) holds "
                                f"{self.n_ctx}, with room for the answer under {self.n_ctx - CONTEXT_MARGIN}")
        limit = max_tokens or (self.max_tokens if task == "parse" else PERCEIVE_MAX_TOKENS)
        n_best = n_best if task == "parse" and self.grammar != "none" else 1
        question = messages[-1]["content"]
        try:
            out, reason, choices, alternatives = self._decode(task, tokens, question, self.grammar, limit, deadline,
                                                              n_best)
        except GrammarError as e:
            if task != "parse" or self.grammar != "question":
                raise
            # llguidance gave up on this question's grammar (its work bound, on an odd question):
            # the pattern grammar without the question's words still makes every answer valid
            log.warning("the question's grammar failed (%s); decoding under the pattern grammar alone", e)
            self.grammar_fallbacks += 1
            out, reason, choices, alternatives = self._decode(task, tokens, question, "free", limit, deadline, n_best)
        return Generation(self._text(out).strip(), reason, len(tokens), len(out), time.perf_counter() - t0,
                          logprob=sum(choices.values()), choices=tuple(choices.values()), alternatives=alternatives)

    def _decode(self, task: Task, tokens: list[int], question: str, grammar: str, limit: int,
                deadline: float, n_best: int = 1):
        """The answer's tokens, its finish reason, the model's choices in it (by position:
        ``ecqa.decoding.grammars.Choices``) and its alternatives (``n_best``)."""
        # the parse grammar is the question's own: its words are the names a pattern may use
        if grammar == "none":
            new_chooser = Greedy
        else:  # relevel redoes a node with a fresh chooser: a copy of one compiled once
            template = GreedyGrammar(self.guidance, self.parse_grammar(question, grammar)) \
                if task == "parse" else self._perceive
            new_chooser = template.copy

        # under its grammar a perception answer ends with its class: no pass for the end of turn
        done = self._is_class if task == "perceive" and self.grammar != "none" else None
        chooser = new_chooser()
        if n_best > 1:
            chooser.choices.runner_ups = {}
        # parallel: counted in only now, the grammar compiled (milliseconds the others' pass would wait)
        with self.shared.decoding() if self.shared is not None else nullcontext():
            try:
                out, reason = greedy_decode(self.slots[task], tokens, chooser, self.is_stop, limit, deadline,
                                            self.drafters[task], done, self.fast_forward)
            finally:
                chooser.close()
            greedy, choices = (out, reason), dict(chooser.choices)
            redecode = redecoder(self.slots[task], tokens, new_chooser, self.is_stop, limit, deadline,
                                 self.drafters[task], self.fast_forward)
            out, reason, choices = self._read(question, out, reason, choices, redecode, task)
            alternatives = self._alternatives(question, greedy, chooser.choices, redecode, n_best,
                                              self._text(out)) if n_best > 1 and reason == "stop" else []
        return out, reason, choices, alternatives

    def _read(self, question: str, out: list[int], reason: str, choices: dict, redecode, task: Task = "parse",
              counted: bool = True):
        """The answer redone where it breaks a reading (``readings``; parse only); ``counted``:
        its fixes go into ``fixes`` (the answer's, not an alternative's)."""
        if task != "parse" or not self.readings:
            return out, reason, choices
        out, reason, made, choices = relevel(out, reason, self._text, self._tokens, redecode,
                                             bind(question, self.lexicon, self.readings), choices=choices)
        if counted:
            self.fixes.update(made)
        return out, reason, choices

    def _alternatives(self, question: str, greedy: tuple[list[int], str], choices, redecode, n_best: int,
                      answer: str) -> list[tuple[str, float]]:
        """The next most probable answers after ``answer``: the greedy answer turned at one choice
        to the token the model liked next (the most probable turns first, twice as many as
        wanted, as some lead to an answer already found), written on greedily from there under
        the grammar, then read as the answer is (``readings``); each with its log-probability over
        its choices. Beam search would find the exact n best; this costs one redecode from the
        turn per alternative, in the cache, and finds the alternatives that differ in one
        decision, which is what a robot can ask back about."""
        out, _ = greedy
        found: dict[str, float] = {}
        turns = sorted(choices.runner_ups.items(), key=lambda kv: -kv[1][1])[:2 * (n_best - 1)]
        for pos, (token, logp) in turns:
            head = {k: v for k, v in choices.items() if k < pos} | {pos: logp}
            if self.is_stop(token):  # the answer could have ended there
                alt, alt_reason, alt_choices = out[:pos], "stop", head
            else:
                more = redecode(out[:pos] + [token])
                if more is None or more[1] != "stop":
                    continue
                alt, alt_reason, alt_choices = out[:pos] + [token] + more[0], "stop", head | more[2]
            alt, alt_reason, alt_choices = self._read(question, alt, alt_reason, alt_choices, redecode, counted=False)
            text = self._text(alt).strip()
            if alt_reason == "stop" and text != answer.strip() and text not in found:
                found[text] = sum(alt_choices.values())
        return sorted(found.items(), key=lambda kv: -kv[1])[:n_best - 1]

    def generate(self, conversations: list[list[dict]], progress=None, task: Task = "parse") -> list[str]:
        """One answer per conversation (the interface ``HFGenerator`` shares); their finish
        reasons in ``finish_reasons``, their log-probabilities in ``logprobs``."""
        out, self.finish_reasons, self.logprobs = [], [], []
        for messages in conversations:
            gen = self.complete(task, messages)
            out.append(gen.text)
            self.finish_reasons.append(gen.finish_reason)
            self.logprobs.append(gen.logprob)
            if progress is not None:
                progress.update(1)
        return out

    def parse_grammar(self, question: str, grammar: str | None = None) -> str:
        """The regex a parse of ``question`` decodes under (``grammar``: this model's by default)."""
        return parse_regex(question, grammar or self.grammar, self.known_words)

    def _tokens(self, text: str) -> list[int]:
        """The tokens of a piece of an answer ("1 upstairs", " >"), as a fix forces them."""
        return self.llm.tokenize(text.encode(), add_bos=False, special=False)

    def _text(self, ids: list[int]) -> str:
        return self.llm.detokenize(ids).decode("utf-8", errors="replace")

    def _is_class(self, out: list[int]) -> bool:
        return self._text(out) in PERCEPTION_CLASSES

    def close(self) -> None:
        if self.is_fork:
            return
        for slot in self.slots.values():
            slot.close()
        if self.shared is not None:
            self.shared.close()
        self.llm.close()
