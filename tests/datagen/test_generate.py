"""The dataset generator end to end: files, splits, determinism, bad input."""

from __future__ import annotations

import json
import random
import re
import subprocess
import sys
from pathlib import Path

import pytest

from ecqa.config import ConfigError
from ecqa.datagen.families import FAMILIES
from ecqa.datagen.generate import PARSE_SPLITS, generate, heldout_household_nouns, load_data_config, stats
from ecqa.datagen.noise import NoiseRates, add_noise
from ecqa.home import HOME_FORMAT
from ecqa.io import OutputExistsError, read_jsonl
from ecqa.lexicon import load_lexicon
from ecqa.pattern import from_json, parse
from ecqa.prompts import normalize_question
from ecqa.words import default_speller

REPO = Path(__file__).resolve().parents[2]
CONFIG = REPO / "configs" / "data" / "ecqa.yaml"
# 600 held-out phrasings: floor_attribute, held out to two frames and in half the homes, is about
# one question in 130 there, so 400 missed it (0 of an expected 3) once the 29th family came in
SMALL = ["homes.train=40", "homes.val=6", "homes.test=8", "questions.train=3000", "questions.val=300",
         "questions.test=400", "questions.test_unseen_phrasing=600", "questions.test_unseen_vocab=400",
         "perception.train=500", "perception.val=50", "perception.test=80", "perception.test_unseen=80"]
FIELDS = ["id", "question", "pattern", "pattern_json", "perception", "family", "group", "split", "scene_id",
          "answer", "template"]


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("data") / "small"
    generate(load_data_config(CONFIG, SMALL), out, progress=False)
    return out


def rows(d: Path, split: str) -> list[dict]:
    return read_jsonl(d / f"{split}.jsonl")


def test_every_family_has_five_phrasings_and_held_out_ones():
    for fam in FAMILIES.values():
        seen, held = fam.frames
        assert seen >= 5 and held >= 1, fam.name


@pytest.mark.slow
def test_files_and_records(small):
    for split in PARSE_SPLITS:
        data = rows(small, split)
        assert data, split
        for r in data:
            assert list(r) == FIELDS
            assert r["split"] == split
            p = parse(r["pattern"])
            assert from_json(r["pattern_json"]) == p.with_perception(r["perception"])
            assert p.to_text() == r["pattern"]
            assert (small / "homes" / f"{r['scene_id']}.json").exists()
            assert r["answer"]
    manifest = json.loads((small / "manifest.json").read_text())
    assert manifest["counts"]["train"] == 3000


def test_perception_labels_follow_the_lexicon(small):
    lex = load_lexicon()
    for r in rows(small, "test"):
        target = r["pattern_json"]["target"]
        if target["kind"] == "attribute":
            assert r["perception"] == lex.perception[target["name"]]
        else:
            assert r["perception"] is None


def test_no_question_in_two_splits(small):
    owner: dict[str, str] = {}
    for split in PARSE_SPLITS:
        for r in rows(small, split):
            assert owner.setdefault(r["question"], split) == split, r["question"]


def test_every_family_in_train_and_test(small):
    for split in ("train", "test", "test_unseen_phrasing"):
        assert {r["family"] for r in rows(small, split)} == set(FAMILIES), split


def test_held_out_phrasings_never_in_train(small):
    train_templates = {r["template"] for r in rows(small, "train")}
    held = {r["template"] for r in rows(small, "test_unseen_phrasing")}
    assert held and not (held & train_templates)
    # hw: a where frame asked of a big thing; whereh: a where-test (the existence of a thing at a place)
    assert all(re.search(r"/(yn|where)?hw?\d+$", t) for t in held)


def test_held_out_vocabulary_only_in_its_split(small):
    cfg = load_data_config(CONFIG)
    household = heldout_household_nouns(load_lexicon(), cfg.questions.heldout_household)
    assert len(household) > 50  # a tenth of the household kinds, every noun of each
    heldout = set(cfg.questions.heldout_vocab) | set(household)
    # a word of its own: "fridge-freezers" says no "freezer"
    words = re.compile(r"(?<![\w'-])(" + "|".join(sorted(heldout)) + r")s?(?![\w'-])")
    for split in ("train", "val", "test", "test_unseen_phrasing"):
        for r in rows(small, split):
            names = {s["name"] for s in r["pattern_json"]["steps"]}
            assert not names & heldout, (split, r["question"])
            assert not words.search(r["question"].lower()), (split, r["question"])
    vocab = rows(small, "test_unseen_vocab")
    assert all({s["name"] for s in r["pattern_json"]["steps"]} & heldout for r in vocab)


