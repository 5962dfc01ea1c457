"""The real questions (data/eval/real.jsonl, data/train/real.jsonl): people's questions from
public datasets, verbatim, labelled by hand, split by source (docs/dataset.md, "Real questions").

real_test is scored only to report; real_dev is where misses are looked at; real_train is the
only split training may read. A whole source is in one split, so a score on real_test says how
the parser reads people whose way of asking it never saw."""

import importlib.util
import re
from collections import Counter
from pathlib import Path

from ecqa.io import read_jsonl, sha256_file
from ecqa.pattern import Attribute, parse

REPO = Path(__file__).resolve().parents[1]
FILES = {"eval": REPO / "data/eval/real.jsonl", "train": REPO / "data/train/real.jsonl"}
ROWS = {k: read_jsonl(p) for k, p in FILES.items()}
ALL = ROWS["eval"] + ROWS["train"]
RESERVED = re.compile(r"open-?eqa|hm-?eqa|explore-?eqa|cd-?hri|avsd", re.I)  # measured from outside: never ours


def _prepare():
    spec = importlib.util.spec_from_file_location("prepare_real", REPO / "data/real/prepare.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_sha256_is_the_recorded_one_and_prepare_rebuilds_it():
    # To change a label on purpose: edit data/real/sources/, run data/real/prepare.py (it rewrites
    # both files and their .sha256), and say why in the commit message.
    for path in FILES.values():
        assert sha256_file(path) == path.with_suffix(".sha256").read_text().strip(), path
    built = _prepare().build()
    for path in FILES.values():
        assert built[path] == read_jsonl(path), path


def test_size_sources_and_a_split_by_source():
    assert len(ALL) >= 600
    split_of = {}
    for r in ALL:
        assert split_of.setdefault(r["source"], r["split"]) == r["split"], f"{r['source']} is in two splits"
        assert not RESERVED.search(r["source"] + " " + r["source_ref"]), r["id"]
    assert split_of == _prepare().SPLITS
    sizes = Counter(r["split"] for r in ALL)
    assert set(sizes) == {"real_train", "real_dev", "real_test"}
    assert sizes["real_test"] >= 200 and len(split_of) >= 3
    assert {r["split"] for r in ROWS["train"]} == {"real_train"}  # training reads this file only
    assert {r["split"] for r in ROWS["eval"]} == {"real_dev", "real_test"}


def test_no_question_we_score_is_trained_on():
    prepare = _prepare()  # its own normalization: the one the build drops twins by
    held = {prepare._norm(r["question"]) for r in ROWS["eval"]} | {prepare._norm(q) for q in prepare.scored_questions()}
    assert not [r["id"] for r in ROWS["train"] if prepare._norm(r["question"]) in held]
    assert len({r["id"] for r in ALL}) == len(ALL)


def test_every_gold_pattern_is_valid_and_labelled():
    for r in ALL:
        p = parse(r["pattern"])
        assert (r["perception"] in ("remote", "close")) == isinstance(p.target, Attribute), r["id"]
        assert r["source_ref"] and r["question"] == r["question"].strip("\n"), r["id"]
