"""Training examples: the generated dataset as conversational prompt/completion pairs.

trl's SFTTrainer applies the model's own chat template to them and masks the prompt, so the
loss covers only the answer (the pattern, or "remote"/"close") and its end-of-turn token.
"""

from __future__ import annotations

import random
from pathlib import Path

from ecqa.eval.data import read_questions
from ecqa.io import DataError, read_jsonl
from ecqa.prompts import parse_messages, perceive_messages, perception_pairs_from_patterns


def parse_example(row: dict) -> dict:
    return {"prompt": parse_messages(row["question"]),
            "completion": [{"role": "assistant", "content": row["pattern"]}],
            "task": "parse", "family": row["family"]}


def perceive_example(row: dict) -> dict:
    return {"prompt": perceive_messages(row["attribute"], row["object"]),
            "completion": [{"role": "assistant", "content": row["perception"]}],
            "task": "perceive", "family": "perception"}


def _take(rows: list[dict], n: int | None, rng: random.Random) -> list[dict]:
    """The first ``n`` rows of a seeded shuffle (None: all of them)."""
    rows = list(rows)
    rng.shuffle(rows)
    return rows if n is None else rows[:n]


def split_file(data_dir: str | Path, split: str) -> Path:
    """``data_dir/SPLIT.jsonl``, which must be a file; else one error line that says how to make it."""
    path = Path(data_dir) / f"{split}.jsonl"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such split (data.dir); generate the dataset with `ecqa data generate`")
    return path


# The only split of a questions file that training takes: the held-out ones (real_dev, real_test,
# human_*) measure how the parser reads people it never saw, and a row of them trained on
# measures nothing. A file that holds any other split is refused, not filtered.
TRAIN_SPLIT = "real_train"


def load_real_examples(path: str | Path, n: int | None, repeat: int, seed: int) -> list[dict]:
    """Parse examples from questions people wrote (``data.real``): ``n`` of them (None: all), in a
    seeded order that does not depend on ``n`` (a quarter is a prefix of a half), each ``repeat``
    times. Every row must be of split ``real_train``: a held-out row is an error, never skipped."""
    rows, _ = read_questions(path)  # each row's gold pattern checked against the spec
    held = sorted({r["split"] for r in rows} - {TRAIN_SPLIT})
    if held:
        raise DataError(f"{path}: data.real holds rows of split {', '.join(held)}; training takes only "
                        f"{TRAIN_SPLIT} (the other real and human-written splits are held out)")
    if n is not None and n > len(rows):
        raise DataError(f"{path}: data.real_examples is {n}, but the file has {len(rows)} questions")
    rows = _take(rows, n, random.Random(f"{seed}:real"))
    return [parse_example(r) for r in rows for _ in range(repeat)]


def load_examples(data_dir: str | Path, split: str, parse_n: int | None, perceive_n: int | None, seed: int,
                  perceive_from_questions: int | None = 0, real: list[dict] = ()) -> list[dict]:
    """Parse and perceive examples of one split, mixed in a seeded order. ``None``: all rows.

    Perception pairs come from two places: the perception table (every attribute about equally
    often) and, ``perceive_from_questions`` of them, the attribute targets of the split's
    questions (attributes as often as people ask about them: color, state and count lead).
    Without the second kind the model saw "state" in 1% of its pairs and got a third of the
    state questions wrong.
    """
    data_dir = Path(data_dir)
    path = split_file(data_dir, split)
    rng = random.Random(f"{seed}:{split}")
    questions = read_jsonl(path, required=("question", "pattern", "family"))
    examples = [parse_example(r) for r in _take(questions, parse_n, rng)]
    if perceive_n != 0:
        ppath = data_dir / "perception" / f"{split}.jsonl"
        if not ppath.exists():
            raise FileNotFoundError(f"{ppath}: no such perception split")
        pairs = read_jsonl(ppath, required=("attribute", "object", "perception"))
        examples += [perceive_example(r) for r in _take(pairs, perceive_n, rng)]
    if perceive_from_questions != 0:
        # its own seeded order, so that adding these pairs leaves the other samples as they were
        own = random.Random(f"{seed}:{split}:perceive-from-questions")
        pairs = perception_pairs_from_patterns(_take(questions, None, own))
        examples += [perceive_example(r) for r in pairs[:perceive_from_questions]]
    examples += list(real)  # shuffled in with the rest; the samples above are as they were without them
    rng.shuffle(examples)
    return examples
