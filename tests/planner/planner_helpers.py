"""Small hand-built homes for the planner tests (the ``ecqa-home/1`` format, docs/home-format.md)."""

from __future__ import annotations

from typing import Any


def node(nid: str, level: int, name: str, parent: str | None, relation: str | None = "in", kind: str | None = None,
         **attributes: str) -> dict[str, Any]:
    return {"id": nid, "level": level, "name": name, "kind": kind or name.replace(" ", "_"), "parent": parent,
            "relation": relation if parent else None, "known": level < 4,
            "attributes": {k.replace("_", " "): v for k, v in attributes.items()}}


def home(*nodes: dict[str, Any], relations: tuple[tuple[str, str, str], ...] = (), scene_id: str = "t-0") -> dict:
    return {"format": "ecqa-home/1", "scene_id": scene_id, "nodes": list(nodes),
            "relations": [{"subject": s, "relation": r, "object": o} for s, r, o in relations]}


def two_tables() -> dict:
    """A living room with two tables told apart by material (close range) and a kitchen."""
    return home(
        node("f", 1, "ground floor", None, kind="ground"),
        node("lr", 2, "living room", "f", kind="living_room"),
        node("t1", 3, "table", "lr", color="brown", material="oak"),
        node("c1", 4, "cup", "t1", "on", color="red", material="ceramic", state="empty"),
        node("t2", 3, "table", "lr", color="white", material="glass"),
        node("b1", 4, "book", "t2", "on", color="blue", title="dune", state="open"),
        node("s1", 3, "sofa", "lr", color="gray", material="leather"),
        node("p1", 4, "person", "s1", "on", clothing="black shirt", activity="reading", pose="sitting"),
        node("ph", 4, "phone", "p1", "held by", color="black", brand="acme"),
        node("k", 2, "kitchen", "f"),
        node("t3", 3, "table", "k", color="white", material="pine"),
        node("d1", 4, "cup", "t3", "in", color="green"),
        relations=(("t1", "next to", "t2"), ("t2", "next to", "t1"), ("t2", "left of", "s1"),
                   ("s1", "right of", "t2")),
    )
