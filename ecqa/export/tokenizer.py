"""A HF byte-level BPE tokenizer as llama.cpp's ``gpt2`` vocabulary: tokens, types, merges,
special ids, the chat template, and the pre-tokenizer name.

llama.cpp cannot read a tokenizer.json: it re-implements each family's pre-tokenizer (the regex
that splits text before BPE) and picks one by the name in ``tokenizer.ggml.pre``. A wrong name
silently changes how digits, contractions and whitespace split, so the name is never guessed
from the model's architecture: we encode a fixed reference text, hash the ids, and look the hash
up in :data:`PRE_TOKENIZERS`. An unknown hash is an error. The table is ours (our reference
text, our hashes); llama.cpp's converter does the same with its own text and table.

To add a tokenizer: ``python -m ecqa.export.tokenizer DIR`` prints its hash; check that llama.cpp
and HF give the same ids on its test vectors with the candidate name (tests/export shows how),
then add a row.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from gguf import TokenType


class TokenizerError(ValueError):
    """A tokenizer the exporter cannot represent faithfully in GGUF."""


# Exercises what the pre-tokenizers disagree on: digit runs of every length (qwen2 and smollm
# split single digits, llama3 groups of three, gpt-2 keeps runs), contractions in both cases,
# runs of spaces, tabs and newlines (\s+(?!\S) and the trailing-space rules), CRLF, accented,
# Cyrillic, Greek, Arabic, Hebrew, CJK and fullwidth letters, emoji with modifiers, symbols,
# code, and our own pattern syntax. Only precomposed characters: normalizers (Qwen2's NFC) must
# not make the hash depend on the text's encoding.
REFERENCE_TEXT = (
    "Hello world! HELLO World? hello, WORLD.\n"
    "It's, they're, we've, I'm, you'll, he'd; IT'S THEY'RE WE'VE I'M\n"
    "1 12 123 1234 12345 123456 3.14159 1,000,000 0x1F 2024-06-01 v2.5 7B 14b 1e-6\n"
    "  two spaces,   three, \t tab,\n\n two newlines\r\n CRLF \n\n\n    indented\n"
    "Ünïcödé façade naïve Größe — “quotes” ‘single’ … «guillemets»\n"
    "Привет мир Γειά σου κόσμε مرحبا بالعالم שלום עולם\n"
    "你好，世界。こんにちは世界 안녕하세요 세계 ｆｕｌｌｗｉｄｔｈ\n"
    "🙂🚀👍🏽 🇯🇵 ❤️ ∑∫√∞ ≠ ≤ ≥ ¼ ½ ² ³ ①\n"
    "def f(x):\n    return x**2  # comment\n\tif a<=b: {'k': [1, 2]}\n"
    "V2 kitchen > V3 table (red, wooden) > A color... ???!!! ''' \"\"\" ``` ~~~ ___ ---   \n"
    "                 trailing spaces and an ending   "
)


@dataclass(frozen=True)
class PreTokenizer:
    name: str  # llama.cpp's tokenizer.ggml.pre
    description: str


# sha256 of the ids of REFERENCE_TEXT (see reference_hash) -> llama.cpp pre-tokenizer.
# Each row was checked: llama.cpp with that name and HF give the same ids on llama.cpp's test
# vectors, the regression set and the reference text (tests/export/test_tokenizer.py).
PRE_TOKENIZERS: dict[str, PreTokenizer] = {
    "0b5488e4631c77c36ead6e181ee46b2a1ff016a9a74be9db768447f84860f3f2": PreTokenizer(
        "qwen2", "Qwen1.5 / Qwen2 / Qwen2.5: single digits, the llama3-style split"),
    "47b483922f44399eed5b70be871e0d6a5e5cf614d02467b0ecbefce24ae40fd5": PreTokenizer(
        "smollm", "SmolLM / SmolLM2 as published: single digits, then GPT-2's split"),
    # ecqa's checkpoints/base/smollm2-135m: the SmolLM2 vocabulary read back from a GGUF by
    # transformers, which drops the digit splitter (the wheel's GGUF says "smollm"). The model is
    # tuned and evaluated with this tokenizer, so llama.cpp must split as GPT-2 does. The vocabulary
    # has no multi-digit tokens, so ASCII numbers ("12345 apples", "room 101", "3.14") come out the
    # same either way; "smollm" differs where a space precedes another numeric character: 465 of
    # the 1791 " " + Unicode N* strings (" ½", " ²", " ①", " ١"), HF and "gpt-2" on none.
    "a3909dfb13b25f43b2a0eab8c38178646098fb121ec300dd70b0fb4377e9a6fa": PreTokenizer(
        "gpt-2", "the SmolLM2 vocabulary with GPT-2's split (no digit splitter)"),
}

# llama.cpp's token types, as HF marks tokens (gguf.TokenType values).
NORMAL, CONTROL, USER_DEFINED, BYTE = TokenType.NORMAL, TokenType.CONTROL, TokenType.USER_DEFINED, TokenType.BYTE

# The end-of-turn tokens of the chat templates we export, in order of preference. llama.cpp
# stops generating at eos and eot; an instruct model's eos is often the document end token, so
# without eot a chat answer would run on past <|im_end|>.
EOT_CANDIDATES = ("<|im_end|>", "<|eot_id|>", "<|end|>", "<end_of_turn>")


def reference_hash(tokenizer) -> str:
    ids = tokenizer.encode(REFERENCE_TEXT, add_special_tokens=False)
    return hashlib.sha256(",".join(map(str, ids)).encode()).hexdigest()


def pre_tokenizer_name(tokenizer, where: str = "tokenizer") -> tuple[str, str]:
    """(llama.cpp pre-tokenizer name, hash). Unknown tokenizers are an error, never a guess."""
    h = reference_hash(tokenizer)
    known = PRE_TOKENIZERS.get(h)
    if known is None:
        names = ", ".join(sorted({p.name for p in PRE_TOKENIZERS.values()}))
        raise TokenizerError(
            f"{where}: unknown pre-tokenizer (reference hash {h}); known: {names}. Exporting it under a "
            "guessed name would make llama.cpp split text differently from HF. To add it, check llama.cpp/HF "
            "parity on its test vectors and add the hash to ecqa.export.tokenizer.PRE_TOKENIZERS.")
    return known.name, h


@dataclass
class Vocab:
    """Everything tokenizer.ggml.* holds, ready to write: a byte-level BPE (``gpt2``: merges) or
    a SentencePiece one (``llama``: scores, no merges)."""

    tokens: list[str]
    token_types: list[int]
    merges: list[str]
    pre: str
    pre_hash: str | None
    special_ids: dict[str, int] = field(default_factory=dict)  # bos, eos, eot, pad, unk
    add_bos: bool = False
    add_eos: bool = False
    chat_template: str | None = None
    n_tokenizer: int = 0  # tokens the tokenizer knows; the rest up to the embedding size are padding
    model: str = "gpt2"
    scores: list[float] | None = None  # SentencePiece: a merge makes the highest-scored piece first

    def write(self, w) -> None:
        w.add_tokenizer_model(self.model)
        w.add_tokenizer_pre(self.pre)
        w.add_token_list(self.tokens)
        if self.scores is not None:
            w.add_token_scores(self.scores)
        w.add_token_types(self.token_types)
        if self.model == "gpt2":
            w.add_token_merges(self.merges)
        else:
            w.add_add_space_prefix(False)  # build_vocab refuses a SentencePiece tokenizer that adds one
        adders = {"bos": w.add_bos_token_id, "eos": w.add_eos_token_id, "eot": w.add_eot_token_id,
                  "pad": w.add_pad_token_id, "unk": w.add_unk_token_id}
        for role, token_id in self.special_ids.items():
            adders[role](token_id)
        w.add_add_bos_token(self.add_bos)
        w.add_add_eos_token(self.add_eos)
        if self.chat_template:
            w.add_chat_template(self.chat_template)


def load_tokenizer(model_dir: str | Path):
    from transformers import AutoTokenizer

    try:
        return AutoTokenizer.from_pretrained(str(model_dir))
    except (OSError, ValueError, TypeError) as e:
        raise TokenizerError(f"{model_dir}: cannot load its tokenizer: {e}") from None


def _merges(model: dict) -> list[str]:
    # tokenizers >= 0.20 stores merges as pairs, older files as "a b" strings
    return [m if isinstance(m, str) else " ".join(m) for m in model.get("merges", [])]


def _is_byte_level(spec: dict | None) -> bool:
    if not spec:
        return False
    if spec.get("type") == "ByteLevel":
        return True
    return any(_is_byte_level(s) for s in spec.get("pretokenizers", []) + spec.get("decoders", []))


def build_vocab(tokenizer, n_vocab: int, where: str = "tokenizer") -> Vocab:
    """The GGUF vocabulary for a model whose embedding has ``n_vocab`` rows."""
    backend = getattr(tokenizer, "backend_tokenizer", None)
    if backend is None:
        raise TokenizerError(f"{where}: only fast (tokenizers) BPE tokenizers can be exported")
    spec = json.loads(backend.to_str())
    model = spec["model"]
    if model.get("type") == "BPE" and model.get("byte_fallback") and _is_sentencepiece(spec):
        return build_spm_vocab(tokenizer, n_vocab, where)
    if model.get("type") != "BPE" or not (_is_byte_level(spec.get("pre_tokenizer")) or _is_byte_level(spec.get("decoder"))):
        raise TokenizerError(f"{where}: a {model.get('type')} tokenizer; only byte-level BPE (gpt2) is supported")
    if model.get("byte_fallback"):
        raise TokenizerError(f"{where}: byte-fallback BPE (sentencepiece style) is not the gpt2 vocabulary")

    vocab = tokenizer.get_vocab()  # the BPE vocabulary and the added tokens
    n_tokenizer = max(vocab.values()) + 1
    if n_tokenizer > n_vocab:
        raise TokenizerError(f"{where}: the tokenizer has {n_tokenizer} tokens but the model's embedding only "
                             f"{n_vocab} rows; this tokenizer does not belong to this model")
    by_id = {i: t for t, i in vocab.items()}
    added = tokenizer.added_tokens_decoder  # id -> AddedToken
    tokens, types = [], []
    for i in range(n_vocab):
        if i in added:
            tokens.append(added[i].content)
            types.append(CONTROL if added[i].special else USER_DEFINED)
        elif i in by_id:
            tokens.append(by_id[i])
            types.append(NORMAL)
        else:
            # Rows the embedding has and the tokenizer never produces (Qwen pads 151665 to
            # 151936 for fast matmuls); llama.cpp's own name and type for them.
            tokens.append(f"[PAD{i}]")
            types.append(USER_DEFINED)
    if len(set(tokens)) != len(tokens):
        raise TokenizerError(f"{where}: two ids share one token text; the vocabulary is not a bijection")

    pre, pre_hash = pre_tokenizer_name(tokenizer, where)
    special = _special_ids(tokenizer, vocab, n_tokenizer, where)
    add_bos, add_eos = _adds_special(tokenizer, special)
    return Vocab(tokens=tokens, token_types=[int(t) for t in types], merges=_merges(model), pre=pre,
                 pre_hash=pre_hash, special_ids=special, add_bos=add_bos, add_eos=add_eos,
                 chat_template=_template(tokenizer), n_tokenizer=n_tokenizer)


def _special_ids(tokenizer, vocab: dict[str, int], n_tokenizer: int, where: str) -> dict[str, int]:
    special = {}
    for role in ("bos", "eos", "pad", "unk"):
        token_id = getattr(tokenizer, f"{role}_token_id")
        if token_id is not None:
            special[role] = int(token_id)
    for text in EOT_CANDIDATES:
        if text in vocab:
            special["eot"] = vocab[text]
            break
    for role, token_id in special.items():
        if not 0 <= token_id < n_tokenizer:
            raise TokenizerError(f"{where}: {role} token id {token_id} is outside the vocabulary")
    return special


def _adds_special(tokenizer, special: dict[str, int]) -> tuple[bool, bool]:
    """llama.cpp adds BOS/EOS itself when these say so; mirror what HF's post-processor does."""
    probe = tokenizer.encode("a", add_special_tokens=True)
    bare = tokenizer.encode("a", add_special_tokens=False)
    add_bos = "bos" in special and probe[:1] == [special["bos"]] and bare[:1] != [special["bos"]]
    add_eos = "eos" in special and probe[-1:] == [special["eos"]] and bare[-1:] != [special["eos"]]
    return add_bos, add_eos


