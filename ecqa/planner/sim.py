"""A simulated home: the Observation tool over the true scene graph.

The simulator holds the whole home (four levels, every attribute) and the robot's position.
What a look returns depends on where the robot stands:

- at the entrance (no position): the floors; on a floor: its rooms;
- in a room: its big objects with their remote attributes, the people and pets in it, and each
  small object on or under a big object with probability ``visibility`` (occlusion; what is
  *in* a cabinet is never seen from the room). Occlusion is a fixed draw per (thing, viewpoint)
  from the seed: looking again from the same place shows the same things;
- at a big object: the object with all its attributes, its parts, everything on, in or under
  it, and its neighbours, with remote attributes, and the relations between them;
- at a small object, person or pet: the thing with all its attributes (close range), what it
  holds, and its neighbours.

"Remote" and "close" are the lexicon's perception classes (``pose`` is remote; an attribute the
lexicon does not class needs a close look). Moves and looks are counted.
"""

from __future__ import annotations

import functools
import random

from ecqa.lexicon import load_lexicon
from ecqa.planner.answers import format_count, format_names, format_yesno, normalise_answer  # noqa: F401
from ecqa.planner.observe import Seen, View
from ecqa.planner.parsers import table_perception
from ecqa.planner.scene import HomeNode, SceneGraph

DEFAULT_VISIBILITY = 0.7


class SimError(RuntimeError):
    """The planner asked the simulator for something a robot cannot do."""


def perception_class(attribute: str) -> str:
    """The true class of an attribute: what the simulator's camera can see from afar. The
    lexicon's table (``parsers.table_perception``), and a pose is seen from afar."""
    return "remote" if attribute == "pose" else table_perception(attribute)


class SimulatedHome:
    """Implements :class:`ecqa.planner.observe.Observation` over a true :class:`SceneGraph`."""

    def __init__(self, scene: SceneGraph, seed: int = 0, visibility: float = DEFAULT_VISIBILITY,
                 start: str | None = None):
        if not 0.0 <= visibility <= 1.0:
            raise ValueError(f"visibility must be a probability in [0, 1], got {visibility}")
        if start is not None and start not in scene:
            raise SimError(f"start {start!r} is not a node of {scene.scene_id}")
        self.scene, self.seed, self.visibility = scene, seed, visibility
        self.position: str | None = start
        self.moves = 0
        self.distance = 0  # tree edges travelled
        self.observations = 0
        self._seen: set[str] = set()

    # -- the Observation protocol --------------------------------------------------------
    def move_to(self, node_id: str) -> None:
        if node_id not in self.scene:
            raise SimError(f"no node {node_id!r} in {self.scene.scene_id}")
        if not self.scene[node_id].known and node_id not in self._seen:
            raise SimError(f"cannot go to {node_id!r}: a V4 thing must be seen before the robot can approach it")
        if node_id != self.position:
            self.distance += self.scene.distance(self.position, node_id)
            self.moves += 1
            self.position = node_id

    def observe(self) -> View:
        self.observations += 1
        objects = self._look(self.position)
        ids = {o.id for o in objects} | ({self.position} if self.position else set())
        rels = tuple((s, r, o) for s, r, o in self.scene.relations if s in ids and o in ids)
        self._seen.update(o.id for o in objects)
        return View(self.position, tuple(objects), rels)

    # -- what is seen from where ---------------------------------------------------------
    def visible(self, node_id: str, viewpoint: str | None) -> bool:
        """The occlusion draw of one thing from one viewpoint: fixed by the seed."""
        if self.visibility >= 1.0:
            return True
        rng = random.Random(f"{self.seed}|{self.scene.scene_id}|{node_id}|{viewpoint}")
        return rng.random() < self.visibility

    def seen(self, node: HomeNode, close: bool = False) -> Seen:
        attrs = dict(node.attributes) if close else \
            {k: v for k, v in node.attributes.items() if perception_class(k) == "remote"}
        return Seen(node.id, node.level, node.name, node.kind, node.parent, node.relation, attrs, close)

    def _look(self, pos: str | None) -> list[Seen]:
        scene = self.scene
        if pos is None or scene[pos].level == 1:
            return [self.seen(n) for n in scene.children(pos)]
        here = scene[pos]
        if here.level == 2:
            out = []
            for n in scene.children(pos):
                out.append(self.seen(n))
                if n.level == 4:  # a person or pet in the room, and what they hold
                    out += [self.seen(h) for h in scene.children(n.id) if self.visible(h.id, pos)]
                    continue
                for item in scene.children(n.id):
                    if item.level != 4:
                        continue  # parts are seen at their whole
                    being = item.kind in _being_kinds() or "pose" in item.attributes  # people are not hidden
                    if being or (item.relation in ("on", "under") and self.visible(item.id, pos)):
                        out.append(self.seen(item))
                        out += [self.seen(h) for h in scene.children(item.id) if self.visible(h.id, pos)]
            return out
        # At a big or small thing: itself up close, what it holds, its neighbours.
        out = [self.seen(here, close=True)]
        for n in scene.descendants(pos):
            out.append(self.seen(n))
        near = {s for s, _, o in scene.relations if o == pos} | {o for s, _, o in scene.relations if s == pos}
        out += [self.seen(scene[i]) for i in sorted(near, key=list(scene.nodes).index)]
        return out


@functools.lru_cache(maxsize=1)
def _being_kinds() -> frozenset[str]:
    return frozenset(load_lexicon().beings)
