"""The lexicon: what can be in a home and what users call it.

The data lives in ``lexicon.yaml`` next to this file (data, not logic); ``kinds`` gives it
types and ``load`` checks it once at load. Every other part of the generator reads the lexicon through
:func:`load_lexicon`, so a typo in the YAML fails at start-up with the key that is wrong,
never halfway through writing a dataset.

Nouns are written ``singular/plural`` (``shelf/shelves``); a noun that exists only in the
plural (``stairs``, ``scissors``) is written once and has ``singular == plural``. The first noun
of a kind is its canonical name, the one the home file stores; the others are synonyms that
users say (``couch`` for ``sofa``) and that a pattern keeps as said (PATTERNS.md rule 4).
"""

from ecqa.lexicon.kinds import (
    SECTION_LEVELS,
    TESTED_BY_VALUE,
    BeingKind,
    BigKind,
    Floor,
    ItemKind,
    Lexicon,
    LexiconError,
    Noun,
    Part,
    Room,
)
from ecqa.lexicon.load import (
    HOUSEHOLD_PATH,
    HOUSEHOLD_SOURCES,
    HOUSEHOLD_WEIGHT,
    LEXICON_PATH,
    RELATIONS_FOR_ITEMS,
    add_household,
    load_lexicon,
    parse_lexicon,
)

__all__ = ["HOUSEHOLD_PATH", "HOUSEHOLD_SOURCES", "HOUSEHOLD_WEIGHT", "LEXICON_PATH", "RELATIONS_FOR_ITEMS",
           "SECTION_LEVELS", "TESTED_BY_VALUE", "BeingKind", "BigKind", "Floor", "ItemKind", "Lexicon", "LexiconError",
           "Noun", "Part", "Room", "add_household", "load_lexicon", "parse_lexicon"]
