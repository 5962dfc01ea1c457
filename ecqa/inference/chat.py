"""Chat templates, rendered as transformers renders them (jinja2 sandbox, trim_blocks and
lstrip_blocks, loop controls, ``raise_exception``, ``tojson``), so a GGUF's template gives the
text ``apply_chat_template`` gives."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path


def compile_template(source: str):
    """A chat template compiled as transformers compiles it."""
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


@dataclass
class ChatTemplate:
    """A compiled template with the text of its model's bos and eos tokens."""

    template: object
    bos: str | None = None
    eos: str | None = None

    @classmethod
    def of(cls, source: str | None, bos: str | None, eos: str | None, where: str) -> ChatTemplate:
        if not source:
            raise ValueError(f"{where}: the GGUF carries no chat template (tokenizer.chat_template)")
        return cls(compile_template(source), bos, eos)

    def render(self, messages: list[dict]) -> str:
        return self.template.render(messages=messages, add_generation_prompt=True, bos_token=self.bos or "",
                                    eos_token=self.eos or "")


def gguf_chat(path: str | Path) -> tuple[ChatTemplate, list[str], tuple[str, ...]]:
    """(the template, the end-of-turn stop strings, the token texts) of a GGUF file, read with
    gguf-py and no model loaded: what a client of a remote server needs to prompt it."""
    from gguf import GGUFReader

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such GGUF file (chat_template)")
    reader = GGUFReader(str(path))

    def value(key: str):
        f = reader.fields.get(key)
        return None if f is None else f.contents()

    tokens = value("tokenizer.ggml.tokens") or []

    def text(key):
        i = value(key)
        return None if i is None else tokens[int(i)]

    bos, eos = text("tokenizer.ggml.bos_token_id"), text("tokenizer.ggml.eos_token_id")
    stop = [t for t in {text("tokenizer.ggml.eot_token_id"), eos} if t]
    return ChatTemplate.of(value("tokenizer.chat_template"), bos, eos, str(path)), stop, tuple(tokens)
