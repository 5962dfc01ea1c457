"""The words a pattern may use for a given question (PATTERNS.md rules 3-5).

A pattern names only what the question mentions, in the question's own words: its names and
qualifiers are words of the question, plurals made singular, obvious misspellings corrected
(rule 4). :func:`question_words` computes that set, and ``ecqa.pattern.gbnf(words)`` turns it
into a per-request grammar, so the served model cannot write a word the question does not
support ("plant" for "houseplant", "stove" for "stovetop", "blanket" for "basket"). Attribute
names stay free: "Is the door open?" asks for ``A state``, a word the question does not say.
:func:`said_relations` does the same for a query's relation (rule 6): "beside" says ``next to``.

    question_words("How many sinnks do we have in the kitchen?")
    # {'how', 'many', 'sink', 'sinks', 'do', 'we', 'have', 'in', 'the', 'kitchen'} with is_known

A name of the lexicon with several words that the question says ("bluetooth speaker", "chests
of drawers") is one item of the set, and its words stand alone only where the question says
them outside it: rule 4 keeps such a name whole ("chest of drawers"). So is a qualifier value
of several words ("faux leather"), and the lexicon's plurals are left out (names are singular).

Our reading of "obvious misspelling" (also in docs/pattern-readings.md): a word of four or more letters
that is not in the lexicon (its nouns, poses and attribute values, ``ecqa/lexicon/lexicon.yaml``),
nor the plural of a word that is, and that is one edit (a dropped, added, changed or swapped
letter) from a lexicon word. Its corrections join the allowed words. The word itself stays
allowed too when it is a real word (``is_known``: the engine's tokenizer holds it whole; a BPE
vocabulary keeps frequent words as one token: "lamb", "selves" and "many" are, "sinnks" and
"claendars" are not), so a real word the lexicon lacks is never forced into one it has; a
non-word is replaced. Without ``is_known`` every such word is replaced. Words that are not
one edit from the lexicon stay as said, and questions about things the lexicon has never heard
of still parse.

:class:`Speller` applies a stricter reading to the question itself, before the model reads it
(``ecqa.prompts.normalize_question``): a non-word is replaced only when exactly one real word
is one edit away.
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from ecqa.lexicon import load_lexicon
from ecqa.lexicon.function_words import load_function_words

WORD = re.compile(r"[a-z0-9][a-z0-9'-]*")  # a pattern word (ecqa.pattern's WORD_FIRST / WORD_REST)
_PHRASE = re.compile(r"[a-z0-9][a-z0-9'-]*( [a-z0-9][a-z0-9'-]*)*")  # words of a name
_TOKEN = re.compile(r"[a-z0-9'-]+")  # a word of a lowercase text, for the speller
_LETTERS = re.compile(r"[a-z]+")
# the attributes whose values the generator writes as qualifiers ("the red book", "the girl in
# denim shorts"; ecqa.datagen.phrases): the others are answers (titles, brands, notes)
QUALIFIER_ATTRIBUTES = ("color", "size", "material", "clothing")
MIN_CORRECTED = 4  # shorter words have too many one-edit neighbours to call any of them obvious
MAX_CORRECTED = 32  # longer than any real word: not worth the deletions of a 500-letter "word"
# English words for telling a typo from a word: the lowercase words that the Qwen2 and SmolLM2
# tokenizers hold whole (:func:`build_real_words`; a test checks the file against them).
REAL_WORDS_FILE = Path(__file__).with_name("real_words.txt")


@dataclass(frozen=True)
class Vocabulary:
    """Known words: what a misspelling is corrected to, and the irregular plurals."""

    words: frozenset[str]
    singular: dict[str, str]  # plural word -> singular word, where the lexicon says so
    # the lexicon's names of more than one word, singular and plural, each to its singular
    # ("chests of drawers" -> "chest of drawers"): a question that says one says one thing
    compounds: dict[str, str] = field(default_factory=dict)
    multiword_values: frozenset[str] = frozenset()  # "light gray", "faux leather"
    plurals: frozenset[str] = frozenset()  # words of the lexicon's plurals only: "teakettles", not "drawers" or "clothes"
    # qualifier values of several words that name no thing: "faux leather", "speckled gray" (not
    # "light gray": a light is a thing; not "black shirt": a shirt is one too)
    qualifier_phrases: frozenset[str] = frozenset()
    # what users say -> the pattern's relation (PATTERNS.md rule 6): "beside" -> "next to"
    relation_words: dict[str, str] = field(default_factory=dict)

    @classmethod
    def from_lexicon(cls, lexicon) -> Vocabulary:
        nouns = [noun for kind in _kinds(lexicon) for noun in kind.nouns]
        values = {v for pool in lexicon.values.values() for v in pool}
        for kind in _kinds(lexicon):
            values.update(v for pool in getattr(kind, "attributes", {}).values() for v in pool)
            values.update(getattr(kind, "poses", {}))  # people and pets: sitting, lying, ...
        spell = getattr(lexicon, "spellings", {})
        values |= {" ".join(spell.get(w, w) for w in v.split()) for v in values}  # "light grey" too
        names = {n.singular for n in nouns} | {n.plural for n in nouns}
        words = {w for phrase in names | values for w in phrase.split()}
        words |= {w for pair in getattr(lexicon, "spellings", {}).items() for w in pair}  # "grey" is no typo of "gray"
        singular = {many: one for n in nouns for one, many in zip(n.singular.split(), n.plural.split()) if one != many}
        # "cardboard box" is a name, and also the value "cardboard" before the name "box": the
        # generator writes both, so such a compound is not held together
        # so is one that opens with a color, size or material ("metal shelving": the generator
        # writes "the metal shelving unit" as `shelving unit (metal)` too)
        qualifier_values = {v for kind in _kinds(lexicon) for attribute, pool in getattr(kind, "attributes", {}).items()
                            if attribute in QUALIFIER_ATTRIBUTES for v in pool}

        def ambiguous(name):
            w = name.split()
            return any(" ".join(w[:k]) in qualifier_values or (" ".join(w[:k]) in values and " ".join(w[k:]) in names)
                       for k in range(1, len(w)))
        compounds = {said: n.singular for n in nouns if " " in n.singular and not ambiguous(n.singular)
                     for said in (n.singular, n.plural)}
        # a word said only in plurals ("teakettles"; not "drawers", which "chest of drawers" says)
        in_singular = {w for phrase in {n.singular for n in nouns} | values for w in phrase.split()}
        plurals = {w for n in nouns for w in n.plural.split()} - in_singular
        noun_words = {name for name in names if " " not in name}  # "light" names a thing; "leather" alone does not
        qualifier_phrases = {v for kind in _kinds(lexicon) for attribute, pool in getattr(kind, "attributes", {}).items()
                             if attribute in QUALIFIER_ATTRIBUTES for v in pool
                             if " " in v and noun_words.isdisjoint(v.split())}
        return cls(frozenset(words), singular, compounds, frozenset(v for v in values if " " in v), frozenset(plurals),
                   frozenset(qualifier_phrases), dict(lexicon.relation_words))

    @functools.cached_property
    def _by_deletion(self) -> dict[str, set[str]]:
        return _deletion_index(self.words)

    def known(self, word: str) -> bool:
        """In the lexicon, itself or as the plural of a lexicon word."""
        return word in self.words or any(s in self.words for s in self.singular_forms(word))

    def corrections(self, word: str) -> frozenset[str]:
        """Lexicon words one edit from ``word``; none if ``word`` is short or :meth:`known`."""
        if len(word) < MIN_CORRECTED or self.known(word):
            return frozenset()
        return frozenset(_one_edit_neighbours(self._by_deletion, word))

    def singular_forms(self, word: str) -> set[str]:
        """What ``word`` may be the plural (or possessive) of: the lexicon's irregular plurals
        and the regular English endings. Over-generation is harmless: the set only allows."""
        out = set()
        if word.endswith("'s") and len(word) > 2:  # a possessive: the owner, and its singular ("people's")
            owner = word[:-2]
            return {owner} | self.singular_forms(owner)
        if word in self.singular:
            out.add(self.singular[word])
        if word.endswith("s") and len(word) > 2:
            out.add(word[:-1])
            if word.endswith("es"):
                out.add(word[:-2])
            if word.endswith("ies"):
                out.add(word[:-3] + "y")
            if word.endswith("ves"):
                out.update((word[:-3] + "f", word[:-3] + "fe"))
        return out


def _kinds(lexicon):
    for group in (lexicon.floors, lexicon.rooms, lexicon.parts, lexicon.big, lexicon.items, lexicon.beings):
        yield from group.values()


@functools.lru_cache(maxsize=1)
def default_vocabulary() -> Vocabulary:
    return Vocabulary.from_lexicon(load_lexicon())


def question_words(question: str, vocabulary: Vocabulary | None = None,
                   is_known: Callable[[str], bool] | None = None) -> frozenset[str]:
    """The items a pattern for ``question`` may make its names and qualifiers of: the question's
    words and their singular forms, with each obvious misspelling replaced by its corrections
    (and their singular forms), but not the lexicon's plurals; and the lexicon's compound names
    and multiword qualifier values it says, each as one item (a name as said and singular),
    whose words then count only where said outside such an item. Empty
    when the question has no word a pattern can hold. ``is_known(word)``: true for real words
    beyond the lexicon (see the module docstring). ``unsaid`` checks a pattern against it."""
    vocab = vocabulary or default_vocabulary()
    tokens = WORD.findall(question.lower())
    out: set[str] = set()
    covered = [False] * len(tokens)
    values = _occurrences(tokens, vocab.multiword_values)
    names = _occurrences(tokens, vocab.compounds)
    for i, j in names:
        # "the ceiling light gray": "ceiling light", or "ceiling" and "light gray"
        if _crosses((i, j), values):
            continue
        out |= {vocab.compounds[" ".join(tokens[i:j])], " ".join(tokens[i:j])}
        covered[i:j] = [True] * (j - i)
    for i, j in _occurrences(tokens, vocab.qualifier_phrases):  # "faux leather": one qualifier
        if not _crosses((i, j), names):
            out.add(" ".join(tokens[i:j]))
            covered[i:j] = [True] * (j - i)
    said = {t for t, c in zip(tokens, covered) if not c}
    said |= {w.strip("'-") for w in said} - {""}
    for word in said:
        fixes = vocab.corrections(word)
        # a real word the lexicon lacks ("selves", "lamb") may be meant as said: keep it beside
        # the corrections; a non-word ("sinnks") is replaced by them
        if fixes and is_known is not None and any(map(is_known, (word, *vocab.singular_forms(word)))):
            fixes |= {word}
        for w in fixes or (word,):
            out.add(w)
            out |= vocab.singular_forms(w)
    # rule 4: names are singular, and the lexicon knows these ones' singular; but a thing said
    # after "with" is a qualifier, kept as said (rule 5: "the cabinet with the glass doors")
    out -= vocab.plurals - _after_with(tokens)
    return frozenset(w for w in out if _PHRASE.fullmatch(w))


def _after_with(tokens: list[str]) -> set[str]:
    """The words of the phrases after "with" (up to three words past its determiners)."""
    determiners = load_function_words().determiners
    out: set[str] = set()
    for i, t in enumerate(tokens):
        if t == "with":
            rest = [w for w in tokens[i + 1:i + 6] if w not in determiners]
            out.update(rest[:3])
    return out


def said_relations(question: str, vocabulary: Vocabulary | None = None) -> frozenset[str]:
    """The pattern relations that ``question`` says (PATTERNS.md rule 6, through the lexicon's
    ``relation_words``: "beside" and "by" say ``next to``, "on top of" says ``on``). A word of
    four or more letters one edit from a relation's word counts as that word ("cloose to" says
    ``near``), as :func:`question_words` corrects names. Empty when the question says no
    relation; then a grammar allows them all.

    The chain's own relations are said too ("on the table in the kitchen"), so the set is wider
    than the target's relation; what it rules out is a relation the question gives no word for
    ("near" when it says "beside")."""
    vocab = vocabulary or default_vocabulary()
    tokens = WORD.findall(question.lower())

    def same(said: str, word: str) -> bool:
        return said == word or (len(word) >= MIN_CORRECTED and one_edit(said, word))

    out = set()
    for phrase, relation in vocab.relation_words.items():
        words = phrase.split()
        if any(all(same(tokens[i + k], w) for k, w in enumerate(words)) for i in range(len(tokens) - len(words) + 1)):
            out.add(relation)
    return frozenset(out)


def _crosses(span: tuple[int, int], spans: list[tuple[int, int]]) -> bool:
    """Whether ``span`` starts or ends strictly inside one of ``spans``: whether it overlaps one
    without holding it whole (the same span, or one inside ``span``, does not count)."""
    i, j = span
    return any(a < i < b or a < j < b for a, b in spans)


def _occurrences(tokens: list[str], phrases) -> list[tuple[int, int]]:
    """The spans ``(start, end)`` of ``tokens`` that are one of ``phrases`` (of two or more words)."""
    longest = max((len(p.split()) for p in phrases), default=0)
    return [(i, i + n) for i in range(len(tokens)) for n in range(2, min(longest, len(tokens) - i) + 1)
            if " ".join(tokens[i:i + n]) in phrases]


def build_real_words(tokenizer_files: Iterable[str | Path]) -> list[str]:
    """The lines of ``REAL_WORDS_FILE``: the all-letter words (two or more letters) that the
    tokenizers of the ``tokenizer.json`` files hold whole, sorted. A BPE vocabulary keeps
    frequent words as one token ("lamb", "selves", "where"), not typos ("sinnks", "wherre");
    it also keeps some pieces of words ("larg", "gren"), which only makes the speller correct less."""
    words: set[str] = set()
    for path in tokenizer_files:
        vocab = json.loads(Path(path).read_text(encoding="utf-8"))["model"]["vocab"]
        words |= {w for w in whole_words(vocab) if _LETTERS.fullmatch(w) and len(w) > 1}
    return sorted(words)


@functools.lru_cache(maxsize=1)
def real_words() -> frozenset[str]:
    """``REAL_WORDS_FILE`` and the lexicon's words."""
    lines = REAL_WORDS_FILE.read_text(encoding="ascii").split()
    return frozenset(lines) | default_vocabulary().words


