"""The answer as the readings see it: a finished pattern's steps and where each starts in the
decoded text, and the :class:`Redo` a reading returns (what to write where; ``ecqa.decoding.loop.relevel``
makes it)."""

from __future__ import annotations

from dataclasses import dataclass

from ecqa.pattern import SEPARATOR, Node, PatternError, parse


def read_answer(text: str):
    """(the pattern, the index in ``text`` of each of its steps, the target last), or None when
    ``text`` (as decoded: maybe a leading space) is no valid pattern."""
    try:
        pattern = parse(text.strip())
    except PatternError:
        return None
    starts, at = [], len(text) - len(text.lstrip())
    for part in text.strip().split(SEPARATOR):  # a name never holds ">"
        starts.append(at)
        at += len(part) + len(SEPARATOR)
    return pattern, starts


@dataclass(frozen=True)
class Redo:
    """A fix of a finished answer (:func:`relevel`): its text before ``pos`` stays, ``text`` is
    written at ``pos``, and the model goes on from there under the grammar."""

    pos: int
    text: str
    fallback: str | None = None  # written instead where ``text`` does not tokenize as written


def redo_step(text: str, start: int, written: str) -> Redo:
    """A :class:`Redo` that writes a step anew from ``start``, with the space before it, as a
    tokenizer that joins a space to the word after it (" V") needs."""
    pos = max(start - 1, 0)
    return Redo(pos, text[pos:start] + written)


def requalified(start: int, node: Node, kept: list[str]) -> Redo:
    """A :class:`Redo` of the node at ``start`` from after its name: only the qualifiers
    ``kept``, then " >", the model writing on."""
    return Redo(start + len(f"V{node.level} {node.name}"), (f" ({', '.join(kept)})" if kept else "") + SEPARATOR.rstrip())
