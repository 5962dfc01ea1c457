"""The sequential loop and the one-step baseline, on generated homes and on hand-built ones."""

from __future__ import annotations

import json
from collections import defaultdict

import pytest
from planner_helpers import home, node, two_tables

from ecqa.io import read_jsonl
from ecqa.planner.answers import answers_match
from ecqa.planner.parsers import FixedParser, GoldParser, ParserError
from ecqa.planner.plan import OneStepPlanner, SequentialPlanner, run_question
from ecqa.planner.scene import SceneGraph, load_scene
from ecqa.planner.sim import SimulatedHome
from ecqa.planner.trace import Trace


@pytest.fixture(scope="module")
def test_split(dataset_dir):
    rows = read_jsonl(dataset_dir / "test.jsonl")
    scenes = {s: load_scene(dataset_dir / "homes" / f"{s}.json") for s in sorted({r["scene_id"] for r in rows})}
    return rows, scenes, GoldParser.from_rows(rows)


@pytest.fixture(scope="module")
def results(test_split):
    rows, scenes, parser = test_split
    out = {}
    for planner in ("sequential", "one-step"):
        out[planner] = [(r, run_question(scenes[r["scene_id"]], r["question"], parser, planner)) for r in rows]
    return out


def _accuracy(pairs) -> float:
    return sum(answers_match(t.answer, r["answer"]) for r, t in pairs) / len(pairs)


@pytest.mark.slow
def test_sequential_with_gold_patterns_answers_the_test_split(results):
    # Measured 1.000 on the default dataset (1500 questions, visibility 0.7, seed 0).
    acc = _accuracy(results["sequential"])
    assert acc >= 0.98, acc
    by_group = defaultdict(list)
    for r, t in results["sequential"]:
        by_group[r["group"]].append((r, t))
    for group, pairs in by_group.items():
        assert _accuracy(pairs) >= 0.95, group


def test_one_step_baseline_is_well_behind(results):
    # Measured 0.517: one look cannot find a small thing the map does not hold, nor see it up close.
    seq, one = _accuracy(results["sequential"]), _accuracy(results["one-step"])
    assert one <= seq - 0.3, (seq, one)
    assert one >= 0.3, one  # ... but it does answer what one look at a known node shows
    # One look at most: none when the map already shows the named place lacks the next node
    # (of two hatstands it went to the nearer, iron one, from the map alone: no sofa table by it).
    looks = [t.observations for _, t in results["one-step"]]
    assert set(looks) <= {0, 1} and looks.count(1) >= 0.95 * len(looks), sorted(set(looks))


def test_traces_are_json_and_round_trip(results):
    for _, t in results["sequential"][:200]:
        obj = json.loads(json.dumps(t.to_json()))
        assert obj["answer"] == t.answer
        assert Trace.from_json(obj) == t
        assert t.moves <= t.observations  # every move was made to look


def test_gold_parser_rejects_an_unknown_question(test_split):
    with pytest.raises(ParserError, match="no gold pattern"):
        test_split[2].parse("What is the meaning of life?")


def test_determinism_with_a_seed(test_split):
    rows, scenes, parser = test_split
    sample = rows[:150]

    def run(seed: int) -> list[dict]:
        return [run_question(scenes[r["scene_id"]], r["question"], parser, seed=seed, visibility=0.5).to_json()
                for r in sample]

    first = run(3)
    assert run(3) == first
    assert run(4) != first  # another seed hides other things (and the robot searches elsewhere)


# -- hand-built homes -----------------------------------------------------------------------------
def _run(doc, pattern, question="?", planner="sequential", **kw) -> Trace:
    return run_question(SceneGraph.from_json(doc), question, FixedParser(pattern), planner, **kw)


def test_two_tables_tries_candidates_in_order():
    trace = _run(two_tables(), "V2 living room > V3 table (glass) > V4 book > A title",
                 "What is the title of the book on the glass table in the living room?")
    assert trace.answer == "dune" and trace.found
    table = trace.steps[2]
    assert table.subgoal == "V3 table (glass)" and "2 candidate(s)" in table.plan and "1 elsewhere" in table.plan
    looked = [look.at for look in table.observed]
    assert looked == ["lr", "t1", "t2"]  # room view (material is close-range), then each table up close
    assert "t1] seen up close: not (glass)" in table.check and "t2] matches (glass)" in table.check and table.ok
    # Without the room, the kitchen's table is a candidate too: the nearest unknown one is tried first.
    trace = _run(two_tables(), "V3 table (glass) > V4 book > A title")
    assert trace.answer == "dune" and "3 candidate(s)" in trace.steps[1].plan


