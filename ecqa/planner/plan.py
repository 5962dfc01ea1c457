"""The planners: the sequential loop of the paper, and a one-step baseline.

Sequential (Lan et al., TCSVT 2025): parse the question once, then take the pattern's steps as
subgoals, coarse to fine. For each: plan (which node of the map, or where to look for a thing
the map does not hold), move, observe, check the feedback (is the thing seen? do its
qualifiers match?) and go on or try the next candidate. When a name fits several nodes (two
tables), candidates are tried in order: qualifiers seen to match first, then those inside the
node already fixed, then the nearest; when a later step fails inside the chosen one, the next
candidate is tried (backtracking); a budget of looks bounds the whole run. The target is
observed where the rule-based plan says (``tools.observation_rule``), and the answer is read
from the observations.

One-step: plans once from the pattern, as one-shot planners (ReAct-style) do: go to the most
specific node of the map the pattern names, look once, answer from that one view.

Every run returns a :class:`Trace` (JSON-serialisable; the final answer under ``answer``).
"""

from __future__ import annotations

from ecqa.lexicon import load_lexicon
from ecqa.pattern import Attribute, Node, Pattern, Query
from ecqa.planner.answers import format_count, format_yesno, none_in, not_found
from ecqa.planner.belief import Belief
from ecqa.planner.observe import Observation, Seen, View
from ecqa.planner.parsers import Parser
from ecqa.planner.reading import choose
from ecqa.planner.scene import SceneGraph, kind_of_name
from ecqa.planner.sim import DEFAULT_VISIBILITY, SimulatedHome
from ecqa.planner.tools import (
    COLLECTIVE,
    canonical_attribute,
    observation_rule,
    said_values,
    simplified_question,
)
from ecqa.planner.trace import Look, Trace, TraceStep

DEFAULT_BUDGET = 40  # looks per question: a whole-home search of a 9-room home may take 30


class _OutOfBudget(Exception):
    pass


def _collective_answer(target: Attribute, n: int) -> str:
    return format_yesno(n > 0) if target.name == "existence" else format_count(n)


