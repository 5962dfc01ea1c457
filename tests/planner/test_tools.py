"""The rule-based plan (PATTERNS.md's observation points), the final question, yes/no reading."""

from __future__ import annotations

import re

import pytest
from conftest import REPO
from planner_helpers import two_tables

from ecqa.pattern import parse
from ecqa.planner.parsers import FixedParser
from ecqa.planner.plan import run_question
from ecqa.planner.scene import SceneGraph
from ecqa.planner.tools import canonical_attribute, observation_rule, said_values, simplified_question

# Every example of PATTERNS.md -> (where, the index of the step to stand at; None: what holds the node).
EXPECTED = {
    "V3 piano > V2 ?": ("search", 0),
    "V4 vase > A color": ("parent", None),
    "V2 living room > V3 sofa > A color": ("parent", 0),
    "V2 kitchen > V3 counter > V4 ? (on)": ("node", 1),
    "V2 bedroom > V3 bed > V3 ? (next to)": ("node", 1),
    "V2 family room > V3 sofa > A texture": ("node", 1),
    "V2 dining room > V3 chair > A count": ("parent", 0),
    "V3 couch > V4 cushion > A count": ("parent", 0),
    "V2 living room > V3 table > V4 phone > A existence": ("parent", 1),
    "V3 desk > V4 laptop > A state": ("node", 1),
    "V3 bed > V4 person > A state": ("node", 1),
    "V2 living room > V3 table > V4 book (open) > A title": ("node", 2),
    "V2 living room > V3 sofa > V4 person (black shirt, sitting) > A activity": ("node", 2),
    "V2 living room > V3 sofa > V4 person (sitting) > V4 phone > A color": ("parent", 2),
    "V4 key > V3 ?": ("search", 0),
    "V1 upstairs > V3 table > A material": ("node", 1),
    "V3 treadmill > V1 ?": ("search", 0),
    "V2 study > V3 bookcase > V3 ? (left of)": ("node", 1),
    "V3 wardrobe > V3 ? (next to)": ("node", 0),
    "V2 hall > V3 table > V4 key > A existence": ("parent", 1),  # a where-test: seen from the table
    "V3 door > V3 window > A existence": ("parent", 0),
    "V2 bathroom > V3 light > A state": ("node", 1),
    "V3 dresser (white) > V3 knob > A color": ("parent", 0),
    "V4 scissors > V3 ?": ("search", 0),
}


def _examples() -> list[tuple[str, str | None]]:
    text = (REPO / "docs" / "PATTERNS.md").read_text()
    section = text.split("## Examples", 1)[1].split("##", 1)[0]
    rows = re.findall(r"^\| (.+?) \| `(.+?)` \| (\w*) *\|$", section, flags=re.M)
    return [(pattern, perception or None) for _, pattern, perception in rows]


def test_every_example_of_patterns_md_is_covered():
    examples = _examples()
    assert len(examples) == 24
    assert {p for p, _ in examples} == set(EXPECTED)


@pytest.mark.parametrize("text, perception", _examples())
def test_observation_point_of_each_example(text, perception):
    pattern = parse(text).with_perception(perception) if perception else parse(text)
    rule = observation_rule(pattern)
    assert (rule.where, rule.step) == EXPECTED[text], rule.reason


def test_the_parser_s_class_overrides_the_attached_one():
    pattern = parse("V2 living room > V3 sofa > A color").with_perception("remote")
    assert observation_rule(pattern, "close").where == "node"


@pytest.mark.parametrize("question, pattern, expected_last_look", [
    ("What color is the sofa in the living room?", "V2 living room > V3 sofa > A color", "lr"),
    ("What material is the sofa?", "V3 sofa > A material", "s1"),
    ("What is on the glass table?", "V3 table (glass) > V4 ? (on)", "t2"),
    ("What is the person on the sofa doing?", "V3 sofa > V4 person > A activity", "p1"),
    ("What brand is the phone held by the person?", "V4 person > V4 phone > A brand", "ph"),
])
def test_the_planner_looks_where_the_rule_says(question, pattern, expected_last_look):
    trace = run_question(SceneGraph.from_json(two_tables()), question, FixedParser(pattern), visibility=1.0)
    assert trace.found
    assert trace.steps[-1].observed[-1].at == expected_last_look