def _template(tokenizer) -> str | None:
    template = tokenizer.chat_template
    if isinstance(template, dict):  # several named templates: llama.cpp's default is "default"
        template = template.get("default") or next(iter(template.values()))
    return template


def _is_sentencepiece(spec: dict) -> bool:
    """SentencePiece's BPE as tokenizers writes it: spaces become "▁", and pieces decode back
    through "▁" and byte fallback. Only one that adds no "▁" before the text (Gemma's; Llama 2's
    prepends one, which llama.cpp's add_space_prefix would have to mirror) is taken."""
    norm = spec.get("normalizer") or {}
    return norm.get("type") == "Replace" and norm.get("content") == "\u2581" and "ByteFallback" in json.dumps(spec.get("decoder"))


_BYTE_PIECE = re.compile(r"<0x[0-9A-F]{2}>")


def build_spm_vocab(tokenizer, n_vocab: int, where: str) -> Vocab:
    """llama.cpp's ``llama`` (SentencePiece) vocabulary of a byte-fallback BPE tokenizer (Gemma's).

    llama.cpp's SentencePiece tokenizer merges the pair whose result scores highest, where HF's
    BPE merges by rank; tokenizers keeps no scores, but a SentencePiece BPE model's pieces stand
    in merge order (its scores fall as the id grows: in Gemma 3's published GGUF each of the
    255,474 normal pieces scores 494 - id or 463 - id, lower for every later one), so -id orders
    every merge as the rank does. Only that order is read. ``check_tokenizer_in_llama`` checks the
    ids on export."""
    vocab = tokenizer.get_vocab()
    n_tokenizer = max(vocab.values()) + 1
    if n_tokenizer > n_vocab:
        raise TokenizerError(f"{where}: the tokenizer has {n_tokenizer} tokens but the model's embedding only "
                             f"{n_vocab} rows; this tokenizer does not belong to this model")
    by_id = {i: t for t, i in vocab.items()}
    added = tokenizer.added_tokens_decoder
    tokens, types, scores = [], [], []
    for i in range(n_vocab):
        text = added[i].content if i in added else by_id.get(i, f"[PAD{i}]")
        if i in added:
            kind, score = (CONTROL if added[i].special else USER_DEFINED), 0.0
        elif _BYTE_PIECE.fullmatch(text):
            kind, score = BYTE, 0.0
        elif i in by_id:
            kind, score = NORMAL, -float(i)
        else:
            kind, score = USER_DEFINED, 0.0
        tokens.append(text)
        types.append(int(kind))
        scores.append(score)
    special = _special_ids(tokenizer, vocab, n_tokenizer, where)
    add_bos, add_eos = _adds_special(tokenizer, special)
    return Vocab(tokens=tokens, token_types=types, merges=[], pre="default", pre_hash=None, special_ids=special,
                 add_bos=add_bos, add_eos=add_eos, chat_template=_template(tokenizer), n_tokenizer=n_tokenizer,
                 model="llama", scores=scores)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="print a tokenizer's reference hash and its llama.cpp pre-tokenizer")
    p.add_argument("dirs", nargs="+")
    args = p.parse_args(argv)
    for d in args.dirs:
        tok = load_tokenizer(d)
        h = reference_hash(tok)
        known = PRE_TOKENIZERS.get(h)
        print(f"{d}: {h} {known.name if known else 'UNKNOWN'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