def test_a_qualifier_seen_from_afar_needs_no_close_look():
    trace = _run(two_tables(), "V2 living room > V3 table (white) > V4 ? (on)", "What is on the white table?",
                 visibility=1.0)
    assert trace.answer == "book"
    assert [look.at for look in trace.steps[2].observed] == ["lr"]


def test_ambiguity_stops_at_the_budget():
    trace = _run(two_tables(), "V3 table (glass) > V4 book > A title", budget=2)
    assert not trace.found and "budget of 2 looks" in trace.answer
    assert trace.observations == 2 and "out of budget" in trace.steps[-1].check


def test_a_name_not_in_the_home():
    trace = _run(two_tables(), "V3 piano > A color", "What color is the piano?")
    assert not trace.found and trace.answer.startswith("I could not find the piano")
    assert trace.observations == 0  # not on the map: nothing to search
    trace = _run(two_tables(), "V2 living room > V4 guitar > A color", "What color is the guitar in the living room?")
    assert not trace.found
    assert trace.answer == "I could not find the guitar (searched: living room, sofa, table)"


def test_count_and_existence_sweep_the_room():
    doc = two_tables()
    assert _run(doc, "V2 kitchen > V4 cup > A count", visibility=0.0).answer == "1"  # found in the table
    assert _run(doc, "V2 living room > V4 cup > A existence", visibility=0.0).answer == "yes"
    absent = _run(doc, "V2 living room > V4 guitar > A existence", visibility=0.0)
    assert absent.answer == "no" and absent.found and absent.searched == ["living room", "sofa", "table"]  # where guitars go first
    assert _run(doc, "V2 living room > V4 phone > A count").answer == "0"  # a held phone is not counted
    assert _run(doc, "V3 table > A count").answer == "3"
    assert _run(doc, "V2 living room > V3 table (white) > A count").answer == "1"
    # The one-step baseline counts what one look from the room shows: occluded things are missed.
    assert _run(doc, "V2 kitchen > V4 cup > A count", planner="one-step", visibility=0.0).answer == "0"


def test_locations_and_relations():
    doc = two_tables()
    assert _run(doc, "V4 phone > V3 ?").answer == "sofa"  # held by a person on the sofa
    assert _run(doc, "V4 phone > V2 ?").answer == "living room"
    assert _run(doc, "V3 table (pine) > V1 ?").answer == "ground floor"
    assert _run(doc, "V3 table (glass) > V3 ? (right of)").answer == "sofa"  # the sofa is right of it
    assert _run(doc, "V3 table (glass) > V3 ? (left of)").answer == "nothing"
    assert _run(doc, "V3 sofa > V3 ? (left of)").answer == "table"
    assert _run(doc, "V2 living room > V3 table (oak) > V3 ? (next to)").answer == "table"
    assert _run(doc, "V3 sofa > V4 person (sitting) > A activity").answer == "reading"
    assert _run(doc, "V3 sofa > V4 person > A clothing", "Is the person wearing a black shirt?").answer == "yes"
    assert _run(doc, "V3 sofa > V4 person > A clothing", "What is the person wearing?").answer == "black shirt"
    assert _run(doc, "V3 table (oak) > V4 cup > A color", "Is the cup on the oak table red?").answer == "yes"
    assert _run(doc, "V3 table (oak) > V4 cup > A color", "Is the cup on the oak table blue?").answer == "no"


def test_what_a_person_wears_is_read_off_their_clothing():
    """"What colour shirt is the person on the sofa wearing?": the shirt is no node of the home
    (a held one would be): the person's clothing, "green shirt", says its colour."""
    doc = two_tables()
    next(n for n in doc["nodes"] if n["id"] == "p1")["attributes"]["clothing"] = "green shirt"
    trace = _run(doc, "V3 sofa > V4 person > V4 shirt > A colour", "What colour shirt is the person wearing?")
    assert trace.answer == "green" and trace.found and any("worn" in s.check for s in trace.steps)
    assert _run(doc, "V4 person > V4 blouse > A color").answer == "green"  # a synonym of shirt (the lexicon's)
    assert _run(doc, "V4 person > V4 phone > A color").answer == "black"  # held: the phone's own colour
    for other in ("V4 person > V4 jumper > A color", "V4 person > V4 shirt > A material"):
        assert not _run(doc, other).found, other  # not what they wear; and a colour only


