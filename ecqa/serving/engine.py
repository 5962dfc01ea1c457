"""What answers a request: three engines behind one ``complete(task, messages, deadline)``,
and the two tasks built on it (:func:`parse_question`, :func:`perceive`).

- ``llama-cpp``: llama-cpp-python over a GGUF, greedy, constrained by PATTERNS.md's grammar
  over the question's own words (``names: question``, ``ecqa.decoding.grammars.parse_regex``, run by
  llguidance).
  One ``Llama`` per instance (model copy), with ``parallel`` engines on it that decode together;
  consecutive prompts of a task share the fixed instruction prefix, which stays in the KV cache
  (only the tokens after the longest common prefix of the previous prompt are evaluated).
- ``transformers``: ``ecqa.inference.hf.HFGenerator``'s greedy generation, unconstrained; the text
  is then checked with ``ecqa.pattern.parse`` like every engine's. No grammar: a model that
  writes an invalid pattern gets a 422, never a 200.
- ``openai``: any OpenAI-compatible server, sent the GBNF grammar in the ``grammar`` field
  (llama.cpp's server and llama-cpp-python's read it) or ``ecqa.pattern.regex()`` as
  ``guided_regex`` (vLLM). With ``chat_template`` (a GGUF) the prompt is rendered here with the
  model's own template and sent to ``/v1/completions``; without it the messages go to
  ``/v1/chat/completions`` and the server renders them.

Engines are not thread-safe; the pool (:mod:`ecqa.serving.pool`) gives each to one thread at a time.
"""

from __future__ import annotations

import copy
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass, field

from ecqa.confidence import confidence
from ecqa.decoding.grammars import parse_grammar, parse_relations, parse_words
from ecqa.inference import PERCEIVE_MAX_TOKENS, Generation, PromptTooLong, Task  # noqa: F401 - the engines' API
from ecqa.inference.chat import gguf_chat
from ecqa.inference.hf import HFGenerator
from ecqa.inference.llama import PERCEIVE_GBNF, LlamaModel
from ecqa.pattern import Attribute, Pattern, PatternError, parse, regex
from ecqa.prompts import PERCEPTION_CLASSES, parse_messages, perceive_messages
from ecqa.serving.settings import ServeSettings
from ecqa.words import default_speller, whole_words


class DeadlineExceeded(Exception):
    """The request's deadline passed while it waited or while the model wrote."""


class ModelOutputError(Exception):
    """The model's answer is not a valid pattern (or perception class)."""

    def __init__(self, message: str, output: str, detail: dict | None = None):
        super().__init__(message)
        self.output = output
        self.detail = detail or {}


# ---------------------------------------------------------------------------------------------
# llama.cpp
# ---------------------------------------------------------------------------------------------
class LlamaCppEngine(LlamaModel):
    """``ecqa.inference.llama.LlamaModel`` built from the server's settings: the evaluation's
    decoding (``ecqa eval --model FILE.gguf --grammar question --readings all``), one KV slot
    per task, plus the perception cache."""

    def __init__(self, settings: ServeSettings):
        s = settings
        draft = "auto" if s.prompt_lookup == "auto" else (s.prompt_lookup_tokens if s.prompt_lookup else 0)
        super().__init__(s.model, n_ctx=s.n_ctx, n_threads=s.threads, n_threads_batch=s.threads_batch,
                         n_gpu_layers=s.n_gpu_layers, lora=s.lora, grammar=s.names if s.grammar else "none",
                         readings=s.readings, draft=draft, draft_max=s.prompt_lookup_tokens, max_tokens=s.max_tokens,
                         fast_forward=s.fast_forward, parallel=s.parallel, flash_attn=s.flash_attn)
        self.name = s.name
        self.settings = s
        self.perception_cache = PerceptionCache(s.perception_cache) if s.perception_cache else None


# ---------------------------------------------------------------------------------------------
# transformers
# ---------------------------------------------------------------------------------------------
class TransformersEngine:
    """HFGenerator's greedy generation, one conversation at a time. No constrained decoding:
    the answer is validated afterwards, and the deadline is checked after generation only."""

    def __init__(self, settings: ServeSettings):
        import torch

        torch.set_num_threads(settings.threads)
        self.settings = settings
        self.name = settings.name
        self.perception_cache = PerceptionCache(settings.perception_cache) if settings.perception_cache else None
        self.generators = {"parse": HFGenerator(settings.model, dtype=settings.dtype, batch_size=1,
                                                max_new_tokens=settings.max_tokens, device="cpu")}
        # the perception answer is one word: the same model, a shorter budget
        self.generators["perceive"] = _shorter(self.generators["parse"], PERCEIVE_MAX_TOKENS)

    def complete(self, task: Task, messages: list[dict], deadline: float, max_tokens: int | None = None) -> Generation:
        t0 = time.perf_counter()
        gen = self.generators[task]
        text = gen.generate([messages])[0]
        reason = "deadline" if time.monotonic() > deadline else "stop"
        return Generation(text, reason, seconds=time.perf_counter() - t0)

    def close(self) -> None:
        self.generators.clear()


