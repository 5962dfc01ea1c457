"""The two tasks the model is taught, as chat messages. Training, evaluation and serving all
build their prompts here, so the model is always asked exactly the way it was taught.

Each task has one fixed, short system instruction: every request of a task then shares the same
prompt prefix, which the server keeps in the KV cache, and short prompts keep training cheap.
"""

from __future__ import annotations

PARSE_INSTRUCTION = "Parse the question into a standard pattern."
PERCEIVE_INSTRUCTION = "Is the attribute seen from afar (remote) or only up close (close)?"
PERCEPTION_CLASSES = ("remote", "close")


def parse_messages(question: str) -> list[dict]:
    return [{"role": "system", "content": PARSE_INSTRUCTION}, {"role": "user", "content": question}]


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
