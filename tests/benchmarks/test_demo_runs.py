"""benchmarks/demo_runs.py over demo directories written here: the rows, the table and the
question-weighted held-out means it reports."""

import json
import subprocess
import sys
from pathlib import Path

from conftest import REPO


def _demo_dir(root: Path, name: str, right: dict[str, tuple[int, int]], steps: int, no_checks: bool = False) -> Path:
    d = root / name
    by_split = {s: {"n": n, "exact_match": k / n, "valid": 1.0} for s, (k, n) in right.items()}
    report = {"parse": {"by_split": by_split, "overall": {"valid": 1.0}}, "perception": {"accuracy": 0.97}}
    for sub in ["eval/Q8_0", *(["eval/Q8_0-no-checks"] if no_checks else [])]:
        (d / sub).mkdir(parents=True)
        (d / sub / "eval.json").write_text(json.dumps(report))
    (d / "run").mkdir()
    (d / "run" / "train.json").write_text(json.dumps(
        {"steps": steps, "seconds_this_session": 100.0 + steps, "tokens_non_padding": 1000, "trainable_parameters": 7}))
    (d / "export").mkdir()
    (d / "export" / "manifest.json").write_text(json.dumps(
        {"files": {"ecqa-Q8_0.gguf": {"kind": "model", "type": "Q8_0", "bytes": 3 * 2**20}}}))
    (d / "demo.json").write_text(json.dumps({"stages": {"serve + plan": {"parse_ms_p50": 12.5}}}))
    return d


def test_rows_table_and_the_question_weighted_held_out_means(tmp_path):
    # held out together: (80 + 10) / (100 + 20) = 75.0 and (60 + 20) / 120 = 66.7; mean 70.8
    a = _demo_dir(tmp_path, "a", {"real_test": (80, 100), "human_test": (10, 20), "human_dev": (9, 10)}, 300)
    b = _demo_dir(tmp_path, "b", {"real_test": (60, 100), "human_test": (20, 20), "human_dev": (8, 10)}, 310,
                  no_checks=True)
    c = _demo_dir(tmp_path, "c", {"real_test": (50, 100), "human_test": (10, 20), "human_dev": (5, 10)}, 320)
    out = tmp_path / "runs.json"
    proc = subprocess.run([sys.executable, "benchmarks/demo_runs.py", "--run", f"mix:0={a}", "--run", f"mix:1={b}",
                           "--run", f"none:0={c}", "--note", "here", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(out.read_text())
    assert result["note"] == "here"
    assert [r["held_out_exact_match"] for r in result["rows"]] == [75.0, 66.7, 50.0]
    assert result["held_out_means"] == {"mix": {"seeds": 2, "mean": 70.8}, "none": {"seeds": 1, "mean": 50.0}}
    assert [r["seed"] for r in result["rows"]] == [0, 1, 0] and result["rows"][0]["train"]["steps"] == 300
    assert result["rows"][1]["no_checks_q8_0"]["exact_match"]["human_test"] == 100.0
    assert result["rows"][0]["no_checks_q8_0"] is None and result["rows"][0]["mib"] == {"Q8_0": 3.0}
    assert result["table"] in proc.stdout and "| mix | 1 | 310 |" in result["table"]


def test_a_run_without_its_directory_is_an_error(tmp_path):
    proc = subprocess.run([sys.executable, "benchmarks/demo_runs.py", "--run", "x:0"], cwd=REPO,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "expected LABEL:SEED=DEMO_DIR" in proc.stderr


def test_an_unfinished_demo_run_is_a_clear_error(tmp_path):
    d = _demo_dir(tmp_path, "half", {"human_test": (80, 100), "real_test": (10, 20)}, steps=10)
    (d / "eval" / "Q8_0" / "eval.json").unlink()  # trained, not yet scored
    proc = subprocess.run([sys.executable, "benchmarks/demo_runs.py", "--run", f"x:0={d}"], cwd=REPO,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1 and "not a finished demo run (no eval/Q8_0/eval.json)" in proc.stderr
