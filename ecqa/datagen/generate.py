"""``ecqa data generate``: homes -> questions -> splits -> JSONL, deterministically.

Output layout (``DIR``)::

    train.jsonl val.jsonl test.jsonl            parse task, homes of their own split
    test_unseen_phrasing.jsonl                  test homes, held-out question templates
    test_unseen_vocab.jsonl                     test homes, held-out object words
    perception/{train,val,test,test_unseen}.jsonl   the perception task (attribute, object)
    homes/<scene_id>.json                       every home, ecqa-home/1 format
    config.yaml                                 the resolved config
    manifest.json                               counts and sha256 of every file

The same config and seed give byte-identical files: every random choice draws from a
``random.Random`` seeded by a string (stable across processes), and nothing iterates a set.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import sys
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from tqdm import tqdm

from ecqa.config import ConfigError, load_config, to_dict
from ecqa.datagen.families import FAMILIES
from ecqa.datagen.homes import Home, HomeBuilder
from ecqa.datagen.noise import NoiseRates, add_noise, respell
from ecqa.datagen.phrases import Writer
from ecqa.io import (
    OutputExistsError,
    atomic_dir,
    atomic_write_text,
    check_output_dir,
    dumps_jsonl,
    read_jsonl,
    sha256_file,
)
from ecqa.lexicon import load_lexicon
from ecqa.pattern import parse

PARSE_SPLITS = ("train", "val", "test", "test_unseen_phrasing", "test_unseen_vocab")
PERCEPTION_SPLITS = ("train", "val", "test", "test_unseen")
GENERATOR_VERSION = "1"


@dataclass
class HomesConfig:
    train: int = 300  # homes whose questions are the train split
    val: int = 30
    test: int = 40  # test, test_unseen_phrasing and test_unseen_vocab all ask about these
    floors: tuple[int, int] = (1, 2)
    rooms: tuple[int, int] = (3, 9)
    people: tuple[int, int] = (0, 3)
    pets: tuple[int, int] = (0, 1)
    items_per_host: tuple[int, int] = (0, 3)
    room_types: list[str] = field(default_factory=list)  # empty: every room type of the lexicon

    def validate(self) -> None:
        for name in ("train", "val", "test"):
            if getattr(self, name) < 1:
                raise ValueError(f"homes.{name}: need at least 1 home, got {getattr(self, name)}")
        for name in ("floors", "rooms", "people", "pets", "items_per_host"):
            lo, hi = getattr(self, name)
            if lo < 0 or hi < lo:
                raise ValueError(f"homes.{name}: [{lo}, {hi}] is not a range of counts (0 <= min <= max)")
        if self.floors[0] < 1 or self.floors[1] > 2:
            raise ValueError(f"homes.floors: homes have 1 or 2 floors, got {list(self.floors)}")
        if self.rooms[0] < 1:
            raise ValueError("homes.rooms: a home needs at least one room")
        lex = load_lexicon()
        for room in self.room_types:
            if room not in lex.rooms:
                raise ValueError(f"homes.room_types: unknown room {room!r}; known: {sorted(lex.rooms)}")


@dataclass
class QuestionsConfig:
    train: int = 24000
    val: int = 1000
    test: int = 1500
    test_unseen_phrasing: int = 1500
    test_unseen_vocab: int = 1500
    families: dict[str, float] = field(default_factory=dict)  # name -> weight; empty: all, equally
    heldout_vocab: list[str] = field(default_factory=list)  # nouns only test_unseen_vocab may say
    # and this share of the household vocabulary's kinds, every noun of each (picked by a hash of the key)
    heldout_household: float = 0.1
    noise: NoiseRates = field(default_factory=NoiseRates)
    attempts_per_question: int = 40  # give up on a split after this many failed tries per question

    def validate(self) -> None:
        for name in PARSE_SPLITS:
            if getattr(self, name) < 0:
                raise ValueError(f"questions.{name}: a count cannot be negative, got {getattr(self, name)}")
        for name, weight in self.families.items():
            if name not in FAMILIES:
                raise ValueError(f"questions.families: unknown family {name!r}; known: {sorted(FAMILIES)}")
            if weight < 0:
                raise ValueError(f"questions.families.{name}: weight cannot be negative")
        lex = load_lexicon()
        for noun in self.heldout_vocab:
            if lex.kind_of(noun) is None:
                raise ValueError(f"questions.heldout_vocab: {noun!r} is no noun of the lexicon")
        if not 0.0 <= self.heldout_household <= 1.0:
            raise ValueError(f"questions.heldout_household: {self.heldout_household} is not a share in [0, 1]")
        self.noise.validate()


@dataclass
class PerceptionConfig:
    train: int = 4000
    val: int = 300
    test: int = 500
    test_unseen: int = 500
    heldout_attributes: list[str] = field(default_factory=list)
    heldout_objects: list[str] = field(default_factory=list)

    def validate(self) -> None:
        for name in PERCEPTION_SPLITS:
            if getattr(self, name) < 0:
                raise ValueError(f"perception.{name}: a count cannot be negative")
        lex = load_lexicon()
        for attr in self.heldout_attributes:
            if attr not in lex.perception:
                raise ValueError(f"perception.heldout_attributes: {attr!r} has no class in the lexicon")
        known = set(perception_objects(lex))
        for obj in self.heldout_objects:
            if obj not in known:
                raise ValueError(f"perception.heldout_objects: {obj!r} is no object of the lexicon")


@dataclass
class DataConfig:
    seed: int = 0
    homes: HomesConfig = field(default_factory=HomesConfig)
    questions: QuestionsConfig = field(default_factory=QuestionsConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)


def _rng(seed: int, *parts: object) -> random.Random:
    return random.Random("/".join(map(str, (seed, *parts))))


def build_homes(cfg: DataConfig) -> dict[str, list[Home]]:
    lex = load_lexicon()
    h = cfg.homes
    room_types = h.room_types or list(lex.rooms)
    out = {}
    for split in ("train", "val", "test"):
        homes = []
        for i in range(getattr(h, split)):
            scene_id = f"{split}-{i:05d}"
            builder = HomeBuilder(lex, _rng(cfg.seed, "home", scene_id), scene_id, h.floors, h.rooms,
                                  room_types, h.people, h.pets, h.items_per_host)
            homes.append(builder.build())
        out[split] = homes
    return out


def _normal(question: str) -> str:
    """The question without case and punctuation: two questions that differ only there are one."""
    return " ".join(re.sub(r"[^a-z0-9' -]", " ", question.lower()).split())


def _mentions_heldout(question: str, heldout: list[str]) -> bool:
    text = f" {_normal(question)} "
    return any(f" {noun} " in text for noun in heldout)


def write_questions(cfg: DataConfig, homes: dict[str, list[Home]], progress: bool = False) -> dict[str, list[dict]]:
    lex = load_lexicon()
    q = cfg.questions
    held_nouns = [*q.heldout_vocab, *heldout_household_nouns(lex, q.heldout_household)]
    heldout = frozenset(held_nouns)
    heldout_forms = sorted({f for n in held_nouns for f in (n, lex_plural(lex, n))})
    names = [n for n in FAMILIES if q.families.get(n, 1.0 if not q.families else 0.0) > 0]
    weights = [q.families.get(n, 1.0) for n in names]
    seen_questions: set[str] = set()  # membership only, never iterated: output stays ordered
    out: dict[str, list[dict]] = {}
    bar = _progress(sum(getattr(q, s) for s in PARSE_SPLITS), "questions") if progress else None
    for split in PARSE_SPLITS:
        pool = homes[split if split in homes else "test"]
        phrasing = "heldout" if split == "test_unseen_phrasing" else "seen"
        vocab = "heldout" if split == "test_unseen_vocab" else "seen"
        rng = _rng(cfg.seed, "questions", split)
        target, rows, attempts = getattr(q, split), [], 0
        while len(rows) < target and attempts < target * q.attempts_per_question:
            attempts += 1
            home = pool[rng.randrange(len(pool))]
            fam = FAMILIES[rng.choices(names, weights=weights)[0]]
            w = Writer(lex, home, rng, heldout, vocab)
            written = fam.write(fam, w, "heldout_phrasing" if phrasing == "heldout" else "seen")
            if written is None or (vocab == "heldout" and not w.used_heldout):
                continue
            written = respell(written, lex.spellings, rng, q.noise.british)
            question = add_noise(written.question, rng, q.noise, held=phrasing == "heldout")
            if _normal(question) in seen_questions:
                continue
            if vocab == "seen" and _mentions_heldout(question, heldout_forms):
                continue  # a synonym of a context word can still collide: keep the split clean
            seen_questions.add(_normal(question))
            text = written.pattern.to_text()
            assert parse(text) == written.pattern.with_perception(None), text  # the writer's own check
            rows.append({
                "id": f"{split}-{len(rows):06d}", "question": question, "pattern": text,
                "pattern_json": written.pattern.to_json(), "perception": written.pattern.perception,
                "family": fam.name, "group": fam.group, "split": split, "scene_id": home.scene_id,
                "answer": written.answer, "template": written.template,
            })
            if bar is not None:
                bar.update(1)
        if len(rows) < target:
            print(f"warning: {split}: made {len(rows)} of {target} questions in {attempts} attempts",
                  file=sys.stderr)
        out[split] = rows
    if bar is not None:
        bar.close()
    return out


def heldout_household_nouns(lex, share: float) -> list[str]:
    """The singular nouns of ``share`` of the household kinds (``lexicon.sources``), chosen by a
    hash of each kind's key, so that the same kinds stay out whatever else changes."""
    keys = [k for k in lex.sources if int(hashlib.sha256(k.encode()).hexdigest(), 16) % 1000 < share * 1000]
    return [n.singular for k in sorted(keys) for n in (lex.big.get(k) or lex.items[k]).nouns]


