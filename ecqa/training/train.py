"""LoRA instruction tuning: load data, build the model with its adapter, train, save.

    ecqa train --config configs/train/smollm2-135m-lora-cpu.yaml
    accelerate launch --config_file configs/accelerate/ddp.yaml -m ecqa train --config configs/train/qwen2.5-7b-lora.yaml

A run directory holds everything about one run:
    config.yaml        the resolved config (a rerun with a different one is refused)
    checkpoint-N/      trainer checkpoints; a killed run resumes from the newest
    adapter/           the final LoRA adapter and tokenizer (written last, atomically)
    log.jsonl          one line per logging step: step, loss, lr, tokens seen, seconds
    loss.png           the loss curve
    train.json         summary: steps, tokens, throughput, time
"""

from __future__ import annotations

import ctypes
import json
import os
import re
import shutil
import sys
import time
from pathlib import Path

import yaml

from ecqa.config import ConfigError, load_config, to_dict
from ecqa.io import atomic_savefig, atomic_write_text
from ecqa.training.config import ModelSection, TrainConfig
from ecqa.training.data import load_examples, load_real_examples, split_file

# ------------------------------------------------------------------------------------------
# The run directory


def last_checkpoint(run: Path) -> Path | None:
    ckpts = [p for p in run.glob("checkpoint-*") if re.fullmatch(r"checkpoint-\d+", p.name)
             and (p / "trainer_state.json").exists()]
    return max(ckpts, key=lambda p: int(p.name.split("-")[1]), default=None)


# How a run is executed, not what it computes: a resumed run may change these.
RUNTIME_KEYS = ("threads", "keep_freed_memory", "share_prefix", "report_to")


def _identity(cfg: dict) -> dict:
    return {**cfg, "train": {k: v for k, v in cfg.get("train", {}).items() if k not in RUNTIME_KEYS}}


def _claim_run_dir(run: Path, cfg: TrainConfig, force: bool) -> str:
    """'done', 'resume' or 'fresh'. A run directory belongs to one config: resuming with a
    different one would silently mix two runs, so it is refused."""
    text = yaml.safe_dump(to_dict(cfg), sort_keys=False)
    saved = run / "config.yaml"
    if force and run.exists():
        shutil.rmtree(run)
    if saved.exists():
        # the saved config read as a config, so that a key added since (with its default) is no difference
        if _identity(to_dict(load_config(TrainConfig, saved))) != _identity(yaml.safe_load(text)):
            raise ConfigError(f"{run} holds a run with another config ({saved}); "
                              "pick another train.output_dir or pass --force to start over")
        if (run / "adapter" / "adapter_config.json").exists():
            return "done"
        return "resume" if last_checkpoint(run) else "fresh"
    if run.exists() and any(run.iterdir()):
        raise ConfigError(f"{run} is not empty and holds no ecqa run; pick another train.output_dir")
    atomic_write_text(saved, text)
    return "fresh"


# ------------------------------------------------------------------------------------------
# Logging: a JSONL line per logging step, and the loss curve


def _trainer_callback():
    from transformers import TrainerCallback

    class JsonlLog(TrainerCallback):
        """Appends the trainer's logs to log.jsonl. After a resume, lines past the checkpoint's
        step (logged before the kill, then lost) are dropped so the curve continues cleanly."""

        def __init__(self, run: Path):
            self.path = run / "log.jsonl"
            self.tokens_at_begin, self.t0 = 0, time.perf_counter()

        def on_train_begin(self, args, state, control, **kw):
            self.tokens_at_begin, self.t0 = state.num_input_tokens_seen, time.perf_counter()
            if not state.is_world_process_zero or not self.path.exists():
                return
            keep = [line for line in self.path.read_text().splitlines()
                    if line.strip() and json.loads(line)["step"] <= state.global_step]
            atomic_write_text(self.path, "".join(f"{line}\n" for line in keep))

        def on_log(self, args, state, control, logs=None, **kw):
            if not state.is_world_process_zero or not logs:
                return
            row = {"step": state.global_step, "epoch": round(state.epoch or 0, 4),
                   "tokens": state.num_input_tokens_seen, "seconds": round(time.perf_counter() - self.t0, 2),
                   **{k: v for k, v in logs.items() if k != "epoch"}}
            with open(self.path, "a") as f:
                f.write(json.dumps(row) + "\n")

        def on_save(self, args, state, control, **kw):
            if state.is_world_process_zero:
                plot_loss(self.path.parent)

    return JsonlLog