def test_homes_are_well_formed(small):
    for path in sorted((small / "homes").glob("*.json"))[:20]:
        home = json.loads(path.read_text())
        assert home["format"] == HOME_FORMAT
        nodes = {n["id"]: n for n in home["nodes"]}
        floors = [n for n in nodes.values() if n["level"] == 1]
        rooms = [n for n in nodes.values() if n["level"] == 2]
        assert 1 <= len(floors) <= 2 and 1 <= len(rooms) <= 9
        for n in nodes.values():
            assert n["known"] == (n["level"] < 4)
            if n["parent"] is None:
                assert n["level"] == 1
                continue
            # (parent level, child level) -> how the child may sit there
            allowed = {(1, 2): {"in"}, (2, 3): {"in"}, (3, 3): {"part of"}, (3, 4): {"on", "in", "under"},
                       (4, 4): {"held by"}, (2, 4): {"in"}}
            assert n["relation"] in allowed[(nodes[n["parent"]]["level"], n["level"])], n
        for rel in home["relations"]:
            assert rel["subject"] in nodes and rel["object"] in nodes


def test_perception_task_splits(small):
    cfg = load_data_config(CONFIG)
    held_a, held_o = set(cfg.perception.heldout_attributes), set(cfg.perception.heldout_objects)
    lex = load_lexicon()
    train = read_jsonl(small / "perception" / "train.jsonl")
    unseen = read_jsonl(small / "perception" / "test_unseen.jsonl")
    assert train and unseen
    assert all(r["attribute"] not in held_a and r["object"] not in held_o for r in train)
    assert all(r["attribute"] in held_a or r["object"] in held_o for r in unseen)
    assert all(r["perception"] == lex.perception[r["attribute"]] for r in train + unseen)
    outside_table = {"material", "color", "size", "shape", "count", "existence", "position", "height", "length",
                     "texture", "state", "text", "title", "brand", "label", "writing", "number shown", "time shown",
                     "activity", "expression", "contents", "pattern"}
    assert len({r["attribute"] for r in train} - outside_table) >= 20


@pytest.mark.slow
def test_same_seed_same_bytes(tmp_path, small):
    again = tmp_path / "again"
    generate(load_data_config(CONFIG, SMALL), again, progress=False)
    for path in sorted(small.rglob("*")):
        if path.is_file():
            assert (again / path.relative_to(small)).read_bytes() == path.read_bytes(), path
    other = tmp_path / "other"
    generate(load_data_config(CONFIG, [*SMALL, "seed=1"]), other, progress=False)
    assert (other / "train.jsonl").read_bytes() != (small / "train.jsonl").read_bytes()


def test_loads_with_datasets(small):
    from datasets import load_dataset

    ds = load_dataset("json", data_files={s: str(small / f"{s}.jsonl") for s in PARSE_SPLITS})
    assert ds["train"].num_rows == 3000
    assert set(FIELDS) <= set(ds["train"].column_names)


def test_stats(small):
    result = stats(small)
    assert result["totals"]["train"] == 3000
    assert sum(result["counts"]["test"].values()) == 400


def test_default_config_size(dataset_dir):
    """At least 20,000 training questions (the dataset every training test reads: the default
    config, generated once per run)."""
    manifest = json.loads((dataset_dir / "manifest.json").read_text())
    assert manifest["counts"]["train"] >= 20_000
    assert all(manifest["counts"][s] > 0 for s in PARSE_SPLITS)


@pytest.mark.parametrize("override,message", [
    ("homes.room_types=[kitchen, ballroom]", "unknown room 'ballroom'"),
    ("questions.families={eqa_color: 1, eqa_colour: 1}", "unknown family 'eqa_colour'"),
    ("questions.train=-5", "cannot be negative"),
    ("homes.rooms=[5, 2]", "homes.rooms"),
    ("questions.noise.typo=1.5", "noise.typo"),
    ("questions.heldout_vocab=[sofa, flibbertigibbet]", "flibbertigibbet"),
    ("questions.trian=10", "unknown key(s) ['trian']"),
    ("homes.train=ten", "homes.train: expected an integer"),
])
def test_bad_config_is_a_clear_error(override, message):
    with pytest.raises(ConfigError) as info:
        load_data_config(CONFIG, [override])
    assert message in str(info.value)
    assert str(CONFIG) in str(info.value)


