"""The pattern language: spec examples, invalid strings, properties, and the grammars."""

from __future__ import annotations

import json
import re
from pathlib import Path

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecqa.pattern import (
    LEVELS,
    RELATIONS,
    Attribute,
    Node,
    Pattern,
    PatternError,
    Query,
    from_json,
    gbnf,
    is_valid,
    json_schema,
    parse,
    regex,
)

SPEC = Path(__file__).resolve().parents[1] / "docs" / "PATTERNS.md"
REGEX = re.compile(regex())
SCHEMA = jsonschema.Draft202012Validator(json_schema())


def spec_examples() -> list[tuple[str, str]]:
    """(question, pattern) rows of the spec's Examples table."""
    rows = []
    for line in SPEC.read_text().splitlines():
        m = re.match(r"\| (.+?\?) \| `(.+?)` \|", line)
        if m:
            rows.append((m.group(1), m.group(2)))
    return rows


def test_spec_has_examples():
    assert len(spec_examples()) >= 20


@pytest.mark.parametrize("question,text", spec_examples())
def test_spec_examples_round_trip(question, text):
    p = parse(text)
    assert p.to_text() == text
    assert from_json(p.to_json()) == p
    assert from_json(json.dumps(p.to_json())) == p
    assert REGEX.fullmatch(text)
    SCHEMA.validate(p.to_json())


def test_spec_json_example():
    obj = {"steps": [{"level": 2, "name": "living room", "qualifiers": []},
                     {"level": 3, "name": "table", "qualifiers": []},
                     {"level": 4, "name": "book", "qualifiers": ["open"]}],
           "target": {"kind": "attribute", "name": "title", "perception": "close"}}
    p = from_json(obj)
    assert p.to_text() == "V2 living room > V3 table > V4 book (open) > A title"
    assert p.perception == "close"
    assert p.to_json() == obj
    # Text carries no perception; the JSON form says it once the model has.
    assert parse(p.to_text()).perception is None
    assert parse(p.to_text()).with_perception("close") == p


def test_query_json_form():
    assert parse("V2 kitchen > V3 counter > V4 ? (on)").to_json()["target"] == {"kind": "query", "level": 4, "relation": "on"}
    assert parse("V3 piano > V2 ?").to_json()["target"] == {"kind": "query", "level": 2, "relation": None}


# (text, position of the first offending character, rule)
INVALID = [
    ("", 0, "grammar"),
    (" ", 0, "grammar"),
    ("V3 table", 8, "rule 1"),  # no target
    ("A color", 0, "rule 1"),  # target without a node
    ("V2 ?", 0, "rule 1"),
    ("V3 table > A color > V2 ?", 18, "rule 1"),  # target not last
    ("V3 piano > V2 ? > V3 sofa > A color", 15, "rule 1"),
    ("V3 table > V2 kitchen > A color", 11, "rule 2"),  # levels decrease
    ("V4 book > V3 table > A color", 10, "rule 2"),
    ("V2 kitchen > V1 upstairs > V3 ?", 13, "rule 2"),
    # A location query that is not coarser: the text could still become "V3 ? (relation)",
    # so it is reported as cut off at its end.
    ("V2 kitchen > V3 ?", 17, "grammar"),
    ("V3 piano > V3 ?", 15, "grammar"),
    ("V4 cup > V4 ?", 13, "grammar"),
    ("V4 cup > V4 ? > A color", 14, "grammar"),
    ("V4 cup > V3 ? (on)", 9, "rule 2"),  # relation query coarser than its anchor
    ("V3 bed > V2 ? (next to)", 9, "rule 2"),
    ("V3 Table > A color", 3, "grammar"),  # uppercase
    ("v3 table > A color", 0, "grammar"),
    ("V3 table > a color", 11, "grammar"),
    ("V3 table > A Color", 13, "grammar"),
    ("V3 table>A color", 8, "grammar"),  # spacing
    ("V3 table >A color", 10, "grammar"),
    ("V3 table  > A color", 9, "grammar"),
    ("V3  table > A color", 3, "grammar"),
    (" V3 table > A color", 0, "grammar"),
    ("V3 table > A color ", 19, "grammar"),
    ("V3 living  room > A color", 10, "grammar"),
    ("V3 table > A  color", 13, "grammar"),
    ("V3table > A color", 2, "grammar"),
    ("V5 table > A color", 1, "grammar"),  # no such level
    ("V0 table > A color", 1, "grammar"),
    ("V table > A color", 1, "grammar"),
    ("X3 table > A color", 0, "grammar"),
    ("V3 tablé > A color", 7, "grammar"),  # unicode
    ("V3 table > A cölor", 14, "grammar"),
    ("V3 ｔable > A color", 3, "grammar"),
    ("V3 table\n > A color", 8, "grammar"),  # control characters
    ("V3 table\t> A color", 8, "grammar"),
    ("V3 table > A color\x00", 18, "grammar"),
    ("V3 table () > A color", 10, "grammar"),  # empty qualifiers
    ("V3 table (red > A color", 13, "grammar"),
    ("V3 table (red,blue) > A color", 13, "grammar"),
    ("V3 table (red , blue) > A color", 13, "grammar"),
    ("V3 table(red) > A color", 8, "grammar"),
    ("V3 table > V4 ? (onto)", 17, "grammar"),  # unknown relation
    ("V3 table > V4 ? on", 16, "grammar"),
    ("V3 table > V4 ? (On)", 17, "grammar"),
    ("V3 table > V4 ?(on)", 15, "grammar"),
    ("V3 table > A color (red)", 18, "grammar"),  # attributes take no qualifiers
    ("V3 table > V4 ? (on) > A color", 20, "rule 1"),
    ("V3 -table > A color", 3, "grammar"),  # a word starts with a letter or digit
    ("V3 'table > A color", 3, "grammar"),
    ("V3 table? > A color", 8, "grammar"),
    ("V3 table, chair > A color", 8, "grammar"),
    ("V3 ta>ble > A color", 5, "grammar"),
    ("V3 table > A", 12, "grammar"),
    ("V3 table >", 10, "grammar"),
    ("V3 table > ", 11, "grammar"),
    ("V3 table > A color" + " x" * 5000 + " X", 10_018, "grammar"),  # 10 kB, wrong at its end
    ("x" * 10_000, 0, "grammar"),
]