def _shorter(gen, max_new_tokens: int):
    short = copy.copy(gen)  # shares the model and the tokenizer
    short.max_new_tokens = max_new_tokens
    return short


# ---------------------------------------------------------------------------------------------
# An OpenAI-compatible server
# ---------------------------------------------------------------------------------------------
class OpenAIEngine:
    """Forwards to ``{base_url}/v1/completions`` with the prompt rendered here from the served
    model's template (read from a GGUF with gguf-py, so the remote model sees what it was trained
    on), or, with no ``chat_template``, to ``/v1/chat/completions`` with the messages. The
    constraint travels as ``grammar`` (llama.cpp) or ``guided_regex`` (vLLM)."""

    def __init__(self, settings: ServeSettings):
        import httpx

        self.settings = settings
        self.name = settings.name
        self.perception_cache = PerceptionCache(settings.perception_cache) if settings.perception_cache else None
        if settings.chat_template:
            self.chat, self.stop, tokens = gguf_chat(settings.chat_template)
            self.known_words = whole_words(tokens)
        else:  # the server's own template and stop tokens; real words from the speller's list
            self.chat, self.stop, self.known_words = None, None, frozenset()
        parse_grammar("What color is the vase?", settings.names, self.known_words)  # loads the lexicon now
        headers = {"Authorization": f"Bearer {settings.upstream_api_key}"} if settings.upstream_api_key else {}
        self.http = httpx.Client(base_url=settings.base_url.rstrip("/"), headers=headers,
                                 timeout=settings.deadline_s)

    def complete(self, task: Task, messages: list[dict], deadline: float, max_tokens: int | None = None) -> Generation:
        import httpx

        t0 = time.perf_counter()
        body = {"model": self.settings.model, "max_tokens": max_tokens or (self.settings.max_tokens if task == "parse" else PERCEIVE_MAX_TOKENS),
                "temperature": 0.0, "top_k": 1, "top_p": 1.0, "min_p": 0.0, "repeat_penalty": 1.0,
                "frequency_penalty": 0.0, "presence_penalty": 0.0}
        if self.chat is not None:
            route, body["prompt"], body["stop"] = "/v1/completions", self.chat.render(messages), self.stop
        else:
            route, body["messages"] = "/v1/chat/completions", messages
        constraint, names = self.settings.constraint, self.settings.names
        if constraint == "grammar":
            body["grammar"] = parse_grammar(messages[-1]["content"], names, self.known_words) \
                if task == "parse" else PERCEIVE_GBNF
        elif constraint == "guided_regex" and task == "parse":
            question = messages[-1]["content"]
            body["guided_regex"] = regex(parse_words(question, names, self.known_words), parse_relations(question, names))
        elif constraint == "guided_regex":
            body["guided_regex"] = "|".join(PERCEPTION_CLASSES)
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            raise DeadlineExceeded("the deadline passed before the upstream call")
        try:
            r = self.http.post(route, json=body, timeout=remaining)
        except httpx.TimeoutException:
            raise DeadlineExceeded("the upstream server did not answer before the deadline") from None
        except httpx.HTTPError as e:
            raise UpstreamError(f"the upstream server failed: {type(e).__name__}") from None
        if r.status_code != 200:
            raise UpstreamError(f"the upstream server answered {r.status_code}")
        try:
            out = r.json()
            choice, usage = out["choices"][0], out.get("usage") or {}
            text = choice["text"] if self.chat is not None else (choice.get("message") or {}).get("content") or ""
        except (ValueError, KeyError, IndexError, TypeError, AttributeError):
            raise UpstreamError(f"the upstream server's answer is not a completion: {r.text[:200]!r}") from None
        return Generation(str(text).strip(), choice.get("finish_reason") or "stop",
                          usage.get("prompt_tokens", 0), usage.get("completion_tokens", 0), time.perf_counter() - t0)

    def close(self) -> None:
        self.http.close()


class UpstreamError(Exception):
    """The OpenAI-compatible server behind the openai engine failed."""


ENGINES = {"llama-cpp": LlamaCppEngine, "transformers": TransformersEngine, "openai": OpenAIEngine}


def load_engine(settings: ServeSettings):
    default_speller()  # the speller's index (under a second to build) at start-up, not in the first request
    return ENGINES[settings.engine](settings)


def load_engines(settings: ServeSettings) -> list:
    """One model copy's engines, one per worker thread: the engine, and with ``parallel`` > 1
    (llama-cpp) its forks, which decode together in one batched context and share its
    perception cache."""
    engine = load_engine(settings)
    try:
        return [engine, *(engine.fork() for _ in range(settings.parallel - 1))]
    except BaseException:
        engine.close()
        raise


