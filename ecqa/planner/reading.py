"""Which reading of the question the planner acts on: the parser's pattern, or, where the parser
offers alternatives (``ecqa.client.ECQAClient.parse_scored(question, n_best=k)``), the most
confident one the robot's map can hold, and when none is confident enough, the one the person
picks when asked back.

A misread question sends the robot to the wrong room with full conviction. Two things tell it
otherwise: the parser's confidence (``ecqa.confidence``) and the map. A pattern whose storey,
room or furniture (V1-V3) the map does not have names a place the robot cannot go to, so a
reading that names only what the map has is likelier the one meant: the parser's own answer
if it fits (the readings were applied to it), else the surest alternative that fits, else the
parser's answer still; small things (V4) are not on
the map and decide nothing here. When the best reading that fits is less sure than
``ask_below`` and another fits too, the robot asks one short question built from the readings
("Do you mean the lamp in the bedroom, or the lamp in the hall?"), and ``ask(question, options)``
(a person at ``ecqa ask``, the gold pattern in ``ecqa bench e2e``) says which, or None.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from ecqa.lexicon.function_words import load_function_words
from ecqa.pattern import Attribute, Node, Pattern, Query

MAX_OPTIONS = 3  # a question back names at most three readings: more is a menu, not a question
_PLACE_WORD = {1: "on the", 2: "in the", 3: "at the", 4: "with the"}
_BARE_PLACES = frozenset(load_function_words().bare_storeys)


@dataclass
class Reading:
    """The reading chosen, how sure the parser was of it, and how it was chosen."""

    pattern: Pattern
    confidence: float | None = None
    readings: int = 1  # the readings the parser offered
    off_map: list[str] = field(default_factory=list)  # readings that name a V1-V3 node the map lacks
    asked: str | None = None  # the question asked back
    picked: int | None = None  # the option the answer to it picked (None: no answer, the best fit stands)

    def notes(self) -> list[str]:
        """What the trace says of the choice."""
        out = [f"readings the map cannot hold: {'; '.join(self.off_map)}"] if self.off_map and self.readings > 1 else []
        if self.asked:
            out.append(f"asked back: {self.asked!r} -> " + ("no answer: the best fit" if self.picked is None
                                                            else f"option {self.picked + 1}"))
        return out


def fits_map(pattern: Pattern, scene_map) -> bool:
    """Whether every storey, room and piece of furniture the pattern names (V1-V3) is on the map
    at that level (``SceneGraph.candidates``: the same lexicon kind or the same name)."""
    return all(scene_map.candidates(step.name, step.level) for step in pattern.steps if step.level <= 3)


def describe(pattern: Pattern) -> str:
    """A reading in a few words, for a question back: "the colour of the open book at the table
    in the living room", "what is next to the sofa", "where the keys are"."""
    nodes = list(pattern.steps)
    last, rest = nodes[-1], nodes[:-1]

    def thing(node: Node) -> str:
        return "the " + " ".join((*node.qualifiers, node.name))

    def where(n: Node) -> str:  # "upstairs", not "on the upstairs"
        return f" {n.name}" if n.name in _BARE_PLACES else f" {_PLACE_WORD[n.level]} {' '.join((*n.qualifiers, n.name))}"

    place = "".join(where(n) for n in reversed(rest))
    target = pattern.target
    if isinstance(target, Query):
        if target.relation is None:
            return f"where to find {thing(last)}{place}"
        return f"what is {target.relation} {thing(last)}{place}"
    if isinstance(target, Attribute) and target.name == "existence":
        return f"whether there is any {' '.join((*last.qualifiers, last.name))}{place}"
    if isinstance(target, Attribute) and target.name == "count":
        return f"the number of {' '.join((*last.qualifiers, last.name))}{place}"
    return f"the {target.name} of {thing(last)}{place}"


def choose(parser, question: str, scene_map, n_best: int = 1, ask_below: float = 0.0,
           ask: Callable[[str, list[Pattern]], int | None] | None = None) -> Reading:
    """The reading to act on (module docstring). ``n_best`` 1, or a parser without
    ``parse_scored`` (the gold parser): its pattern, as it is."""
    scored = getattr(parser, "parse_scored", None)
    if n_best <= 1 or scored is None:
        return Reading(parser.parse(question))
    s = scored(question, n_best=n_best)
    # the parser's own answer first (its readings were applied to it), then the others, surest first
    readings = [(s.pattern, s.confidence), *sorted(((a.pattern, a.confidence) for a in s.alternatives),
                                                   key=lambda r: -(r[1] if r[1] is not None else 0.0))]
    fitting = [r for r in readings if fits_map(r[0], scene_map)]
    chosen = Reading(*(fitting or readings)[0], readings=len(readings),
                     off_map=[p.to_text() for p, _ in readings if not fits_map(p, scene_map)])
    sure = chosen.confidence is not None and chosen.confidence >= ask_below
    if ask is not None and not sure and len(fitting) > 1:
        options = [p for p, _ in fitting[:MAX_OPTIONS]]
        chosen.asked = "Do you mean " + ", or ".join(describe(p) for p in options) + "?"
        chosen.picked = ask(chosen.asked, options)
        if chosen.picked is not None:
            chosen.pattern, chosen.confidence = fitting[chosen.picked]
    return chosen
