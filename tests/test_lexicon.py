"""The lexicon data file: it loads, covers what the generator needs, and its checks bite."""

from __future__ import annotations

import copy
import re
from collections import Counter

import pytest
import yaml
from conftest import REPO

from ecqa.lexicon import (
    HOUSEHOLD_PATH,
    HOUSEHOLD_SOURCES,
    LEXICON_PATH,
    LexiconError,
    add_household,
    load_lexicon,
    parse_lexicon,
)

PHRASE = re.compile(r"[a-z0-9][a-z0-9'-]*( [a-z0-9][a-z0-9'-]*)*")
PATTERN_RELATIONS = {"on", "in", "under", "above", "below", "behind", "in front of", "next to", "near",
                     "left of", "right of"}
# PATTERNS.md, "Attribute-perception class" table.
TABLE_REMOTE = {"color", "size", "shape", "count", "existence", "position", "height", "length"}
TABLE_CLOSE = {"material", "texture", "state", "text", "title", "brand", "label", "writing", "number shown",
               "time shown", "activity", "expression", "contents", "pattern"}


@pytest.fixture(scope="module")
def lex():
    return load_lexicon()


@pytest.fixture(scope="module")
def raw() -> dict:
    with open(LEXICON_PATH, encoding="utf-8") as f:
        return yaml.safe_load(f)


def fresh(raw: dict) -> dict:
    return copy.deepcopy(raw)


# -- it loads, and every noun and value is a pattern phrase -----------------------------------

def test_loads_through_parse_lexicon(raw):
    lex = parse_lexicon(fresh(raw))
    assert lex.rooms and lex.big and lex.items and lex.beings and lex.perception


def test_no_duplicate_mapping_keys():
    """yaml.safe_load keeps the last of two equal keys silently (a host or attribute would vanish)."""

    class Strict(yaml.SafeLoader):
        pass

    def construct_mapping(loader, node, deep=False):
        keys = [loader.construct_object(k, deep=deep) for k, _ in node.value if k.tag != "tag:yaml.org,2002:merge"]
        dups = [k for k, n in Counter(keys).items() if n > 1]
        assert not dups, f"duplicate keys {dups} at line {node.start_mark.line + 1}"
        return yaml.SafeLoader.construct_mapping(loader, node, deep)

    Strict.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct_mapping)
    with open(LEXICON_PATH, encoding="utf-8") as f:
        yaml.load(f, Loader=Strict)  # noqa: S506 - a SafeLoader subclass


def test_no_yaml_booleans_or_stray_scalars(raw):
    """Bare on/off/yes/no would load as booleans and reach the homes as 'True'/'False'."""
    flags, numbers = {"person", "structural", "holdable"}, {"weight", "max", "count"}
    bad = []

    def walk(node, path: tuple):
        if isinstance(node, dict):
            for k, v in node.items():
                if not isinstance(k, str):
                    bad.append((path, k))
                walk(v, (*path, str(k)))
        elif isinstance(node, list):
            for v in node:
                walk(v, path)
        elif isinstance(node, str):
            return
        elif path[-1] in flags:
            if not isinstance(node, bool):
                bad.append((path, node))
        elif path[-1] in numbers or (path[0] == "big" and len(path) == 4 and path[2] == "rooms"):
            if isinstance(node, bool) or not isinstance(node, (int, float)):
                bad.append((path, node))
        else:
            bad.append((path, node))

    walk(raw, ())
    assert not bad, bad[:10]


def test_every_value_is_a_phrase(lex):
    bad = [(pool, v) for pool, vals in lex.values.items() for v in vals if not PHRASE.fullmatch(v)]
    for section in ("parts", "big", "items", "beings"):
        for key, kind in getattr(lex, section).items():
            bad += [(f"{section}.{key}.{a}", v) for a, vals in kind.attributes.items() for v in vals
                    if not PHRASE.fullmatch(v)]
    assert not bad, bad[:10]


