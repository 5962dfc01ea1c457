"""What answers a request: three engines behind one ``complete(task, messages, deadline)``,
and the two tasks built on it (:func:`parse_question`, :func:`perceive`).

- ``llama-cpp``: llama-cpp-python over a GGUF, greedy, constrained by ``ecqa.pattern.gbnf()``
  over the question's own words (``names: question``, ``ecqa.decoding.parse_grammar``).
  One ``Llama`` per instance; consecutive prompts share the fixed instruction prefix, which
  llama-cpp-python keeps in the KV cache (it evaluates only the tokens after the longest
  common prefix of the previous prompt).
- ``transformers``: ``ecqa.eval.run.HFGenerator``'s greedy generation, unconstrained; the text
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

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from ecqa.datagen.lexicon import load_lexicon
from ecqa.decoding import (
    Drafter,
    Greedy,
    GreedyGrammar,
    KVSlot,
    auto_draft,
    digit_tokens,
    end_of_generation,
    greedy_decode,
    parse_grammar,
    parse_relations,
    parse_words,
    perceive_gbnf,
    redecoder,
    relevel,
    tokenizer_words,
)
from ecqa.eval.gguf import LlamaCppGenerator, _compile
from ecqa.pattern import Attribute, Pattern, PatternError, parse, regex
from ecqa.prompts import PERCEPTION_CLASSES, parse_messages, perceive_messages
from ecqa.serving.settings import ServeSettings
from ecqa.words import whole_words

Task = Literal["parse", "perceive"]
PERCEIVE_GBNF = perceive_gbnf()
PERCEIVE_MAX_TOKENS = 4  # "remote" and "close" are one or two tokens in every tokenizer we ship
_USER_SLOT = "\x00ecqa-user-text\x00"  # stands for the user's text while the template renders


@dataclass
class Generation:
    text: str
    finish_reason: str  # "stop" | "length" | "deadline"
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0


class DeadlineExceeded(Exception):
    """The request's deadline passed while it waited or while the model wrote."""


class PromptTooLong(Exception):
    """The request's text makes a prompt the context cannot hold: the request's fault, not the
    model's. 512 characters fit in most tokenizers, not in all: a character can take 4 byte tokens."""


class ModelOutputError(Exception):
    """The model's answer is not a valid pattern (or perception class)."""

    def __init__(self, message: str, output: str, detail: dict | None = None):
        super().__init__(message)
        self.output = output
        self.detail = detail or {}


