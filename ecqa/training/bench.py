"""``ecqa bench train``: what a training job costs before you pay for it.

    ecqa bench train --config configs/train/smollm2-135m-lora-cpu.yaml            # the prepared base
    ecqa bench train --config configs/train/qwen2.5-7b-lora.yaml --shape qwen2.5-7b-instruct
    ecqa bench train --config configs/train/tiny-qwen2-cpu.yaml --shape tiny --steps 6  # CI

Trains a few steps of the config's LoRA (or QLoRA) run on its dataset, on its prepared base or,
with ``--shape NAME``, on a model built from ``configs/export/shapes/NAME.json`` with random
weights: speed and memory do not depend on the weights' values, so a random 7B-shaped model
sizes a 7B job on a machine that holds no Qwen2.5 weights. Rows, side by side in one run:

  ecqa      the config as shipped (``ecqa train``: batches of similar length, only the answer
            positions through the output layer, the prompt's shared opening once per batch);
  baseline  a plain HF Trainer on the same model, examples and LoRA, every example padded to
            the longest, random batches, the model's own loss;
  flash     on CUDA with flash-attn installed: the config with flash_attention_2;
  without   with ``--without share_prefix`` (or another boolean of ``train``): the config with
            that part off, to show what it adds.

Each row: non-padding tokens/s, seconds per step, the padding share of the batches, peak memory
(CUDA allocated, or the process's resident set on CPU) and the loss of the first and last
logged steps. ``--repeats 2`` runs the rows in order and then reversed, so that a host whose
speed drifts tilts no ratio. Prints a table and writes JSON (``--out``).
"""

from __future__ import annotations

import argparse
import gc
import importlib.util
import json
import platform
import tempfile
import threading
import time
from pathlib import Path

from ecqa.config import ConfigError
from ecqa.io import atomic_write_text
from ecqa.training.config import TrainSection, load_train_config
from ecqa.training.data import load_examples
from ecqa.training.train import load_model, read_log, train

SHAPES = Path(__file__).resolve().parents[2] / "configs" / "export" / "shapes"
DEFAULT_TOKENIZER = Path("checkpoints/base/qwen2-tokenizer")  # `ecqa model prepare qwen2-tokenizer`


def shape_config(name: str):
    """The transformers config of ``configs/export/shapes/NAME.json``."""
    from transformers import AutoConfig

    path = SHAPES / f"{name}.json"
    if not path.is_file():
        known = sorted(p.stem for p in SHAPES.glob("*.json"))
        raise ConfigError(f"--shape {name}: no {path}; known shapes: {', '.join(known)}")
    doc = json.loads(path.read_text())
    return AutoConfig.for_model(doc.pop("model_type"), **doc)


def shape_model(name: str, device: str = "cpu"):
    """A model of that shape with random weights in the shape's dtype; ``device="meta"`` builds
    it without memory (to count its parameters)."""
    import torch
    from transformers import AutoModelForCausalLM

    cfg = shape_config(name)
    dtype = getattr(torch, str(getattr(cfg, "dtype", None) or getattr(cfg, "torch_dtype", None) or "float32")
                    .removeprefix("torch."))
    with torch.device(device):
        return AutoModelForCausalLM.from_config(cfg, dtype=dtype)


def build_shape(name: str, out: Path, tokenizer: Path = DEFAULT_TOKENIZER) -> Path:
    """Save a random model of shape ``name`` with a prepared tokenizer as a base directory."""
    from transformers import AutoTokenizer

    if not (tokenizer / "tokenizer.json").is_file():
        raise ConfigError(f"--tokenizer {tokenizer}: no tokenizer.json; run `ecqa model prepare qwen2-tokenizer`")
    tok = AutoTokenizer.from_pretrained(tokenizer)
    model = shape_model(name)
    model.config.pad_token_id = tok.pad_token_id
    model.config.eos_token_id = tok.eos_token_id
    model.save_pretrained(out)
    tok.save_pretrained(out)
    return out


