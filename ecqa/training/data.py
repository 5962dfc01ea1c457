"""Training examples: the generated dataset as conversational prompt/completion pairs.

trl's SFTTrainer applies the model's own chat template to them and masks the prompt, so the
loss covers only the answer (the pattern, or "remote"/"close") and its end-of-turn token.
"""

from __future__ import annotations

import random
from pathlib import Path

from ecqa.io import read_jsonl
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


def load_examples(data_dir: str | Path, split: str, parse_n: int | None, perceive_n: int | None, seed: int,
                  perceive_from_questions: int | None = 0) -> list[dict]:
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
    rng.shuffle(examples)
    return examples