# ---------------------------------------------------------------------------------------------
# One episode: the search, its looks within the budget and the trace of them; what the robot
# knows (the map and what it saw) is its belief (ecqa.planner.belief)
# ---------------------------------------------------------------------------------------------
class _Episode:
    def __init__(self, scene_map: SceneGraph, observer: Observation, budget: int, trace: Trace):
        self.map, self.obs, self.budget, self.trace = scene_map, observer, budget, trace
        self.belief = Belief(scene_map)
        self.looks = 0

    # -- trace ---------------------------------------------------------------------------
    @property
    def step(self) -> TraceStep:
        return self.trace.steps[-1]

    def begin(self, subgoal: str, plan: str) -> TraceStep:
        self.trace.steps.append(TraceStep(subgoal, plan, position=self.obs.position))
        return self.step

    def note(self, check: str, ok: bool = True) -> None:
        self.step.check = check if not self.step.check else f"{self.step.check}; {check}"
        self.step.ok = self.step.ok and ok

    # -- looking -------------------------------------------------------------------------
    def look(self, pos: str | None) -> View:
        """Move to ``pos`` (None: stay) and observe. The home does not change while the robot
        works, so a place already looked from is remembered, not looked at again."""
        pos = self.obs.position if pos is None else pos
        if pos in self.belief.memory and self.belief.memory[pos].relation == "worn by":
            pos = self.belief.memory[pos].parent  # what a person wears is looked at on them
        if pos in self.belief.views:
            view = self.belief.views[pos]
            if not any(look.at == pos for look in self.step.observed):
                self.step.observed.append(Look(pos, self.belief.name_of(pos),
                                               [self.belief.describe(o) for o in view.objects], remembered=True))
            return view
        if self.looks >= self.budget:
            raise _OutOfBudget
        self.looks += 1
        if pos is not None:
            self.obs.move_to(pos)
        view = self.obs.observe()
        self.belief.remember(pos, view)
        name = self.belief.name_of(pos)
        if name not in self.trace.searched:
            self.trace.searched.append(name)
        self.step.observed.append(Look(pos, name, [self.belief.describe(o) for o in view.objects]))
        self.step.position = pos
        return view


    def rank(self, ids: list[str], quals: tuple[str, ...], scope: str | None) -> list[str]:
        order = {"match": 0, "unknown": 1, "mismatch": 2}
        here = self.belief.on_map(self.obs.position)
        return sorted(ids, key=lambda i: (order[self.belief.qualifiers(i, quals)[0]], not self.belief.inside(i, scope),
                                          self.map.distance(here, i) if i in self.map else 0))

    # -- where to look for a thing the map does not hold ---------------------------------

    def search_points(self, scope: str | None, name: str | None = None) -> list[str]:
        """Coarse to fine: a thing or big object is looked at; a room from inside, then each big
        object in it that can hold things; a floor (or the home) room by room, each room then its
        hosts where a ``name`` is usually found, the nearest room next (so the robot crosses the home
        once for the likely places); the other hosts after, room by room."""
        if scope is not None and self.belief.level_of(scope) >= 3:
            return [scope]
        if scope is not None and self.belief.level_of(scope) == 2:
            rooms = [scope]
        else:
            left = [n.id for n in self.map.of_level(2) if self.map.is_inside(n.id, scope)]
            rooms, here = [], self.belief.on_map(self.obs.position)
            while left:  # greedy: the nearest room from the last one
                here = min(left, key=lambda r, at=here: self.map.distance(at, r))
                rooms.append(here)
                left.remove(here)
        likely = load_lexicon().likely_hosts(name) if name else frozenset()
        first = [p for r in rooms for p in (r, *(h for h in self.belief.hosts(r) if self.map[h].kind in likely))]
        if len(rooms) == 1:
            return first + [h for h in self.belief.hosts(rooms[0]) if h not in first]
        # Several rooms: each room, then its big objects where such a thing usually is, then the
        # next room; the other big objects only when that found nothing (a second round).
        return first + [h for r in rooms for h in self.belief.hosts(r) if h not in first]

    # -- resolving one step of the pattern -----------------------------------------------
    def choose(self, step: Node, ordered: list[str], scope: str | None) -> str:
        """Try candidates: the views that show their qualifiers from afar first, then up close."""
        quals = step.qualifiers
        for pass_close in (False, True):
            for c in self.rank(ordered, quals, scope):
                status, _ = self.belief.qualifiers(c, quals)
                if status == "match":
                    self.note(f"{self.belief.name_of(c)} [{c}] matches ({', '.join(quals)})")
                    return c
                if status == "mismatch":
                    continue
                point = c if pass_close else self.belief.holder(c)
                if point is not None and point not in self.belief.views:
                    self.look(point)
                    if self.belief.qualifiers(c, quals)[0] == "match":
                        self.note(f"{self.belief.name_of(c)} [{c}] matches ({', '.join(quals)})")
                        self.step.ok = True  # the step is fixed, whatever was ruled out on the way
                        return c
                    if self.belief.qualifiers(c, quals)[0] == "mismatch":
                        self.note(f"{self.belief.name_of(c)} [{c}] seen up close: not ({', '.join(quals)})", ok=False)
        best = max(self.rank(ordered, quals, scope), key=lambda c: self.belief.qualifiers(c, quals)[1])
        self.note(f"no candidate shows ({', '.join(quals)}); best guess {self.belief.name_of(best)} [{best}]", ok=False)
        self.step.ok = True  # a best guess still fixes the step
        return best

    def resolve_known(self, step: Node, scope: str | None, exclude: frozenset[str] = frozenset()) -> str | None:
        """A V1-V3 step: a node of the map. The named scope counts (PATTERNS.md rule 3): when
        nothing in it fits the name, the step fails, whatever the rest of the home holds.
        ``exclude``: candidates already tried (backtracking), and those seen not to match."""
        inside = [n.id for n in self.map.candidates(step.name, step.level, scope)
                  if n.relation != "part of" or step.level == 3]
        if not inside and step.level == 3 and scope in self.map and self.map[scope].level == 3:
            # a big object located by its neighbour: "the armchair in front of the bookcase" is
            # `V3 bookcase > V3 armchair` (docs/pattern-readings.md, reading 11)
            near = self.map.neighbours(scope)
            inside = [n.id for n in self.map.candidates(step.name, step.level) if n.id in near]
        where = f" in the {self.belief.name_of(scope)}" if scope else ""
        if exclude:
            inside = [i for i in inside if i not in exclude and self.belief.qualifiers(i, step.qualifiers)[0] != "mismatch"]
            self.step.plan = f"backtrack: the next {step.to_text()[3:]}{where}: " + \
                (f"{len(inside)} candidate(s) left {inside}" if inside else "none left")
            if not inside:
                self.note(f"no other {step.name}{where} to try", ok=False)
                return None
        else:
            elsewhere = [n.id for n in self.map.candidates(step.name, step.level) if n.id not in inside]
            self.step.plan = f"find the {step.to_text()[3:]}{where} on the map: " + \
                (f"{len(inside)} candidate(s) {inside}" if inside else "none there") + \
                (f", {len(elsewhere)} elsewhere" if elsewhere else "")
            if not inside:
                self.note(f"no {step.name}{where}" + (" (the named place counts, not the rest of the home)"
                                                      if elsewhere else " on the map"), ok=False)
                return None
        if len(inside) == 1:
            self.note(f"the only {step.name}{where}{' left' if exclude else ''}: {inside[0]}")
            return inside[0]
        if not step.qualifiers:
            best = self.rank(inside, (), scope)[0]
            self.note(f"{len(inside)} candidates and no qualifier: the nearest, {best}")
            return best
        return self.choose(step, inside, scope)

    def find_thing(self, step: Node, scope: str | None, exclude: frozenset[str] = frozenset()) -> str | None:
        """A V4 step: search coarse to fine until a thing with the name (and qualifiers) is seen.
        ``exclude``: things already tried (backtracking): the search goes on past them."""
        where = f" in the {self.belief.name_of(scope)}" if scope else " anywhere in the home"
        points = self.search_points(scope, step.name)
        self.step.plan = ("backtrack: another " if exclude else "search for the ") + \
            f"{step.to_text()[3:]}{where}: look from " + \
            ", ".join(self.belief.name_of(p) for p in points[:6]) + (" ..." if len(points) > 6 else "")

        def candidates() -> list[str]:
            return [c for c in self.belief.seen_things(step, scope) if c not in exclude]

        def found() -> str | None:
            hit = next((c for c in candidates() if self.belief.qualifiers(c, step.qualifiers)[0] == "match"), None)
            if hit is not None:
                self.note(f"seen: {self.belief.name_of(hit)} [{hit}] {self.belief.memory[hit].relation} the "
                          f"{self.belief.name_of(self.belief.parent_of(hit))}")
            return hit

        for p in points:
            self.look(p)
            if (hit := found()) is not None:
                return hit
            # Feedback: a thing of that name is in view, but its qualifiers cannot be seen from
            # here (open, asleep, made of linen): go closer before searching on.
            for c in candidates():
                if self.belief.qualifiers(c, step.qualifiers)[0] == "unknown":
                    self.look(c)
                    if (hit := found()) is not None:
                        return hit
        cands = candidates()
        if exclude:  # a best guess was tried already: one refuted up close is no better
            cands = [c for c in cands if self.belief.qualifiers(c, step.qualifiers)[0] != "mismatch"]
        if not cands and not exclude and scope is not None and (worn := self.worn(scope, step)) is not None:
            return worn
        if not cands:
            self.note(f"no {'other ' if exclude else ''}{step.name} seen{where}", ok=False)
            return None
        self.note(f"{len(cands)} {step.name}(s) seen, qualifiers not yet: going closer")
        return self.choose(step, cands, scope)

    def resolve(self, step: Node, scope: str | None, exclude: frozenset[str] = frozenset()) -> str | None:
        return self.resolve_known(step, scope, exclude) if step.level <= 3 else self.find_thing(step, scope, exclude)

    def resolve_chain(self, nodes: tuple[Node, ...] | list[Node]) -> tuple[list[str], tuple[Node, str | None] | None]:
        """Resolve the steps in order, each inside the one before. When a step fails, the step
        before it tries its next candidate, in ranked order (two bathrooms: the sock may be in
        the farther one), within the look budget. Returns the resolved ids, and on failure the
        first step that failed with its scope (the answer names them)."""
        resolved: list[str] = []
        tried: list[set[str]] = [set() for _ in nodes]
        failed: tuple[Node, str | None] | None = None
        i = 0
        for _ in range(200):  # the budget bounds looks; this bounds map-only retries
            if i == len(nodes):
                return resolved, None
            scope = resolved[-1] if resolved else None
            self.begin(nodes[i].to_text(), "")
            nid = self.resolve(nodes[i], scope, frozenset(tried[i]))
            if nid is not None:
                resolved.append(nid)
                i += 1
                continue
            failed = failed or (nodes[i], scope)
            tried[i] = set()  # a new scope gives fresh candidates
            if i == 0:
                break
            i -= 1
            tried[i].add(resolved.pop())
        return resolved, failed or (nodes[i], resolved[-1] if resolved else None)

    # -- targets -------------------------------------------------------------------------
    def collect(self, step: Node, scope: str | None, existence: bool) -> tuple[list[str], bool]:
        """Every node of the step's kind in the scope (count), or the first (existence); and
        whether the search was complete. When the budget ends mid-search the answer is what the
        looks showed so far (False)."""
        found: list[str] = []
        try:
            self._collect(step, scope, existence, found)
        except _OutOfBudget:
            self.note(f"the budget of {self.budget} looks ended mid-search: the answer counts what was seen",
                      ok=False)
            return found, False
        return found, True

    def _collect(self, step: Node, scope: str | None, existence: bool, found: list[str]) -> None:
        quals = step.qualifiers

        def keep(ids: list[str]) -> None:
            found[:] = [c for c in ids if self.belief.qualifiers(c, quals)[0] == "match"]

        if step.level <= 3:
            cands = [n.id for n in self.map.candidates(step.name, step.level, scope)
                     if self.belief.counted(n.relation, n.parent, step, scope)]
            rooms = [r for r in dict.fromkeys(self.belief.holder(c) for c in cands) if r is not None]
            self.step.plan += f"; the map holds {len(cands)} {step.name}(s)" + \
                (f"; look from {', '.join(self.belief.name_of(r) for r in rooms)}" if rooms else "")
            for r in rooms:
                self.look(r)
                keep(cands)
            for c in cands:
                if self.belief.qualifiers(c, quals)[0] == "unknown":
                    self.look(c)
                    keep(cands)
            keep(cands)
            return
        points = self.search_points(scope, step.name)
        self.step.plan += "; sweep " + ", ".join(self.belief.name_of(p) for p in points[:6]) + (" ..." if len(points) > 6 else "")

        def matching() -> list[str]:
            keep([c for c in self.belief.seen_things(step, scope)
                  if self.belief.counted(self.belief.memory[c].relation, self.belief.memory[c].parent, step, scope)])
            return found

        for p in points:
            self.look(p)
            if matching() and existence:
                return
        for c in self.belief.seen_things(step, scope):
            if self.belief.qualifiers(c, quals)[0] == "unknown" and not (existence and matching()):
                self.look(c)
        matching()

    def worn(self, person: str, step: Node) -> str | None:
        """What a person wears, as a thing seen on them ("what colour jumper is the man
        wearing?" -> ``V4 man > V4 jumper > A colour``, rule 2): the home holds no node for it,
        but the person's clothing says it (``Lexicon.worn``: "green sweater" is a green thing of
        the jumper's kind). Returns its id, None when they wear no such thing."""
        seen = self.belief.memory.get(person)
        if seen is None or seen.kind not in load_lexicon().beings:
            return None
        self.look(person)
        value = self.belief.attrs(person).get("clothing", "")
        found = load_lexicon().worn(value)
        if found is None or found[1] != kind_of_name(step.name):
            return None
        worn = f"{person}/worn"
        self.belief.memory[worn] = Seen(worn, 4, step.name, found[1], person, "worn by", {"color": found[0]}, close=True)
        if self.belief.qualifiers(worn, step.qualifiers)[0] != "match":
            del self.belief.memory[worn]
            return None
        self.note(f"not held but worn: the {self.belief.name_of(person)} is in a {value}")
        return worn

    def attribute_answer(self, question: str, pattern: Pattern, node_id: str, attribute: str) -> tuple[str, bool]:
        said = attribute
        attribute = canonical_attribute(attribute)  # "colour" is the home's "color"
        value = self.belief.attrs(node_id).get(attribute)
        if value is None:
            return f"I could not see the {said} of the {self.belief.name_of(node_id)}", False
        # A question that says one value of the attribute tests it ("Is the mug red?"); one that
        # says none or several asks for the value ("What color ...?", "Is it red or blue?").
        tested = said_values(question, pattern, attribute, value)
        if len(tested) == 1:
            self.note(f"the question tests {attribute}={tested[0]}; seen {value}")
            return format_yesno(tested[0] == value), True
        return value, True