class PeakMemory:
    """Peak memory of one row: CUDA's allocator peak, or on CPU the process's resident set
    sampled every 20 ms. The previous row's model is collected first; on CPU the process keeps
    what glibc holds for reuse (``train.keep_freed_memory``), so a later row reads at least the
    resident set it starts from (``start_gib``)."""

    def __enter__(self):
        import torch

        gc.collect()
        self.cuda = torch.cuda.is_available()
        self.peak = self.start = 0
        if self.cuda:
            torch.cuda.empty_cache()
            torch.cuda.reset_peak_memory_stats()
            self.start = torch.cuda.memory_allocated()
            return self
        import psutil

        proc, self._stop = psutil.Process(), threading.Event()
        self.start = proc.memory_info().rss

        def sample():
            while not self._stop.is_set():
                self.peak = max(self.peak, proc.memory_info().rss)
                self._stop.wait(0.02)

        self._thread = threading.Thread(target=sample, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc):
        import torch

        if self.cuda:
            self.peak = torch.cuda.max_memory_allocated()
        else:
            self._stop.set()
            self._thread.join()

    @property
    def gib(self) -> float:
        return round(self.peak / 2**30, 2)

    @property
    def start_gib(self) -> float:
        return round(self.start / 2**30, 2)


def _bench_config(config: Path, overrides: list[str], steps: int, examples: int, out: Path, base: Path | None):
    cfg = load_train_config(config, overrides)
    if base is not None:
        cfg.model.base = base
    d, t = cfg.data, cfg.train
    d.parse_examples = min(examples, d.parse_examples or examples)
    d.perceive_examples = d.parse_examples // 8 if d.perceive_examples is None else min(d.perceive_examples,
                                                                                         d.parse_examples // 8)
    # no checkpoint (HF saves one at the last step otherwise, inside the timed run), no validation
    t.output_dir, t.max_steps, t.save_steps, t.eval_steps, t.logging_steps = out, steps, 0, 0, 1
    return cfg


def run_ecqa(cfg, name: str) -> dict:
    with PeakMemory() as mem:
        run = train(cfg, force=True, progress=False)
    summary = json.loads((run / "train.json").read_text())
    losses = [r["loss"] for r in read_log(run) if "loss" in r]
    return {"name": name, "seconds": summary["seconds_this_session"], "steps": summary["steps"],
            "tokens_non_padding": summary["tokens_non_padding"], "padding_share": summary.get("padding_share"),
            "peak_gib": mem.gib, "start_gib": mem.start_gib,
            "loss_first": losses[0] if losses else None, "loss_last": losses[-1] if losses else None}


def run_baseline(cfg) -> dict:
    """A plain HF Trainer: the same model, examples and LoRA, padded to the longest example."""
    import torch
    from datasets import Dataset
    from peft import LoraConfig, get_peft_model
    from transformers import AutoTokenizer, Trainer, TrainingArguments, default_data_collator

    d, t = cfg.data, cfg.train
    examples = load_examples(d.dir, "train", d.parse_examples, d.perceive_examples, t.seed, d.perceive_from_questions)
    tok = AutoTokenizer.from_pretrained(cfg.model.base)
    rows = []
    for e in examples:
        prompt = tok.apply_chat_template(e["prompt"], add_generation_prompt=True, tokenize=True, return_dict=False)
        full = tok.apply_chat_template(e["prompt"] + e["completion"], tokenize=True, return_dict=False)
        rows.append((prompt, full))
    width = max(len(full) for _, full in rows)  # the smallest fixed padding that truncates nothing
    feats = [{"input_ids": full + [tok.pad_token_id] * (width - len(full)),
              "attention_mask": [1] * len(full) + [0] * (width - len(full)),
              "labels": [-100] * len(prompt) + full[len(prompt):] + [-100] * (width - len(full))}
             for prompt, full in rows]
    on_cpu = not torch.cuda.is_available()
    with PeakMemory() as mem:
        model = load_model(cfg.model)
        if t.gradient_checkpointing:
            model.gradient_checkpointing_enable()
            model.enable_input_require_grads()
        model = get_peft_model(model, LoraConfig(r=cfg.lora.r, lora_alpha=cfg.lora.alpha, lora_dropout=cfg.lora.dropout,
                                                 target_modules=cfg.lora.target_modules, task_type="CAUSAL_LM"))
        with tempfile.TemporaryDirectory() as out:
            args = TrainingArguments(output_dir=out, max_steps=t.max_steps, per_device_train_batch_size=t.batch_size,
                                     gradient_accumulation_steps=t.grad_accum, learning_rate=t.lr,
                                     lr_scheduler_type=t.lr_scheduler, warmup_steps=t.warmup_ratio, seed=t.seed,
                                     weight_decay=t.weight_decay,
                                     logging_steps=1, save_strategy="no", report_to="none", use_cpu=on_cpu,
                                     bf16=cfg.model.dtype == "bfloat16" and not on_cpu,
                                     fp16=cfg.model.dtype == "float16", disable_tqdm=True,
                                     include_num_input_tokens_seen="non_padding", dataloader_num_workers=0)
            trainer = Trainer(model=model, args=args, train_dataset=Dataset.from_list(feats),
                              data_collator=default_data_collator)
            t0 = time.perf_counter()
            trainer.train()
            seconds = time.perf_counter() - t0
    losses = [r["loss"] for r in trainer.state.log_history if "loss" in r]
    tokens = trainer.state.num_input_tokens_seen
    steps = trainer.state.global_step
    return {"name": "baseline: HF Trainer, padded to the longest example", "seconds": round(seconds, 1),
            "steps": steps, "tokens_non_padding": tokens,
            "padding_share": round(1 - tokens / (steps * t.batch_size * t.grad_accum * width), 3),
            "peak_gib": mem.gib, "start_gib": mem.start_gib, "loss_first": losses[0] if losses else None,
            "loss_last": losses[-1] if losses else None}