def test_times_and_numbers_are_words(lex):
    for pool in ("times", "day_numbers", "thermostat_numbers", "weight_numbers", "oven_temperatures"):
        for v in lex.values[pool]:
            assert not re.search(r"\d|:", v), (pool, v)


def test_kind_keys_are_unique_across_sections(lex):
    """A home node stores only its kind key; the question writer looks it up in every section."""
    keys = Counter(k for s in ("floors", "rooms", "parts", "big", "items", "beings") for k in getattr(lex, s))
    assert not [k for k, n in keys.items() if n > 1]


def test_colors_are_not_materials(lex):
    """"the walnut table" must not leave open whether walnut is its color or its material."""
    for section in ("parts", "big", "items"):
        for key, kind in getattr(lex, section).items():
            both = set(kind.attributes.get("color", ())) & set(kind.attributes.get("material", ()))
            assert not both - {"silver", "gold", "brass", "copper", "bronze"}, (section, key, both)


def test_nouns_never_start_with_a_room_word(lex):
    """PATTERNS.md rule 4: "kitchen cabinets" is room + cabinet, so no kind may be named that way."""
    room_nouns = {form for room in lex.rooms.values() for n in room.nouns for form in (n.singular, n.plural)}
    for section in ("parts", "big", "items", "beings"):
        for key, kind in getattr(lex, section).items():
            for noun in kind.nouns:
                words = noun.singular.split()
                for i in range(1, len(words)):
                    assert " ".join(words[:i]) not in room_nouns, f"{section}.{key}: {noun.singular!r}"


# -- coverage minimums --------------------------------------------------------------------------

def test_floors(lex):
    assert set(lex.floors) == {"ground", "upper", "basement"}
    for noun in ("ground floor", "downstairs", "main floor", "second floor", "upstairs", "upper floor",
                 "basement", "lower level"):
        assert lex.kind_of(noun)[0] == "floors", noun


def test_rooms(lex):
    required = {"living_room", "kitchen", "bedroom", "bathroom", "dining_room", "study", "hallway", "garage",
                "laundry_room", "balcony", "family_room", "closet"}
    assert required <= set(lex.rooms)
    assert lex.rooms["bedroom"].max == 3 and lex.rooms["bathroom"].max == 2
    for key, room in lex.rooms.items():
        assert room.floors and room.weight > 0 and room.max >= 1, key
    for noun, key in [("lounge", "living_room"), ("sitting room", "living_room"), ("office", "study"),
                      ("home office", "study"), ("restroom", "bathroom"), ("washroom", "bathroom"),
                      ("hall", "hallway"), ("corridor", "hallway"), ("utility room", "laundry_room")]:
        assert lex.kind_of(noun) == ("rooms", key), noun


def test_big_kinds(lex):
    assert len(lex.big) >= 45
    required = {"sofa", "armchair", "chair", "table", "coffee_table", "dining_table", "desk", "bed", "nightstand",
                "dresser", "wardrobe", "bookcase", "shelf", "cabinet", "counter", "fridge", "oven", "stove",
                "microwave", "dishwasher", "sink", "toilet", "bathtub", "shower", "mirror", "tv", "tv_stand", "piano",
                "treadmill", "washing_machine", "dryer", "workbench", "bench", "stool", "lamp", "light", "rug",
                "curtain", "fireplace", "radiator", "whiteboard", "window", "door", "wall", "floor", "ceiling",
                "stairs", "chest_of_drawers", "coat_rack", "shoe_rack", "ironing_board", "crib"}
    assert required <= set(lex.big), sorted(required - set(lex.big))
    for noun, key in [("couch", "sofa"), ("couches", "sofa"), ("bedside table", "nightstand"),
                      ("bookshelves", "bookcase"), ("shelves", "shelf"), ("countertop", "counter"),
                      ("refrigerator", "fridge"), ("televisions", "tv"), ("lights", "light"), ("lamps", "lamp"),
                      ("curtains", "curtain"), ("chest of drawers", "chest_of_drawers"),
                      ("chests of drawers", "chest_of_drawers"), ("floor", "floor")]:
        assert lex.kind_of(noun) == ("big", key), noun
    assert lex.big["stairs"].nouns[0].plural_only
    for key, kind in lex.big.items():
        assert kind.rooms and all(w > 0 for w in kind.rooms.values()), key
        assert kind.max >= 1, key


