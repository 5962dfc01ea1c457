"""The server's settings: one dataclass, every default here with the reason for it.

Precedence: defaults < ``--config`` YAML < ``ECQA_*`` environment variables < command-line
flags (``--model``, ``--host``, ``--port``) and ``key=value`` overrides. Unknown keys and
values of the wrong type are errors that name the key (``ecqa.config``), for the YAML file and
the environment alike: ``ECQA_N_THREAD=2`` is an error, not a silent no-op.
"""

from __future__ import annotations

import dataclasses
import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, Literal

from ecqa.config import ConfigError, load_config
from ecqa.decoding.drafting import DEFAULT_DRAFT
from ecqa.readings import select

ENV_PREFIX = "ECQA_"
# Environment variables that start with the prefix but are not settings (other ecqa tools).
_ENV_IGNORED = frozenset({"ECQA_HOME"})


@dataclass
class ServeSettings:
    RENAMED: ClassVar[dict[str, str]] = {"levels": "write readings: all (was lexicon) or none (was model)"}
    # -- the model ----------------------------------------------------------------------------
    engine: Literal["llama-cpp", "transformers", "openai"] = "llama-cpp"
    model: str = ""                  # llama-cpp: a GGUF file; transformers: a HF model directory; openai: the remote model's name
    model_name: str | None = None    # the name /v1/models and every response report; default the file's stem
    lora: str | None = None          # llama-cpp: a GGUF LoRA adapter (`ecqa export` of a run) applied on top of model
    # -- where it listens ---------------------------------------------------------------------
    host: str = "127.0.0.1"          # loopback: exposing the server is a decision, not a default
    port: int = 8000
    api_key: str | None = None       # when set, every route but /healthz needs "Authorization: Bearer KEY"
    # -- llama.cpp ----------------------------------------------------------------------------
    n_threads: int = 0               # 0: half the cores. More threads than free cores is far slower (they spin)
    n_threads_batch: int = 0         # 0: as n_threads. llama.cpp's own default (all cores) was 45x slower on a busy CPU
    n_ctx: int = 512                 # prompts are ~40 tokens, patterns ~30: 512 leaves room for 512-char questions
    grammar: bool = True             # constrain decoding to PATTERNS.md's grammar (ecqa.pattern.regex); off only to measure it
    # write the tokens the grammar forces without a choice, in the next pass with the token before
    # them: it paid on an AVX2 host and lost on an AVX-512 one, so "auto" decides from the passes
    # over 1 and 2 tokens timed at load (ecqa.decoding.drafting.choose_fast_forward)
    fast_forward: bool | Literal["auto"] = "auto"
    names: Literal["question", "free"] = "question"  # under the grammar, names, qualifiers and relations are the question's (docs/pattern-readings.md)
    # llama-cpp: with "all" an answer that breaks a reading the lexicon or the question settles
    # (a name the lexicon knows at another level, a storey or room left out, a tested value as a
    # qualifier, a query's level...; ecqa.readings, docs/pattern-readings.md) is redone from
    # there (ecqa.decoding.loop.relevel). "none": as the model wrote it (what the transformers and
    # openai engines always return); or some by name, "place,level", or all but some, "-tested"
    readings: str = "all"
    # speculative decoding with lookup drafts (ecqa.decoding.drafting.Drafter). It paid on the AVX-512 hosts
    # and lost on an AVX2 one (docs/serving.md), so "auto" times passes at load and decides
    prompt_lookup: bool | Literal["auto"] = "auto"
    prompt_lookup_tokens: int = DEFAULT_DRAFT  # draft tokens per pass (auto: at most, and at most 3)
    flash_attn: bool = True          # llama.cpp's flash-attention kernel: 8% faster per question here, more with parallel
    n_gpu_layers: int = 0            # layers offloaded to the GPU (a CUDA build, e.g. on a Jetson): -1 for all
    # -- generation ---------------------------------------------------------------------------
    max_tokens: int = 64             # the longest gold pattern is ~45 tokens; a cut-off pattern is an error, never returned
    perception: bool = True          # ask the perception question for an attribute target
    perception_cache: int = 4096     # answers kept per model copy by (attribute, object); 0: ask every time
    # -- concurrency and limits ---------------------------------------------------------------
    instances: int = 1               # model copies, each with its own thread; more only helps with free cores
    # llama-cpp: requests one model copy decodes at once, one pass over the next token of each. Here
    # a pass over 8 of them cost 4.3x a pass over one; 1 (one at a time) is a little faster for a
    # lone client, 8 gave 1.26x the throughput at concurrency 8 (docs/serving.md)
    parallel: int = 1
    queue_size: int = 8              # requests that may wait for a free instance; beyond: 503 with Retry-After
    deadline_s: float = 10.0         # per request (a batch: per question), queue wait included; then 504
    retry_after_s: int = 1           # the Retry-After of a 503
    max_question_chars: int = 512
    max_batch: int = 64
    max_body_bytes: int = 65536      # a batch of 64 questions of 512 characters, JSON-escaped, fits
    shutdown_timeout_s: float = 30.0  # on SIGTERM, requests in flight get this long to finish
    # -- transformers engine ------------------------------------------------------------------
    dtype: Literal["float32", "bfloat16", "float16"] = "float32"
    # -- openai engine (a llama.cpp server, vLLM, ...) ---------------------------------------
    base_url: str | None = None      # e.g. http://127.0.0.1:8080 (the /v1/completions route is appended)
    chat_template: str | None = None  # a GGUF whose chat template renders the prompt; unset: /v1/chat/completions
    constraint: Literal["grammar", "guided_regex", "none"] = "grammar"  # llama.cpp: grammar; vLLM: guided_regex
    upstream_api_key: str | None = None

    def validate(self) -> None:
        if not self.model:
            raise ValueError("model: required (a GGUF file, a HF model directory, or the remote model's name)")
        for name in ("instances", "parallel", "queue_size", "max_tokens", "n_ctx", "max_question_chars", "max_batch",
                     "max_body_bytes", "prompt_lookup_tokens"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: must be at least 1")
        for name in ("n_threads", "n_threads_batch", "retry_after_s", "perception_cache"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name}: must be 0 or more")
        if self.deadline_s <= 0 or self.shutdown_timeout_s < 0:
            raise ValueError("deadline_s must be positive and shutdown_timeout_s not negative")
        if self.engine == "openai" and not self.base_url:
            raise ValueError("engine openai: base_url is required (the OpenAI-compatible server)")
        if self.parallel > 1 and self.engine != "llama-cpp":
            raise ValueError(f"parallel: batched decoding is the llama-cpp engine's, not {self.engine}'s "
                             "(instances gives the others more model copies)")
        if self.parallel > 64:
            raise ValueError("parallel: at most 64")
        if self.lora is not None and self.engine != "llama-cpp":
            raise ValueError(f"lora: a GGUF adapter for the llama-cpp engine, not {self.engine} "
                             "(serve the merged model, or the adapter through the remote server)")
        select(self.readings)  # a misspelt reading's name is an error that lists them
        if self.readings not in ("all", "none") and self.engine != "llama-cpp":
            raise ValueError(f"readings: the llama-cpp engine's, not {self.engine}'s")
        if self.api_key is not None and not self.api_key:
            raise ValueError("api_key: empty; leave it unset for no authentication")

    # -- derived ------------------------------------------------------------------------------
    @property
    def threads(self) -> int:
        return self.n_threads or max(1, (os.cpu_count() or 2) // 2)

    @property
    def threads_batch(self) -> int:
        return self.n_threads_batch or self.threads

    @property
    def name(self) -> str:
        if self.model_name:
            return self.model_name
        stem = Path(self.model).stem or self.model
        return f"{stem}+{Path(self.lora).stem}" if self.lora else stem


def _env_overrides(environ: Mapping[str, str]) -> list[str]:
    """ECQA_N_THREADS=2 -> "n_threads=2"; string settings are quoted, so "0123" stays a string."""
    fields = {f.name: f for f in dataclasses.fields(ServeSettings)}
    out = []
    for key, value in sorted(environ.items()):
        if not key.startswith(ENV_PREFIX) or key in _ENV_IGNORED:
            continue
        name = key[len(ENV_PREFIX):].lower()
        if name in ServeSettings.RENAMED:
            raise ConfigError(f"environment variable {key}: renamed; {ServeSettings.RENAMED[name]}")
        if name not in fields:
            raise ConfigError(f"environment variable {key}: no such setting; known: "
                              f"{', '.join(ENV_PREFIX + n.upper() for n in sorted(fields))}")
        is_text = "str" in str(fields[name].type) and "Literal" not in str(fields[name].type)
        out.append(f"{name}={json.dumps(value) if is_text else value}")
    return out


def load_settings(path: str | Path | None = None, overrides: Sequence[str] = (),
                  environ: Mapping[str, str] | None = None, **flags) -> ServeSettings:
    """Defaults < YAML < environment < overrides and flags (``model=..., port=...``; None: not given)."""
    env = _env_overrides(os.environ if environ is None else environ)
    given = [f"{k}={json.dumps(v)}" for k, v in flags.items() if v is not None]
    return load_config(ServeSettings, path, [*env, *overrides, *given])