def _flash_attention() -> bool:
    import torch

    return torch.cuda.is_available() and importlib.util.find_spec("flash_attn") is not None


def _combine(repeats: list[dict]) -> dict:
    """One row from its repeats (the same data and seed: the same tokens)."""
    if len({r["tokens_non_padding"] for r in repeats}) != 1:
        raise RuntimeError(f"{repeats[0]['name']}: the repeats trained on different tokens")
    row = dict(repeats[0])
    row["seconds"] = round(sum(r["seconds"] for r in repeats) / len(repeats), 2)
    row["peak_gib"] = max(r["peak_gib"] for r in repeats)
    row["tokens_per_second"] = round(row["tokens_non_padding"] / max(row["seconds"], 1e-9), 1)
    row["seconds_per_step"] = round(row["seconds"] / max(row["steps"], 1), 3)
    row["tokens_per_second_each_repeat"] = [round(r["tokens_non_padding"] / max(r["seconds"], 1e-9), 1)
                                            for r in repeats]
    return row


def bench_train(config: str | Path, overrides: list[str] = (), shape: str | None = None, steps: int = 20,
                examples: int = 2000, repeats: int = 1, baseline: bool = True, without: list[str] = (),
                tokenizer: Path = DEFAULT_TOKENIZER, out: str | Path | None = None) -> dict:
    import torch

    if steps < 1 or repeats < 1 or examples < 8:
        raise ConfigError("--steps and --repeats must be at least 1, --examples at least 8")
    switches = sorted(k for k, v in vars(TrainSection()).items() if isinstance(v, bool))
    for part in without:
        if part not in switches:
            raise ConfigError(f"--without {part}: not a switch of train ({', '.join(switches)})")
    with tempfile.TemporaryDirectory(prefix="ecqa-bench-train-") as tmp:
        tmp = Path(tmp)
        base = None
        if shape:
            t0 = time.perf_counter()
            base = build_shape(shape, tmp / "model", tokenizer)
            print(f"built a random {shape} model in {time.perf_counter() - t0:.0f} s")
        cfg = _bench_config(Path(config), list(overrides), steps, examples, tmp / "run", base)
        if baseline and cfg.lora.top_layers is not None:
            raise ConfigError("bench train's baseline adapts every layer: drop lora.top_layers or pass --no-baseline")
        jobs = [("ecqa: " + Path(config).stem, lambda: run_ecqa(cfg, "ecqa: " + Path(config).stem))]
        if baseline:
            jobs.append(("baseline", lambda: run_baseline(cfg)))
        # flash-attn takes bf16 / fp16 only: a float32 config gets no such row
        if (_flash_attention() and cfg.model.attn_implementation != "flash_attention_2"
                and cfg.model.dtype in ("bfloat16", "float16")):
            flash = _bench_config(Path(config), [*overrides, "model.attn_implementation=flash_attention_2"], steps,
                                  examples, tmp / "run", base)
            jobs.append(("flash", lambda: run_ecqa(flash, "ecqa, flash_attention_2")))
        for part in without:
            off = _bench_config(Path(config), [*overrides, f"train.{part}=false"], steps, examples, tmp / "run", base)
            jobs.append((part, lambda off=off, part=part: run_ecqa(off, f"ecqa without {part}")))
        results: list[list[dict]] = [[] for _ in jobs]
        for repeat in range(repeats):
            order = range(len(jobs)) if repeat % 2 == 0 else reversed(range(len(jobs)))
            for i in order:
                results[i].append(jobs[i][1]())
        rows = [_combine(r) for r in results]
    n_params = sum(p.numel() for p in shape_model(shape, "meta").parameters()) if shape else None
    gpu = torch.cuda.get_device_name() if torch.cuda.is_available() else None
    result = {"config": str(config), "overrides": list(overrides), "shape": shape, "parameters": n_params,
              "steps": steps, "batch_size": cfg.train.batch_size, "grad_accum": cfg.train.grad_accum,
              "dtype": cfg.model.dtype, "repeats": repeats,
              "machine": gpu or f"{platform.processor() or platform.machine()}, {torch.get_num_threads()} threads",
              "torch": torch.__version__, "runs": rows}
    if baseline:
        result["speedup_over_baseline"] = round(rows[0]["tokens_per_second"] / rows[1]["tokens_per_second"], 2)
    # what each part adds: the config's tokens/s over the same run without it
    result["gains"] = {r["name"].removeprefix("ecqa without "): round(rows[0]["tokens_per_second"]
                                                                      / r["tokens_per_second"], 2)
                       for r in rows if r["name"].startswith("ecqa without ")}
    if out is not None:
        atomic_write_text(Path(out), json.dumps(result, indent=2) + "\n")
    return result


