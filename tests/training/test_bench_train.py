"""`ecqa bench train`: the real shapes' parameter counts (on the meta device) and a real run of
every row on the tiny shape, as CI runs it."""

import json

import pytest
from conftest import REPO

from ecqa.cli import main
from ecqa.config import ConfigError
from ecqa.training.bench import bench_train, format_table, shape_model


@pytest.mark.parametrize(("shape", "parameters"), [
    # Qwen2.5's model cards: 7.61B and 14.7B parameters
    ("qwen2.5-7b-instruct", 7_615_616_512), ("qwen2.5-14b-instruct", 14_770_033_664)])
def test_a_real_shape_builds_with_its_parameter_count(shape, parameters):
    import torch

    model = shape_model(shape, device="meta")
    assert sum(p.numel() for p in model.parameters()) == parameters
    assert {p.dtype for p in model.parameters()} == {torch.bfloat16}  # the shape's own dtype


def test_an_unknown_shape_names_the_known_ones():
    with pytest.raises(ConfigError, match="known shapes: .*qwen2.5-7b-instruct.*tiny"):
        shape_model("qwen2.5-7b")


@pytest.mark.slow
def test_bench_train_runs_the_config_and_the_baseline_on_the_tiny_shape(qwen2_tokenizer_dir, dataset_dir, tmp_path,
                                                                        capsys):
    out = tmp_path / "bench.json"
    assert main(["bench", "train", "--config", str(REPO / "configs/train/tiny-qwen2-cpu.yaml"), "--shape", "tiny",
                 "--tokenizer", str(qwen2_tokenizer_dir), "--steps", "3", "--examples", "64", "--out", str(out),
                 f"data.dir={dataset_dir}", "train.batch_size=4", "train.threads=1"]) == 0
    result = json.loads(out.read_text())
    assert result["shape"] == "tiny" and result["parameters"] == 9_798_208
    ours, base = result["runs"]
    assert ours["name"].startswith("ecqa: tiny-qwen2-cpu") and base["name"].startswith("baseline")
    for row in result["runs"]:
        assert row["steps"] == 3 and row["tokens_non_padding"] > 0 and row["peak_gib"] >= row["start_gib"] > 0
        assert row["seconds_per_step"] * 3 == pytest.approx(row["seconds"], rel=0.01)
        assert row["loss_first"] > 0 and row["loss_last"] > 0
        assert 0 <= row["padding_share"] < 1
    # the baseline pads every example to the longest; length batches pad less
    assert ours["padding_share"] < base["padding_share"]
    # the ratio is the rows' own (how fast is the benchmark's to say, not a test's)
    assert result["speedup_over_baseline"] == pytest.approx(ours["tokens_per_second"] / base["tokens_per_second"],
                                                            abs=0.006)
    printed = capsys.readouterr().out
    assert format_table(result) in printed and "non-padding tokens/s over the baseline" in printed


def test_bench_train_refuses_nonsense_before_any_work():
    with pytest.raises(ConfigError, match="--steps"):
        bench_train(REPO / "configs/train/tiny-qwen2-cpu.yaml", steps=0)


@pytest.mark.slow
def test_the_7b_config_runs_at_the_tiny_shape(qwen2_tokenizer_dir, dataset_dir, tmp_path):
    """The GPU config's own path (bf16 weights, gradient checkpointing, so no shared prefix,
    gradient accumulation) on CPU: what `benchmarks/gpu/check.sh` runs on an H100, shrunk."""
    result = bench_train(REPO / "configs/train/qwen2.5-7b-lora.yaml",
                         [f"data.dir={dataset_dir}", "train.batch_size=4", "train.threads=1"], shape="tiny",
                         steps=2, examples=32, baseline=False, tokenizer=qwen2_tokenizer_dir,
                         out=tmp_path / "b.json")
    (row,) = result["runs"]
    assert result["dtype"] == "bfloat16" and result["grad_accum"] == 2
    assert row["steps"] == 2 and row["tokens_non_padding"] > 0 and row["loss_first"] > 0
    assert json.loads((tmp_path / "b.json").read_text())["runs"][0]["name"] == "ecqa: qwen2.5-7b-lora"