def lex_plural(lex, noun: str) -> str:
    found = lex.kind_of(noun)
    if found is None:
        return noun
    section, key = found
    for n in getattr(lex, section)[key].nouns:
        if noun in (n.singular, n.plural):
            return n.plural
    return noun


def perception_objects(lex) -> list[str]:
    return sorted({n.singular for sec in ("big", "items", "beings", "parts")
                   for k in getattr(lex, sec).values() for n in k.nouns} | set(lex.perception_objects))


def write_perception(cfg: DataConfig) -> dict[str, list[dict]]:
    """(attribute, object) -> remote | close. The class belongs to the attribute (PATTERNS.md's
    table is per attribute); the object varies so the model learns to ignore it. Held-out
    attributes and objects appear only in ``test_unseen``."""
    lex = load_lexicon()
    p = cfg.perception
    objects = perception_objects(lex)
    attrs = sorted(lex.perception)
    held_a, held_o = set(p.heldout_attributes), set(p.heldout_objects)
    seen_pairs = [(a, o) for a in attrs for o in objects if a not in held_a and o not in held_o]
    unseen_pairs = [(a, o) for a in attrs for o in objects if a in held_a or o in held_o]
    rng = _rng(cfg.seed, "perception")
    rng.shuffle(seen_pairs)
    rng.shuffle(unseen_pairs)
    out, start = {}, 0
    for split in ("train", "val", "test"):
        n = getattr(p, split)
        out[split] = seen_pairs[start:start + n]
        start += n
    out["test_unseen"] = unseen_pairs[:p.test_unseen]
    rows = {}
    for split, pairs in out.items():
        rows[split] = [{"id": f"perceive-{split}-{i:06d}", "attribute": a, "object": o,
                        "perception": lex.perception[a], "split": split} for i, (a, o) in enumerate(pairs)]
    return rows