# ---------------------------------------------------------------------------------------------
# The two tasks
# ---------------------------------------------------------------------------------------------
@dataclass
class ParseResult:
    pattern: Pattern
    timing_ms: dict[str, float] = field(default_factory=dict)
    tokens: dict[str, int] = field(default_factory=dict)
    confidence: float | None = None  # the pattern's, perception aside (ecqa.confidence); None: the engine gives none
    alternatives: list[tuple[Pattern, float | None]] = field(default_factory=list)  # n_best > 1: the next readings


def _check_deadline(gen: Generation) -> Generation:
    if gen.finish_reason == "deadline":
        raise DeadlineExceeded("the deadline passed while the model was writing")
    return gen


class PerceptionCache:
    """The model's perception answers by (attribute, object), least recently used out first.

    Decoding is greedy and deterministic, so a cached answer is the answer the model would give
    (up to the float rounding of batched passes, ``parallel``);
    a robot asks about the same few dozen attributes all day, and the second prompt costs as
    much as the parse (and evicts the parse instruction from the KV cache)."""

    def __init__(self, size: int):
        self.size, self.items, self.hits, self.misses = size, OrderedDict(), 0, 0
        self.lock = threading.Lock()  # the forks of a parallel engine share one cache

    def get(self, key: tuple[str, str | None]) -> str | None:
        with self.lock:
            value = self.items.get(key)
            if value is None:
                self.misses += 1
                return None
            self.hits += 1
            self.items.move_to_end(key)
            return value

    def put(self, key: tuple[str, str | None], value: str) -> None:
        with self.lock:
            self.items[key] = value
            self.items.move_to_end(key)
            while len(self.items) > self.size:
                self.items.popitem(last=False)


def perceive(engine, attribute: str, obj: str | None, deadline: float) -> tuple[str, Generation]:
    cache: PerceptionCache | None = getattr(engine, "perception_cache", None)
    if cache is not None and (hit := cache.get((attribute, obj))) is not None:
        return hit, Generation(hit, "stop")
    gen = _check_deadline(engine.complete("perceive", perceive_messages(attribute, obj), deadline))
    if gen.text not in PERCEPTION_CLASSES:
        raise ModelOutputError(f"the model's perception answer {gen.text[:40]!r} is not one of "
                               f"{list(PERCEPTION_CLASSES)}", gen.text)
    if cache is not None:
        cache.put((attribute, obj), gen.text)
    return gen.text, gen


def _perceived(engine, pattern: Pattern, deadline: float, result: ParseResult | None = None) -> Pattern:
    """``pattern`` with the perception class of its attribute target (asked of the model where
    the pattern has none); the time and tokens counted into ``result``."""
    if pattern.perception is not None or not isinstance(pattern.target, Attribute):
        return pattern
    cls, pgen = perceive(engine, pattern.target.name, pattern.last_node.name, deadline)
    if result is not None:
        result.timing_ms["perceive"] = result.timing_ms.get("perceive", 0.0) + pgen.seconds * 1000
        result.tokens["prompt"] += pgen.prompt_tokens
        result.tokens["generated"] += pgen.completion_tokens
    return pattern.with_perception(cls)


def parse_question(engine, question: str, deadline: float, with_perception: bool = True,
                   n_best: int = 1) -> ParseResult:
    """The model's pattern for ``question``, valid by ``ecqa.pattern.parse`` or an exception;
    with ``n_best`` > 1 (llama-cpp) also up to ``n_best - 1`` alternatives, each with its confidence."""
    gen = _check_deadline(engine.complete("parse", parse_messages(question), deadline,
                                          **({"n_best": n_best} if n_best > 1 else {})))
    try:
        pattern = parse(gen.text)
    except PatternError as e:
        why = "it stopped at the token limit" if gen.finish_reason == "length" else "it broke the pattern rules"
        raise ModelOutputError(f"the model's output is not a valid pattern ({why}): {e.message}", gen.text,
                               {"position": e.position, "rule": e.rule, "incomplete": e.incomplete,
                                "finish_reason": gen.finish_reason}) from None
    calibration = getattr(engine, "calibration", None)
    result = ParseResult(pattern, {"parse": gen.seconds * 1000},
                         {"prompt": gen.prompt_tokens, "generated": gen.completion_tokens},
                         confidence(gen.logprob, calibration))
    for text, logprob in gen.alternatives:
        try:  # decoded under the grammar, so valid; one that is not would be dropped, not served
            result.alternatives.append((parse(text), confidence(logprob, calibration)))
        except PatternError:
            continue
    if with_perception:
        result.pattern = _perceived(engine, pattern, deadline, result)
        result.alternatives = [(_perceived(engine, p, deadline, result), c) for p, c in result.alternatives]
    return result