def test_unknown_key_in_file_names_key_and_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("seed: 1\nhomes:\n  train: 3\n  bedrooms: 2\n")
    with pytest.raises(ConfigError) as info:
        load_data_config(bad)
    assert "bad.yaml" in str(info.value) and "bedrooms" in str(info.value)


def test_non_empty_output_is_not_overwritten(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("precious")
    with pytest.raises(OutputExistsError):
        generate(load_data_config(CONFIG, SMALL), out, progress=False)
    assert (out / "keep.txt").read_text() == "precious"
    assert not list(tmp_path.glob(".out.*"))  # no temporary left behind


@pytest.mark.slow
def test_cli_generate_and_errors(tmp_path):
    out = tmp_path / "cli"
    run = [sys.executable, "-m", "ecqa", "data", "generate", "--config", str(CONFIG), "--out", str(out), "--quiet",
           *SMALL]
    done = subprocess.run(run, capture_output=True, text=True, cwd=REPO)
    assert done.returncode == 0, done.stderr
    again = subprocess.run(run, capture_output=True, text=True, cwd=REPO)
    assert again.returncode == 2 and "--force" in again.stderr
    bad = subprocess.run([*run, "--force", "questions.families={nope: 1}"], capture_output=True, text=True, cwd=REPO)
    assert bad.returncode == 2 and "unknown family 'nope'" in bad.stderr
    assert (out / "train.jsonl").exists()  # the failed run left the good output alone
    st = subprocess.run([sys.executable, "-m", "ecqa", "data", "stats", str(out)], capture_output=True, text=True,
                        cwd=REPO)
    assert st.returncode == 0 and "eqa_color" in st.stdout and "total" in st.stdout


def test_drawers_shelves_and_steps_have_places_and_hold_things(small):
    """A whole's several drawers, shelves or steps stand one above another, each with its place
    (rank, and position where it has one), and things are in or on them; questions name them by
    their place, after the whole or without it ("the tin on the top shelf in the pantry")."""
    lex = load_lexicon()
    held = places = 0
    for path in sorted((small / "homes").glob("*.json")):
        nodes = {n["id"]: n for n in json.loads(path.read_text())["nodes"]}
        for n in nodes.values():
            part = lex.parts.get(n["kind"]) if n["relation"] == "part of" else None
            if part is None or part.stack is None:
                continue
            alike = [m for m in nodes.values() if m["parent"] == n["parent"] and m["kind"] == n["kind"]]
            ranks = [m["attributes"].get("rank") for m in alike]
            assert (len(alike) > 1) == ("rank" in n["attributes"]), n
            if len(alike) > 1:
                places += 1
                assert len(set(ranks)) == len(alike), alike  # each its own place
                positions = [m["attributes"].get("position") for m in alike]
                assert positions.count("top") == 1 and positions.count("bottom") == 1, alike
            inside = [m for m in nodes.values() if m["parent"] == n["id"]]
            assert all(m["level"] == 4 and m["relation"] in part.holds for m in inside), inside
            held += len(inside)
    assert places > 50 and held > 50, (places, held)
    train = rows(small, "train")
    said = [r for r in train if re.search(r"V3 (drawer|shelf|step) \((top|bottom|middle|first|second|third|fourth)",
                                          r["pattern"])]
    assert len(said) > 0.01 * len(train), len(said)
    for r in said:
        for place in re.findall(r"V3 (?:drawer|shelf|step) \((\w+)", r["pattern"]):
            assert place in normalize_question(r["question"]), r  # the question's own word (rule 5), typos mended
    assert any(re.search(r"V3 (drawer|shelf|step) \([^)]*\) > V4 \? \((in|on)\)", r["pattern"]) for r in said)
    assert any(re.match(r"V2 [a-z ]+ > V3 (drawer|shelf|step) \(", r["pattern"]) for r in said)  # no whole said


def _home(d: Path, scene_id: str) -> dict:
    return json.loads((d / "homes" / f"{scene_id}.json").read_text())


def test_whole_home_counts_and_existence_are_answered_from_the_home(small):
    """"Do we have an extension lead anywhere?", "How many chairs do we have?": the whole home,
    which no node names, so the pattern is the thing and its target (rule 3), and the answer
    counts every one of its kind in the home."""
    lex = load_lexicon()
    whole = [r for r in rows(small, "train") if re.fullmatch(r"V[34] [^>]+ > A (count|existence)", r["pattern"])]
    assert len(whole) > 40, len(whole)
    assert {r["pattern"].rsplit(" ", 1)[1] for r in whole} == {"count", "existence"}
    answers = set()
    for r in whole:
        assert "  " not in r["question"] and not re.search(r"\b(are|of) *[?.]|are (altogether|in total)", r["question"]), r
        node = r["pattern_json"]["steps"][0]
        found = lex.kind_of(node["name"])
        assert found is not None, r
        nodes = _home(small, r["scene_id"])["nodes"]
        same = [n for n in nodes if n["kind"] == found[1] and n["relation"] not in ("held by", "part of")
                and all(q in n["attributes"].values() for q in node["qualifiers"])]
        if r["pattern"].endswith("count"):
            assert r["answer"] == str(len(same)), r
        else:
            assert r["answer"] == ("yes" if same else "no"), r
        answers.add(r["answer"])
    assert {"yes", "no"} <= answers


def test_a_room_on_two_storeys_is_told_apart_by_its_storey(small):
    """"the upstairs bathroom", "the bedroom downstairs": a room whose kind the home has on another
    storey is named with its storey (V1 before V2), often as a modifier before the room word."""
    lex = load_lexicon()
    modifier = told = 0
    for r in rows(small, "train"):
        steps = r["pattern_json"]["steps"]
        rooms = [s for s in steps if s["level"] == 2]
        if not rooms or (lex.kind_of(rooms[0]["name"]) or ("", ""))[0] != "rooms":
            continue
        nodes = _home(small, r["scene_id"])["nodes"]
        kind = lex.kind_of(rooms[0]["name"])[1]
        by_id = {n["id"]: n for n in nodes}
        storeys = {n["parent"] for n in nodes if n["kind"] == kind and by_id[n["parent"]]["level"] == 1}
        if len(storeys) < 2:
            continue
        assert steps[0]["level"] == 1, r  # without its storey the room says nothing
        told += 1
        q = normalize_question(r["question"])
        modifier += f"{steps[0]['name']} {rooms[0]['name']}" in q
    assert told >= 8 and modifier > 0.2 * told, (told, modifier)


def test_what_a_person_wears_is_a_node_of_its_own(small):
    """"What colour jumper is the man by the door wearing?" -> ... > V4 man > V4 jumper > A colour:
    the garment is said in the question, of the kind the person's clothing names, and the answer
    is that clothing's colour."""
    lex = load_lexicon()
    worn = [r for r in rows(small, "train") if r["family"] == "person_worn"]
    assert len(worn) > 10, len(worn)
    for r in worn:
        *_, person, garment = r["pattern_json"]["steps"]
        assert person["level"] == 4 and (lex.kind_of(person["name"]) or ("", ""))[0] == "beings", r
        assert garment["level"] == 4 and garment["name"] in normalize_question(r["question"]), r
        assert re.search(r"> A colou?r$", r["pattern"]), r
        who, what = lex.kind_of(person["name"])[1], lex.kind_of(garment["name"])[1]
        wearers = [n for n in _home(small, r["scene_id"])["nodes"] if n["kind"] == who
                   and lex.worn(n["attributes"].get("clothing", "")) == (r["answer"], what)]
        assert wearers, r  # someone of that kind wears a garment of that kind in that colour


def test_a_room_word_modifies_a_big_thing_anywhere_in_the_chain(small):
    """"the label on the bottle in the bathroom cabinet" -> V2 bathroom > V3 cabinet > V4 bottle:
    the room said as a modifier of a big thing that is not the target's node too (rule 4), and
    that big thing stands in that room in the home."""
    lex = load_lexicon()
    further_up = 0
    for r in rows(small, "train"):
        steps = r["pattern_json"]["steps"]
        q = normalize_question(r["question"])
        for i, (room, big) in enumerate(zip(steps, steps[1:])):
            if room["level"] == 2 and big["level"] == 3 and i + 2 < len(steps) and \
                    re.search(rf"\bthe (\w+ )?{room['name']} {big['name']}s?\b", q):
                nodes = {n["id"]: n for n in _home(small, r["scene_id"])["nodes"]}
                room_kind, big_kind = lex.kind_of(room["name"])[1], lex.kind_of(big["name"])[1]
                assert any(n["kind"] == big_kind and nodes[n["parent"]]["kind"] == room_kind
                           for n in nodes.values() if n["level"] == 3 and n["parent"] in nodes), r
                further_up += 1
    assert further_up >= 20, further_up


def test_a_part_with_its_look_is_a_qualifier_of_the_whole(small):
    """"the dresser with the brass knobs" -> V3 dresser (brass knobs): the part is no node of its
    own (rule 5), its look is one the lexicon gives that part, and the whole has such parts."""
    lex = load_lexicon()
    part_nouns = {n: k for k, part in lex.parts.items() for noun in part.nouns for n in (noun.singular, noun.plural)}
    found = 0
    for r in rows(small, "train"):
        for s in r["pattern_json"]["steps"]:
            for qual in s["qualifiers"]:
                words = qual.split()
                tail = next((" ".join(words[i:]) for i in range(1, len(words)) if " ".join(words[i:]) in part_nouns), None)
                if s["level"] != 3 or tail is None or f"with the {qual}" not in normalize_question(r["question"]):
                    continue
                part = part_nouns[tail]
                american = {b: a for a, b in lex.spellings.items()}  # "grey" is said for "gray"
                look = " ".join(american.get(w, w) for w in words[: len(words) - len(tail.split())])
                assert any(look in vals for vals in lex.parts[part].attributes.values()), r
                whole = lex.kind_of(s["name"])
                assert whole and part in getattr(lex, whole[0])[whole[1]].parts, r
                found += 1
    assert found >= 5, found


def test_what_a_note_or_a_label_says_is_asked_with_little_context(small):
    """tpl_text: "What does the note on the fridge say?" -> V3 fridge > V4 note > A writing, a
    close look (PATTERNS.md's table), answered from the home."""
    text = [r for r in rows(small, "train") if r["family"] == "tpl_text"]
    assert len(text) > 50, len(text)
    attrs = {r["pattern"].rsplit("> A ", 1)[1] for r in text}
    assert {"writing", "title", "label"} <= attrs, attrs
    assert all(r["perception"] == "close" and len(r["pattern_json"]["steps"]) <= 4 for r in text)
    assert any(re.search(r"\bsay\b", r["question"].lower()) for r in text)


def test_typos_hit_short_words_and_come_in_pairs():
    """"how mnay beds", "is the bak door lockd": four-letter words take typos too, and a typed
    question sometimes has two; every one is a misspelling the speller takes back."""
    only_typos = NoiseRates(british=0, chat=0, remark=0, contraction=0, typo=1, politeness=0, punctuation=0,
                            lowercase=0, uppercase=0)
    q = "how many beds does the back room have near the blue door"
    rng = random.Random(0)
    outs = [add_noise(q, rng, only_typos, held=False) for _ in range(200)]
    changed = [[(a, b) for a, b in zip(q.split(), o.split()) if a != b] for o in outs]
    assert any(len(c) == 2 for c in changed) and any(len(c) == 1 for c in changed)
    assert any(a == "many" for c in changed for a, _ in c)
    assert all(default_speller().word(b) == a for c in changed for a, b in c)


def test_what_is_under_any_furniture_is_asked_and_answered_from_the_home(small):
    """"what's under the sofa?" -> V3 sofa > V3 ? (under), asked of furniture that holds nothing
    under it too: the answer is what the home puts there, "nothing" when it puts nothing; and a
    person's pose after "who" takes its verb ("the man who's sitting", never "who sitting")."""
    under = [r for r in rows(small, "train") if r["pattern"].endswith("V3 ? (under)")]
    assert len(under) >= 20, len(under)
    assert any(r["answer"] == "nothing" for r in under) and any(r["answer"] != "nothing" for r in under)
    assert not [r for r in rows(small, "train")
                if re.search(r"\bwho (sitting|standing|lying|sleeping|kneeling|crawling)\b", r["question"].lower())]