def test_a_remote_attribute_not_seen_from_afar_is_looked_at_closer():
    # The parser says "remote" (wrong): the feedback check sends the robot to the node itself.
    class WrongClass:  # a Parser by duck typing, as ecqa.client.ECQAClient is
        def parse(self, question):
            return parse("V2 living room > V3 sofa > A material")  # no class attached: perceive() decides

        def perceive(self, attribute, object):
            return "remote"

    trace = run_question(SceneGraph.from_json(two_tables()), "What is the material of the sofa in the living room?",
                         WrongClass(), visibility=1.0)
    assert trace.perception == "remote" and trace.answer == "leather"
    assert [look.at for look in trace.steps[-1].observed] == ["lr", "s1"]
    assert "going closer" in trace.steps[-1].check


@pytest.mark.parametrize("pattern, question", [
    ("V2 living room > V3 table > V4 book (open) > A title", "What is the title of the book?"),
    ("V2 living room > V3 sofa > A color", "What color is the sofa?"),
    ("V2 dining room > V3 chair > A count", "How many chairs are there?"),
    ("V3 couch > V4 cushion > A count", "How many cushions are there?"),
    ("V3 table > V4 phone > A existence", "Is there a phone?"),
    ("V2 kitchen > V3 counter > V4 ? (on)", "What is on the counter?"),
    ("V2 study > V3 bookcase > V3 ? (left of)", "What is to the left of the bookcase?"),
    ("V3 piano > V2 ?", "Which room is the piano in?"),
    ("V4 key > V3 ?", "Where is the key?"),
    ("V3 treadmill > V1 ?", "Which floor is the treadmill on?"),
])
def test_simplified_question(pattern, question):
    assert simplified_question(parse(pattern)) == question


@pytest.mark.parametrize("question, pattern, tested", [
    ("Is the mug red?", "V4 mug > A color", ["red"]),
    ("Hey robot, are the cushions blue?", "V4 cushion > A color", ["blue"]),
    ("Does the rug feel soft?", "V3 rug > A texture", ["soft"]),
    ("Is the lamp on the white table red?", "V3 table (white) > V3 lamp > A color", ["red"]),
    ("Is the rug dark blue in color?", "V3 rug > A color", ["dark blue"]),
    ("kettle on?", "V4 kettle > A state", ["on"]),
    ("What color is the red mug?", "V4 mug (red) > A color", []),
    ("Do you know the color of the mug?", "V4 mug > A color", []),
    ("What is the state of the book on the table?", "V3 table > V4 book > A state", []),
    ("Is the oven on or off?", "V3 oven > A state", ["on", "off"]),
    ("Is it awake or asleep, the woman?", "V4 woman > A state", ["awake", "asleep"]),
    ("first dimmer of the wall down in the pantry - state ?", "V2 pantry > V3 wall > V3 dimmer (first) > A state", []),
    ("Is the switch down in the hall down?", "V2 hall > V3 switch > A state", ["down"]),
    ("is the lamp on in the downstairs study", "V1 downstairs > V2 study > V3 lamp > A state", ["on"]),
    ("are the blinds up on the first floor", "V1 first floor > V3 blind > A state", ["up"]),
])
def test_tested_values_read_the_question_through_its_pattern(question, pattern, tested):
    assert said_values(question, parse(pattern), parse(pattern).target.name) == tested


def test_an_observed_value_the_lexicon_lacks_can_be_tested():
    assert said_values("Is the door ajar?", parse("V3 door > A state"), "state", observed="ajar") == ["ajar"]
    assert canonical_attribute("colour") == "color" and canonical_attribute("state") == "state"