def test_big_fields_follow_the_brief(lex):
    big = lex.big
    assert {k for k, b in big.items() if b.structural} == {"wall", "floor", "ceiling", "window", "door"}
    for key in ("door", "window", "fridge", "oven", "microwave", "dishwasher", "washing_machine", "curtain"):
        assert {"open", "closed"} <= set(big[key].attributes["state"]), key
    for key in ("tv", "lamp", "light", "oven", "stove", "fireplace"):
        assert {"on", "off"} <= set(big[key].attributes["state"]), key
    assert set(big["bed"].attributes["state"]) == {"made", "unmade"}
    for key in ("rug", "curtain", "sofa"):
        assert "pattern" in big[key].attributes, key
    assert set(big["table"].holds) == {"on", "under"}
    assert set(big["cabinet"].holds) == {"in", "on"}
    assert set(big["fridge"].holds) == {"in", "on"}
    assert set(big["bed"].holds) == {"on", "under"}
    assert big["wall"].holds == ("on",) and big["floor"].holds == ("on",) and big["ceiling"].holds == ()
    assert {"drawer", "knob"} <= set(big["dresser"].parts) and "burner" in big["stove"].parts
    assert big["chair"].max == 6 and big["window"].max == 3 and big["stool"].max == 4
    assert big["light"].max == 4 and big["shelf"].max == 3
    # The stairs join storeys above ground only.
    for room in big["stairs"].rooms:
        assert set(lex.rooms[room].floors) <= {"ground", "upper"}, room


def test_every_room_is_furnishable(lex):
    for room in lex.rooms:
        fitting = [k for k, b in lex.big.items() if room in b.rooms]
        assert {"floor", "door"} <= set(fitting), room
        assert sum(1 for k in fitting if not lex.big[k].structural) >= 5, room


def test_items(lex):
    assert len(lex.items) >= 90
    required = {"book", "cup", "phone", "remote", "laptop", "pillow", "cushion", "plant", "vase", "key", "glasses",
                "scissors", "headphones", "clothes", "pants", "wallet", "purse", "bag", "backpack", "bottle",
                "water_bottle", "wine_glass", "plate", "bowl", "fork", "knife", "spoon", "pan", "pot", "kettle",
                "toaster", "blender", "cutting_board", "apple", "banana", "orange", "bread", "towel", "soap",
                "toothbrush", "toothpaste", "shampoo", "hair_dryer", "clock", "watch", "picture_frame", "painting",
                "poster", "candle", "alarm_clock", "magazine", "newspaper", "notebook", "pen", "pencil", "marker",
                "tablet", "keyboard", "mouse", "monitor", "printer", "charger", "cable", "toy", "teddy_bear",
                "ball", "doll", "blanket", "shoe", "sock", "hat", "jacket", "umbrella", "box", "basket", "jar",
                "can", "toolbox", "hammer", "screwdriver", "drill", "bucket", "broom", "mop", "vacuum_cleaner",
                "iron", "laundry_basket", "detergent", "game_console", "speaker", "camera", "guitar",
                "board_game", "puzzle", "calendar", "note", "letter", "envelope", "piece_of_paper", "tissue_box",
                "medicine_bottle", "coin", "trash_can"}
    assert required <= set(lex.items), sorted(required - set(lex.items))
    for noun, key in [("novels", "book"), ("mug", "cup"), ("cell phone", "phone"), ("smartphones", "phone"),
                      ("remote control", "remote"), ("potted plant", "plant"), ("keys", "key"),
                      ("sticky notes", "note"), ("pieces of paper", "piece_of_paper"), ("cushions", "cushion")]:
        assert lex.kind_of(noun) == ("items", key), noun
    for key in ("glasses", "scissors", "headphones", "clothes", "pants"):
        assert lex.items[key].nouns[0].plural_only, key
    assert sum(item.holdable for item in lex.items.values()) >= 40
    for key in ("phone", "book", "cup", "remote", "tablet", "magazine", "newspaper", "pen", "bottle", "apple"):
        assert lex.items[key].holdable, key