# ---------------------------------------------------------------------------------------------
# llama.cpp
# ---------------------------------------------------------------------------------------------
class LlamaCppEngine:
    """A GGUF under llama-cpp-python, decoded by :func:`greedy_decode` under the pattern grammar,
    one :class:`KVSlot` per task. The prompt is rendered by the same code as the evaluation
    (``LlamaCppGenerator.render``: the GGUF's template as transformers renders it), but the
    user's text is tokenized without parsing special tokens, so a question that contains
    "<|im_end|>" cannot close its own turn. For ordinary questions the ids are the same as
    ``LlamaCppGenerator.prompt_tokens`` (tests/serving/test_engine.py checks it)."""

    render = LlamaCppGenerator.render  # reads self.template and self.special

    def __init__(self, settings: ServeSettings):
        from llama_cpp import Llama

        path = Path(settings.model)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such GGUF file")
        if settings.lora is not None and not Path(settings.lora).is_file():
            raise FileNotFoundError(f"{settings.lora}: no such GGUF LoRA file")
        self.name = settings.name
        self.perception_cache = PerceptionCache(settings.perception_cache) if settings.perception_cache else None
        self.settings = settings
        # n_threads_batch too: llama-cpp-python's default for the prompt is every core.
        self.llm = Llama(model_path=str(path), n_ctx=settings.n_ctx, n_batch=settings.n_ctx,
                         n_threads=settings.threads, n_threads_batch=settings.threads_batch,
                         n_gpu_layers=settings.n_gpu_layers, lora_path=settings.lora, seed=0, verbose=False)
        self.template, self.special = LlamaCppGenerator.chat_of(self.llm, path)
        self.is_stop = end_of_generation(self.llm)
        self.known_words = tokenizer_words(self.llm)  # real words, for telling a misspelling (ecqa.words)
        self.slots = {"parse": KVSlot.of(self.llm), "perceive": KVSlot.new(self.llm, settings.n_ctx)}
        self.digits = digit_tokens(self.llm)  # levels: lexicon redoes a node from its level digit
        self.level_of = load_lexicon().level_of
        self._buffers: dict = {}
        warm = self.prompt_tokens(parse_messages("What color is the vase?"))  # fails now if the template hides the user text
        parse_grammar("What color is the vase?", settings.names, self.known_words)  # loads the lexicon now, not in a request
        self.pass_ms: dict[int, float] = {}  # prompt_lookup auto: what a pass over n tokens took here
        self.draft_tokens = self._draft_tokens(warm)
        self.drafters = {task: Drafter(self.draft_tokens) if self.draft_tokens else None for task in self.slots}

    def _draft_tokens(self, context: list[int]) -> int:
        """How many draft tokens each pass carries: the setting, or with ``prompt_lookup: auto``
        what :func:`auto_draft` picks, up to ``prompt_lookup_tokens``, from passes timed on this
        host now (kernels and cores decide it more than the model)."""
        s = self.settings
        if s.prompt_lookup != "auto":
            return s.prompt_lookup_tokens if s.prompt_lookup else 0
        n, costs = auto_draft(self.slots["parse"], context, s.prompt_lookup_tokens)
        self.pass_ms = {k: round(c * 1000, 2) for k, c in costs.items()}
        return n

    def prompt_tokens(self, messages: list[dict]) -> list[int]:
        *head_msgs, user = messages
        text = self.render([*head_msgs, {**user, "content": _USER_SLOT}])
        if text.count(_USER_SLOT) != 1:
            raise ValueError("the chat template does not place the user's text verbatim once")
        head, tail = text.split(_USER_SLOT)

        def tok(s: str, special: bool) -> list[int]:
            return self.llm.tokenize(s.encode("utf-8"), add_bos=False, special=special) if s else []

        return tok(head, True) + tok(user["content"], False) + tok(tail, True)

    def complete(self, task: Task, messages: list[dict], deadline: float, max_tokens: int | None = None) -> Generation:
        t0 = time.perf_counter()
        tokens = self.prompt_tokens(messages)
        if len(tokens) >= self.settings.n_ctx - 8:
            raise PromptTooLong(f"the text makes a prompt of {len(tokens)} tokens; the context (n_ctx) holds "
                                f"{self.settings.n_ctx}, with room for the answer under {self.settings.n_ctx - 8}")
        limit = max_tokens or (self.settings.max_tokens if task == "parse" else PERCEIVE_MAX_TOKENS)
        s = self.settings
        # the parse grammar is the question's own: its words are the names a pattern may use
        grammar = None if not s.grammar else (parse_grammar(messages[-1]["content"], s.names, self.known_words)
                                              if task == "parse" else PERCEIVE_GBNF)

        def new_chooser():
            return Greedy() if grammar is None else GreedyGrammar(self.llm._model.vocab, grammar, self._buffers)

        # under its grammar a perception answer ends with its class: no pass for the end of turn
        done = self._is_class if task == "perceive" and s.grammar else None
        chooser = new_chooser()
        try:
            out, reason = greedy_decode(self.slots[task], tokens, chooser, self.is_stop, limit, deadline,
                                        self.drafters[task], done)
        finally:
            chooser.close()
        if task == "parse" and s.levels == "lexicon":
            out, reason, _ = relevel(out, reason, self._text, self.digits.get, self.level_of,
                                     redecoder(self.slots[task], tokens, new_chooser, self.is_stop, limit, deadline,
                                               self.drafters[task]))
        return Generation(self._text(out).strip(), reason, len(tokens), len(out), time.perf_counter() - t0)

    _text = LlamaCppGenerator._text  # reads self.llm

    def _is_class(self, out: list[int]) -> bool:
        return self._text(out) in PERCEPTION_CLASSES

    def close(self) -> None:
        for slot in self.slots.values():
            slot.close()
        self.llm.close()


# ---------------------------------------------------------------------------------------------
# transformers
# ---------------------------------------------------------------------------------------------
class TransformersEngine:
    """HFGenerator's greedy generation, one conversation at a time. No constrained decoding:
    the answer is validated afterwards, and the deadline is checked after generation only."""

    def __init__(self, settings: ServeSettings):
        import torch

        from ecqa.eval.run import HFGenerator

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
    import copy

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
            self.template, self.special, self.stop, self.known_words = _template_from_gguf(Path(settings.chat_template))
        else:  # the server's own template and stop tokens; real words from the speller's list
            self.template, self.special, self.stop, self.known_words = None, {}, None, frozenset()
        parse_grammar("What color is the vase?", settings.names, self.known_words)  # loads the lexicon now
        headers = {"Authorization": f"Bearer {settings.upstream_api_key}"} if settings.upstream_api_key else {}
        self.http = httpx.Client(base_url=settings.base_url.rstrip("/"), headers=headers,
                                 timeout=settings.deadline_s)

    render = LlamaCppGenerator.render

    def complete(self, task: Task, messages: list[dict], deadline: float, max_tokens: int | None = None) -> Generation:
        import httpx

        t0 = time.perf_counter()
        body = {"model": self.settings.model, "max_tokens": max_tokens or (self.settings.max_tokens if task == "parse" else PERCEIVE_MAX_TOKENS),
                "temperature": 0.0, "top_k": 1, "top_p": 1.0, "min_p": 0.0, "repeat_penalty": 1.0,
                "frequency_penalty": 0.0, "presence_penalty": 0.0}
        if self.template is not None:
            route, body["prompt"], body["stop"] = "/v1/completions", self.render(messages), self.stop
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
        out = r.json()
        choice, usage = out["choices"][0], out.get("usage") or {}
        text = choice["text"] if self.template is not None else (choice.get("message") or {}).get("content") or ""
        return Generation(text.strip(), choice.get("finish_reason") or "stop",
                          usage.get("prompt_tokens", 0), usage.get("completion_tokens", 0), time.perf_counter() - t0)

    def close(self) -> None:
        self.http.close()


