"""LoRA training on the tiny Qwen2: configs, the run directory, resume after SIGKILL, DDP, merge."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from conftest import REPO

from ecqa.config import ConfigError
from ecqa.training.config import ModelSection, TrainConfig, load_train_config
from ecqa.training.train import last_checkpoint, read_log, train

CONFIGS = sorted((REPO / "configs/train").glob("*.yaml"))


def tiny_overrides(data: Path, out: Path, steps: int = 30, **extra) -> list[str]:
    # threads 0: torch's default, which follows OMP_NUM_THREADS (one under make test's workers)
    pairs = {"data.dir": data, "train.output_dir": out, "train.max_steps": steps, "train.save_steps": 10, "train.threads": 0,
             "train.logging_steps": 5, "data.parse_examples": 800, "data.perceive_examples": 100, **extra}
    return [f"{k}={v}" for k, v in pairs.items()]


@pytest.mark.parametrize("path", CONFIGS, ids=[p.stem for p in CONFIGS])
def test_every_shipped_config_loads_and_says_how_to_run_it(path):
    cfg = load_train_config(path)
    assert isinstance(cfg, TrainConfig)
    head = path.read_text().splitlines()[:8]
    assert any(f"ecqa train --config configs/train/{path.name}" in line for line in head), "the command comes first"
    assert cfg.train.output_dir.name == path.stem  # the run is named after its config


def test_unknown_keys_and_bad_values_are_errors():
    path = REPO / "configs/train/tiny-qwen2-cpu.yaml"
    with pytest.raises(ConfigError, match=r"unknown key\(s\) \['lr_rate'\]"):
        load_train_config(path, ["train.lr_rate=1"])
    with pytest.raises(ConfigError, match="train: batch_size and grad_accum must be at least 1"):
        load_train_config(path, ["train.batch_size=0"])
    with pytest.raises(ConfigError, match="model: load_in_4bit computes in bfloat16"):
        load_train_config(path, ["model.load_in_4bit=true"])


@pytest.fixture(scope="module")
def tiny_run(tiny_qwen2_dir, dataset_dir, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "tiny"
    cfg = load_train_config(REPO / "configs/train/tiny-qwen2-cpu.yaml", tiny_overrides(dataset_dir, out, 40))
    return train(cfg, progress=False)


@pytest.mark.slow
def test_run_directory_holds_adapter_log_curve_and_summary(tiny_run):
    summary = json.loads((tiny_run / "train.json").read_text())
    assert summary["steps"] == 40 and summary["tokens_non_padding"] > 0 and summary["tokens_per_second"] > 0
    assert (tiny_run / "adapter" / "adapter_config.json").exists()
    assert (tiny_run / "loss.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    log = read_log(tiny_run)
    steps = [r["step"] for r in log if "loss" in r]
    assert steps == [1, 5, 10, 15, 20, 25, 30, 35, 40]
    losses = [r["loss"] for r in log if "loss" in r]
    assert losses[-1] < losses[0] - 1.0, f"the loss should fall: {losses}"
    tokens = [r["tokens"] for r in log if "loss" in r]
    assert tokens == sorted(tokens) and tokens[-1] == summary["tokens_non_padding"]


@pytest.mark.slow
def test_loss_covers_only_the_answer(tiny_run):
    """The collated labels of one example: only the pattern and its end-of-turn token."""
    from datasets import Dataset
    from transformers import AutoTokenizer
    from trl import SFTConfig, SFTTrainer

    from ecqa.prompts import parse_messages
    from ecqa.training.train import load_model

    tok = AutoTokenizer.from_pretrained(tiny_run / "adapter")
    row = {"prompt": parse_messages("Where is the mug?"),
           "completion": [{"role": "assistant", "content": "V4 mug > V3 ?"}]}
    args = SFTConfig(output_dir=str(tiny_run / "tmp-mask"), report_to="none", use_cpu=True, bf16=False,
                     completion_only_loss=True)
    trainer = SFTTrainer(model=load_model(ModelSection(base=REPO / "checkpoints/base/tiny-qwen2")), args=args,
                         train_dataset=Dataset.from_list([row]), processing_class=tok)
    batch = trainer.data_collator([trainer.train_dataset[0]])
    labelled = [t for t, lab in zip(batch["input_ids"][0].tolist(), batch["labels"][0].tolist()) if lab != -100]
    assert tok.decode(labelled).strip() == "V4 mug > V3 ?<|im_end|>"


def test_a_finished_run_is_skipped_and_a_changed_config_refused(tiny_run, dataset_dir):
    cfg = load_train_config(REPO / "configs/train/tiny-qwen2-cpu.yaml", tiny_overrides(dataset_dir, tiny_run, 40))
    before = (tiny_run / "train.json").stat().st_mtime_ns
    train(cfg, progress=False)
    assert (tiny_run / "train.json").stat().st_mtime_ns == before
    # how a run executes is not what it computes: these may change, the run is still the same one
    runtime = {"train.threads": 1, "train.keep_freed_memory": "false", "train.report_to": "tensorboard"}
    train(load_train_config(REPO / "configs/train/tiny-qwen2-cpu.yaml",
                            tiny_overrides(dataset_dir, tiny_run, 40, **runtime)), progress=False)
    assert (tiny_run / "train.json").stat().st_mtime_ns == before
    # a run written before a key existed is the same run under that key's default
    saved = yaml.safe_load((tiny_run / "config.yaml").read_text())
    older = {**saved, "data": {k: v for k, v in saved["data"].items() if not k.startswith("real")}}
    (tiny_run / "config.yaml").write_text(yaml.safe_dump(older, sort_keys=False))
    train(cfg, progress=False)
    assert (tiny_run / "train.json").stat().st_mtime_ns == before
    other = load_train_config(REPO / "configs/train/tiny-qwen2-cpu.yaml", tiny_overrides(dataset_dir, tiny_run, 41))
    with pytest.raises(ConfigError, match="holds a run with another config"):
        train(other, progress=False)


def _cli(*args: str, **kw) -> subprocess.Popen:
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen([sys.executable, "-m", "ecqa", *args], cwd=REPO, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


@pytest.mark.slow
def test_resume_after_sigkill_continues_the_same_run(tiny_qwen2_dir, dataset_dir, tmp_path):
    config = "configs/train/tiny-qwen2-cpu.yaml"
    killed, clean = tmp_path / "killed", tmp_path / "clean"
    args = ["train", "--config", config, "--quiet"]
    proc = _cli(*args, *tiny_overrides(dataset_dir, killed, 40))
    deadline = time.time() + 300
    while time.time() < deadline:  # kill once a checkpoint exists and training has gone past it
        ckpt = last_checkpoint(killed) if killed.exists() else None
        if ckpt is not None and any(r["step"] > int(ckpt.name.split("-")[1]) for r in read_log(killed)):
            break
        if proc.poll() is not None:
            pytest.fail(f"training ended before it could be killed:\n{proc.stdout.read()}")
        time.sleep(0.2)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (killed / "adapter").exists()
    killed_at = int(last_checkpoint(killed).name.split("-")[1])
    assert killed_at < 40

    out = subprocess.run([sys.executable, "-m", "ecqa", *args, *tiny_overrides(dataset_dir, killed, 40)],
                         cwd=REPO, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "resuming from" in out.stdout
    summary = json.loads((killed / "train.json").read_text())
    assert summary["steps"] == 40 and summary["resumed_from"].endswith(f"checkpoint-{killed_at}")

    # the same run without the kill: the resumed curve must be its curve
    out = subprocess.run([sys.executable, "-m", "ecqa", *args, *tiny_overrides(dataset_dir, clean, 40)],
                         cwd=REPO, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    resumed = {r["step"]: r["loss"] for r in read_log(killed) if "loss" in r}
    straight = {r["step"]: r["loss"] for r in read_log(clean) if "loss" in r}
    assert sorted(resumed) == sorted(straight)  # every logging step once: no gap, no duplicate
    for step in straight:
        assert resumed[step] == pytest.approx(straight[step], rel=1e-3, abs=1e-3), step


@pytest.mark.slow
def test_ddp_config_trains_with_two_cpu_processes(tiny_qwen2_dir, dataset_dir, tmp_path):
    out = tmp_path / "ddp"
    cmd = [sys.executable, "-m", "accelerate.commands.launch", "--config_file", "configs/accelerate/ddp.yaml",
           "--num_processes", "2", "--mixed_precision", "no", "-m", "ecqa", "train",
           "--config", "configs/train/tiny-qwen2-cpu.yaml", "--quiet", *tiny_overrides(dataset_dir, out, 10)]
    env = {**os.environ, "CUDA_VISIBLE_DEVICES": "", "OMP_NUM_THREADS": "1"}
    r = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    summary = json.loads((out / "train.json").read_text())
    assert summary["world_size"] == 2 and summary["steps"] == 10
    # 10 steps x 2 processes x 16 examples: about twice the tokens of one process's 10 steps
    per_example = summary["tokens_non_padding"] / (10 * 2 * 16)
    assert 30 < per_example < 90, summary
    assert (out / "adapter" / "adapter_model.safetensors").exists()


@pytest.mark.slow
def test_merged_model_computes_what_the_adapter_does(tiny_run, tmp_path):
    import torch
    from peft import PeftModel
    from transformers import AutoModelForCausalLM, AutoTokenizer

    from ecqa.training.merge import merge

    merged = merge(tiny_run, out=tmp_path / "merged")
    tok = AutoTokenizer.from_pretrained(merged)
    base = AutoModelForCausalLM.from_pretrained(REPO / "checkpoints/base/tiny-qwen2")
    adapted = PeftModel.from_pretrained(base, tiny_run / "adapter").eval()
    plain = AutoModelForCausalLM.from_pretrained(merged).eval()
    ids = tok(["Where is the red mug in the kitchen?", "What color is the sofa?"], return_tensors="pt", padding=True)
    with torch.no_grad():
        a, b = adapted(**ids).logits, plain(**ids).logits
    assert torch.allclose(a, b, atol=1e-4, rtol=1e-4)
    # and the adapter did change the model (a merge of a no-op adapter would pass the check above)
    with torch.no_grad(), adapted.disable_adapter():
        c = adapted(**ids).logits
    assert (a - c).abs().max() > 1e-2
    assert json.loads((merged / "merge.json").read_text())["dtype"] == "float32"


def test_length_batches_are_homogeneous_shuffled_and_reproducible():
    import random

    from ecqa.training.train import _length_batches_class

    LengthBatches = _length_batches_class()
    lengths = [random.Random(i).randint(20, 80) for i in range(1000)]
    sampler = LengthBatches(lengths, batch_size=16, seed=0)
    order = list(sampler)
    assert sorted(order) == list(range(1000))  # every example once
    batches = [order[i:i + 16] for i in range(0, 1000, 16)]
    spread = [max(lengths[j] for j in b) - min(lengths[j] for j in b) for b in batches]
    assert sum(spread) / len(spread) < 3  # little padding
    maxima = [max(lengths[j] for j in b) for b in batches[:-1]]
    assert maxima != sorted(maxima, reverse=True)  # not one long-to-short sweep
    assert list(sampler) == order  # the same epoch gives the same order: resuming relies on it
    sampler.set_epoch(1)
    assert list(sampler) != order


@pytest.mark.slow
def test_top_layers_adapts_only_the_last_layers(tiny_qwen2_dir, dataset_dir, tmp_path):
    """lora.top_layers=1 on the 2-layer tiny model: the adapter holds layer 1's matrices only, and
    the trained layer still learns (the loss falls)."""
    from safetensors import safe_open

    cfg = load_train_config(REPO / "configs/train/tiny-qwen2-cpu.yaml",
                            [*tiny_overrides(dataset_dir, tmp_path / "top", 10), "lora.top_layers=1"])
    run = train(cfg, progress=False)
    with safe_open(run / "adapter" / "adapter_model.safetensors", "pt") as f:
        layers = {k.split(".layers.")[1].split(".")[0] for k in f.keys()}
    assert layers == {"1"}
    losses = [r["loss"] for r in read_log(run) if "loss" in r]
    assert losses[-1] < losses[0]
    with pytest.raises(ConfigError, match="top_layers: at least 1"):
        load_train_config(REPO / "configs/train/tiny-qwen2-cpu.yaml", ["lora.top_layers=0"])
    with pytest.raises(ValueError, match="the model has 2 layers"):
        train(load_train_config(REPO / "configs/train/tiny-qwen2-cpu.yaml",
                                [*tiny_overrides(dataset_dir, tmp_path / "too-many", 2), "lora.top_layers=3"]),
              progress=False)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt")
@pytest.mark.parametrize("keep", [False, True])
def test_keep_freed_memory_stops_refaulting_the_same_pages(keep):
    """Blocks of a few MB allocated, written and freed over and over (a training step's matmul
    outputs): by default glibc gives them back and every round faults them in again."""
    code = f"""
