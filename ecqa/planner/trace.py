"""What a planner did and answered, step by step: a :class:`Trace` of its subgoals, the plan of each,
the looks it took (:class:`Look`) and the checks of what it saw; JSON both ways, and readable
text (``ecqa ask`` prints it)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any


@dataclass
class Look:
    at: str | None
    at_name: str
    seen: list[str] = field(default_factory=list)
    remembered: bool = False  # this view was taken before, in an earlier step: no move, no new look


@dataclass
class TraceStep:
    subgoal: str
    plan: str
    position: str | None = None  # where the robot stands at the end of the step
    observed: list[Look] = field(default_factory=list)
    check: str = ""
    ok: bool = True


@dataclass
class Trace:
    question: str
    scene_id: str
    planner: str
    pattern: str | None = None
    perception: str | None = None
    confidence: float | None = None  # the parser's, where it gives one (ecqa.planner.reading)
    asked: str | None = None  # the question asked back, if any
    steps: list[TraceStep] = field(default_factory=list)
    answer: str = ""
    found: bool = False  # the answer comes from what was observed (not "I could not find ...")
    searched: list[str] = field(default_factory=list)
    moves: int = 0
    observations: int = 0
    distance: int = 0

    def to_json(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_json(cls, obj: dict[str, Any]) -> Trace:
        steps = [TraceStep(**{**s, "observed": [Look(**o) for o in s["observed"]]}) for s in obj["steps"]]
        return cls(**{**obj, "steps": steps})

    def format(self) -> str:
        """The trace as readable steps."""
        lines = [f"question: {self.question}", f"pattern:  {self.pattern}" +
                 (f"  [{self.perception}]" if self.perception else "") +
                 (f"  (confidence {self.confidence:.2f})" if self.confidence is not None else "")]
        if self.asked:
            lines.append(f"asked:    {self.asked}")
        for i, s in enumerate(self.steps, 1):
            lines.append(f"{i}. {s.subgoal}: {s.plan}")
            for look in s.observed:
                shown = "; ".join(look.seen[:8]) + (f"; ... ({len(look.seen)} in all)" if len(look.seen) > 8 else "")
                how = "remembered view of" if look.remembered else "look at"
                lines.append(f"   {how} {look.at_name}: {shown or 'nothing'}")
            if s.check:
                lines.append(f"   {'ok' if s.ok else 'FAILED'}: {s.check}")
        lines.append(f"moves {self.moves}, looks {self.observations}")
        lines.append(f"answer: {self.answer}")
        return "\n".join(lines)
