"""The simulated home: what a look shows from where, occlusion by seed, counters."""

from __future__ import annotations

import pytest
from planner_helpers import two_tables

from ecqa.planner.observe import Observation
from ecqa.planner.scene import SceneGraph, load_scene
from ecqa.planner.sim import SimError, SimulatedHome


def _sim(**kw) -> SimulatedHome:
    return SimulatedHome(SceneGraph.from_json(two_tables()), **kw)


def _ids(view) -> list[str]:
    return [o.id for o in view.objects]


def test_is_an_observation():
    assert isinstance(_sim(), Observation)


def test_entrance_floor_and_room_views():
    sim = _sim(visibility=1.0)
    assert _ids(sim.observe()) == ["f"]
    sim.move_to("f")
    assert _ids(sim.observe()) == ["lr", "k"]
    sim.move_to("k")
    view = sim.observe()
    assert "t3" in _ids(view) and "d1" not in _ids(view)  # a cup *in* something is not seen from the room
    sim.move_to("lr")
    view = sim.observe()
    assert {"t1", "t2", "s1", "c1", "b1", "p1", "ph"} <= set(_ids(view))
    assert view.get("t2").attributes == {"color": "white"}  # remote attributes only from the room
    assert view.get("p1").attributes == {"clothing": "black shirt", "pose": "sitting"}


def test_occlusion_hides_small_things_but_not_people():
    sim = _sim(visibility=0.0)
    sim.move_to("lr")
    ids = _ids(sim.observe())
    assert "c1" not in ids and "b1" not in ids and "ph" not in ids
    assert "p1" in ids and "t1" in ids


def test_at_a_big_object_everything_on_it_and_its_neighbours():
    sim = _sim(visibility=0.0)
    sim.move_to("k")
    sim.move_to("t3")
    view = sim.observe()
    assert view.get("t3").close and view.get("t3").attributes["material"] == "pine"  # its own close attributes
    assert view.get("d1").attributes == {"color": "green"}
    sim.move_to("t2")
    view = sim.observe()
    assert {"b1", "t1", "s1"} <= set(_ids(view))
    assert ("t2", "left of", "s1") in view.relations and "state" not in view.get("b1").attributes


def test_at_a_small_thing_its_close_attributes():
    sim = _sim()
    sim.move_to("t2")
    sim.observe()
    sim.move_to("b1")
    view = sim.observe()
    assert view.get("b1").attributes["title"] == "dune"


def test_a_thing_must_be_seen_before_the_robot_goes_to_it():
    sim = _sim()
    with pytest.raises(SimError, match="must be seen"):
        sim.move_to("b1")
    with pytest.raises(SimError, match="no node"):
        sim.move_to("zz")


def test_counters():
    sim = _sim()
    sim.move_to("lr")
    sim.move_to("lr")  # standing still is no move
    sim.observe()
    sim.move_to("t3")
    assert (sim.moves, sim.observations) == (2, 1)
    assert sim.distance == 2 + 3


def test_occlusion_is_deterministic_per_seed(dataset_dir):
    scene = load_scene(sorted((dataset_dir / "homes").glob("test-*.json"))[0])
    room = scene.of_level(2)[0].id

    def seen(seed: int) -> list[str]:
        sim = SimulatedHome(scene, seed=seed, visibility=0.5)
        sim.move_to(room)
        first = _ids(sim.observe())
        assert _ids(sim.observe()) == first  # the same look again shows the same things
        return first

    assert seen(1) == seen(1)
    assert any(seen(1) != seen(s) for s in range(2, 6))


def test_bad_settings():
    with pytest.raises(ValueError, match="visibility"):
        _sim(visibility=1.5)
    with pytest.raises(SimError, match="start"):
        _sim(start="zz")
