"""The training config: its four sections (model, data, LoRA, trainer), each checked when loaded.

Defaults live here, in one place; a YAML under configs/train/ names only what it changes:

    ecqa train --config configs/train/smollm2-135m-lora-cpu.yaml train.seed=1
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from ecqa.config import load_config


@dataclass
class ModelSection:
    base: Path                       # a prepared base model directory (ecqa model prepare NAME)
    dtype: Literal["float32", "bfloat16", "float16"] = "float32"
    attn_implementation: str = "sdpa"  # flash_attention_2 on GPUs that have it installed
    load_in_4bit: bool = False       # QLoRA: nf4 + double quant (bitsandbytes, CUDA only)

    def validate(self):
        if self.load_in_4bit and self.dtype == "float32":
            raise ValueError("load_in_4bit computes in bfloat16 or float16; set dtype")


@dataclass
class DataSection:
    dir: Path = Path("data/ecqa")            # from `ecqa data generate`
    parse_examples: int | None = None        # training questions to use (null: all)
    perceive_examples: int | None = None     # perception pairs to mix in (null: all, 0: none)
    perceive_from_questions: int | None = 0  # more pairs, from the questions' attribute targets (null: all)
    val_parse_examples: int | None = 200     # for the validation loss
    val_perceive_examples: int | None = 50
    # Questions people wrote, with gold patterns (data/train/real.jsonl: split real_train only),
    # mixed into the generated ones: how many (null: all) and how often each is seen.
    real: Path | None = None
    real_examples: int | None = None
    real_repeat: int = 1

    def validate(self):
        if self.real_repeat < 1:
            raise ValueError("real_repeat: at least 1 (set real: null to train without real questions)")
        if self.real_examples is not None and self.real_examples < 0:
            raise ValueError("real_examples: 0 or more (null: all)")


@dataclass
class LoraSection:
    r: int = 16
    alpha: int = 32
    dropout: float = 0.0
    target_modules: str | list[str] = "all-linear"  # every linear projection but the output layer
    top_layers: int | None = None    # adapt only the last N decoder layers: backward stops below them (null: all)

    def validate(self):
        if self.top_layers is not None and self.top_layers < 1:
            raise ValueError("top_layers: at least 1 (null: every layer)")


@dataclass
class TrainSection:
    output_dir: Path = Path("checkpoints/runs/default")
    epochs: float = 1.0
    max_steps: int = -1              # > 0 overrides epochs
    batch_size: int = 16             # per device
    grad_accum: int = 1
    lr: float = 2e-4
    lr_scheduler: str = "cosine"
    warmup_ratio: float = 0.05
    weight_decay: float = 0.0
    max_length: int = 256            # no question comes near it; guards against bad data
    group_by_length: bool = True     # batches of similar length: little padding, no wasted work
    share_prefix: bool = True        # the prompt's shared opening runs once per batch (single process or DDP, no checkpointing)
    gradient_checkpointing: bool = False
    logging_steps: int = 10
    save_steps: int = 100            # 0: no checkpoints (no resume); the adapter is still written at the end
    save_total_limit: int = 2
    eval_steps: int = 0              # 0: no validation loss during training
    seed: int = 0
    threads: int = 0                 # torch CPU threads (0: leave torch's default)
    keep_freed_memory: bool = True   # CPU: glibc keeps freed blocks for reuse, not re-faulted pages
    report_to: str = "none"          # "wandb", "tensorboard", ...

    def validate(self):
        if self.batch_size < 1 or self.grad_accum < 1:
            raise ValueError("batch_size and grad_accum must be at least 1")
        if self.max_steps <= 0 and self.epochs <= 0:
            raise ValueError("set epochs > 0 or max_steps > 0")


@dataclass
class TrainConfig:
    model: ModelSection
    data: DataSection = field(default_factory=DataSection)
    lora: LoraSection = field(default_factory=LoraSection)
    train: TrainSection = field(default_factory=TrainSection)


def load_train_config(path, overrides=()) -> TrainConfig:
    return load_config(TrainConfig, path, overrides)