def test_at_least_forty_invalid_strings():
    assert len(INVALID) >= 40


@pytest.mark.parametrize("text,position,rule", INVALID)
def test_invalid_rejected_with_position(text, position, rule):
    with pytest.raises(PatternError) as info:
        parse(text)
    err = info.value
    assert (err.position, err.rule) == (position, rule), str(err)
    assert f"column {position + 1}" in str(err)
    assert not REGEX.fullmatch(text)


def test_error_message_points_at_the_offence():
    with pytest.raises(PatternError) as info:
        parse("V3 table > V2 kitchen > A color")
    msg = str(info.value)
    assert "rule 2" in msg and "V2 node after a V3 node" in msg
    assert msg.splitlines()[2].index("^") == 2 + 11


def test_long_valid_pattern_parses():
    text = "V3 table > A color" + " x" * 5000
    assert parse(text).target.name.startswith("color x x")
    assert REGEX.fullmatch(text)


def test_cut_off_text_is_incomplete_not_wrong():
    full = "V2 living room > V3 sofa > V4 person (black shirt, sitting) > V4 phone > A color"
    for i in range(len(full)):
        try:
            parse(full[:i])  # "... > A c" is itself a pattern
        except PatternError as e:
            assert e.incomplete, (full[:i], str(e))
    for bad in ("V3 table > V2 kitchen", "V3 Table", "V3 table > A color > "):
        with pytest.raises(PatternError) as info:
            parse(bad)
        assert not info.value.incomplete


def test_constructed_patterns_follow_the_rules():
    with pytest.raises(PatternError):
        Pattern((Node(3, "table"), Node(2, "kitchen")), Attribute("color"))
    with pytest.raises(PatternError):
        Pattern((), Attribute("color"))
    with pytest.raises(PatternError):
        Pattern((Node(3, "Table"),), Attribute("color"))