def test_an_empty_home():
    for pattern in ("V4 cup > A color", "V2 kitchen > V4 cup > A count", "V4 key > V3 ?"):
        trace = _run(home(), pattern)
        assert not trace.found and trace.answer.startswith("I could not find") and trace.moves == 0
    assert _run(home(), "V4 cup > A existence").answer == "no"  # nowhere to look: no cup


def test_planners_plan_on_the_map_only():
    scene = SceneGraph.from_json(two_tables())
    sim = SimulatedHome(scene)
    planner = SequentialPlanner(scene, sim, FixedParser("V3 sofa > A color"))
    assert all(n.known and not n.attributes for n in planner.map.nodes.values())
    assert planner.run("?").answer == "gray"
    one = OneStepPlanner(scene.known(), SimulatedHome(scene), FixedParser("V4 cup > A color"))
    trace = one.run("What color is the cup?")
    assert not trace.found and trace.observations == 1  # no node of the map named: it looks from the entrance


def test_trace_format_is_readable():
    text = _run(two_tables(), "V3 table (glass) > V4 book > A title", "What is the title of the book?").format()
    assert "2. V3 table (glass): find the table (glass)" in text and text.endswith("answer: dune")


# -- the reviewer's findings ------------------------------------------------------------------------
def _two_bathrooms() -> dict:
    """Two bathrooms on one floor; the sock lies on the rug of the second (file order: farther)."""
    return home(
        node("f", 1, "ground floor", None, kind="ground"),
        node("b1", 2, "bathroom", "f"),
        node("s1", 3, "sink", "b1", color="white"),
        node("b2", 2, "bathroom", "f"),
        node("r2", 3, "rug", "b2", color="blue"),
        node("sock", 4, "sock", "r2", "on", color="green"),
        node("br", 2, "bedroom", "f"),
        node("d1", 3, "dresser", "br", color="white"),
        node("k1", 3, "knob", "d1", "part of", color="brass"),
        node("k2", 3, "knob", "d1", "part of", color="brass"),
        node("k3", 3, "knob", "d1", "part of", color="brass"),
        node("d2", 3, "dresser", "br", color="brown"),
        node("k4", 3, "knob", "d2", "part of", color="black"),
        node("k5", 3, "knob", "d2", "part of", color="black"),
        node("bed", 3, "bed", "br", color="gray"),
        node("toy", 4, "toy", "bed", "on", color="red"),
    )


def test_the_named_room_counts():
    # PATTERNS.md rule 3: the sofa is in the living room, not in the kitchen the question names.
    doc = two_tables()
    trace = _run(doc, "V2 kitchen > V3 sofa > A color", "What color is the sofa in the kitchen?")
    assert trace.answer == "there is no sofa in the kitchen" and not trace.found
    assert "the named place counts" in trace.steps[2].check and "several" not in trace.steps[2].check
    assert _run(doc, "V2 kitchen > V3 sofa > V4 person > A existence").answer == "no"
    assert _run(doc, "V2 kitchen > V3 sofa > V4 person > A count").answer == "0"
    one = _run(doc, "V2 kitchen > V3 sofa > A color", planner="one-step")
    assert one.answer == "there is no sofa in the kitchen" and not one.found
    assert _run(doc, "V2 kitchen > V3 sofa > V4 person > A existence", planner="one-step").answer == "no"
    # Several candidates: the note says how many.
    assert "3 candidates and no qualifier" in _run(doc, "V3 table > A color").steps[1].check


