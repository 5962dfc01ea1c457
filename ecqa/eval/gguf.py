"""Greedy generation with llama.cpp (llama-cpp-python) over a GGUF file: the engine the edge
device runs, behind the same ``.name`` / ``.generate(conversations)`` as ``HFGenerator``, so
``ecqa.eval.run.evaluate`` scores a GGUF exactly as it scores a HF model.

    gen = LlamaCppGenerator("exports/smollm2/smollm2-135m-lora-cpu-Q4_K_M.gguf")
    result = evaluate(gen, parse_rows, perc_rows)

The prompt is the chat template stored in the GGUF, rendered the way transformers renders it
(jinja2 sandbox, trim_blocks and lstrip_blocks, loop controls), then tokenized with special
tokens parsed and nothing added: exactly the ids ``apply_chat_template`` gives. Generation is
``ecqa.decoding.greedy_decode``, the server's loop; it stops at an end-of-generation token.
``grammar``: "none" (the default: the model alone), "free" (the pattern grammar) or "question"
(the pattern grammar over the question's words: what the server runs by default).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

from ecqa.datagen.lexicon import load_lexicon
from ecqa.decoding import (
    DEFAULT_DRAFT,
    Drafter,
    Greedy,
    GreedyGrammar,
    KVSlot,
    auto_draft,
    digit_tokens,
    end_of_generation,
    greedy_decode,
    parse_grammar,
    perceive_gbnf,
    redecoder,
    relevel,
    tokenizer_words,
)
from ecqa.eval.sources import ChatSource

GRAMMARS = ("none", "free", "question")
LEVELS = ("model", "lexicon")


class LlamaCppGenerator(ChatSource):
    def __init__(self, path: str | Path, n_ctx: int = 512, n_threads: int | None = None,
                 lora_path: str | Path | None = None, max_tokens: int = 64, n_draft: int | str = "auto",
                 grammar: str = "none", levels: str = "model"):
        from llama_cpp import Llama

        if grammar not in GRAMMARS:
            raise ValueError(f"grammar: {grammar!r}; one of {', '.join(GRAMMARS)}")
        if levels not in LEVELS:
            raise ValueError(f"levels: {levels!r}; one of {', '.join(LEVELS)}")

        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such GGUF file")
        if lora_path is not None and not Path(lora_path).is_file():
            raise FileNotFoundError(f"{lora_path}: no such GGUF LoRA file")
        self.name = str(path) if lora_path is None else f"{path}+{lora_path}"
        self.max_tokens = max_tokens
        # Default half the cores, for the prompt too (llama-cpp-python would take all of them
        # there). More threads than free cores is far slower, not faster: llama.cpp's threads
        # spin while they wait, and on a busy 2-core machine 2 threads were 40x slower than 1.
        n_threads = n_threads or max(1, (os.cpu_count() or 2) // 2)
        self.llm = Llama(model_path=str(path), n_ctx=n_ctx, n_threads=n_threads, n_threads_batch=n_threads, n_batch=n_ctx,
                         lora_path=str(lora_path) if lora_path else None, verbose=False)
        self.template, self.special = self.chat_of(self.llm, path)
        self.is_stop = end_of_generation(self.llm)
        self.slot = KVSlot.of(self.llm)
        if n_draft == "auto":  # the serving default: draft only where this host's passes make it pay
            from ecqa.prompts import parse_messages

            n_draft = auto_draft(self.slot, self.prompt_tokens(parse_messages("What color is the vase?")), DEFAULT_DRAFT)[0]
        self.n_draft = n_draft
        self.drafter = Drafter(n_draft) if n_draft else None  # speculative; the output is the greedy output
        self.grammar = grammar
        self.levels = levels  # "lexicon": as the server's default, known names at their level (ecqa.decoding.relevel)
        self.digits = digit_tokens(self.llm)
        self.level_of = load_lexicon().level_of
        self.known_words = tokenizer_words(self.llm) if grammar == "question" else frozenset()
        self._buffers: dict = {}
        self.finish_reasons: list[str] = []  # "stop" or "length", one per conversation of the last call

    @staticmethod
    def chat_of(llm, path: Path) -> tuple:
        """The GGUF's chat template, compiled, and the text of its bos and eos tokens."""
        meta = llm.metadata
        source = meta.get("tokenizer.chat_template")
        if not source:
            raise ValueError(f"{path}: the GGUF carries no chat template (tokenizer.chat_template)")

        def text(token_id: str | None) -> str | None:
            return None if token_id is None else llm.detokenize([int(token_id)], special=True).decode("utf-8", "replace")

        return _compile(source), {role: text(meta.get(f"tokenizer.ggml.{role}_token_id")) for role in ("bos", "eos")}

    def render(self, messages: list[dict]) -> str:
        return self.template.render(messages=messages, add_generation_prompt=True,
                                    bos_token=self.special["bos"] or "", eos_token=self.special["eos"] or "")

    def prompt_tokens(self, messages: list[dict]) -> list[int]:
        return self.llm.tokenize(self.render(messages).encode("utf-8"), add_bos=False, special=True)

    def chooser(self, task: str, messages: list[dict]):
        if self.grammar == "none":
            return Greedy()
        text = parse_grammar(messages[-1]["content"], self.grammar, self.known_words) if task == "parse" \
            else perceive_gbnf()
        return GreedyGrammar(self.llm._model.vocab, text, self._buffers)

    def generate(self, conversations: list[list[dict]], progress=None, task: str = "parse") -> list[str]:
        """Greedy, stopping at an end-of-generation token: with grammar "none" what HF's
        ``generate(do_sample=False)`` writes. ``task``: "parse" or "perceive" (which grammar)."""
        out, self.finish_reasons = [], []
        for messages in conversations:
            chooser, prompt = self.chooser(task, messages), self.prompt_tokens(messages)
            try:
                ids, reason = greedy_decode(self.slot, prompt, chooser, self.is_stop, self.max_tokens, math.inf,
                                            self.drafter)
            finally:
                chooser.close()
            if task == "parse" and self.levels == "lexicon":
                ids, reason, _ = relevel(ids, reason, self._text, self.digits.get, self.level_of,
                                         redecoder(self.slot, prompt, lambda m=messages: self.chooser(task, m), self.is_stop,
                                                   self.max_tokens, math.inf, self.drafter))
            out.append(self._text(ids).strip())
            self.finish_reasons.append(reason)
            if progress is not None:
                progress.update(1)
        return out

    def _text(self, ids: list[int]) -> str:
        return self.llm.detokenize(ids).decode("utf-8", errors="replace")

    def close(self) -> None:
        self.llm.close()


def _compile(source: str):
    """A chat template compiled as transformers compiles it, so both render the same text."""
    from jinja2.ext import loopcontrols
    from jinja2.sandbox import ImmutableSandboxedEnvironment

    def raise_exception(message):
        raise ValueError(f"chat template: {message}")

    def tojson(value, ensure_ascii=False, indent=None, separators=None, sort_keys=False):
        return json.dumps(value, ensure_ascii=ensure_ascii, indent=indent, separators=separators, sort_keys=sort_keys)

    env = ImmutableSandboxedEnvironment(trim_blocks=True, lstrip_blocks=True, extensions=[loopcontrols])
    env.globals["raise_exception"] = raise_exception
    env.filters["tojson"] = tojson
    return env.from_string(source)