class Speller:
    """Corrects the obvious misspellings of a text before the model reads it (``normalize_question``).

    Our reading of "obvious" here, stricter than :func:`question_words`' (which only widens what
    a pattern may say): a word of four or more letters that is not a real word (``real``: the
    lexicon and ``REAL_WORDS_FILE``), nor the plural of one, and that has exactly one real word
    one edit away, is replaced by that word. So "sinnks" becomes "sinks" and "wherre" "where";
    "nmber" (amber? number?) and "cloor" (color? floor?) stay as typed, for the model to read;
    "lamb" stays "lamb". Words with digits, apostrophes or hyphens are left alone.
    """

    def __init__(self, vocabulary: Vocabulary, real: frozenset[str]):
        self.vocabulary, self.real = vocabulary, real
        self._index = _deletion_index(real)
        # bounded: a server that runs for weeks sees endless new words (hostile input among them)
        self.word = functools.lru_cache(maxsize=1 << 14)(self._word)

    def _word(self, word: str) -> str:
        """``word`` corrected, or ``word`` itself (``self.word``: the same, cached)."""
        if (not MIN_CORRECTED <= len(word) <= MAX_CORRECTED or not _LETTERS.fullmatch(word) or word in self.real
                or self.vocabulary.known(word) or not self.real.isdisjoint(self.vocabulary.singular_forms(word))):
            return word
        near = _one_edit_neighbours(self._index, word)
        return near.pop() if len(near) == 1 else word

    def __call__(self, text: str) -> str:
        """``text`` (lowercase) with each word corrected."""
        return _TOKEN.sub(lambda m: self.word(m.group()), text)