@pytest.mark.parametrize("obj,where", [
    ({}, "$"),
    ([], "$"),
    ({"steps": [], "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps"),
    ({"steps": [{"level": 3, "name": "table"}], "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps[0]"),
    ({"steps": [{"level": 5, "name": "table", "qualifiers": []}], "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps[0].level"),
    ({"steps": [{"level": True, "name": "table", "qualifiers": []}], "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps[0].level"),
    ({"steps": [{"level": 3, "name": "Table", "qualifiers": []}], "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps[0].name"),
    ({"steps": [{"level": 3, "name": "table > V2 ?", "qualifiers": []}], "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps[0].name"),
    ({"steps": [{"level": 3, "name": "table", "qualifiers": ["red", 1]}], "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps[0].qualifiers[1]"),
    ({"steps": [{"level": 3, "name": "table", "qualifiers": []}], "target": {"kind": "attribute", "name": "color", "perception": "far"}}, "target.perception"),
    ({"steps": [{"level": 3, "name": "table", "qualifiers": []}], "target": {"kind": "query", "level": 4, "relation": "onto"}}, "target.relation"),
    ({"steps": [{"level": 3, "name": "table", "qualifiers": []}], "target": {"kind": "query", "level": 3, "relation": None}}, "target"),
    ({"steps": [{"level": 3, "name": "table", "qualifiers": []}, {"level": 2, "name": "kitchen", "qualifiers": []}],
      "target": {"kind": "attribute", "name": "color", "perception": None}}, "steps[1]"),
    ({"steps": [{"level": 3, "name": "table", "qualifiers": []}], "target": {"kind": "thing"}}, "target"),
])
def test_invalid_json_names_the_field(obj, where):
    with pytest.raises(PatternError) as info:
        from_json(obj)
    assert info.value.where == where, str(info.value)


# ---------------------------------------------------------------------------------------
# Property tests
# ---------------------------------------------------------------------------------------
word = st.from_regex(r"[a-z0-9][a-z0-9'-]{0,7}", fullmatch=True)
phrase = st.lists(word, min_size=1, max_size=3).map(" ".join)


@st.composite
def patterns(draw) -> Pattern:
    levels = sorted(draw(st.lists(st.sampled_from(LEVELS), min_size=1, max_size=6)))
    steps = tuple(Node(lv, draw(phrase), tuple(draw(st.lists(phrase, max_size=3)))) for lv in levels)
    last = levels[-1]
    options = [Attribute(draw(phrase), draw(st.sampled_from(["remote", "close", None])))]
    options += [Query(lv, None) for lv in LEVELS if lv < last]
    options += [Query(lv, draw(st.sampled_from(RELATIONS))) for lv in LEVELS if lv >= last]
    return Pattern(steps, draw(st.sampled_from(options)))


@pytest.mark.slow
@given(patterns())
@settings(max_examples=400)
def test_random_patterns_round_trip(p):
    text = p.to_text()
    assert parse(text) == p.with_perception(None)
    assert from_json(p.to_json()) == p
    assert REGEX.fullmatch(text)
    SCHEMA.validate(p.to_json())


MUTATION_CHARS = "abz09 >()?,'-VA1234\n\té"


@st.composite
def mutated(draw) -> str:
    text = draw(patterns()).to_text()
    for _ in range(draw(st.integers(1, 3))):
        i = draw(st.integers(0, len(text)))
        op = draw(st.sampled_from(["insert", "delete", "replace", "swap_steps", "cut"]))
        ch = draw(st.sampled_from(MUTATION_CHARS))
        if op == "insert":
            text = text[:i] + ch + text[i:]
        elif op == "delete":
            text = text[:i] + text[i + 1:]
        elif op == "replace":
            text = text[:i] + ch + text[i + 1:]
        elif op == "swap_steps":
            parts = text.split(" > ")
            draw(st.randoms()).shuffle(parts)
            text = " > ".join(parts)
        else:
            text = text[:i]
    return text


@pytest.mark.slow
@given(mutated())
@settings(max_examples=1000, suppress_health_check=[HealthCheck.too_slow])
def test_regex_accepts_exactly_what_the_parser_accepts(text):
    assert bool(REGEX.fullmatch(text)) == is_valid(text), text


def _mutate_json(obj, rnd):
    obj = json.loads(json.dumps(obj))
    choice = rnd.randrange(10)
    step = rnd.choice(obj["steps"])
    if choice == 0:
        step["level"] = rnd.choice([0, 1, 2, 3, 4, 5, 2.0, 2.5, "3", None, True])
    elif choice == 1:
        step["name"] = rnd.choice(["", "Table", "two  spaces", "ok name", "x>y", 3, "tab\n", " lead"])
    elif choice == 2:
        step["qualifiers"] = rnd.choice([[], ["red"], ["Red"], "red", [1], ["a b", "c"]])
    elif choice == 3:
        step[rnd.choice(["extra", "name"])] = "x"
        step.pop(rnd.choice(["level", "qualifiers", "extra"]), None)
    elif choice == 4:
        rnd.shuffle(obj["steps"])
    elif choice == 5:
        obj["target"] = rnd.choice([
            {"kind": "query", "level": rnd.choice([1, 2, 3, 4, 5]), "relation": rnd.choice([None, "on", "onto", "next to"])},
            {"kind": "attribute", "name": rnd.choice(["color", "Color", ""]), "perception": rnd.choice(["remote", "far", None])},
            {"kind": "attribute", "name": "color"},
            {"kind": "other"},
        ])
    elif choice == 6:
        obj["steps"] = []
    elif choice == 7:
        obj[rnd.choice(["extra", "steps"])] = rnd.choice([None, [], "x"])
    elif choice == 8:
        obj.pop(rnd.choice(["steps", "target"]))
    else:
        step["level"] = rnd.choice(LEVELS)
    return obj


@pytest.mark.slow
@given(patterns(), st.randoms(use_true_random=False))
@settings(max_examples=500, suppress_health_check=[HealthCheck.too_slow])
def test_json_schema_accepts_what_the_parser_accepts(p, rnd):
    """The schema states every single-step rule; ordering across steps (rule 2) is beyond JSON
    Schema, so there and only there may the schema accept what from_json rejects."""
    obj = _mutate_json(p.to_json(), rnd)
    schema_ok = SCHEMA.is_valid(obj)
    try:
        from_json(obj)
        parser_ok, rule = True, None
    except PatternError as e:
        parser_ok, rule = False, e.rule
    if parser_ok:
        assert schema_ok, obj
    elif schema_ok:
        assert rule == "rule 2", (obj, rule)


def test_grammars_come_from_the_same_relations_and_levels():
    g = gbnf()
    for rel in RELATIONS:
        assert json.dumps(rel) in g
    assert json_schema()["$defs"]["query"]["properties"]["relation"]["enum"][:-1] == list(RELATIONS)
    for lv in LEVELS:
        assert f"node{lv} ::=" in g and f"after{lv} ::=" in g


# ---------------------------------------------------------------------------------------
# GBNF under the real llama.cpp sampler
# ---------------------------------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.llama
def test_gbnf_sampling_yields_only_valid_patterns(tiny_random_gguf):
    """Sample a tiny random Qwen2 (real tokenizer) under the GBNF at temperature 1.5.

    A random model never chooses to stop, so the structural tokens (" >", " (", "?", the end
    of turn ...) get a logit bias: the sampler then walks every branch of the grammar, and the
    grammar alone decides what is allowed. Completed samples must parse; samples cut off by
    the token limit must be valid beginnings (the parser calls them incomplete).
    """
    from llama_cpp import Llama, LlamaGrammar

    llm = Llama(str(tiny_random_gguf), n_ctx=256, n_threads=1, verbose=False, seed=0)
    grammar = LlamaGrammar.from_string(gbnf(), verbose=False)
    structural = [" >", " > ", " (", ")", ",", ", ", " ?", "?", "V", " V", "1", "2", "3", "4", "A", " A", " on", " in",
                  " next", " to", " of"]
    bias = {}
    for piece in structural:
        ids = llm.tokenize(piece.encode(), add_bos=False, special=False)
        if len(ids) == 1:
            bias[ids[0]] = 11.0
    bias[llm.token_eos()] = 11.0
    done, cut, targets = [], [], set()
    for seed in range(40):
        out = llm.create_completion("Pattern:", grammar=grammar, temperature=1.5, max_tokens=40, seed=seed,
                                    logit_bias=bias)
        choice = out["choices"][0]
        text = choice["text"]
        if choice["finish_reason"] == "stop":
            p = parse(text)  # raises on any invalid completion
            done.append(text)
            targets.add(type(p.target).__name__ + ("" if not isinstance(p.target, Query) else str(p.target.relation is None)))
        else:
            try:
                parse(text)  # cut off where it happens to be whole ("... > A on"): valid too
            except PatternError as e:
                assert e.incomplete, (text, str(e))
            cut.append(text)
    assert len(done) >= 10, (done, cut)
    assert len(set(done)) == len(done)
    assert "Attribute" in targets and len(targets) >= 2, targets  # attribute and query targets both reached
