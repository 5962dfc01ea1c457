"""Procedural homes: 4-level scene graphs, and their JSON file format (``ecqa-home/1``).

A home file is one JSON object (documented in ``docs/home-format.md``)::

    {"format": "ecqa-home/1", "scene_id": "train-00012",
     "nodes": [{"id": "n0", "level": 1, "name": "ground floor", "kind": "ground",
                "parent": null, "relation": null, "known": true, "attributes": {}}, ...],
     "relations": [{"subject": "n7", "relation": "next to", "object": "n8"}, ...]}

``name`` is the kind's canonical noun, ``kind`` its lexicon key; ``relation`` says how a node
sits at its parent ("in" a room, "on"/"in"/"under" a big object, "held by" a person,
"part of" a big object). V1-V3 are ``known`` in advance (the robot's map); V4 and every
attribute must be observed. ``relations`` holds the spatial relations between siblings.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

from ecqa.home import HOME_FORMAT, HomeNode
from ecqa.lexicon import Lexicon
from ecqa.lexicon.function_words import load_function_words

PARENT_RELATIONS = ("in", "on", "under", "held by", "part of")


@dataclass
class Home:
    scene_id: str
    nodes: dict[str, HomeNode]
    relations: list[tuple[str, str, str]]  # (subject id, relation, object id)

    # -- queries the question generator needs ------------------------------------------
    def children(self, node_id: str | None) -> list[HomeNode]:
        return [n for n in self.nodes.values() if n.parent == node_id]

    def parent(self, node: HomeNode) -> HomeNode | None:
        return self.nodes[node.parent] if node.parent else None

    def ancestors(self, node: HomeNode) -> list[HomeNode]:
        out, cur = [], self.parent(node)
        while cur is not None:
            out.append(cur)
            cur = self.parent(cur)
        return out

    def ancestor_at(self, node: HomeNode, level: int) -> HomeNode | None:
        for a in self.ancestors(node):
            if a.level == level:
                return a
        return None

    def related(self, node_id: str, relation: str) -> list[HomeNode]:
        """Nodes that stand in ``relation`` to ``node_id`` (X is <relation> node)."""
        return [self.nodes[s] for s, r, o in self.relations if o == node_id and r == relation]

    def of_level(self, level: int) -> list[HomeNode]:
        return [n for n in self.nodes.values() if n.level == level]

    # -- the file format ----------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        return {
            "format": HOME_FORMAT,
            "scene_id": self.scene_id,
            "nodes": [n.to_json() for n in self.nodes.values()],
            "relations": [{"subject": s, "relation": r, "object": o} for s, r, o in self.relations],
        }


# Spatial relations written between neighbouring big objects in a room, and their inverses.
_INVERSE = {"next to": "next to", "left of": "right of", "right of": "left of",
            "behind": "in front of", "in front of": "behind", "above": "below", "below": "above",
            "near": "near"}


class HomeBuilder:
    """Furnishes one home from the lexicon with its own seeded RNG."""

    def __init__(self, lex: Lexicon, rng: random.Random, scene_id: str, floors: tuple[int, int],
                 rooms: tuple[int, int], room_types: list[str], people: tuple[int, int],
                 pets: tuple[int, int], items_per_host: tuple[int, int]):
        self.lex, self.rng, self.scene_id = lex, rng, scene_id
        self.n_floors, self.n_rooms = floors, rooms
        self.room_types, self.people, self.pets = room_types, people, pets
        self.items_per_host = items_per_host
        self.nodes: dict[str, HomeNode] = {}
        self.relations: list[tuple[str, str, str]] = []

    def add(self, level: int, kind_key: str, name: str, parent: str | None, relation: str | None,
            attributes: dict[str, tuple[str, ...]]) -> HomeNode:
        node = HomeNode(f"n{len(self.nodes)}", level, name, kind_key, parent, relation,
                        {a: self.rng.choice(vals) for a, vals in attributes.items()})
        self.nodes[node.id] = node
        return node

    def relate(self, a: HomeNode, rel: str, b: HomeNode) -> None:
        self.relations.append((a.id, rel, b.id))
        self.relations.append((b.id, _INVERSE[rel], a.id))

    def build(self) -> Home:
        rng, lex = self.rng, self.lex
        floor_keys = ["ground"]
        if rng.randint(*self.n_floors) > 1:
            floor_keys.append(rng.choices(["upper", "basement"], weights=[0.8, 0.2])[0])
        floors = {k: self.add(1, k, lex.floors[k].nouns[0].singular, None, None, {}) for k in floor_keys}

        for room_key, floor_key in self.pick_rooms(floor_keys):
            room = self.add(2, room_key, lex.rooms[room_key].nouns[0].singular, floors[floor_key].id, "in", {})
            self.furnish(room, multi_floor=len(floor_keys) > 1)
        self.place_beings()
        return Home(self.scene_id, self.nodes, self.relations)

    def pick_rooms(self, floor_keys: list[str]) -> list[tuple[str, str]]:
        rng, lex = self.rng, self.lex
        target = rng.randint(*self.n_rooms)
        counts: dict[str, int] = {}
        picked: list[tuple[str, str]] = []
        candidates = [k for k in self.room_types if any(f in floor_keys for f in lex.rooms[k].floors)]
        for _ in range(target * 10):
            if len(picked) >= target:
                break
            open_ = [k for k in candidates if counts.get(k, 0) < lex.rooms[k].max]
            if not open_:
                break
            key = rng.choices(open_, weights=[lex.rooms[k].weight for k in open_])[0]
            floor = rng.choice([f for f in floor_keys if f in lex.rooms[key].floors])
            counts[key] = counts.get(key, 0) + 1
            picked.append((key, floor))
        return picked

    def furnish(self, room: HomeNode, multi_floor: bool) -> None:
        rng, lex = self.rng, self.lex
        fitting = [k for k, b in lex.big.items() if room.kind in b.rooms]
        structural = [k for k in fitting if lex.big[k].structural]
        movable = [k for k in fitting if not lex.big[k].structural and (k != "stairs" or multi_floor)]
        chosen: list[str] = [k for k in structural if rng.random() < 0.6]
        n = min(len(movable), rng.randint(3, 7))
        pool = list(movable)
        for _ in range(n):
            key = rng.choices(pool, weights=[lex.big[k].rooms[room.kind] * lex.big[k].weight for k in pool])[0]
            pool.remove(key)
            chosen.append(key)
        placed: list[HomeNode] = []
        for key in chosen:
            kind = lex.big[key]
            # Alike big things side by side are common (two bedside tables, two armchairs) and
            # people tell them apart by side ("the left bedside table"): one in three is a pair or more.
            count = 1 if kind.max <= 1 else rng.choices(range(1, kind.max + 1),
                                                        weights=[2] + [1] * (kind.max - 1))[0]
            for _ in range(count):
                node = self.add(3, key, kind.nouns[0].singular, room.id, "in", kind.attributes)
                self.fill(node)
                for part_key in kind.parts:
                    self.add_parts(node, part_key)
                if not kind.structural:
                    placed.append(node)
        # Neighbours in a row along the room: each next to the following one.
        for a, b in zip(placed, placed[1:]):
            self.relate(a, "next to", b)
            self.relate(a, rng.choice(["left of", "right of"]), b)
        # And some in depth or height ("the rug in front of the sofa", "the shelf above the desk").
        for a, b in zip(placed, placed[2:]):
            if rng.random() < 0.5:
                self.relate(a, rng.choice(["behind", "in front of", "above", "below"]), b)

    def add_parts(self, whole: HomeNode, part_key: str) -> None:
        """A whole's parts: one, or several one above another, each with its place (the
        qualifier that tells them apart, PATTERNS.md rule 5: "the top drawer", "the third
        step"); a part that holds things gets some of what its whole would hold."""
        part = self.lex.parts[part_key]
        n = self.rng.randint(*part.count)
        for i in range(n):
            node = self.add(3, part_key, part.nouns[0].singular, whole.id, "part of", part.attributes)
            if part.stack is not None and n > 1:
                node.attributes.update(stack_place(i if part.stack == "down" else n - 1 - i, n, part.stack))
            if part.holds:
                self.fill(node, like=whole.kind, at=part.holds[0], most=2)

    def fill(self, host: HomeNode, like: str | None = None, at: str | None = None,
             most: int | None = None) -> None:
        """Put small objects on, in and under a big object; at a part, those its whole (``like``)
        would hold, all ``at`` the one relation the part holds things by, at most ``most`` kinds."""
        rng, lex = self.rng, self.lex
        if like is None:
            fitting = [k for k, item in lex.items.items() if host.kind in item.hosts]
        else:  # in a drawer what goes in the dresser (not its lamp); on a shelf what goes in or on the whole
            fits = {"in"} if at == "in" else {"in", "on"}
            fitting = [k for k, item in lex.items.items() if fits & set(item.hosts.get(like, ()))]
        if not fitting:
            return
        lo, hi = self.items_per_host
        n = rng.randint(0 if most else lo, min(hi, most or hi))
        kinds = []  # n kinds without replacement, household kinds less often (lexicon.HOUSEHOLD_WEIGHT)
        for _ in range(min(n, len(fitting))):
            key = rng.choices(fitting, weights=[lex.items[k].weight for k in fitting])[0]
            fitting.remove(key)
            kinds.append(key)
        prev = None
        for key in kinds:
            item = lex.items[key]
            relation = at or rng.choice(item.hosts[host.kind])
            count = rng.choices(range(1, item.max + 1), weights=[4] + [1] * (item.max - 1))[0]
            for _ in range(count):
                node = self.add(4, key, item.nouns[0].singular, host.id, relation, item.attributes)
                if prev is not None and prev.relation == relation:
                    self.relate(prev, "next to", node)
                    self.relate(prev, rng.choice(["left of", "right of", "behind", "in front of"]), node)
                prev = node

    def place_beings(self) -> None:
        rng, lex = self.rng, self.lex
        rooms = [n for n in self.nodes.values() if n.level == 2]
        big_by_kind: dict[str, list[HomeNode]] = {}
        for n in self.nodes.values():
            if n.level == 3 and n.relation == "in":
                big_by_kind.setdefault(n.kind, []).append(n)
        people = [k for k, b in lex.beings.items() if b.is_person]
        pets = [k for k, b in lex.beings.items() if not b.is_person]
        for pool, (lo, hi) in ((people, self.people), (pets, self.pets)):
            for _ in range(rng.randint(lo, hi) if pool else 0):
                key = rng.choice(pool)
                being = lex.beings[key]
                pose = rng.choice(list(being.poses))
                hosts = [h for kind in being.poses[pose] if kind for h in big_by_kind.get(kind, [])]
                if "" in being.poses[pose] or not hosts:
                    parent, relation = rng.choice(rooms), "in"
                    if hosts and rng.random() < 0.7:
                        parent, relation = rng.choice(hosts), "on"
                else:
                    parent, relation = rng.choice(hosts), "on"
                node = self.add(4, key, being.nouns[0].singular, parent.id, relation, being.attributes)
                node.attributes["pose"] = pose
                # Asleep, sleeping and the activity "sleeping" go together, or not at all.
                asleep = pose == "sleeping" or node.attributes.get("activity") == "sleeping" or \
                    node.attributes.get("state") == "asleep"
                if asleep:
                    for attr, value in (("state", "asleep"), ("activity", "sleeping")):
                        if attr in node.attributes and value in being.attributes.get(attr, ()):
                            node.attributes[attr] = value
                holdable = [k for k, item in lex.items.items() if item.holdable]
                if being.is_person and holdable and rng.random() < 0.5:
                    held = lex.items[rng.choices(holdable, weights=[lex.items[k].weight for k in holdable])[0]]
                    self.add(4, held.key, held.nouns[0].singular, node.id, "held by", held.attributes)


