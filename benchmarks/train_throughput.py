"""Training throughput: ecqa's LoRA path against a plain padded HF Trainer, side by side.

    python benchmarks/train_throughput.py                       # smollm2-135m, 40 steps each
    python benchmarks/train_throughput.py --model checkpoints/base/tiny-qwen2 --steps 60

Both runs train the same LoRA adapter (same rank, targets, learning rate, batch size, seed) on
the same examples, and both count only non-padding tokens. What differs is what ecqa does:
  baseline  every example padded to the longest one in the data, random batches, the model's
            own loss (logits for every position, prompt positions masked);
  ecqa      batches of similar length padded to their own longest (group_by_length), only the
            answer positions go through the output layer (AnswerLossTrainer), and the prompt's
            shared opening (template + instruction) runs once per batch (train.share_prefix);
            one more row turns the last off, to show what it adds.
The rows run one after another, so a host whose speed drifts (shared cloud cores do, by 10-30%
within an hour) would tilt every ratio. With ``--repeats 2`` (the default) they run in order
and then in reverse order, and each row's tokens/s is its tokens over its mean time: a drift
that is linear in time then falls equally on every row. Each repeat's tokens/s is kept too.
Prints a table and writes benchmarks/results/train_throughput.json.
"""

from __future__ import annotations

