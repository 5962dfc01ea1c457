"""The scene graph the planner plans on: a home file (``ecqa-home/1``), loaded and checked.

A home file (``docs/home-format.md``) holds the whole truth: four levels and every attribute.
The robot may plan on its known part only (:meth:`SceneGraph.known`: V1-V3, the structure and
the spatial relations between known nodes, no attributes); the simulator (``sim.py``) keeps
the whole graph and answers observations from it.

Validation is deep, because a planner that walks a broken graph fails far from the cause:
unknown parents, cycles, duplicate ids, levels out of 1-4 or finer than a child's, a V4 node
listed as known in advance. Each error is a :class:`SceneError` that names the node.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path
from typing import Any

from ecqa.home import HOME_FORMAT, NODE_KEYS, PLACE_ATTRIBUTES, HomeNode
from ecqa.lexicon import load_lexicon


class SceneError(ValueError):
    """A home file that breaks the format; the message names the node (and the file)."""


def kind_of_name(name: str) -> str | None:
    """The lexicon kind a name says (``couch`` -> ``sofa``, ``cushions`` -> ``pillow``...), or None.

    The synonyms live in the lexicon (``ecqa/lexicon/lexicon.yaml``); this reads them, it does
    not copy them.
    """
    hit = load_lexicon().kind_of(name)
    return hit[1] if hit else None


class SceneGraph:
    """Nodes by id (file order kept), the sibling relations, and the queries the planner asks."""

    def __init__(self, scene_id: str, nodes: Iterable[HomeNode], relations: Iterable[tuple[str, str, str]] = ()):
        self.scene_id = scene_id
        self.nodes: dict[str, HomeNode] = {}
        for n in nodes:
            self.nodes[n.id] = n
        self.relations = list(relations)
        self._children: dict[str | None, list[HomeNode]] = {}
        for n in self.nodes.values():
            self._children.setdefault(n.parent, []).append(n)

    # -- loading -------------------------------------------------------------------------
    @classmethod
    def from_json(cls, doc: Any, source: str = "home") -> SceneGraph:
        return validate(doc, source)

    @classmethod
    def load(cls, path: str | Path) -> SceneGraph:
        return load_scene(path)

    def to_json(self) -> dict[str, Any]:
        return {"format": HOME_FORMAT, "scene_id": self.scene_id, "nodes": [n.to_json() for n in self.nodes.values()],
                "relations": [{"subject": s, "relation": r, "object": o} for s, r, o in self.relations]}

    # -- structure -----------------------------------------------------------------------
    def __contains__(self, node_id: object) -> bool:
        return node_id in self.nodes

    def __getitem__(self, node_id: str) -> HomeNode:
        return self.nodes[node_id]

    def __len__(self) -> int:
        return len(self.nodes)

    def roots(self) -> list[HomeNode]:
        return list(self._children.get(None, []))

    def children(self, node_id: str | None, relation: str | None = None) -> list[HomeNode]:
        kids = self._children.get(node_id, [])
        return [n for n in kids if relation is None or n.relation == relation]

    def parent(self, node_id: str) -> HomeNode | None:
        p = self.nodes[node_id].parent
        return self.nodes[p] if p is not None else None

    def ancestors(self, node_id: str) -> list[HomeNode]:
        """Fine to coarse, the node itself excluded."""
        out, cur = [], self.parent(node_id)
        while cur is not None:
            out.append(cur)
            cur = self.parent(cur.id)
        return out

    def ancestor_at(self, node_id: str, level: int) -> HomeNode | None:
        return next((a for a in self.ancestors(node_id) if a.level == level), None)

    def is_inside(self, node_id: str, scope: str | None) -> bool:
        """True when ``scope`` is an ancestor of the node (None, the whole home, holds all)."""
        return scope is None or any(a.id == scope for a in self.ancestors(node_id))

    def descendants(self, node_id: str | None) -> list[HomeNode]:
        out, stack = [], list(reversed(self.children(node_id)))
        while stack:
            n = stack.pop()
            out.append(n)
            stack.extend(reversed(self.children(n.id)))
        return out

    def of_level(self, level: int) -> list[HomeNode]:
        return [n for n in self.nodes.values() if n.level == level]

    def neighbours(self, node_id: str) -> set[str]:
        """The nodes with a recorded spatial relation to ``node_id``, either way."""
        return {s for s, _, o in self.relations if o == node_id} | {o for s, _, o in self.relations if s == node_id}

    def related(self, node_id: str, relation: str) -> list[HomeNode]:
        """Nodes X with "X <relation> node" recorded ("what is next to the bed")."""
        return [self.nodes[s] for s, r, o in self.relations if o == node_id and r == relation]

    def _up(self, node_id: str | None) -> list[str | None]:
        """The node, its ancestors, then None (the entrance, above the floors)."""
        if node_id is None:
            return [None]
        return [node_id, *(n.id for n in self.ancestors(node_id)), None]

    def _meet(self, a: str | None, b: str | None) -> tuple[list[str | None], list[str | None], int, int]:
        up_a, up_b = self._up(a), self._up(b)
        i = next(k for k, x in enumerate(up_a) if x in up_b)
        return up_a, up_b, i, up_b.index(up_a[i])

    def path(self, a: str | None, b: str | None) -> list[str]:
        """Node ids from ``a`` to ``b`` through the tree, both ends included (None: the entrance)."""
        up_a, up_b, i, j = self._meet(a, b)
        return [x for x in [*up_a[:i + 1], *reversed(up_b[:j])] if x is not None]

    def distance(self, a: str | None, b: str | None) -> int:
        """Edges between two nodes in the tree (through the entrance between floors)."""
        _, _, i, j = self._meet(a, b)
        return i + j

    # -- names ---------------------------------------------------------------------------
    def candidates(self, name: str, level: int | None = None, scope: str | None = None) -> list[HomeNode]:
        """Nodes a pattern name may mean: the same lexicon kind (synonyms, plurals), or the same name.

        In file order; ``scope`` keeps only those inside that node.
        """
        kind = kind_of_name(name)
        out = []
        for n in self.nodes.values():
            if level is not None and n.level != level:
                continue
            if not (n.name == name or (kind is not None and n.kind == kind)):
                continue
            if scope is not None and not self.is_inside(n.id, scope):
                continue
            out.append(n)
        return out

    # -- what the robot may know ---------------------------------------------------------
    def known(self) -> SceneGraph:
        """The map: V1-V3 nodes without their attributes (attributes must be observed) but for
        a part's place (``PLACE_ATTRIBUTES``), and the relations between known nodes. V4 nodes
        are not in it."""
        nodes = [replace(n, attributes={a: v for a, v in n.attributes.items() if a in PLACE_ATTRIBUTES})
                 for n in self.nodes.values() if n.known]
        ids = {n.id for n in nodes}
        rels = [(s, r, o) for s, r, o in self.relations if s in ids and o in ids]
        return SceneGraph(self.scene_id, nodes, rels)


# ---------------------------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------------------------
def _fail(source: str, message: str) -> SceneError:
    return SceneError(f"{source}: {message}")


def validate(doc: Any, source: str = "home") -> SceneGraph:
    """Check a home file object and build its graph. Raises :class:`SceneError`."""
    if not isinstance(doc, dict):
        raise _fail(source, f"expected a JSON object, got {type(doc).__name__}")
    if doc.get("format") != HOME_FORMAT:
        raise _fail(source, f"not an {HOME_FORMAT} file (format={doc.get('format')!r})")
    for key in ("scene_id", "nodes"):
        if key not in doc:
            raise _fail(source, f"missing key {key!r}")
    if not isinstance(doc["nodes"], list):
        raise _fail(source, "'nodes' must be a list")
    nodes: list[HomeNode] = []
    seen: set[str] = set()
    for i, raw in enumerate(doc["nodes"]):
        where = f"node {raw.get('id', f'#{i}')!r}" if isinstance(raw, dict) else f"node #{i}"
        if not isinstance(raw, dict):
            raise _fail(source, f"{where}: expected an object")
        missing = [k for k in NODE_KEYS if k not in raw]
        if missing:
            raise _fail(source, f"{where}: missing key(s) {missing}")
        nid = raw["id"]
        if not isinstance(nid, str) or not nid:
            raise _fail(source, f"{where}: id must be a non-empty string")
        if nid in seen:
            raise _fail(source, f"{where}: duplicate id (ids must be unique in the file)")
        seen.add(nid)
        level = raw["level"]
        if isinstance(level, bool) or level not in (1, 2, 3, 4):
            raise _fail(source, f"{where}: bad level {level!r} (1 floor, 2 room, 3 big object, 4 small object)")
        if not isinstance(raw["name"], str) or not raw["name"]:
            raise _fail(source, f"{where}: name must be a non-empty string")
        if raw["known"] is not (level < 4):
            what = "a V4 node listed as known in advance (V4 must be observed)" if level == 4 else \
                f"a V{level} node listed as unknown (V1-V3 are the robot's map)"
            raise _fail(source, f"{where}: {what}")
        attrs = raw["attributes"]
        if not isinstance(attrs, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in attrs.items()):
            raise _fail(source, f"{where}: attributes must map names to string values")
        nodes.append(HomeNode(nid, level, raw["name"], str(raw["kind"]), raw["parent"], raw["relation"], dict(attrs)))
    by_id = {n.id: n for n in nodes}
    for n in nodes:
        where = f"node {n.id!r} ({n.name})"
        if n.parent is None:
            if n.level != 1:
                raise _fail(source, f"{where}: a V{n.level} node without a parent (only floors, V1, are roots)")
            continue
        if n.parent not in by_id:
            raise _fail(source, f"{where}: unknown parent {n.parent!r}")
        parent = by_id[n.parent]
        if parent.level > n.level:
            raise _fail(source, f"{where}: bad levels: a V{n.level} node inside a V{parent.level} node "
                        f"{parent.id!r}; a node is never coarser than its parent")
        if parent.level == n.level and n.level < 3:
            raise _fail(source, f"{where}: bad levels: a V{n.level} node inside another V{n.level} node {parent.id!r}")
    for n in nodes:  # cycles: walk up; a walk longer than the graph has gone round
        cur, steps = n, 0
        while cur.parent is not None:
            cur = by_id[cur.parent]
            steps += 1
            if cur.id == n.id or steps > len(nodes):
                raise _fail(source, f"node {n.id!r} ({n.name}): cycle in the parent links")
    rels = []
    for i, r in enumerate(doc.get("relations", [])):
        if not isinstance(r, dict) or set(r) != {"subject", "relation", "object"}:
            raise _fail(source, f"relations[{i}]: expected {{subject, relation, object}}")
        for end in ("subject", "object"):
            if r[end] not in by_id:
                raise _fail(source, f"relations[{i}]: unknown {end} {r[end]!r}")
        rels.append((r["subject"], r["relation"], r["object"]))
    return SceneGraph(str(doc["scene_id"]), nodes, rels)


def load_scene(path: str | Path) -> SceneGraph:
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise SceneError(f"{path}: no such home file") from None
    except IsADirectoryError:
        raise SceneError(f"{path}: a directory, not a home file (e.g. data/ecqa/homes/test-00001.json)") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise SceneError(f"{path}: not JSON: {e}") from None
    return validate(doc, str(path))