# ---------------------------------------------------------------------------------------------
# The planners
# ---------------------------------------------------------------------------------------------
class _Planner:
    name = "planner"

    def __init__(self, scene_map: SceneGraph, observer: Observation, parser: Parser, budget: int = DEFAULT_BUDGET,
                 n_best: int = 1, ask_below: float = 0.0, ask=None):
        if any(not n.known for n in scene_map.nodes.values()):
            scene_map = scene_map.known()  # plan on the map only, never on the truth
        self.map, self.obs, self.parser, self.budget = scene_map, observer, parser, budget
        self.n_best, self.ask_below, self.ask = n_best, ask_below, ask  # the reading's choice: ecqa.planner.reading

    def run(self, question: str) -> Trace:
        trace = Trace(question, self.map.scene_id, self.name)
        ep = _Episode(self.map, self.obs, self.budget, trace)
        moves0, looks0, dist0 = self.obs.moves, self.obs.observations, getattr(self.obs, "distance", 0)
        ep.begin("parse", "Language Parsing: the question -> the standard pattern")
        reading = choose(self.parser, question, self.map, self.n_best, self.ask_below, self.ask)
        pattern, trace.confidence, trace.asked = reading.pattern, reading.confidence, reading.asked
        perception = None
        if isinstance(pattern.target, Attribute):
            perception = pattern.perception or self.parser.perceive(pattern.target.name, pattern.last_node.name)
            pattern = pattern.with_perception(perception)
        trace.pattern, trace.perception = pattern.to_text(), perception
        for note in reading.notes():
            ep.note(note)
        ep.note(f"{pattern}" + (f"; LLM-based Plan: {pattern.target.name} of a {pattern.last_node.name} "
                                f"is {perception}" if perception else ""))
        try:
            trace.answer, trace.found = self.solve(ep, question, pattern)
        except _OutOfBudget:
            ep.note(f"out of budget ({self.budget} looks)", ok=False)
            trace.answer, trace.found = (f"I ran out of my budget of {self.budget} looks "
                                         f"(searched: {', '.join(trace.searched)})"), False
        trace.moves = self.obs.moves - moves0
        trace.observations = self.obs.observations - looks0
        trace.distance = getattr(self.obs, "distance", 0) - dist0
        return trace

    def solve(self, ep: _Episode, question: str, pattern: Pattern) -> tuple[str, bool]:
        raise NotImplementedError

    @staticmethod
    def _nodes(pattern: Pattern) -> tuple[bool, list]:
        """Whether the target is collective (count, existence: over every match of the last
        step), and the steps to locate: all of them, or all but that last one."""
        target = pattern.target
        collective = isinstance(target, Attribute) and target.name in COLLECTIVE
        return collective, (pattern.steps[:-1] if collective else pattern.steps)