class UpstreamError(Exception):
    """The OpenAI-compatible server behind the openai engine failed."""


def _template_from_gguf(path: Path):
    from gguf import GGUFReader

    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such GGUF file (chat_template)")
    reader = GGUFReader(str(path))

    def value(key: str):
        f = reader.fields.get(key)
        return None if f is None else f.contents()

    source = value("tokenizer.chat_template")
    if not source:
        raise ValueError(f"{path}: the GGUF carries no chat template")
    tokens = value("tokenizer.ggml.tokens")

    def text(key):
        i = value(key)
        return None if i is None else tokens[int(i)]

    special = {"bos": text("tokenizer.ggml.bos_token_id"), "eos": text("tokenizer.ggml.eos_token_id")}
    stop = [t for t in {text("tokenizer.ggml.eot_token_id"), special["eos"]} if t]
    return _compile(source), special, stop, whole_words(tokens or ())


ENGINES = {"llama-cpp": LlamaCppEngine, "transformers": TransformersEngine, "openai": OpenAIEngine}


def load_engine(settings: ServeSettings):
    from ecqa.words import default_speller

    default_speller()  # the speller's index (under a second to build) at start-up, not in the first request
    return ENGINES[settings.engine](settings)


# ---------------------------------------------------------------------------------------------
# The two tasks
# ---------------------------------------------------------------------------------------------
@dataclass
class ParseResult:
    pattern: Pattern
    timing_ms: dict[str, float] = field(default_factory=dict)
    tokens: dict[str, int] = field(default_factory=dict)


def _check_deadline(gen: Generation) -> Generation:
    if gen.finish_reason == "deadline":
        raise DeadlineExceeded("the deadline passed while the model was writing")
    return gen


class PerceptionCache:
    """The model's perception answers by (attribute, object), least recently used out first.

    Decoding is greedy and deterministic, so a cached answer is the answer the model would give;
    a robot asks about the same few dozen attributes all day, and the second prompt costs as
    much as the parse (and evicts the parse instruction from the KV cache)."""

    def __init__(self, size: int):
        from collections import OrderedDict

        self.size, self.items, self.hits, self.misses = size, OrderedDict(), 0, 0

    def get(self, key: tuple[str, str | None]) -> str | None:
        value = self.items.get(key)
        if value is None:
            self.misses += 1
            return None
        self.hits += 1
        self.items.move_to_end(key)
        return value

    def put(self, key: tuple[str, str | None], value: str) -> None:
        self.items[key] = value
        self.items.move_to_end(key)
        while len(self.items) > self.size:
            self.items.popitem(last=False)


def perceive(engine, attribute: str, obj: str | None, deadline: float) -> tuple[str, Generation]:
    # one cache per engine instance: each runs on its own worker thread, so no lock is needed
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


def parse_question(engine, question: str, deadline: float, with_perception: bool = True) -> ParseResult:
    """The model's pattern for ``question``, valid by ``ecqa.pattern.parse`` or an exception."""
    gen = _check_deadline(engine.complete("parse", parse_messages(question), deadline))
    try:
        pattern = parse(gen.text)
    except PatternError as e:
        why = "it stopped at the token limit" if gen.finish_reason == "length" else "it broke the pattern rules"
        raise ModelOutputError(f"the model's output is not a valid pattern ({why}): {e.message}", gen.text,
                               {"position": e.position, "rule": e.rule, "incomplete": e.incomplete,
                                "finish_reason": gen.finish_reason}) from None
    result = ParseResult(pattern, {"parse": gen.seconds * 1000},
                         {"prompt": gen.prompt_tokens, "generated": gen.completion_tokens})
    if with_perception and pattern.perception is None and isinstance(pattern.target, Attribute):
        cls, pgen = perceive(engine, pattern.target.name, pattern.last_node.name, deadline)
        result.pattern = pattern.with_perception(cls)
        result.timing_ms["perceive"] = pgen.seconds * 1000
        result.tokens["prompt"] += pgen.prompt_tokens
        result.tokens["generated"] += pgen.completion_tokens
    return result