def _gib(row: dict) -> str:
    return f"{row['peak_gib']:.2f} ({row['start_gib']:.2f})"


def format_table(result: dict) -> str:
    lines = [f"{'run':<52} {'tokens/s':>9} {'s/step':>7} {'padding':>8} {'peak GiB (from)':>16} "
             f"{'loss first->last':>17}"]
    for r in result["runs"]:
        loss = (f"{r['loss_first']:.3f} -> {r['loss_last']:.3f}" if r["loss_first"] is not None else "-")
        pad = f"{r['padding_share']:.1%}" if r["padding_share"] is not None else "-"
        lines.append(f"{r['name']:<52} {r['tokens_per_second']:>9.1f} {r['seconds_per_step']:>7.3f} {pad:>8} "
                     f"{_gib(r):>16} {loss:>17}")
    if "speedup_over_baseline" in result:
        lines.append(f"non-padding tokens/s over the baseline: {result['speedup_over_baseline']:.2f}x")
    for part, gain in result["gains"].items():
        lines.append(f"{part} adds {gain:.2f}x")
    lines.append(f"machine: {result['machine']}, torch {result['torch']}"
                 + (f"; shape {result['shape']} ({result['parameters'] / 1e9:.2f}B parameters, random weights)"
                    if result["shape"] else ""))
    return "\n".join(lines)


def add_bench_train_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--config", required=True, help="a training config (configs/train/*.yaml)")
    parser.add_argument("--shape", help="random weights of configs/export/shapes/NAME.json instead of model.base "
                        f"({', '.join(sorted(p.stem for p in SHAPES.glob('*.json')))})")
    parser.add_argument("--tokenizer", type=Path, default=DEFAULT_TOKENIZER,
                        help="with --shape: the prepared tokenizer the random model uses")
    parser.add_argument("--steps", type=int, default=20, help="optimizer steps per row")
    parser.add_argument("--examples", type=int, default=2000, help="training questions to draw batches from")
    parser.add_argument("--repeats", type=int, default=1, help="every other repeat runs the rows in reverse order")
    parser.add_argument("--no-baseline", action="store_true", help="only the config's own rows")
    parser.add_argument("--without", action="append", default=[], metavar="SWITCH",
                        help="also a row with this train switch off (share_prefix, group_by_length); repeatable")
    parser.add_argument("--out", default="benchmarks/results/train_bench.json")
    parser.add_argument("overrides", nargs="*", help="config overrides, KEY=VALUE (train.batch_size=8)")
    return parser


def bench_train_main(args: argparse.Namespace) -> int:
    result = bench_train(args.config, args.overrides, shape=args.shape, steps=args.steps, examples=args.examples,
                         repeats=args.repeats, baseline=not args.no_baseline, without=args.without,
                         tokenizer=args.tokenizer, out=args.out)
    print(format_table(result))
    print(f"wrote {args.out}")
    return 0
