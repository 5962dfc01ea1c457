"""Every construction of PATTERNS.md that people use is taught, in at least five phrasings."""

import json
import subprocess
import sys

import pytest
from conftest import REPO

from ecqa.datagen.coverage import MIN_PHRASINGS, coverage, format_coverage


@pytest.mark.slow
def test_every_construction_has_five_phrasings_in_the_default_training_data(dataset_dir):
    table = coverage(dataset_dir)
    assert len(table) >= 40
    few = {t["construction"]: t["phrasings"] for t in table if t["phrasings"] < MIN_PHRASINGS}
    assert not few, few
    text = format_coverage(table)
    assert text.count("\n") == len(table) + 1 and "too few" not in text


@pytest.mark.slow
def test_the_command_prints_the_table_and_fails_on_a_thin_construction(tmp_path):
    from ecqa.datagen.generate import generate, load_data_config

    cfg = load_data_config(REPO / "configs/data/ecqa.yaml", ["questions.train=150", "homes.train=5", "questions.val=10",
                                                               "questions.test=10", "questions.test_unseen_phrasing=10",
                                                               "questions.test_unseen_vocab=10"])
    generate(cfg, tmp_path / "d", progress=False)
    run = subprocess.run([sys.executable, "-m", "ecqa", "data", "coverage", str(tmp_path / "d"), "--json"],
                         capture_output=True, text=True, cwd=REPO)
    table = json.loads(run.stdout)
    assert sum(t["questions"] for t in table) > 150  # a question shows several constructions
    assert any(t["phrasings"] < MIN_PHRASINGS for t in table)  # 150 questions cannot show them all
    assert run.returncode == 1, run.stderr