def test_item_attributes_follow_the_brief(lex):
    items = lex.items
    for key in ("book", "laptop", "box", "jar", "bottle"):
        assert {"open", "closed"} <= set(items[key].attributes["state"]), key
    for key in ("phone", "laptop", "tablet", "speaker", "monitor"):
        assert {"on", "off"} <= set(items[key].attributes["state"]), key
    for key in ("cup", "bottle", "bowl", "kettle", "jar", "basket", "wine_glass"):
        assert {"full", "empty"} <= set(items[key].attributes["state"]), key
    for key in ("plate", "cup", "pan", "pot"):
        assert {"clean", "dirty"} <= set(items[key].attributes["state"]), key
    for key, attr in [("book", "title"), ("magazine", "title"), ("newspaper", "title"), ("phone", "brand"),
                      ("laptop", "brand"), ("shoe", "brand"), ("jar", "label"), ("bottle", "label"),
                      ("box", "label"), ("medicine_bottle", "label"), ("note", "writing"), ("letter", "writing"),
                      ("piece_of_paper", "writing"), ("clock", "time shown"), ("watch", "time shown"),
                      ("alarm_clock", "time shown"), ("calendar", "number shown"), ("box", "contents"),
                      ("jar", "contents"), ("bowl", "contents"), ("basket", "contents"), ("bag", "contents"),
                      ("pillow", "pattern"), ("blanket", "pattern"), ("towel", "pattern"), ("pillow", "texture")]:
        assert attr in items[key].attributes, (key, attr)
    assert len(items["book"].attributes["title"]) >= 20


def test_hosts_are_plausible_and_every_holding_is_used(lex):
    for key, item in lex.items.items():
        assert item.hosts and all(item.hosts.values()), key
        assert 1 <= item.max <= 4, key
    for key, big in lex.big.items():
        used = {rel for item in lex.items.values() for rel in item.hosts.get(key, ())}
        assert used == set(big.holds), f"big.{key}: holds {big.holds}, items use {sorted(used)}"


def test_beings(lex):
    for noun, key in [("person", "person"), ("people", "person"), ("man", "man"), ("men", "man"),
                      ("woman", "woman"), ("women", "woman"), ("child", "child"), ("children", "child"),
                      ("kid", "child"), ("kids", "child"), ("cat", "cat"), ("dog", "dog")]:
        assert lex.kind_of(noun) == ("beings", key), noun
    for key, being in lex.beings.items():
        assert being.poses, key
        assert {"state"} <= set(being.attributes), key
        if being.is_person:
            assert {"clothing", "activity", "expression"} <= set(being.attributes), key
        else:
            assert {"color", "activity"} <= set(being.attributes), key
    assert not lex.beings["cat"].is_person and lex.beings["person"].is_person
    assert "" in lex.beings["person"].poses["standing"]
    assert "sofa" in lex.beings["person"].poses["sitting"]


# -- perception, objects, relation words --------------------------------------------------------

def test_perception_follows_the_table_and_extends_it(lex):
    for attr in TABLE_REMOTE:
        assert lex.perception.get(attr) == "remote", attr
    for attr in TABLE_CLOSE:
        assert lex.perception.get(attr) == "close", attr
    remote = {a for a, c in lex.perception.items() if c == "remote"}
    close = {a for a, c in lex.perception.items() if c == "close"}
    assert len(remote - TABLE_REMOTE) >= 15 and len(close - TABLE_CLOSE) >= 15
    assert lex.perception["clothing"] == "remote"
    for attr in ("serial number", "expiration date", "battery level", "temperature", "handwriting"):
        assert lex.perception[attr] == "close", attr


