"""Build the real-question sets from the labelled sources beside this file.

    python data/real/prepare.py          # writes data/eval/real.jsonl and data/train/real.jsonl (+ .sha256)

Each file in sources/ holds the questions one public dataset's people wrote, verbatim, with the
gold pattern labelled by hand (docs/dataset.md, "Real questions"). A whole source goes to one
split, never a row at a time: a split by source measures how the parser reads people it never
saw. The split of each source was fixed before any model was run on it, and real_test is never
trained on nor searched for misses (its rows are scored only to report counts).
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO))

from ecqa.io import atomic_write_text  # noqa: E402
from ecqa.pattern import parse  # noqa: E402

# source -> split, fixed on 2026-12-24 before any model read these questions.
SPLITS = {
    "scanqa": "real_test",    # annotators of ScanNet scans, question answering
    "teach": "real_test",     # household task dialogue
    "cvdn": "real_test",      # a navigator's questions in Matterport homes
    "slurp": "real_test",     # spoken requests to a home voice assistant
    "vizwiz": "real_dev",     # blind people asking about photos they took at home
    "sqa3d": "real_train",    # situated questions about ScanNet scans (its train split)
    "vqav2": "real_train",    # questions about COCO photos, home things named
    "textvqa": "real_train",  # questions about text in photos
}
OUT = {"real_dev": REPO / "data/eval/real.jsonl", "real_test": REPO / "data/eval/real.jsonl",
       "real_train": REPO / "data/train/real.jsonl"}
KEEP = ("question", "pattern", "perception", "source", "source_ref", "note")


def build() -> dict[Path, list[dict]]:
    files: dict[Path, list[dict]] = {}
    for source, split in SPLITS.items():
        path = HERE / "sources" / f"{source}.jsonl"
        if not path.exists():
            raise SystemExit(f"error: {path}: no such source file (SPLITS names it)")
        rows = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
        kept = [r for r in rows if not r.get("drop")]
        for i, r in enumerate(kept, 1):
            parse(r["pattern"])  # a gold pattern that breaks the spec stops the build
            row = {"id": f"{split}-{source}-{i:04d}", **{k: r.get(k) for k in KEEP},
                   "split": split, "family": source, "group": "real"}
            files.setdefault(OUT[split], []).append(row)
    extra = sorted(p.stem for p in (HERE / "sources").glob("*.jsonl") if p.stem not in SPLITS)
    if extra:
        raise SystemExit(f"error: sources without a split: {', '.join(extra)} (add them to SPLITS)")
    # A training question that any question we score also asks (a held-out source's "where is the
    # backpack?", a human-written "what is the countertop made of?") is not trained on: the score
    # would count it as read from a stranger.
    held = {_norm(r["question"]) for path, rows in files.items() if path != OUT["real_train"] for r in rows}
    held |= {_norm(q) for q in scored_questions()}
    files[OUT["real_train"]] = [r for r in files[OUT["real_train"]] if _norm(r["question"]) not in held]
    return files


def scored_questions() -> list[str]:
    """The questions of the other sets `ecqa eval` scores by default (generated and human-written)."""
    return [json.loads(line)["question"] for name in ("regression.jsonl", "human.jsonl")
            for line in (REPO / "data/eval" / name).read_text(encoding="utf-8").splitlines() if line.strip()]


def _norm(question: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", question.lower()))


def main() -> None:
    for path, rows in build().items():
        text = "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in rows)
        atomic_write_text(path, text)
        atomic_write_text(path.with_suffix(".sha256"), hashlib.sha256(text.encode()).hexdigest() + "\n")
        print(f"{path.relative_to(REPO)}: {len(rows)} questions")


if __name__ == "__main__":
    main()