import ctypes, resource
from ecqa.training.train import keep_freed_memory
libc = ctypes.CDLL("libc.so.6")
libc.malloc.restype, libc.malloc.argtypes, libc.free.argtypes = ctypes.c_void_p, [ctypes.c_size_t], [ctypes.c_void_p]
assert {keep} is False or keep_freed_memory()
def one_round():
    blocks = [(libc.malloc(mb << 20), mb) for mb in (5, 9, 3, 12)]
    for p, mb in blocks:
        ctypes.memset(p, 1, mb << 20)
    for p, _ in blocks:
        libc.free(p)
one_round()
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(10):
    one_round()
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""
    faults = int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
    pages_per_round = (5 + 9 + 3 + 12) * 2**20 // os.sysconf("SC_PAGE_SIZE")
    if keep:
        assert faults < pages_per_round // 10
    else:
        assert faults > 5 * pages_per_round  # the default this guards against


def test_shared_prefix_length_stops_before_rows_differ_and_before_the_answer():
    import torch

    from ecqa.training.train import shared_prefix_length

    ids = torch.tensor([[1, 2, 3, 4, 5, 6, 7, 8], [1, 2, 3, 4, 5, 9, 9, 0]])
    attention = torch.tensor([[1] * 8, [1] * 7 + [0]])
    labels = torch.tensor([[-100] * 6 + [7, 8], [-100] * 6 + [9, -100]])
    assert shared_prefix_length(ids, attention, labels) == 5  # rows differ at position 5
    early = labels.clone()
    early[1, 5] = 9  # position 5 is a label: position 4 must predict it, so it stays with the rows
    assert shared_prefix_length(ids, attention, early) == 4
    assert shared_prefix_length(ids, attention, early, minimum=5) == 0
    assert shared_prefix_length(ids[:1], attention[:1], labels[:1]) == 0  # one row: nothing to share
    left = torch.tensor([[0, 1, 2, 3, 4, 5, 6, 7], [1, 2, 3, 4, 5, 6, 7, 8]])
    assert shared_prefix_length(left, torch.tensor([[0] + [1] * 7, [1] * 8]), labels) == 0