def test_a_failed_step_backtracks_to_the_previous_step_s_next_candidate():
    trace = _run(_two_bathrooms(), "V2 bathroom > V4 sock > A color", "What color is the sock in the bathroom?",
                 visibility=1.0)
    assert trace.answer == "green" and trace.found
    looked = [look.at for s in trace.steps for look in s.observed if not look.remembered]
    assert looked == ["b1", "s1", "b2"]  # the nearer bathroom and its sink, then the other bathroom
    assert any(s.plan.startswith("backtrack") for s in trace.steps)
    # Nothing to go back to: the failure names the first place searched.
    trace = _run(_two_bathrooms(), "V2 bathroom > V4 guitar > A color", visibility=1.0)
    assert not trace.found and trace.answer.startswith("I could not find the guitar")


def test_counting_parts_of_a_whole():
    doc = _two_bathrooms()
    trace = _run(doc, "V3 dresser (white) > V3 knob > A count", "How many knobs are on the white dresser?")
    assert trace.answer == "3" and trace.found
    assert _run(doc, "V3 dresser (brown) > V3 knob > A count").answer == "2"
    assert _run(doc, "V2 bedroom > V3 knob > A count").answer == "5"  # the step names a part kind
    assert _run(doc, "V2 bedroom > V3 dresser > A count").answer == "2"
    assert _run(doc, "V3 dresser (white) > V3 knob > A count", planner="one-step").answer == "3"


def test_an_unscoped_sweep_goes_room_by_room_and_answers_what_the_budget_allowed():
    doc = two_tables()
    trace = _run(doc, "V4 cup > A count", visibility=0.0)
    assert trace.answer == "2" and trace.found
    looked = [look.at for s in trace.steps for look in s.observed if not look.remembered]
    assert looked == ["lr", "t1", "t2", "k", "t3", "s1"]  # each room, then its likely hosts; the others last
    assert _run(doc, "V4 dog > A existence").answer == "no"
    short = _run(doc, "V4 cup > A count", visibility=0.0, budget=3)
    assert short.answer == "1" and not short.found and short.observations == 3
    assert "ended mid-search" in short.steps[-1].check and not short.steps[-1].ok


def test_what_is_in_a_room_lists_things_not_furniture():
    doc = two_tables()
    doc["nodes"].append(node("sh", 4, "shoe", "t1", "under", color="black"))
    inside = _run(doc, "V2 living room > V4 ? (in)", visibility=1.0).answer
    assert "table" not in inside and "sofa" not in inside and "cup" in inside.split(", ")
    assert _run(doc, "V2 living room > V3 table (oak) > V3 ? (under)", visibility=1.0).answer == "shoe"
    assert _run(doc, "V3 table (oak) > V4 ? (on)", visibility=1.0).answer == "cup"


def test_a_remote_attribute_with_nothing_before_is_observed_from_the_room():
    class Remote(FixedParser):
        def perceive(self, attribute, object):
            return "remote"  # wrong for material: the look from the room shows no material

    from ecqa.pattern import parse

    parser = Remote(parse("V4 cup > A material"))
    parser.pattern = parse("V4 cup > A material")  # no class attached: perceive() decides
    trace = run_question(SceneGraph.from_json(two_tables()), "What is the cup made of?", parser, visibility=1.0)
    assert trace.answer == "ceramic"
    assert [look.at for look in trace.steps[-1].observed] == ["lr", "c1"]  # the room holding it, then closer


def test_a_part_s_place_is_on_the_map():
    """The top drawer is told from the bottom one by the map, as the left chair from the right
    one: no look needed to choose it."""
    doc = home(
        node("f", 1, "ground floor", None, kind="ground"),
        node("s", 2, "study", "f"),
        node("d", 3, "desk", "s", color="white"),
        node("d1", 3, "drawer", "d", "part of", rank="first", position="top"),
        node("d2", 3, "drawer", "d", "part of", rank="second", position="bottom"),
        node("k", 4, "key", "d2", "in", color="silver"),
        node("p", 4, "pen", "d1", "in", color="blue"),
    )
    for pattern, answer in (("V3 desk > V3 drawer (top) > V4 ? (in)", "pen"),
                            ("V3 desk > V3 drawer (bottom) > V4 ? (in)", "key"),
                            ("V3 desk > V3 drawer (second) > V4 ? (in)", "key")):
        trace = _run(doc, pattern)
        assert trace.answer == answer and trace.found, (pattern, trace.answer)
    assert SceneGraph.from_json(doc).known()["d1"].attributes == {"rank": "first", "position": "top"}