class SequentialPlanner(_Planner):
    """Subgoal by subgoal, with feedback; see the module docstring."""

    name = "sequential"

    def solve(self, ep: _Episode, question: str, pattern: Pattern) -> tuple[str, bool]:
        target = pattern.target
        collective, nodes = self._nodes(pattern)
        resolved, failed = ep.resolve_chain(nodes)
        if failed is not None:
            node, within = failed
            if within is None:
                return not_found(node.name, ep.trace.searched), False
            if collective:  # nothing of the kind in the named place: none to count
                return _collective_answer(target, 0), True
            if node.level <= 3:
                return none_in(node.name, ep.belief.name_of(within)), False
            return not_found(node.name, ep.trace.searched), False
        scope = resolved[-1] if resolved else None
        rule = observation_rule(pattern)
        ep.begin(target.to_text(), f"Rule-based Plan: {rule.describe(pattern)} ({rule.reason}); "
                 f"final question: {simplified_question(pattern)!r}")
        if collective:
            found, complete = ep.collect(pattern.steps[-1], scope, existence=target.name == "existence")
            ep.note(f"{len(found)} {pattern.last_node.name}(s){'' if complete else ' seen before the budget ended'}: "
                    f"{found}", ok=complete)
            return _collective_answer(target, len(found)), complete
        n = resolved[-1]
        if isinstance(target, Query):
            if target.relation is None:
                answer, ok = ep.belief.location(n, target.level)
                ep.note(f"the {ep.belief.name_of(n)} [{n}] is in/on the {answer}" if ok else answer, ok=ok)
                return answer, ok
            ep.look(n)
            answer = ep.belief.related_names(n, target.relation, target.level)
            ep.note(f"{target.relation} the {ep.belief.name_of(n)}: {answer}")
            return answer, True
        attribute = canonical_attribute(target.name)
        if attribute in ep.belief.attrs(n):
            ep.note(f"already observed: {attribute}={ep.belief.attrs(n)[attribute]}")
        else:
            point = self.point(ep, rule, resolved, n)
            ep.look(point)
            if attribute not in ep.belief.attrs(n) and point != n:
                ep.note(f"the {attribute} of the {ep.belief.name_of(n)} is not seen from the {ep.belief.name_of(point)}: "
                        "going closer", ok=False)
                ep.step.ok = True
                ep.look(n)
        answer, ok = ep.attribute_answer(question, pattern, n, attribute)
        ep.note(answer if ok else f"{attribute} not seen", ok=ok)
        return answer, ok

    @staticmethod
    def point(ep: _Episode, rule, resolved: list[str], n: str) -> str:
        if rule.where != "parent":
            return n
        if rule.step is not None and ep.belief.level_of(resolved[rule.step]) >= 2:
            return resolved[rule.step]
        # Nothing named before n (or only a floor): the room that holds n (PATTERNS.md).
        return next((a for a in ep.belief.ancestors(n) if ep.belief.level_of(a) == 2), None) or ep.belief.holder(n) or n