def stack_place(i: int, n: int, stack: str) -> dict[str, str]:
    """The place of the ``i``-th of ``n`` parts one above another, counted from where people
    count (the top drawer is the first; the bottom step is the first): its ordinal, and where it
    has one its position word ("top", "middle", "bottom"). Both are ways to say it: the qualifier
    of the question's word (PATTERNS.md rule 5)."""
    place = {"rank": ORDINALS[i]}
    first, last = ("top", "bottom") if stack == "down" else ("bottom", "top")
    if i == 0:
        place["position"] = first
    elif i == n - 1:
        place["position"] = last
    elif n == 3:
        place["position"] = "middle"
    return place


ORDINALS = load_function_words().ordinals


def home_from_json(doc: dict[str, Any]) -> Home:
    """Load a home file object (no validation beyond the shape; the planner validates deeply)."""
    if doc.get("format") != HOME_FORMAT:
        raise ValueError(f"not an {HOME_FORMAT} file (format={doc.get('format')!r})")
    nodes = {}
    for raw in doc["nodes"]:
        nodes[raw["id"]] = HomeNode(raw["id"], raw["level"], raw["name"], raw["kind"], raw["parent"],
                                    raw["relation"], dict(raw["attributes"]))
    rels = [(r["subject"], r["relation"], r["object"]) for r in doc["relations"]]
    return Home(doc["scene_id"], nodes, rels)
