"""ecqa.planner.reading: the reading the planner acts on, from the parser's alternatives, the map
and a question back."""

from __future__ import annotations

from planner_helpers import two_tables

from ecqa.client import Scored
from ecqa.pattern import parse
from ecqa.planner.plan import run_question
from ecqa.planner.reading import choose, describe, fits_map
from ecqa.planner.scene import SceneGraph


class ScoredParser:
    """A parser that offers readings with confidences, as ``ECQAClient.parse_scored`` does."""

    def __init__(self, *readings: tuple[str, float]):
        (first, conf), *rest = readings
        self.scored = Scored(parse(first), conf, tuple(Scored(parse(p), c) for p, c in rest))
        self.asked_for: list[int] = []

    def parse(self, question: str):
        return self.scored.pattern

    def parse_scored(self, question: str, n_best: int = 1) -> Scored:
        self.asked_for.append(n_best)
        return Scored(self.scored.pattern, self.scored.confidence, self.scored.alternatives[:n_best - 1])

    def perceive(self, attribute: str, object: str) -> str:  # noqa: A002 - the protocol's name
        return "close"


MAP = SceneGraph.from_json(two_tables()).known()


def test_a_reading_fits_the_map_when_its_storeys_rooms_and_furniture_are_on_it():
    assert fits_map(parse("V2 living room > V3 table > V4 cup > A color"), MAP)
    assert fits_map(parse("V3 couch > A color"), MAP)  # the lexicon's synonym of the sofa
    assert not fits_map(parse("V2 bedroom > V3 table > A color"), MAP)  # no bedroom
    assert not fits_map(parse("V3 cup > A color"), MAP)  # a cup is no furniture of this map
    assert fits_map(parse("V4 keys > V2 ?"), MAP)  # small things decide nothing: they are not on the map


def test_the_surest_reading_the_map_can_hold_is_chosen():
    parser = ScoredParser(("V2 bedroom > V3 table > A color", 0.6), ("V2 kitchen > V3 table > A color", 0.3))
    r = choose(parser, "what colour is the table in the bedroom", MAP, n_best=3)
    assert r.pattern.to_text() == "V2 kitchen > V3 table > A color" and r.confidence == 0.3
    assert r.readings == 2 and r.off_map == ["V2 bedroom > V3 table > A color"] and r.asked is None
    assert parser.asked_for == [3]
    # n_best 1, or a parser without alternatives: its pattern as it is
    assert choose(parser, "q", MAP).pattern.to_text() == "V2 bedroom > V3 table > A color"
    # nothing fits: the parser's own answer stands (the planner then says it cannot find it)
    lost = ScoredParser(("V2 bedroom > V3 bed > A color", 0.4), ("V2 attic > V3 bed > A color", 0.5))
    assert choose(lost, "q", MAP, n_best=2).pattern.to_text() == "V2 bedroom > V3 bed > A color"
    # among those that fit, the parser's own answer first, then the others surest first
    mixed = ScoredParser(("V2 attic > V3 table > A color", 0.5), ("V2 kitchen > V3 table > A color", 0.1),
                         ("V2 living room > V3 table > A color", 0.3))
    assert choose(mixed, "q", MAP, n_best=3).pattern.to_text() == "V2 living room > V3 table > A color"


def test_below_the_threshold_it_asks_back_between_the_readings_that_fit():
    parser = ScoredParser(("V2 living room > V3 table > A color", 0.45), ("V2 kitchen > V3 table > A color", 0.40),
                          ("V2 garage > V3 table > A color", 0.1))
    questions = []

    def person(question, options):
        questions.append((question, [p.to_text() for p in options]))
        return 1

    r = choose(parser, "what colour is the table", MAP, n_best=3, ask_below=0.5, ask=person)
    assert questions == [("Do you mean the color of the table in the living room, or the color of the table in "
                          "the kitchen?", ["V2 living room > V3 table > A color", "V2 kitchen > V3 table > A color"])]
    assert r.pattern.to_text() == "V2 kitchen > V3 table > A color" and r.picked == 1 and r.confidence == 0.4
    # no answer: the best fit stands; sure enough: no question
    assert choose(parser, "q", MAP, 3, 0.5, lambda q, o: None).pattern.to_text() == "V2 living room > V3 table > A color"
    assert choose(parser, "q", MAP, 3, 0.4, person).asked is None
    # one reading fits: nothing to ask
    assert choose(ScoredParser(("V3 sofa > A color", 0.1), ("V2 attic > V3 sofa > A color", 0.05)), "q", MAP, 2,
                  0.5, person).asked is None


def test_a_reading_said_in_a_few_words():
    assert describe(parse("V2 living room > V3 table > V4 book (open) > A title")) == \
        "the title of the open book at the table in the living room"
    assert describe(parse("V3 sofa > V3 ? (next to)")) == "what is next to the sofa"
    assert describe(parse("V4 keys > V2 ?")) == "where to find the keys"
    assert describe(parse("V1 upstairs > V4 kid > A count")) == "the number of kid upstairs"
    assert describe(parse("V2 hall > V3 door (red) > A existence")) == "whether there is any red door in the hall"


def test_the_planner_acts_on_the_reading_chosen_and_the_trace_says_so():
    parser = ScoredParser(("V2 bedroom > V3 table > V4 cup > A color", 0.7),
                          ("V2 kitchen > V3 table > V4 cup > A color", 0.2))
    trace = run_question(SceneGraph.from_json(two_tables()), "what colour is the cup on the table", parser,
                         visibility=1.0, n_best=2)
    assert trace.pattern == "V2 kitchen > V3 table > V4 cup > A color" and trace.answer == "green"
    assert trace.confidence == 0.2 and trace.asked is None
    assert "readings the map cannot hold: V2 bedroom > V3 table > V4 cup > A color" in trace.steps[0].check
    assert "(confidence 0.20)" in trace.format()
