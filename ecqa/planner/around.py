"""A home built around one question's gold pattern, so that questions without a home of their own
(those people wrote or asked: ``data/eval/human.jsonl``, ``data/eval/real.jsonl``) can be asked
of the planner end to end (``ecqa bench e2e`` with ``questions``).

The home holds every node the pattern names, at its level, inside the one before it, with each
qualifier as the attribute value it names and a value for the asked attribute; a count's thing
two or three times, a relation's other end. Around them: a storey and two rooms the pattern does
not name, each with a thing of every kind the pattern names (other values, no qualifier), so a
reading that drops a place or a qualifier can find the wrong one. The right answer is what the
planner answers with the gold pattern in that home (:func:`gold_answer`): a parse is right end
to end when the planner, acting on it, answers the same.

Deterministic: the same question id gives the same home.
"""

from __future__ import annotations

import random
import zlib

from ecqa.home import HOME_FORMAT
from ecqa.lexicon import load_lexicon
from ecqa.pattern import Attribute, Node, Pattern, Query
from ecqa.planner.parsers import FixedParser
from ecqa.planner.plan import run_question
from ecqa.planner.scene import SceneGraph, kind_of_name
from ecqa.planner.tools import canonical_attribute, qualifier_attributes

FALLBACK_VALUES = ("red", "blue", "green", "white", "black", "yellow")


def _kind(name: str) -> str:
    return kind_of_name(name) or name.replace(" ", "_")


def _value(attribute: str, rng: random.Random, avoid: str | None = None) -> str:
    """A value of ``attribute`` a thing may have (the lexicon's), not ``avoid``."""
    pool = sorted(load_lexicon().attribute_values(attribute) - {avoid}) or \
        [v for v in FALLBACK_VALUES if v != avoid]
    return rng.choice(pool)


def _qualified(node: Node) -> dict[str, str]:
    """The attributes a node's qualifiers say: each qualifier as the value of an attribute it is
    a value of ("red": color), or as its own look."""
    out = {}
    for q in node.qualifiers:
        kinds = sorted(qualifier_attributes(q))
        out[kinds[0] if kinds else f"look {len(out)}"] = q
    return out


def _relation(parent: dict, step: Node) -> str:
    """How a node the pattern names stands to the one before it: in a room, part of a whole,
    held by a person, on anything else."""
    lex = load_lexicon()
    if parent["level"] <= 2:
        return "in"
    if step.level == 3 and lex.names_a_part(step.name):
        return "part of"
    return "held by" if parent["level"] == 4 and lex.is_being(parent["name"]) else "on"


def home_around(pattern: Pattern, question_id: str) -> dict:
    """The ``ecqa-home/1`` document of a home around ``pattern`` (module docstring)."""
    rng = random.Random(zlib.crc32(question_id.encode()))
    lex = load_lexicon()
    nodes: dict[str, dict] = {}

    def add(level: int, name: str, parent: str | None, relation: str | None, attributes: dict) -> str:
        nid = f"n{len(nodes)}"
        nodes[nid] = {"id": nid, "level": level, "name": name, "kind": _kind(name), "parent": parent,
                      "relation": relation if parent else None, "known": level < 4, "attributes": dict(attributes)}
        return nid

    named = {s.name for s in pattern.steps}
    target = pattern.target
    asked = canonical_attribute(target.name) if isinstance(target, Attribute) else None
    storeys = [s for s in pattern.steps if s.level == 1]
    floor = add(1, storeys[0].name if storeys else "ground floor", None, None, {})
    other_floor = add(1, next(n.singular for f in lex.floors.values() for n in f.nouns[:1]
                              if n.singular not in named and n.singular != nodes[floor]["name"]), None, None, {})
    rooms = [r.nouns[0].singular for r in lex.rooms.values() if r.nouns[0].singular not in named]
    parent, last = floor, None
    if not any(s.level == 2 for s in pattern.steps):  # the thing is in some room: one the question does not name
        parent = add(2, rng.choice(rooms), floor, "in", {})
    for step in pattern.steps:
        if step.level == 1:
            continue
        attributes = _qualified(step)
        if step is pattern.steps[-1] and asked not in (None, "existence", "count") and asked not in attributes:
            attributes[asked] = _value(asked, rng)
        relation = _relation(nodes[parent], step)
        copies = rng.choice((2, 3)) if asked == "count" and step is pattern.steps[-1] else 1
        for _ in range(copies):
            last = add(step.level, step.name, parent, relation, attributes)
        parent = last
    relations = []
    if isinstance(target, Query) and target.relation is not None and last is not None:
        # the other end of the relation, a thing at the query's level beside the last node
        holder = nodes[last]["parent"] if target.level >= nodes[last]["level"] else last
        other = add(target.level, "box" if target.level == 4 else "cabinet", holder,
                    "in" if nodes[holder]["level"] <= 2 else "on", {"color": _value("color", rng)})
        relations.append({"subject": other, "relation": target.relation, "object": last})
    # distractors: in two rooms the question does not name (one on another storey), a thing of
    # each kind the pattern names below the rooms, with other values; not the thing a "where"
    # asks for (it would be in three rooms)
    kept = [s for s in pattern.steps if s.level > 2]
    if isinstance(target, Query) and target.relation is None:
        kept = kept[:-1]
    for storey in (floor, other_floor):
        holder = add(2, rng.choice(rooms), storey, "in", {})
        for step in kept:
            attributes = {a: _value(a, rng, avoid=v) for a, v in _qualified(step).items() if not a.startswith("look")}
            if asked not in (None, "existence", "count"):
                attributes[asked] = _value(asked, rng)
            holder = add(step.level, step.name, holder, _relation(nodes[holder], step), attributes)
    return {"format": HOME_FORMAT, "scene_id": question_id, "nodes": list(nodes.values()), "relations": relations}


def gold_answer(doc: dict, question: str, pattern: Pattern, seed: int = 0, visibility: float = 1.0,
                planner: str = "sequential") -> tuple[str, bool]:
    """What the planner answers with the gold pattern in the home ``doc``, and whether it found
    it (a question whose gold the planner cannot answer in its own home measures nothing)."""

    trace = run_question(SceneGraph.from_json(doc), question, FixedParser(pattern), planner, seed=seed,
                         visibility=visibility)
    return trace.answer, trace.found