def generate(cfg: DataConfig, out: str | Path, force: bool = False, progress: bool = True) -> dict:
    """Generate the dataset into ``out`` atomically. Returns the manifest."""
    t0 = time.perf_counter()
    check_output_dir(out, force)  # fail before the work, not after it
    homes = build_homes(cfg)
    questions = write_questions(cfg, homes, progress=progress)
    perception = write_perception(cfg)
    with atomic_dir(out, force=force) as tmp:
        for split, rows in questions.items():
            (tmp / f"{split}.jsonl").write_text(dumps_jsonl(rows), encoding="utf-8")
        (tmp / "perception").mkdir()
        for split, rows in perception.items():
            (tmp / "perception" / f"{split}.jsonl").write_text(dumps_jsonl(rows), encoding="utf-8")
        (tmp / "homes").mkdir()
        for split_homes in homes.values():
            for home in split_homes:
                (tmp / "homes" / f"{home.scene_id}.json").write_text(json.dumps(home.to_json(), indent=1) + "\n",
                                                                      encoding="utf-8")
        (tmp / "config.yaml").write_text(yaml.safe_dump(to_dict(cfg), sort_keys=False), encoding="utf-8")
        files = sorted(p for p in tmp.rglob("*") if p.is_file())
        manifest = {
            "generator_version": GENERATOR_VERSION, "seed": cfg.seed,
            "counts": {s: len(r) for s, r in questions.items()},
            "perception_counts": {s: len(r) for s, r in perception.items()},
            "homes": {s: len(h) for s, h in homes.items()},
            "sha256": {str(p.relative_to(tmp)): sha256_file(p) for p in files},
        }
        (tmp / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    manifest["seconds"] = round(time.perf_counter() - t0, 2)
    return manifest


def _progress(total: int, unit: str):
    return tqdm(total=total, unit=unit, desc="generating", disable=None, file=sys.stderr)


# ---------------------------------------------------------------------------------------
# Regression set and stats
# ---------------------------------------------------------------------------------------
def make_regression_set(data_dir: str | Path, out: str | Path, per_family: int = 12,
                        per_family_heldout: int = 6) -> int:
    """Freeze a spread of questions for the pattern-accuracy regression tests.

    Takes the first ``per_family`` questions of every family from ``test`` and the first
    ``per_family_heldout`` from each held-out split, in file order (so the set is a pure
    function of the dataset).
    """
    data_dir = Path(data_dir)
    if Path(out).is_dir():
        raise OutputExistsError(f"{out} is a directory; --out takes the file to write (data/eval/regression.jsonl)")
    rows = []
    for split, n in (("test", per_family), ("test_unseen_phrasing", per_family_heldout),
                     ("test_unseen_vocab", per_family_heldout)):
        taken: Counter = Counter()
        for row in _read(data_dir / f"{split}.jsonl"):
            if taken[row["family"]] < n:
                taken[row["family"]] += 1
                rows.append(row)
    atomic_write_text(out, dumps_jsonl(rows))
    return len(rows)


def _read(path: Path) -> list[dict]:
    """A split of a generated dataset: a missing one says how to make it, a bad line names itself."""
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such split; is {path.parent} an `ecqa data generate` output?")
    return read_jsonl(path, required=("question", "pattern", "family"))


def stats(data_dir: str | Path, tokenizer: str | Path | None = None) -> dict:
    """Counts per family and split, and token lengths when a tokenizer is at hand."""
    data_dir = Path(data_dir)
    if not (data_dir / "manifest.json").exists():
        raise FileNotFoundError(f"{data_dir}: no manifest.json; is this an `ecqa data generate` output?")
    table: dict[str, Counter] = {}
    rows_by_split = {}
    for split in PARSE_SPLITS:
        path = data_dir / f"{split}.jsonl"
        if path.exists():
            rows_by_split[split] = _read(path)
            table[split] = Counter(r["family"] for r in rows_by_split[split])
    result: dict = {"counts": {s: dict(sorted(c.items())) for s, c in table.items()},
                    "totals": {s: sum(c.values()) for s, c in table.items()}}
    if tokenizer is not None:
        if not Path(tokenizer).is_dir():
            raise FileNotFoundError(f"{tokenizer}: no such tokenizer directory (--tokenizer takes a Hugging Face "
                                    "tokenizer directory, e.g. checkpoints/base/qwen2-tokenizer)")
        if not (Path(tokenizer) / "tokenizer_config.json").is_file():
            raise ConfigError(f"{tokenizer}: not a Hugging Face tokenizer directory (no tokenizer_config.json); "
                              "pass --tokenizer checkpoints/base/qwen2-tokenizer")
        from transformers import AutoTokenizer

        try:
            tok = AutoTokenizer.from_pretrained(str(tokenizer))
        except ValueError as e:  # a tokenizer file it cannot read or build from; its message runs over lines
            first = str(e).strip().splitlines()[0] if str(e).strip() else ""
            raise ConfigError(f"{tokenizer}: transformers cannot load this tokenizer ({type(e).__name__}: {first}); "
                              "pass --tokenizer checkpoints/base/qwen2-tokenizer") from None
        lengths = {}
        for split, rows in rows_by_split.items():
            ql = [len(tok(r["question"])["input_ids"]) for r in rows]
            pl = [len(tok(r["pattern"])["input_ids"]) for r in rows]
            lengths[split] = {"question_mean": round(sum(ql) / max(1, len(ql)), 1), "question_max": max(ql, default=0),
                              "pattern_mean": round(sum(pl) / max(1, len(pl)), 1), "pattern_max": max(pl, default=0)}
        result["tokens"] = {"tokenizer": str(tokenizer), **lengths}
    return result


def format_stats(result: dict) -> str:
    splits = list(result["counts"])
    families = sorted({f for c in result["counts"].values() for f in c})
    width = max(len(f) for f in families + ["family"])
    lines = [f"{'family':<{width}} " + " ".join(f"{s:>20}" for s in splits)]
    for fam in families:
        lines.append(f"{fam:<{width}} " + " ".join(f"{result['counts'][s].get(fam, 0):>20}" for s in splits))
    lines.append(f"{'total':<{width}} " + " ".join(f"{result['totals'][s]:>20}" for s in splits))
    if "tokens" in result:
        lines.append("")
        lines.append(f"tokens ({result['tokens']['tokenizer']}): mean / max")
        for s in splits:
            t = result["tokens"].get(s)
            if t:
                lines.append(f"  {s:<22} question {t['question_mean']:>5} / {t['question_max']:<4} "
                             f"pattern {t['pattern_mean']:>5} / {t['pattern_max']}")
    else:
        lines.append("")
        lines.append("token lengths: no tokenizer found at checkpoints/base/qwen2-tokenizer "
                     "(pass --tokenizer DIR, a Hugging Face tokenizer directory)")
    return "\n".join(lines)


def load_data_config(path: str | Path | None, overrides=()) -> DataConfig:
    return load_config(DataConfig, path, overrides)
