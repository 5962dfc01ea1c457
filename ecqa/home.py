"""The home model both sides share: one node type and one file format (docs/home-format.md).
The generator (``ecqa.datagen.homes``) furnishes homes of these nodes and writes them; the
planner (``ecqa.planner.scene``) reads and validates the same files into its scene graph."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

HOME_FORMAT = "ecqa-home/1"
NODE_KEYS = ("id", "level", "name", "kind", "parent", "relation", "known", "attributes")
# A part's place among the whole's alike parts, one above another ("the top drawer", "the third
# step"): geometry, so the map knows it, as it knows which chair is left of which.
PLACE_ATTRIBUTES = ("position", "rank")


@dataclass(frozen=True)
class HomeNode:
    """A floor (level 1), room (2), big object (3) or small thing, person or pet (4)."""

    id: str
    level: int
    name: str
    kind: str  # the lexicon key
    parent: str | None
    relation: str | None  # to the parent: in, on, under, held by, part of
    attributes: dict[str, str] = field(default_factory=dict)

    @property
    def known(self) -> bool:
        """V1-V3 are the robot's map; V4 must be observed."""
        return self.level < 4

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "level": self.level, "name": self.name, "kind": self.kind, "parent": self.parent,
                "relation": self.relation, "known": self.known, "attributes": dict(self.attributes)}
