"""Loading and validating home files; the scene graph's queries."""

from __future__ import annotations

import json

import pytest
from planner_helpers import home, node, two_tables

from ecqa.planner.scene import SceneError, SceneGraph, load_scene, validate


def _error(doc) -> str:
    with pytest.raises(SceneError) as e:
        validate(doc, "h.json")
    return str(e.value)


def test_unknown_parent_names_the_node():
    msg = _error(home(node("f", 1, "ground floor", None), node("r", 2, "kitchen", "nope")))
    assert "node 'r'" in msg and "unknown parent 'nope'" in msg and msg.startswith("h.json:")


def test_cycle_names_a_node_of_it():
    doc = home(node("f", 1, "ground floor", None), node("a", 3, "table", "b"), node("b", 3, "leg", "a", "part of"))
    assert "cycle" in _error(doc)


def test_v4_known_in_advance_is_rejected():
    cup = node("c", 4, "cup", "f", "on")
    cup["known"] = True
    msg = _error(home(node("f", 1, "ground floor", None), node("r", 2, "kitchen", "f"), cup))
    assert "node 'c'" in msg and "V4 node listed as known" in msg


def test_known_flag_of_a_map_node_must_be_true():
    room = node("r", 2, "kitchen", "f")
    room["known"] = False
    assert "listed as unknown" in _error(home(node("f", 1, "ground floor", None), room))


def test_duplicate_ids():
    msg = _error(home(node("f", 1, "ground floor", None), node("f", 2, "kitchen", None)))
    assert "node 'f'" in msg and "duplicate id" in msg


@pytest.mark.parametrize("bad, expected", [
    (node("x", 5, "attic", "f"), "bad level 5"),
    (node("x", True, "attic", "f"), "bad level True"),
    (node("x", 2, "kitchen", None), "without a parent"),
])
def test_bad_levels(bad, expected):
    if bad["level"] is True:
        bad["known"] = True
    msg = _error(home(node("f", 1, "ground floor", None), bad))
    assert "node 'x'" in msg and expected in msg


def test_a_node_coarser_than_its_parent():
    doc = home(node("f", 1, "ground floor", None), node("r", 2, "kitchen", "f"), node("t", 3, "table", "r"),
               node("r2", 2, "study", "t"))
    msg = _error(doc)
    assert "node 'r2'" in msg and "bad levels" in msg


def test_shape_errors():
    assert "not an ecqa-home/1 file" in _error({"format": "other", "nodes": []})
    msg = _error(home({"id": "f", "level": 1}))
    assert "missing key(s)" in msg and "'name'" in msg
    msg = _error(home(node("f", 1, "ground floor", None), relations=(("f", "next to", "zz"),)))
    assert "relations[0]" in msg and "'zz'" in msg


def test_load_scene_errors_name_the_file(tmp_path):
    with pytest.raises(SceneError, match="no such home file"):
        load_scene(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(SceneError, match="bad.json: not JSON"):
        load_scene(bad)


def test_every_generated_home_loads(dataset_dir):
    homes = sorted((dataset_dir / "homes").glob("test-*.json"))
    assert homes
    for path in homes:
        g = load_scene(path)
        assert g.to_json() == json.loads(path.read_text())  # lossless


def test_query_helpers():
    g = SceneGraph.from_json(two_tables())
    assert [n.id for n in g.children("lr")] == ["t1", "t2", "s1"]
    assert [n.id for n in g.children("t2", "on")] == ["b1"]
    assert g.parent("ph").id == "p1" and g.parent("f") is None
    assert [a.id for a in g.ancestors("ph")] == ["p1", "s1", "lr", "f"]
    assert g.ancestor_at("ph", 2).id == "lr"
    assert g.path("b1", "d1") == ["b1", "t2", "lr", "f", "k", "t3", "d1"]
    assert g.distance("b1", "d1") == 6 and g.distance(None, "lr") == 2 and g.distance("t1", "t1") == 0
    assert [n.id for n in g.related("t2", "left of")] == []
    assert [n.id for n in g.related("s1", "left of")] == ["t2"]


def test_candidates_know_synonyms_and_plurals():
    g = SceneGraph.from_json(two_tables())
    assert [n.id for n in g.candidates("couch")] == ["s1"]  # the lexicon's synonym of sofa
    assert [n.id for n in g.candidates("tables")] == ["t1", "t2", "t3"]
    assert [n.id for n in g.candidates("table", level=3, scope="k")] == ["t3"]
    assert g.candidates("piano") == []


def test_known_part_is_the_map_only():
    g = SceneGraph.from_json(two_tables())
    m = g.known()
    assert {n.level for n in m.nodes.values()} == {1, 2, 3}
    assert "b1" not in m and "t1" in m
    assert all(n.attributes == {} for n in m.nodes.values())  # attributes must be observed
    assert ("t1", "next to", "t2") in m.relations


def test_an_empty_home_is_valid():
    g = validate(home())
    assert len(g) == 0 and g.roots() == []
