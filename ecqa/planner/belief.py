"""What the robot knows in one episode: the map it was given (V1-V3, ``SceneGraph.known``) and
what it has seen (:class:`~ecqa.planner.observe.Seen` things and the views it looked from). The
search (``ecqa.planner.plan``) asks it where a node is, what it is called, whether a node's
qualifiers were seen to match, and what the memory holds for an answer; only :meth:`Belief.remember`
changes it, with each new view.
"""

from __future__ import annotations

import dataclasses

from ecqa.home import PLACE_ATTRIBUTES
from ecqa.lexicon import load_lexicon
from ecqa.pattern import Node
from ecqa.planner.answers import format_names
from ecqa.planner.observe import Seen, View
from ecqa.planner.scene import SceneGraph, kind_of_name
from ecqa.planner.tools import canonical_attribute, qualifier_attributes


class Belief:
    """The map and the memory of one episode (see the module docstring)."""

    def __init__(self, scene_map: SceneGraph):
        self.map = scene_map
        self.memory: dict[str, Seen] = {}  # every thing seen, by id, with what was seen of it
        self.views: dict[str | None, View] = {}  # where the robot looked from -> what it saw there
        self.relations: list[tuple[str, str, str]] = []  # the spatial relations seen

    def remember(self, pos: str | None, view: View) -> None:
        """What a look from ``pos`` showed. A thing seen again keeps what was seen of it before
        (its colour from afar, its state up close)."""
        self.views[pos] = view
        for o in view.objects:
            old = self.memory.get(o.id)
            if old is not None:
                o = dataclasses.replace(o, attributes={**old.attributes, **o.attributes}, close=old.close or o.close)
            self.memory[o.id] = o
        self.relations += [r for r in view.relations if r not in self.relations]

    def describe(self, o: Seen) -> str:
        attrs = ", ".join(f"{k}={v}" for k, v in o.attributes.items())
        where = f" {o.relation} {self.name_of(o.parent)}" if o.parent and o.relation else ""
        return f"{o.name} [{o.id}]{where}" + (f" ({attrs})" if attrs else "")

    def name_of(self, node_id: str | None) -> str:
        if node_id is None:
            return "entrance"
        if node_id in self.map:
            return self.map[node_id].name
        if node_id in self.memory:
            return self.memory[node_id].name
        return node_id

    def level_of(self, node_id: str) -> int:
        return self.map[node_id].level if node_id in self.map else self.memory[node_id].level

    def parent_of(self, node_id: str) -> str | None:
        if node_id in self.map:
            return self.map[node_id].parent
        seen = self.memory.get(node_id)
        return seen.parent if seen else None

    def ancestors(self, node_id: str) -> list[str]:
        out, cur = [], self.parent_of(node_id)
        while cur is not None and cur not in out:
            out.append(cur)
            cur = self.parent_of(cur)
        return out

    def inside(self, node_id: str, scope: str | None) -> bool:
        return scope is None or scope in self.ancestors(node_id)

    def attrs(self, node_id: str) -> dict[str, str]:
        seen = self.memory.get(node_id)
        return seen.attributes if seen else {}

    def sides(self, node_id: str) -> set[str]:
        """The sides and ordinals a big object has among its alike neighbours, from the map's
        relations (docs/pattern-readings.md, reading 10: "the left chair", "the second chair"),
        and a part's place among its whole's alike parts ("the top drawer"), from the map."""
        if node_id not in self.map:
            return set()
        kind = self.map[node_id].kind
        out = {v for a, v in self.map[node_id].attributes.items() if a in PLACE_ATTRIBUTES}  # "the top drawer"
        for s, r, o in self.map.relations:
            if s == node_id and r in ("left of", "right of") and o in self.map and self.map[o].kind == kind:
                out |= {"left", "first"} if r == "left of" else {"right", "second"}
        return out

    def qualifiers(self, node_id: str, quals: tuple[str, ...]) -> tuple[str, int]:
        """("match" | "mismatch" | "unknown", how many qualifiers were seen on the node)."""
        attrs = self.attrs(node_id)
        values = set(attrs.values()) | self.sides(node_id)
        quals = tuple(" ".join(canonical_attribute(w) for w in q.split()) for q in quals)  # "grey" is "gray"
        hits = sum(q in values for q in quals)
        if hits == len(quals):
            return "match", hits
        seen = self.memory.get(node_id)
        if seen is not None and seen.close:
            return "mismatch", hits
        # Seen from afar: "brown" is refuted when the node's color was seen and is another one.
        for q in quals:
            kinds = qualifier_attributes(q)
            if q not in values and kinds and all(k in attrs for k in kinds):
                return "mismatch", hits
        return "unknown", hits

    def holder(self, node_id: str) -> str | None:
        """What a node stands in or on: a big object's room (or its whole), a thing's host."""
        return self.parent_of(node_id)

    def on_map(self, node_id: str | None) -> str | None:
        """The node, or where it is when the map does not hold it (the robot standing at a cup)."""
        while node_id is not None and node_id not in self.map:
            node_id = self.parent_of(node_id)
        return node_id

    @staticmethod
    def same_name(name: str, kind: str, step: Node) -> bool:
        k = kind_of_name(step.name)
        return name == step.name or (k is not None and kind == k)

    def seen_things(self, step: Node, scope: str | None) -> list[str]:
        """V4 things seen so far that the step may mean, in the order they were first seen."""
        return [s.id for s in self.memory.values()
                if s.level == step.level and self.same_name(s.name, s.kind, step) and self.inside(s.id, scope)]

    def hosts(self, room: str) -> list[str]:
        return [n.id for n in self.map.children(room, "in")
                if n.level == 3 and (n.kind in load_lexicon().hosting_kinds or n.kind not in load_lexicon().big)]

    def counted(self, relation: str | None, parent: str | None, step: Node, scope: str | None) -> bool:
        """Whether a node of the step's kind counts: a held thing never (it is not in the place);
        a part when the step names a part kind or the scope is its whole (the knobs of the dresser)."""
        if relation == "held by":
            return False
        return relation != "part of" or parent == scope or load_lexicon().names_a_part(step.name)

    def related_names(self, anchor: str, relation: str, level: int) -> str:
        """What is <relation> the anchor, at the query's level or finer: "V4 ? (in)" of a room
        lists the things in it, not its furniture; "V3 ? (under)" of a bed lists what lies under it."""
        spatial = "next to" if relation == "near" else relation
        found = [s.id for s in self.memory.values() if s.parent == anchor and s.relation == relation]
        if relation == "in" and self.level_of(anchor) <= 2:  # in a room: every thing seen inside it
            found += [s.id for s in self.memory.values() if self.inside(s.id, anchor)]
        found += [s for s, r, o in self.relations if o == anchor and r == spatial]
        if relation in ("in", "on"):  # a part is not in or on its whole
            found = [i for i in found if i not in self.memory or self.memory[i].relation != "part of"]
        return format_names(self.name_of(i) for i in dict.fromkeys(found) if self.level_of(i) >= level)

    def location(self, node_id: str, level: int) -> tuple[str, bool]:
        """The node's place at the level (a room, a floor, the big object it is on) and whether
        one was found."""
        for a in self.ancestors(node_id):
            if self.level_of(a) == level:
                return self.name_of(a), True
            if level == 3 and self.level_of(a) < 3:
                return "floor", True  # on a room's floor: the V3 floor (PATTERNS.md rule 7)
        what = "floor room thing".split()[level - 1]
        return f"I found the {self.name_of(node_id)} but could not tell which {what} it is in", False
