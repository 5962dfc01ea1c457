"""What the robot knows in an episode: the map, and what its looks showed."""

from __future__ import annotations

from planner_helpers import two_tables

from ecqa.planner.belief import Belief
from ecqa.planner.observe import Seen, View
from ecqa.planner.scene import SceneGraph


def _belief() -> Belief:
    return Belief(SceneGraph.from_json(two_tables()).known())


def test_a_thing_seen_again_keeps_what_was_seen_of_it_before():
    b = _belief()
    b.remember("lr", View("lr", (Seen("c1", 4, "cup", "cup", "t1", "on", {"color": "red"}),),
                          (("t1", "next to", "t2"),)))
    b.remember("t1", View("t1", (Seen("c1", 4, "cup", "cup", "t1", "on", {"state": "empty"}, close=True),),
                          (("t1", "next to", "t2"),)))
    assert b.attrs("c1") == {"color": "red", "state": "empty"} and b.memory["c1"].close
    assert b.relations == [("t1", "next to", "t2")]  # seen twice, kept once
    assert set(b.views) == {"lr", "t1"}


def test_names_and_places_come_from_the_map_then_from_what_was_seen():
    b = _belief()
    assert b.name_of(None) == "entrance" and b.name_of("t1") == "table" and b.name_of("c1") == "c1"
    b.remember("t1", View("t1", (Seen("c1", 4, "cup", "cup", "t1", "on", {"color": "red"}),)))
    assert b.name_of("c1") == "cup" and b.level_of("c1") == 4
    assert b.ancestors("c1") == ["t1", "lr", "f"] and b.inside("c1", "lr") and not b.inside("c1", "k")
    assert b.on_map("c1") == "t1"  # the map holds no cup: where it is
    assert b.qualifiers("c1", ("red",)) == ("match", 1)
    assert b.qualifiers("c1", ("ceramic",))[0] == "unknown"  # from afar: not seen yet
    b.remember("c1", View("c1", (Seen("c1", 4, "cup", "cup", "t1", "on", {"material": "ceramic"}, close=True),)))
    assert b.qualifiers("c1", ("ceramic",)) == ("match", 1)
    assert b.qualifiers("c1", ("glass",))[0] == "mismatch"  # seen up close, and it is not


def test_a_location_not_found_says_so():
    b = _belief()
    assert b.location("t1", 1) == ("ground floor", True)
    text, found = b.location("f", 2)
    assert not found and "nowhere to search" not in text and "ground floor" in text