class OneStepPlanner(_Planner):
    """Plans once: the most specific node of the map the pattern names, one look, one answer."""

    name = "one-step"

    def solve(self, ep: _Episode, question: str, pattern: Pattern) -> tuple[str, bool]:
        target = pattern.target
        collective, nodes = self._nodes(pattern)
        known = [n for n in nodes if n.level <= 3]
        ep.begin("plan", "one-shot plan: go to the most specific node of the map the pattern names, look once")
        scope: str | None = None
        for node in known:  # the map only; qualifiers cannot be checked without looking
            cands = self.map.candidates(node.name, node.level, scope)
            if not cands and node.level == 3 and scope is not None and self.map[scope].level == 3:
                near = self.map.neighbours(scope)  # located by its neighbour ("the lamp by the sofa")
                cands = [n for n in self.map.candidates(node.name, node.level) if n.id in near]
            if not cands and scope is not None:  # the named place counts (PATTERNS.md rule 3)
                ep.note(f"no {node.name} in the {ep.belief.name_of(scope)} on the map", ok=False)
                if collective:
                    return _collective_answer(target, 0), True
                return none_in(node.name, ep.belief.name_of(scope)), False
            if not cands:
                ep.note(f"no {node.name} on the map", ok=False)
                return not_found(node.name, []), False
            here = ep.belief.on_map(self.obs.position)
            scope = min(cands, key=lambda c: self.map.distance(here, c.id)).id
        ep.note(f"go to the {ep.belief.name_of(scope)}" if scope else "the pattern names no node of the map: look from here")
        ep.begin(target.to_text(), f"look once; final question: {simplified_question(pattern)!r}")
        view = ep.look(scope)
        last = pattern.last_node
        if collective:
            hits = [o for o in view.objects if o.level == last.level and ep.belief.same_name(o.name, o.kind, last)
                    and ep.belief.counted(o.relation, o.parent, last, scope) and ep.belief.qualifiers(o.id, last.qualifiers)[0] == "match"]
            return _collective_answer(target, len(hits)), True
        if last.level <= 3:
            n = scope
        else:
            cands = [o.id for o in view.objects if o.level == 4 and ep.belief.same_name(o.name, o.kind, last)]
            if not cands:
                ep.note(f"no {last.name} in view", ok=False)
                return not_found(last.name, ep.trace.searched), False
            n = max(cands, key=lambda c: ep.belief.qualifiers(c, last.qualifiers)[1])
        if isinstance(target, Query):
            if target.relation is None:
                return ep.belief.location(n, target.level)
            return ep.belief.related_names(n, target.relation, target.level), True
        answer, ok = ep.attribute_answer(question, pattern, n, target.name)
        ep.note(answer, ok=ok)
        return answer, ok


PLANNERS = {SequentialPlanner.name: SequentialPlanner, OneStepPlanner.name: OneStepPlanner}


def run_question(scene: SceneGraph, question: str, parser: Parser, planner: str = "sequential", seed: int = 0,
                 visibility: float | None = None, budget: int = DEFAULT_BUDGET, **reading) -> Trace:
    """Answer one question in a simulated home: the simulator holds ``scene``, the planner its map;
    ``reading``: how the planner picks the reading it acts on (``n_best``, ``ask_below``, ``ask``:
    ``ecqa.planner.reading.choose``)."""

    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r}; known: {sorted(PLANNERS)}")
    sim = SimulatedHome(scene, seed=seed, visibility=DEFAULT_VISIBILITY if visibility is None else visibility)
    return PLANNERS[planner](scene.known(), sim, parser, budget, **reading).run(question)