def test_perception_objects(lex):
    objects = lex.perception_objects
    assert len(objects) >= 40 and len(set(objects)) == len(objects)
    clashes = [o for o in objects if lex.kind_of(o) is not None]
    assert not clashes, clashes


def test_relation_words_follow_rule_6(lex):
    expected = {r: r for r in PATTERN_RELATIONS}
    expected.update({"beside": "next to", "by": "next to", "alongside": "next to", "over": "above",
                     "beneath": "under", "underneath": "under", "inside": "in", "within": "in",
                     "on top of": "on", "hanging on": "on", "hanging from": "on", "leaning on": "on",
                     "attached to": "on", "around": "near", "close to": "near", "to the left of": "left of",
                     "to the right of": "right of"})
    assert lex.relation_words == expected


# -- the loader's checks bite on a broken copy --------------------------------------------------

def test_unknown_key_is_named(raw):
    doc = fresh(raw)
    doc["big"]["sofa"]["colour"] = ["red"]
    with pytest.raises(LexiconError, match=r"big\.sofa.*colour"):
        parse_lexicon(doc)


def test_a_relation_word_for_no_relation_of_the_contract_is_named(raw):
    doc = fresh(raw)
    doc["relation_words"]["atop"] = "on top"
    with pytest.raises(LexiconError, match=r"relation_words\.atop.*'on top' is not a relation"):
        parse_lexicon(doc)


def test_unknown_room_is_named(raw):
    doc = fresh(raw)
    doc["big"]["piano"]["rooms"]["ballroom"] = 1.0
    with pytest.raises(LexiconError, match=r"big\.piano\.rooms.*ballroom"):
        parse_lexicon(doc)


def test_noun_in_two_kinds_is_named(raw):
    doc = fresh(raw)
    doc["items"]["cup"]["names"].append("couch/couches")
    with pytest.raises(LexiconError, match=r"items\.cup.*couch.*big\.sofa"):
        parse_lexicon(doc)


def test_a_part_and_a_big_kind_may_share_a_noun_but_not_a_part_and_an_item(raw):
    """Both V3, "shelf" reads the same pattern either way; a V4 name may not be a part's."""
    lex = parse_lexicon(fresh(raw))
    assert lex.kind_of("shelf") == ("big", "shelf") and lex.parts["inner_shelf"].nouns[0].singular == "shelf"
    doc = fresh(raw)
    doc["big"]["bookcase"]["names"].append("shelf/shelves")  # a second big kind: "shelf" names big.shelf
    with pytest.raises(LexiconError, match=r"big\.(bookcase|shelf).*'shel(f|ves)'.*big\.(shelf|bookcase)"):
        parse_lexicon(doc)
    doc = fresh(raw)
    doc["parts"]["knob"]["names"].append("cup/cups")
    with pytest.raises(LexiconError, match=r"items\.cup.*'cups?'.*parts\.knob"):
        parse_lexicon(doc)


@pytest.mark.parametrize("field, value, message", [
    ("count", [3, 2], r"parts\.drawer\.count.*least"), ("count", 2, r"parts\.drawer\.count"),
    ("count", [1, 9], r"parts\.drawer\.count.*6"), ("stack", "sideways", r"parts\.drawer\.stack"),
    ("stack", None, r"parts\.drawer\.stack.*several"), ("holds", ["under"], r"parts\.drawer\.holds"),
])
def test_a_part_s_count_stack_and_holds_are_checked(raw, field, value, message):
    doc = fresh(raw)
    doc["parts"]["drawer"][field] = value
    with pytest.raises(LexiconError, match=message):
        parse_lexicon(doc)


def test_unclassified_attribute_is_named(raw):
    doc = fresh(raw)
    doc["items"]["cup"]["attributes"]["sparkle"] = ["shiny"]
    with pytest.raises(LexiconError, match=r"cup.*sparkle.*perception"):
        parse_lexicon(doc)


def test_host_relation_outside_holds_is_named(raw):
    doc = fresh(raw)
    doc["items"]["cup"]["hosts"]["ceiling"] = ["on"]
    with pytest.raises(LexiconError, match=r"items\.cup\.hosts\.ceiling"):
        parse_lexicon(doc)