def _trainer_and_batch(tiny_qwen2_dir, dataset_dir, tmp_path, task):
    """An answer-loss trainer on tiny-qwen2 with random (nonzero) LoRA weights, and one batch
    of ``task`` rows ("mixed": 4 perception pairs, then 3 questions)."""
    from datasets import Dataset
    from peft import LoraConfig
    from transformers import AutoTokenizer
    from trl import SFTConfig

    from ecqa.training.data import load_examples
    from ecqa.training.train import _answer_loss_trainer, load_model

    examples = load_examples(dataset_dir, "train", 40, 40, 0)
    if task == "mixed":  # the tasks differ from the 4th token on
        examples = [e for e in examples if e["task"] == "perceive"][:4] + [e for e in examples if e["task"] == "parse"][:3]
    else:
        examples = [e for e in examples if e["task"] == task][:6]
    args = SFTConfig(output_dir=str(tmp_path), report_to="none", use_cpu=True, bf16=False, completion_only_loss=True)
    trainer = _answer_loss_trainer()(
        model=load_model(ModelSection(base=tiny_qwen2_dir)), args=args, processing_class=AutoTokenizer.from_pretrained(tiny_qwen2_dir),
        train_dataset=Dataset.from_list([{k: e[k] for k in ("prompt", "completion")} for e in examples]),
        peft_config=LoraConfig(r=8, lora_alpha=16, target_modules="all-linear", task_type="CAUSAL_LM", init_lora_weights=False))
    return trainer, trainer.data_collator([trainer.train_dataset[i] for i in range(len(examples))])


