"""The two tasks the model is taught, as chat messages. Training, evaluation and serving all
build their prompts here, so the model is always asked exactly the way it was taught.

Each task has one fixed, short system instruction: every request of a task then shares the same
prompt prefix, which the server keeps in the KV cache, and short prompts keep training cheap.
"""

from __future__ import annotations

import re
import unicodedata

from ecqa.pattern import PERCEPTIONS
from ecqa.words import default_speller

PARSE_INSTRUCTION = "Parse the question into a standard pattern."
PERCEIVE_INSTRUCTION = "Is the attribute seen from afar (remote) or only up close (close)?"
PERCEPTION_CLASSES = PERCEPTIONS  # the contract's two classes


# Curly quotes and primes that phones and word processors type for ' and " (NFKC keeps them).
_QUOTES = str.maketrans({"\u2018": "'", "\u2019": "'", "\u201a": "'", "\u201b": "'", "\u2032": "'",
                         "\u201c": '"', "\u201d": '"', "\u201e": '"', "\u201f": '"', "\u2033": '"'})
_SPACE = re.compile(r"\s+")


def normalize_question(question: str) -> str:
    """The question as the model reads it: Unicode compatibility forms folded (NFKC: full-width
    letters, ligatures, non-breaking spaces), curly quotes made straight, each run of whitespace
    one space, lowercase, and obvious misspellings corrected (``ecqa.words.Speller``: "sinnks"
    becomes "sinks" when no other real word is one edit away).

    None of this can change a pattern: its names and qualifiers are lowercase ASCII words
    (PATTERNS.md rule 4). So the model need not learn that "HOW MANY CUPS..." (which SmolLM2's
    tokenizer cuts into pieces it rarely saw) asks what "how many cups..." asks. Measured on the
    shipped SmolLM2 config: without it 8 of the regression set's 10 all-caps questions were
    wrong; trained with it, 1, and exact match went from 86.5% to 88.8% (docs/training.md).
    Pattern names correct misspellings too (rule 4); a model that reads "sinnks" must first guess
    the word, and the 135M model often guessed wrong: correcting the typos of the regression set
    raised the same model's exact match on test from 91.7% to 93.5% (docs/training.md).
    """
    text = _SPACE.sub(" ", unicodedata.normalize("NFKC", question).translate(_QUOTES)).strip().lower()
    return default_speller()(text)


def parse_messages(question: str) -> list[dict]:
    """The parse prompt. The question is normalized here (:func:`normalize_question`), so
    training, evaluation and serving read it the same way."""
    return [{"role": "system", "content": PARSE_INSTRUCTION}, {"role": "user", "content": normalize_question(question)}]


def perceive_text(attribute: str, obj: str | None) -> str:
    return f"{attribute} of {obj}" if obj else attribute


def perceive_messages(attribute: str, obj: str | None = None) -> list[dict]:
    return [{"role": "system", "content": PERCEIVE_INSTRUCTION}, {"role": "user", "content": perceive_text(attribute, obj)}]


def perception_pairs_from_patterns(rows: list[dict]) -> list[dict]:
    """Perception rows derived from parse rows whose target is an attribute: the attribute and
    the object it belongs to (the last node). Lets the regression set gate perception too."""
    out = []
    for r in rows:
        target = r["pattern_json"]["target"]
        if target["kind"] == "attribute" and target.get("perception"):
            out.append({"id": f"{r['id']}-perceive", "attribute": target["name"],
                        "object": r["pattern_json"]["steps"][-1]["name"], "perception": target["perception"],
                        "split": r["split"], "family": r.get("family")})
    return out