import argparse
import functools
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def _examples(data_dir: Path, n: int, seed: int) -> list[dict]:
    from ecqa.training.data import load_examples

    return load_examples(data_dir, "train", n, n // 8, seed)


def run_baseline(model_dir: Path, examples: list[dict], args) -> dict:
    import torch
    from datasets import Dataset
    from peft import LoraConfig, get_peft_model
    from transformers import AutoModelForCausalLM, AutoTokenizer, Trainer, TrainingArguments, default_data_collator

    tok = AutoTokenizer.from_pretrained(model_dir)
    rows = []
    for e in examples:
        prompt = tok.apply_chat_template(e["prompt"], add_generation_prompt=True, tokenize=True, return_dict=False)
        full = tok.apply_chat_template(e["prompt"] + e["completion"], tokenize=True, return_dict=False)
        rows.append((prompt, full))
    width = max(len(full) for _, full in rows)  # the smallest fixed padding that truncates nothing
    feats = []
    for prompt, full in rows:
        pad = width - len(full)
        feats.append({"input_ids": full + [tok.pad_token_id] * pad, "attention_mask": [1] * len(full) + [0] * pad,
                      "labels": [-100] * len(prompt) + full[len(prompt):] + [-100] * pad})
    model = AutoModelForCausalLM.from_pretrained(model_dir, dtype=torch.float32)
    model = get_peft_model(model, LoraConfig(r=args.r, lora_alpha=2 * args.r, target_modules="all-linear",
                                             task_type="CAUSAL_LM"))
    with tempfile.TemporaryDirectory() as out:
        targs = TrainingArguments(output_dir=out, max_steps=args.steps, per_device_train_batch_size=args.batch_size,
                                  learning_rate=1e-3, lr_scheduler_type="cosine", warmup_steps=0.05, seed=0,
                                  logging_steps=10, save_strategy="no", report_to="none", use_cpu=True,
                                  disable_tqdm=True, include_num_input_tokens_seen="non_padding",
                                  dataloader_num_workers=0)
        trainer = Trainer(model=model, args=targs, train_dataset=Dataset.from_list(feats),
                          data_collator=default_data_collator)
        t0 = time.perf_counter()
        result = trainer.train()
        seconds = time.perf_counter() - t0
    tokens = trainer.state.num_input_tokens_seen
    return {"name": "baseline: HF Trainer, padded to the longest example", "seconds": round(seconds, 1),
            "tokens_non_padding": tokens, "tokens_per_second": round(tokens / seconds, 1),
            "padded_width": width, "train_loss": round(result.training_loss, 4)}


ECQA_ROWS = {  # name -> train overrides; the first is what ecqa ships
    "ecqa: grouped, answer-only head, shared prefix": {},
    "ecqa without the shared prefix": {"share_prefix": False},
}


def run_ecqa(model_dir: Path, data_dir: Path, n: int, args, name: str) -> dict:
    from ecqa.config import from_dict
    from ecqa.training.train import TrainConfig, train

    with tempfile.TemporaryDirectory() as out:
        cfg = from_dict(TrainConfig, {
            "model": {"base": str(model_dir)},
            "data": {"dir": str(data_dir), "parse_examples": n, "perceive_examples": n // 8},
            "lora": {"r": args.r, "alpha": 2 * args.r},
            "train": {"output_dir": f"{out}/run", "max_steps": args.steps, "batch_size": args.batch_size,
                      "lr": 1e-3, "save_steps": 10_000, "logging_steps": 10, "threads": args.threads,
                      **ECQA_ROWS[name]}})
        run = train(cfg, progress=False)
        summary = json.loads((run / "train.json").read_text())
    return {"name": name,
            "seconds": summary["seconds_this_session"], "tokens_non_padding": summary["tokens_non_padding"],
            "tokens_per_second": summary["tokens_per_second"], "train_loss": round(summary["train_loss"], 4)}


def _combine(repeats: list[dict]) -> dict:
    """One row from its repeats, which train on the same tokens (same data, same seed)."""
    if len({r["tokens_non_padding"] for r in repeats}) != 1:
        raise RuntimeError(f"{repeats[0]['name']}: the repeats trained on different tokens")
    row = dict(repeats[0])
    row["seconds"] = round(sum(r["seconds"] for r in repeats) / len(repeats), 1)
    row["tokens_per_second"] = round(row["tokens_non_padding"] / row["seconds"], 1)
    row["tokens_per_second_each_repeat"] = [r["tokens_per_second"] for r in repeats]
    return row


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--model", default="checkpoints/base/smollm2-135m")
    p.add_argument("--data", default="data/ecqa", help="a generated dataset (ecqa data generate)")
    p.add_argument("--examples", type=int, default=2000)
    p.add_argument("--steps", type=int, default=40)
    p.add_argument("--batch-size", type=int, default=16)
    p.add_argument("--r", type=int, default=16)
    p.add_argument("--threads", type=int, default=0, help="torch threads (0: torch's default)")
    p.add_argument("--repeats", type=int, default=2,
                   help="run the rows this many times, every other time in reverse order (see above)")
    p.add_argument("--out", default="benchmarks/results/train_throughput.json")
    args = p.parse_args(argv)

    import torch

    if args.threads:
        torch.set_num_threads(args.threads)
    model_dir, data_dir = Path(args.model), Path(args.data)
    if args.repeats < 1:
        p.error("--repeats must be at least 1")
    examples = _examples(data_dir, args.examples, 0)
    jobs = [functools.partial(run_baseline, model_dir, examples, args),
            *(functools.partial(run_ecqa, model_dir, data_dir, args.examples, args, name) for name in ECQA_ROWS)]
    results: list[list[dict]] = [[] for _ in jobs]
    for repeat in range(args.repeats):
        order = range(len(jobs)) if repeat % 2 == 0 else reversed(range(len(jobs)))
        for i in order:
            results[i].append(jobs[i]())
    base, ours, *without = runs = [_combine(repeats) for repeats in results]
    ratio = ours["tokens_per_second"] / base["tokens_per_second"]
    result = {"model": str(model_dir), "steps": args.steps, "batch_size": args.batch_size, "lora_r": args.r,
              "repeats": args.repeats,
              "machine": f"{platform.processor() or platform.machine()}, {torch.get_num_threads()} threads",
              "torch": torch.__version__, "runs": runs, "speedup": round(ratio, 2),
              # what each part adds: ecqa's tokens/s over the same run without it
              "gains": {r["name"].removeprefix("ecqa without the "): round(ours["tokens_per_second"] / r["tokens_per_second"], 2)
                        for r in without}}
    print(f"\n{'run':<60} {'tokens/s':>9} {'each repeat':>14} {'tokens':>8} {'seconds':>8} {'loss':>7}")
    for r in runs:
        each = "/".join(f"{x:.0f}" for x in r["tokens_per_second_each_repeat"])
        print(f"{r['name']:<60} {r['tokens_per_second']:>9.1f} {each:>14} {r['tokens_non_padding']:>8} "
              f"{r['seconds']:>8.1f} {r['train_loss']:>7.4f}")
    gains = ", ".join(f"{k} {v:.2f}x" for k, v in result["gains"].items())
    print(f"speedup over the baseline (non-padding tokens/s): {ratio:.2f}x; each part alone: {gains}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    from ecqa.io import atomic_write_text

    atomic_write_text(out, json.dumps(result, indent=2) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