def test_unknown_value_pool_is_named(raw):
    doc = fresh(raw)
    doc["items"]["book"]["attributes"]["color"] = "@colours"
    with pytest.raises(LexiconError, match=r"items\.book\.attributes\.color.*@colours"):
        parse_lexicon(doc)


# -- the household vocabulary (household.yaml) -------------------------------------------------

@pytest.fixture(scope="module")
def household() -> dict:
    with open(HOUSEHOLD_PATH, encoding="utf-8") as f:
        return yaml.safe_load(f)


def test_the_household_vocabulary_is_at_human_scale(lex, household):
    kinds = household["kinds"]
    assert len(kinds) >= 1000 and len(lex.big) + len(lex.items) >= 1000
    for key, kind in kinds.items():
        assert kind["sources"] and set(kind["sources"]) <= set(HOUSEHOLD_SOURCES), key
        section = lex.big if kind["level"] == 3 else lex.items
        assert section[key].like == kind["like"] and lex.sources[key] == tuple(kind["sources"]), key
        for noun in section[key].nouns:
            assert lex.level_of(noun.singular) == kind["level"] == lex.level_of(noun.plural), (key, noun)
    assert sum("common" not in k["sources"] for k in kinds.values()) >= 600  # most are on a public list


def test_levels_follow_rule_7(lex):
    """PATTERNS.md rule 7: what stands in its place is V3 even if it could be carried, what people
    pick up and carry about is V4, people and pets are V4, a storey is V1."""
    for noun in ("rug", "floor lamp", "radiator", "bookcase", "shoe rack", "fridge", "treadmill", "baby gate"):
        assert lex.level_of(noun) == 3, noun
    for noun in ("desk lamp", "laundry basket", "umbrella", "suitcase", "coffee grinder", "air fryer", "kettle",
                 "walking stick", "person", "cat", "grandpa"):
        assert lex.level_of(noun) == 4, noun
    for noun in ("upstairs", "basement"):
        assert lex.level_of(noun) == 1, noun
    assert lex.level_of("landing") == lex.level_of("loo") == 2  # areas people name


def test_household_kinds_are_placed_in_homes(lex):
    from ecqa.datagen.generate import build_homes, load_data_config

    homes = build_homes(load_data_config(REPO / "configs/data/ecqa.yaml", ["homes.train=20"]))["train"]
    kinds = [n.kind for h in homes for n in h.nodes.values()]
    household = sum(k in lex.sources for k in kinds)
    assert 0.1 < household / len(kinds) < 0.6, household / len(kinds)  # both, familiar ones still common


@pytest.mark.parametrize("kind, message", [
    ({"level": 4, "like": "sofa", "names": ["grinder/grinders"], "sources": ["lvis"]},
     r"household\.yaml: household\.kinds\.grinder\.like.*no item"),
    ({"level": 5, "like": "cup", "names": ["grinder/grinders"], "sources": ["lvis"]}, r"level"),
    ({"level": 4, "like": "cup", "names": ["mug/mugs"], "sources": ["lvis"]}, r"household: items\.grinder.*'mugs?'"),
    ({"level": 4, "like": "cup", "names": ["grinder/grinders"], "sources": ["wikipedia"]}, r"sources"),
])
def test_household_errors_name_the_file_and_key(kind, message):
    with pytest.raises(LexiconError, match=message):
        add_household(load_lexicon(household=None), {"kinds": {"grinder": kind}})


def test_what_clothing_says_is_worn():
    lex = load_lexicon()
    assert lex.worn("green sweater") == ("green", "sweater")
    assert lex.worn("black leather jacket") == ("black", "jacket")  # the longest tail the lexicon knows
    assert lex.worn("dark blue jeans") == ("dark blue", "pants")  # the longest colour
    assert lex.worn("striped pajamas") is None and lex.worn("orange vest") is None  # no colour; no garment