def _loss_and_grads(trainer, batch):
    trainer.model.zero_grad()
    loss = trainer.compute_loss(trainer.model, batch)
    loss.backward()
    return loss.item(), {n: p.grad.clone() for n, p in trainer.model.named_parameters() if p.requires_grad}


def _assert_same(a, b):
    import torch

    (loss_a, grads_a), (loss_b, grads_b) = a, b
    assert loss_b == pytest.approx(loss_a, rel=1e-5)
    assert grads_a.keys() == grads_b.keys() and len(grads_a) > 0
    for name in grads_a:
        torch.testing.assert_close(grads_b[name], grads_a[name], rtol=1e-4, atol=1e-6, msg=name)


@pytest.mark.slow
@pytest.mark.parametrize("task", ["parse", "perceive", "mixed"])
def test_shared_prefix_gives_the_loss_and_gradients_of_the_full_batch(tiny_qwen2_dir, dataset_dir, tmp_path, task):
    """The prompt's common opening runs once per batch (once per task in a mixed batch); the loss
    and every LoRA gradient must be those of running each row in full."""
    from ecqa.training.train import _rows, shared_prefix_length, task_groups

    trainer, batch = _trainer_and_batch(tiny_qwen2_dir, dataset_dir, tmp_path, task)
    parts = (batch["input_ids"], batch["attention_mask"], batch["labels"], batch.get("position_ids"))
    if task == "mixed":
        assert shared_prefix_length(*parts) == 0
        groups = task_groups(*parts)
        assert sorted(len(g) for g in groups) == [3, 4]
        assert all(shared_prefix_length(*_rows(g, *parts)) >= 12 for g in groups)
    else:
        assert shared_prefix_length(*parts) >= 12  # the template and the task's instruction
        assert task_groups(*parts) == [None]
    results = []
    for share in (False, True):
        trainer.share_prefix = share
        results.append(_loss_and_grads(trainer, batch))
    _assert_same(*results)




@pytest.mark.slow
def test_shared_prefix_on_gemma3_gives_the_loss_and_gradients_of_the_full_batch(tiny_gemma3_dir, dataset_dir, tmp_path):
    """The same on Gemma 3, whose cache holds local (sliding-window) layers beside the global one
    and whose prompt opens with <bos> and the user's turn."""
    from ecqa.training.train import shared_prefix_length

    trainer, batch = _trainer_and_batch(tiny_gemma3_dir, dataset_dir, tmp_path, "parse")
    parts = (batch["input_ids"], batch["attention_mask"], batch["labels"], batch.get("position_ids"))
    assert batch["input_ids"][0, 0] == 2 and shared_prefix_length(*parts) >= 12
    results = []
    for share in (False, True):
        trainer.share_prefix = share
        results.append(_loss_and_grads(trainer, batch))
    _assert_same(*results)
