"""The function words: one list, checked at load, and read from there by every part."""

from __future__ import annotations

import ast
import copy
from pathlib import Path

import pytest
import yaml

from ecqa.lexicon import LexiconError
from ecqa.lexicon.function_words import FUNCTION_WORDS_PATH, load_function_words, parse_function_words

ECQA = Path(__file__).resolve().parents[2] / "ecqa"


@pytest.fixture(scope="module")
def raw() -> dict:
    with open(FUNCTION_WORDS_PATH, encoding="utf-8") as f:
        return yaml.safe_load(f)


def test_the_kinds_and_what_is_made_of_them():
    fw = load_function_words()
    assert fw.owners == ("my", "our", "your")  # the generator picks from them in this order
    assert {"the", "my", "his", "this", "some"} <= fw.determiners
    nothing = fw.singling_out_nothing
    assert {"the", "of", "is", "may", "many", "what", "there"} <= nothing
    assert "can" not in nothing  # a thing: "the shelf with the can"
    assert not nothing & {"second", "top", "ground", "upstairs"}  # they single out
    assert {"second", "top", "ground"} <= fw.storey
    assert {"did", "has", "will", "can"} <= fw.verbs


@pytest.mark.parametrize("change, message", [
    (lambda d: d.pop("modals"), r"missing kind\(s\) \['modals'\]"),
    (lambda d: d.update(adverbs=["very"]), r"unknown kind\(s\) \['adverbs'\]"),
    (lambda d: d.update(articles=[]), r"articles: expected a non-empty list"),
    (lambda d: d.update(articles="a an the"), r"articles: expected a non-empty list"),
    (lambda d: d["owners"].append("my"), r"owners: \['my'\] listed twice"),
    (lambda d: d["pronouns"].append("They"), r"pronouns: 'They' is not one lowercase word"),
    (lambda d: d["prepositions"].append("in front of"), r"prepositions: 'in front of' is not one lowercase word"),
])
def test_a_broken_file_is_named_by_its_kind(raw, change, message):
    doc = copy.deepcopy(raw)
    change(doc)
    with pytest.raises(LexiconError, match=message):
        parse_function_words(doc)


def test_a_file_that_is_no_mapping_is_refused():
    with pytest.raises(LexiconError, match="expected a mapping"):
        parse_function_words(["a", "the"])


def _literal_word_lists(tree: ast.AST):
    """Each collection of three or more lowercase words written out in the code: a set, list or
    tuple of string constants, or a constant string's ``.split()``."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.Set, ast.List, ast.Tuple)):
            words = [e.value for e in node.elts if isinstance(e, ast.Constant) and isinstance(e.value, str)]
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "split"
              and isinstance(node.func.value, ast.Constant) and isinstance(node.func.value.value, str)):
            words = node.func.value.value.split()
        else:
            continue
        if len(words) >= 3:
            yield node.lineno, {w for w in words if w.isalpha() and w.islower()}


def test_no_module_writes_the_function_words_again():
    """Word knowledge once: a list in the code that holds three or more of the function words is
    one of them written again (read them from ``load_function_words()``)."""
    fw = load_function_words()
    known = {w for kind in vars(fw).values() if isinstance(kind, tuple) for w in kind}
    again = [f"{path.relative_to(ECQA.parent)}:{line}: {sorted(words & known)}"
             for path in sorted(ECQA.rglob("*.py"))
             for line, words in _literal_word_lists(ast.parse(path.read_text(encoding="utf-8")))
             if len(words & known) >= 3]
    assert not again, "\n".join(again)
