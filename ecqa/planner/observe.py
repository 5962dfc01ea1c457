"""The Observation tool: what the planner asks of a robot (real or simulated).

The planner moves the robot to a node of its map and looks. A look returns a :class:`View`:
the things seen from there, each with the attributes that can be perceived from that distance,
and the spatial relations between them. ``sim.SimulatedHome`` is one implementation; a robot
bridge would be another. The planner never sees more than views.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable


@dataclass(frozen=True)
class Seen:
    """One thing in a view. ``id`` is a track id: the same thing keeps it across views."""

    id: str
    level: int
    name: str
    kind: str
    parent: str | None  # what it stands on, lies in, or is held by (a perceived support relation)
    relation: str | None
    attributes: dict[str, str] = field(default_factory=dict)
    close: bool = False  # seen at close range: every attribute is in ``attributes``

    def describe(self) -> str:
        attrs = ", ".join(f"{k}={v}" for k, v in self.attributes.items())
        return f"{self.name} [{self.id}]" + (f" {self.relation} {self.parent}" if self.parent else "") + \
            (f" ({attrs})" if attrs else "")

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "level": self.level, "name": self.name, "kind": self.kind, "parent": self.parent,
                "relation": self.relation, "attributes": dict(self.attributes), "close": self.close}


@dataclass(frozen=True)
class View:
    position: str | None
    objects: tuple[Seen, ...] = ()
    relations: tuple[tuple[str, str, str], ...] = ()  # (subject id, relation, object id) among what is seen

    def get(self, node_id: str) -> Seen | None:
        return next((o for o in self.objects if o.id == node_id), None)


@runtime_checkable
class Observation(Protocol):
    """Move and look. ``moves`` and ``observations`` count what the planner spent."""

    position: str | None
    moves: int
    observations: int

    def move_to(self, node_id: str) -> None: ...

    def observe(self) -> View: ...