def read_log(run: Path) -> list[dict]:
    path = Path(run) / "log.jsonl"
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()] if path.exists() else []


def plot_loss(run: Path) -> Path | None:
    rows = read_log(run)
    train = [(r["step"], r["loss"]) for r in rows if "loss" in r]
    val = [(r["step"], r["eval_loss"]) for r in rows if "eval_loss" in r]
    if not train:
        return None
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6, 3.5))
    ax = fig.add_subplot()
    ax.plot(*zip(*train), label="train")
    if val:
        ax.plot(*zip(*val), marker="o", label="validation")
    ax.set_xlabel("step")
    ax.set_ylabel("loss (answer tokens)")
    ax.set_yscale("log")
    ax.set_title(Path(run).name)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    out = Path(run) / "loss.png"
    atomic_savefig(fig, out, dpi=110)
    return out


# ------------------------------------------------------------------------------------------
# The model


def check_base(base: str | Path) -> None:
    """model.base is a prepared model directory (its config.json); else one error line."""
    if not (Path(base) / "config.json").exists():
        raise FileNotFoundError(f"{base}: not a prepared model directory (model.base); "
                                "run `ecqa model prepare NAME` first")


def load_model(m: ModelSection, for_training: bool = True):
    """The base model in its training dtype; QLoRA loads it in 4 bits."""
    import torch
    from transformers import AutoModelForCausalLM

    dtype = getattr(torch, m.dtype)
    kwargs = {"dtype": dtype, "attn_implementation": m.attn_implementation}
    if m.load_in_4bit:
        try:
            import bitsandbytes  # noqa: F401
        except ImportError:
            raise ConfigError("model.load_in_4bit needs bitsandbytes and a CUDA GPU: pip install 'ecqa[gpu]'") from None
        from transformers import BitsAndBytesConfig

        kwargs["quantization_config"] = BitsAndBytesConfig(
            load_in_4bit=True, bnb_4bit_quant_type="nf4", bnb_4bit_use_double_quant=True,
            bnb_4bit_compute_dtype=dtype)
    check_base(m.base)
    model = AutoModelForCausalLM.from_pretrained(m.base, **kwargs)
    if m.load_in_4bit and for_training:
        from peft import prepare_model_for_kbit_training

        model = prepare_model_for_kbit_training(model, use_gradient_checkpointing=True)
    return model


def _length_batches_class():
    import torch

    class LengthBatches(torch.utils.data.Sampler):
        """Batches of examples of about one length, the batches in random order.

        transformers' LengthGroupedSampler sorts each mega-batch of 50 batches from longest to
        shortest and keeps that order, so the shortest examples (the perception task's) came in
        bursts at the end of every mega-batch and the model forgot them in between (measured:
        a loss spike every 50 steps, perception at 75% on its own training pairs). Here the
        batches are cut the same way and then shuffled, so padding stays low and both tasks are
        spread over the whole run. Deterministic per (seed, epoch), which resuming relies on.
        """

        def __init__(self, lengths: list[int], batch_size: int, seed: int, mega_batches: int = 50):
            self.lengths, self.batch_size, self.seed, self.mega = lengths, batch_size, seed, mega_batches
            self.epoch = 0

        def set_epoch(self, epoch: int):
            self.epoch = epoch

        def __len__(self):
            return len(self.lengths)

        def __iter__(self):
            g = torch.Generator().manual_seed(self.seed * 1000 + self.epoch)
            order = torch.randperm(len(self.lengths), generator=g).tolist()
            size = self.mega * self.batch_size  # a multiple of the batch size: only the last batch is short
            batches = []
            for start in range(0, len(order), size):
                chunk = sorted(order[start:start + size], key=lambda i: -self.lengths[i])
                batches += [chunk[i:i + self.batch_size] for i in range(0, len(chunk), self.batch_size)]
            tail = [batches.pop()] if len(batches[-1]) < self.batch_size else []
            for b in torch.randperm(len(batches), generator=g).tolist() + [len(batches)] * len(tail):
                yield from (batches + tail)[b]

    return LengthBatches