@functools.lru_cache(maxsize=1)
def default_speller() -> Speller:
    return Speller(default_vocabulary(), real_words())


def unsaid(pattern, allowed: frozenset[str]) -> list[str]:
    """The names and qualifiers of an ``ecqa.pattern.Pattern`` that are not phrases of
    ``allowed`` (a question's :func:`question_words`): what the grammar over that question
    would refuse. Empty for a pattern the question supports."""
    out = []
    for step in pattern.steps:
        for phrase in (step.name, *step.qualifiers):
            words = phrase.split()
            ends = {0}  # how many leading words are made of allowed items
            for j in range(1, len(words) + 1):
                if any(" ".join(words[i:j]) in allowed for i in ends if i < j):
                    ends.add(j)
            if len(words) not in ends:
                out.append(phrase)
    return out


def whole_words(tokens: Iterable[str]) -> frozenset[str]:
    """The lowercase words a tokenizer holds as one token after a space: its pieces that start
    with GPT-2's byte-level space ("Ġ") or SentencePiece's ("▁")."""
    out = set()
    for piece in tokens:
        if piece[:1] in ("\u0120", "\u2581") and WORD.fullmatch(piece[1:]):
            out.add(piece[1:])
    return frozenset(out)


def _deletion_index(words: Iterable[str]) -> dict[str, set[str]]:
    """Every word under itself and under each of its one-letter deletions."""
    index: dict[str, set[str]] = {}
    for w in words:
        for key in {w, *_deletions(w)}:
            index.setdefault(key, set()).add(w)
    return index


def _one_edit_neighbours(index: dict[str, set[str]], word: str) -> set[str]:
    """The words of a :func:`_deletion_index` one edit from ``word``."""
    near: set[str] = set()
    for key in {word, *_deletions(word)}:  # one deletion from either side covers all four edits
        near.update(index.get(key, ()))
    return {w for w in near if one_edit(w, word)}


def _deletions(word: str) -> set[str]:
    return {word[:i] + word[i + 1:] for i in range(len(word))}


def one_edit(a: str, b: str) -> bool:
    """Damerau-Levenshtein distance exactly 1: one letter dropped, added, changed, or two
    neighbours swapped."""
    if a == b or abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1
                                  and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    return any(long_[:i] + long_[i + 1:] == short for i in range(len(long_)))
