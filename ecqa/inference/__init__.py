"""A model, a prompt, a grammar -> an answer: the one layer that runs models, used by the
evaluation (``ecqa.eval``) and by every serving engine (``ecqa.serving.engine``), so that the
answer evaluated and the answer served are one function.

- :mod:`ecqa.inference.chat`: chat templates rendered as transformers renders them.
- :mod:`ecqa.inference.llama`: a GGUF under llama.cpp (:class:`~ecqa.inference.llama.LlamaModel`),
  greedy under the pattern grammar over the question's words, known names at their lexicon level.
- :mod:`ecqa.inference.hf`: a HF model under transformers (:class:`~ecqa.inference.hf.HFGenerator`).

Every model answers the two tasks of ``ecqa.prompts``: "parse" (a question -> a pattern) and
"perceive" (an attribute of an object -> remote | close).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

Task = Literal["parse", "perceive"]
PERCEIVE_MAX_TOKENS = 4  # "remote" and "close" are one or two tokens in every tokenizer we ship


@dataclass
class Generation:
    text: str
    finish_reason: str  # "stop" | "length" | "deadline"
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    # llama.cpp: the answer's log-probability over the model's choices under the grammar (the
    # tokens it allowed alone, and the text a reading wrote, are no choice), and each choice's, in
    # order; None and () where the engine says nothing of it (``ecqa.confidence`` turns it into a confidence)
    logprob: float | None = None
    choices: tuple[float, ...] = ()
    # n_best > 1: the next most probable answers, (text, logprob), most probable first
    alternatives: list[tuple[str, float]] = field(default_factory=list)


class PromptTooLong(ValueError):
    """The request's text makes a prompt the context cannot hold: the request's fault, not the
    model's. 512 characters fit in most tokenizers, not in all: a character can take 4 byte tokens."""