def keep_freed_memory() -> bool:
    """Tell glibc's malloc to keep freed memory for the next allocation instead of giving it
    back to the kernel. By default blocks of a few MB (a matmul's output: 768 x 1536 floats is
    4.7 MB) go back when freed (unmapped, or trimmed off the top of the heap), so every training
    step faults the same pages in again; on this 2-core VM that made a rank-16 LoRA matmul 3.5 ms
    instead of 1.3 ms, and training about 6% slower (docs/training.md). The price: the process
    keeps its peak memory. True when applied (glibc only)."""

    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL("libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):  # not glibc (musl, ...)
        return False
    M_TRIM_THRESHOLD, M_TOP_PAD, M_MMAP_THRESHOLD = -1, -2, -3
    return all([mallopt(M_MMAP_THRESHOLD, 32 << 20),   # glibc's largest: blocks under 32 MB from the heap
                mallopt(M_TRIM_THRESHOLD, 2**31 - 1),  # shrink the heap only past 2 GB free (a C int)
                mallopt(M_TOP_PAD, 64 << 20)])        # grow it in 64 MB steps


def shared_prefix_length(input_ids, attention_mask, labels, position_ids=None, minimum: int = 4) -> int:
    """How many leading positions of a batch can run once for all its rows: the tokens (and
    their positions) are the same in every row and attended, and neither they nor the token
    after them is a label (the last prefix position predicts that token, and its hidden state
    stays in the prefix pass). 0 when the batch has one row (packed data) or the prefix is
    under ``minimum`` tokens (left padding, mixed prompts)."""
    if input_ids.shape[0] < 2 or input_ids.shape[1] < 2:
        return 0
    same = (input_ids == input_ids[:1]).all(0)
    if attention_mask is not None:
        same &= attention_mask.bool().all(0)
    if position_ids is not None:
        same &= (position_ids == position_ids[:1]).all(0)
    n_same = int(same.long().cumprod(0).sum())
    n_unlabelled = int((labels == -100).all(0).long().cumprod(0).sum())
    n = min(n_same, n_unlabelled - 1, input_ids.shape[1] - 1)
    return n if n >= minimum else 0


def task_groups(input_ids, attention_mask, labels, position_ids=None, max_groups: int = 4, minimum: int = 4):
    """The rows of a batch in groups that each share a prompt opening, or ``[None]`` (the whole
    batch as one group). A batch that mixes the parse and perception tasks shares only the
    template's first tokens; split where the rows first differ (the instruction's first token),
    each task's rows share their template and instruction again. The split is kept only when it
    gives at most ``max_groups`` groups and every group of two or more rows shares ``minimum``
    tokens; otherwise the batch runs whole, as before."""
    if shared_prefix_length(input_ids, attention_mask, labels, position_ids, minimum) or input_ids.shape[0] < 2:
        return [None]
    same = (input_ids == input_ids[:1]).all(0).long().cumprod(0)
    first_difference = int(same.sum())
    if first_difference >= input_ids.shape[1]:
        return [None]
    keys = input_ids[:, first_difference]
    groups = [(keys == k).nonzero().flatten() for k in keys.unique()]
    if len(groups) > max_groups:
        return [None]
    for rows in groups:
        if len(rows) > 1 and not shared_prefix_length(*_rows(rows, input_ids, attention_mask, labels, position_ids),
                                                       minimum=minimum):
            return [None]
    return groups


def _rows(rows, input_ids, attention_mask, labels, position_ids):
    """These rows of a batch, cut to their own last attended column (less padding)."""
    width = input_ids.shape[1]
    if attention_mask is not None:
        attended = attention_mask[rows].bool().any(0).nonzero()
        width = int(attended.max()) + 1 if len(attended) else width
    return tuple(None if t is None else t[rows, :width] for t in (input_ids, attention_mask, labels, position_ids))


def _answer_loss_trainer():
    """SFTTrainer whose loss projects only the answer positions through the output layer.

    trl's own loss does the same through a tiled kernel that also computes full-vocabulary
    entropy for its metrics; on CPU that kernel is most of a step for the 152k-vocabulary Qwen2
    models (measured: about 4 s of a 4.4 s step on tiny-qwen2). Here the model runs through its
    (possibly DDP) wrapper as usual, but with a boolean ``logits_to_keep`` that sends only the
    positions whose next token is a label through the output layer. (``logits_to_keep=1``, which
    this used before, still ran the head on every row's last position, through a broadcast
    batched matmul: about 85 ms a step on SmolLM2, for logits nobody read.)

    The prompt opens the same way in every example of a task (template + fixed instruction: 16
    of a parse example's ~45 tokens, 24 of a perception pair's ~36), so that shared prefix runs
    once per batch, not once per row: one row's pass fills a KV cache, repeated over the batch,
    and the rows go on from it. Gradients flow back through the cache into the prefix's one pass,
    so the loss and its gradient are those of the full batch (a test checks it). A batch that
    mixes the two tasks (parse questions and perception pairs overlap in length: 79 of the shipped
    config's 294 batches) runs as one group per task (``task_groups``), each with its own shared
    opening and cut to its own longest row.
    """
    import torch
    import torch.nn.functional as F
    from trl import SFTTrainer

    LengthBatches = _length_batches_class()

    class AnswerLossTrainer(SFTTrainer):
        share_prefix = True  # train() turns it off where it cannot work (checkpointing, FSDP, DeepSpeed)
        batch_tokens = real_tokens = 0  # this process's training batches: every position, and the non-padding ones

        def _get_train_sampler(self, train_dataset=None):
            if self.args.train_sampling_strategy != "group_by_length":
                return super()._get_train_sampler(train_dataset)
            ds = train_dataset if train_dataset is not None else self.train_dataset
            return LengthBatches([len(ids) for ids in ds["input_ids"]], self.args.per_device_train_batch_size,
                                 self.args.seed)

        def compute_loss(self, model, inputs, return_outputs=False, num_items_in_batch=None):
            inner = self.accelerator.unwrap_model(model)
            inner = inner.get_base_model() if hasattr(inner, "get_base_model") else inner
            ids, attention, positions = inputs["input_ids"], inputs.get("attention_mask"), inputs.get("position_ids")
            labels = inputs["labels"]
            if model.training and attention is not None:
                self.batch_tokens += ids.numel()
                self.real_tokens += int(attention.sum())
            groups = task_groups(ids, attention, labels, positions) if self.share_prefix else [None]
            total = 0.0
            for i, rows in enumerate(groups):
                # Exactly one pass per step goes through the (DDP) wrapper: its forward is a
                # collective that every process must make equally often, and another process's
                # batch may split into another number of groups. The other groups run through
                # the unwrapped model; their gradients reach DDP summed with the wrapper's
                # before each parameter's gradient hook fires.
                through = model if i == len(groups) - 1 else inner
                part = (ids, attention, labels, positions) if rows is None else _rows(rows, ids, attention, labels, positions)
                total = total + self._answer_loss_sum(through, inner, *part)
            n = num_items_in_batch if num_items_in_batch is not None else (labels[:, 1:] != -100).sum()
            loss = total / torch.as_tensor(n, device=total.device).clamp(min=1)
            if self.args.average_tokens_across_devices and num_items_in_batch is not None:
                loss = loss * self.accelerator.num_processes  # DDP averages gradients; undo it for a token mean
            return (loss, None) if return_outputs else loss

        def _answer_loss_sum(self, model, inner, ids, attention, labels, positions):
            """The summed cross-entropy of the answer tokens of these rows."""
            cut, cache = 0, None
            if self.share_prefix:
                cut = shared_prefix_length(ids, attention, labels, positions)
            if cut:
                # Through the unwrapped model, for the reason above; no position goes through the head.
                cache = inner(input_ids=ids[:1, :cut], position_ids=None if positions is None else positions[:1, :cut],
                              use_cache=True, logits_to_keep=ids.new_zeros(0)).cache
                cache.batch_repeat_interleave(ids.shape[0])
            labels = labels[:, cut + 1:]
            answer = labels != -100
            # The head runs on the positions whose next token is an answer label, and only on
            # those: a boolean logits_to_keep returns their logits flattened, row by row.
            keep = torch.zeros(ids.shape[0], ids.shape[1] - cut, dtype=torch.bool, device=ids.device)
            keep[:, :-1] = answer
            logits = model(input_ids=ids[:, cut:], attention_mask=attention,
                           position_ids=None if positions is None else positions[:, cut:],
                           cache=cache, use_cache=cache is not None, logits_to_keep=keep).logits
            return F.cross_entropy(logits.float(), labels[answer], reduction="sum")

    return AnswerLossTrainer


def _datasets(cfg: TrainConfig):
    from datasets import Dataset

    d = cfg.data
    keep = ("prompt", "completion")
    real = load_real_examples(d.real, d.real_examples, d.real_repeat, cfg.train.seed) if d.real else []
    train = load_examples(d.dir, "train", d.parse_examples, d.perceive_examples, cfg.train.seed,
                          d.perceive_from_questions, real)
    train_ds = Dataset.from_list([{k: e[k] for k in keep} for e in train])
    val_ds = None
    if cfg.train.eval_steps > 0:
        val = load_examples(d.dir, "val", d.val_parse_examples, d.val_perceive_examples, cfg.train.seed)
        val_ds = Dataset.from_list([{k: e[k] for k in keep} for e in val])
    return train_ds, val_ds


# ------------------------------------------------------------------------------------------
# The stage


def _check_inputs(cfg: TrainConfig) -> None:
    """The base model, the training split and the run directory, before the run directory is
    claimed: a typo is one error line, not a transformers traceback and a run holding that typo."""
    run = Path(cfg.train.output_dir)
    if run.exists() and not run.is_dir():
        raise ConfigError(f"{run} is a file, not a run directory; pick another train.output_dir")
    check_base(cfg.model.base)  # what load_model and load_examples check, before the run directory is claimed
    split_file(cfg.data.dir, "train")
    if cfg.data.real:
        load_real_examples(cfg.data.real, cfg.data.real_examples, cfg.data.real_repeat, cfg.train.seed)


def train(cfg: TrainConfig, force: bool = False, progress: bool = True) -> Path:
    """Train (or resume, or skip when finished) the run ``cfg.train.output_dir``."""
    t = cfg.train
    run = Path(t.output_dir)
    if force or not (run / "adapter" / "adapter_config.json").exists():
        _check_inputs(cfg)  # before the imports: a typo is an error at once
    import torch
    from peft import LoraConfig
    from transformers import AutoTokenizer
    from trl import SFTConfig

    rank = int(os.environ.get("RANK", "0"))
    # Only rank 0 claims (checks, writes) the directory; the others only read whether it is done,
    # so that every process skips a finished run together.
    if rank == 0:
        state = _claim_run_dir(run, cfg, force)
    else:
        state = "done" if (run / "adapter" / "adapter_config.json").exists() and not force else None
    if state == "done":
        print(f"{run}: already trained (adapter/ exists); pass --force to train again")
        return run
    if t.threads:
        torch.set_num_threads(t.threads)
    on_cpu = not torch.cuda.is_available()
    if on_cpu and t.keep_freed_memory:
        keep_freed_memory()

    tokenizer = AutoTokenizer.from_pretrained(cfg.model.base)
    train_ds, val_ds = _datasets(cfg)
    model = load_model(cfg.model)
    args = SFTConfig(
        output_dir=str(run),
        num_train_epochs=t.epochs, max_steps=t.max_steps,
        per_device_train_batch_size=t.batch_size, per_device_eval_batch_size=t.batch_size,
        gradient_accumulation_steps=t.grad_accum,
        learning_rate=t.lr, lr_scheduler_type=t.lr_scheduler, warmup_steps=t.warmup_ratio,
        weight_decay=t.weight_decay, seed=t.seed, data_seed=t.seed,
        max_length=t.max_length,
        train_sampling_strategy="group_by_length" if t.group_by_length else "random",
        completion_only_loss=True,   # the prompt is given, not learned
        packing=False,               # packed rows need FlashAttention's varlen kernels to stay apart
        activation_checkpointing=t.gradient_checkpointing,  # transformers 5.23+ name of gradient checkpointing
        # trl defaults bf16 on; on CPU that is emulated and slow, so follow the model's dtype
        bf16=cfg.model.dtype == "bfloat16" and not on_cpu, fp16=cfg.model.dtype == "float16",
        use_cpu=on_cpu,
        logging_steps=t.logging_steps, logging_first_step=True,
        save_strategy="steps" if t.save_steps > 0 else "no", save_steps=max(t.save_steps, 1),
        save_total_limit=t.save_total_limit,
        eval_strategy="steps" if val_ds is not None else "no", eval_steps=t.eval_steps or None,
        include_num_input_tokens_seen="non_padding",
        report_to=t.report_to, disable_tqdm=not progress,
        dataloader_num_workers=0, dataset_num_proc=None,
        ddp_find_unused_parameters=False,
    )
    n_layers = model.config.num_hidden_layers
    if cfg.lora.top_layers is not None and cfg.lora.top_layers > n_layers:
        raise ValueError(f"lora.top_layers: {cfg.lora.top_layers}, but the model has {n_layers} layers")
    layers, targets = None, cfg.lora.target_modules
    if cfg.lora.top_layers is not None:
        layers = list(range(n_layers - cfg.lora.top_layers, n_layers))
        if targets == "all-linear":  # peft takes a layer subset only with the module names spelled out
            import torch

            targets = sorted({name.rsplit(".", 1)[-1] for name, mod in model.named_modules()
                              if isinstance(mod, torch.nn.Linear) and ".layers." in name})
    peft_config = LoraConfig(r=cfg.lora.r, lora_alpha=cfg.lora.alpha, lora_dropout=cfg.lora.dropout,
                             target_modules=targets, layers_to_transform=layers,
                             task_type="CAUSAL_LM", bias="none")
    log = _trainer_callback()(run)
    trainer = _answer_loss_trainer()(model=model, args=args, train_dataset=train_ds, eval_dataset=val_ds,
                         processing_class=tokenizer, peft_config=peft_config, callbacks=[log])
    # Checkpointed layers drop the KV cache, and FSDP and DeepSpeed gather sharded weights in
    # their own forward, which the prefix pass goes around.
    sharded = trainer.is_fsdp_enabled or trainer.is_deepspeed_enabled
    trainer.share_prefix = t.share_prefix and not t.gradient_checkpointing and not sharded
    resume = last_checkpoint(run)
    if resume is not None and trainer.is_world_process_zero():
        print(f"resuming from {resume}")
    result = trainer.train(resume_from_checkpoint=str(resume) if resume else None)
    seconds = time.perf_counter() - log.t0

    if trainer.is_world_process_zero():
        tmp = run / ".adapter.tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        trainer.model.save_pretrained(tmp)
        tokenizer.save_pretrained(tmp)
        os.replace(tmp, run / "adapter")
        tokens = trainer.state.num_input_tokens_seen  # non-padding, summed over processes
        summary = {
            "steps": trainer.state.global_step, "examples": len(train_ds),
            "train_loss": result.training_loss, "tokens_non_padding": tokens,
            "seconds_this_session": round(seconds, 1), "resumed_from": str(resume) if resume else None,
            "tokens_per_second": round((tokens - log.tokens_at_begin) / max(seconds, 1e-9), 1),
            "world_size": trainer.args.world_size,
            # of this process's batch positions (rank 0's; the others' are alike)
            "padding_share": round(1 - trainer.real_tokens / trainer.batch_tokens, 3) if trainer.batch_tokens else None,
            "trainable_parameters": sum(p.numel() for p in trainer.model.parameters() if p.requires_grad),
        }
        atomic_write_text(run / "train.json", json.dumps(summary, indent=2) + "\n")
        plot_loss(run)
    return run
