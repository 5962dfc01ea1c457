"""HF model directory -> GGUF for llama.cpp, then llama.cpp's own quantizer.

    from ecqa.export.convert import export, dry_run
    export("checkpoints/runs/smollm2-135m-lora-cpu/merged", "exports/smollm2", "f16", ["Q8_0", "Q4_K_M"])
    dry_run("configs/export/shapes/qwen2.5-7b-instruct.json", ["Q8_0", "Q4_K_M"])

One class per HF architecture, looked up by the config's ``architectures`` entry
(``ecqa.export.architectures.REGISTRY``). A class overrides small hooks (read the
hyperparameters, write them, change a tensor on its way out); its base,
``ModelConverter``, fixes the order of everything else: check the source, plan every tensor
(name, shape, type); this module writes the file and reads it back. The tensor names are data
(:mod:`ecqa.export.tensor_map`).

Every file is written under a temporary name in a staging directory beside the outputs, read
back with GGUFReader (names, shapes, types, a checksum of every tensor's bytes, the metadata)
and only then renamed into place; on any error the staging directory goes and nothing is left.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import os
import shutil
import tempfile
import time
import zlib
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from importlib.metadata import version
from pathlib import Path
from typing import Any

import numpy as np
from gguf import GGML_QUANT_VERSION, GGMLQuantizationType, GGUFReader, GGUFWriter
from tqdm import tqdm

from ecqa.confidence import calibration_path
from ecqa.export import tensor_map
from ecqa.export.architectures import (
    OUTTYPES,
    ExportError,
    MetaSource,
    ModelConverter,
    Q,
    SafetensorsSource,
    TensorPlan,
    converter_for,
    read_config,
    tensor_nbytes,
)
from ecqa.export.tokenizer import TokenizerError, Vocab, build_vocab, load_tokenizer
from ecqa.io import OutputExistsError, atomic_write_text, sha256_file
from ecqa.prompts import parse_messages

CONVERTER_VERSION = "2"  # 2: the metadata llama.cpp's converter writes (general.type, key_length, ...)


# Files that define a model's behaviour; their sha256s make up the source fingerprint.
SOURCE_FILES = ("config.json", "generation_config.json", "tokenizer.json", "tokenizer_config.json",
                "special_tokens_map.json", "vocab.json", "merges.txt", "added_tokens.json", "chat_template.jinja")


# ---------------------------------------------------------------------------------------------
# Sources: where tensors come from. Both give HF names and numpy-order shapes; only the real one
# has data.


# ---------------------------------------------------------------------------------------------
# The registry: one converter class per HF architecture.


# ---------------------------------------------------------------------------------------------
# Writing and reading back.


def encode(data: np.ndarray, qtype: GGMLQuantizationType, name: str) -> np.ndarray:
    """float32 data -> the bytes of ``qtype`` (as the numpy array GGUFWriter writes)."""
    from gguf import quants

    if not np.isfinite(data).all():
        raise ExportError(f"{name}: the source has NaN or infinite values")
    if qtype == Q.F32:
        return np.ascontiguousarray(data, dtype=np.float32)
    if qtype == Q.F16:
        out = data.astype(np.float16)
        if not np.isfinite(out).all():
            raise ExportError(f"{name}: values beyond f16's range (65504); export as bf16 or f32")
        return out
    return quants.quantize(np.ascontiguousarray(data, dtype=np.float32), qtype)


def _crc(data: np.ndarray) -> int:
    return zlib.crc32(np.ascontiguousarray(data).view(np.uint8).reshape(-1))


def write_gguf(path: Path, arch: str, plans: list[TensorPlan], metadata, tensor_data, progress: bool = False,
               sparse: bool = False, desc: str = "") -> dict[str, int]:
    """Write ``plans`` to ``path``: ``metadata(writer)`` adds the key/values, ``tensor_data(plan)``
    gives each tensor as float32 (already in llama.cpp's layout). Returns name -> crc32 of the
    bytes written. ``sparse`` writes shapes and no data (a hole of the right size): enough for
    llama.cpp's quantizer to plan a dry run over a 14B model without 28 GB of disk."""

    w = GGUFWriter(str(path), arch)
    metadata(w)
    for p in plans:
        # the dtype argument only matters without raw_dtype; shapes stay in numpy order
        w.add_tensor_info(p.name, p.shape, np.dtype(np.float32), p.nbytes, raw_dtype=p.type)
    w.write_header_to_file()
    w.write_kv_data_to_file()
    w.write_ti_data_to_file()
    crcs = {}
    try:
        if sparse:
            fout = w.fout[0]
            w.write_padding(fout, fout.tell())
            fout.truncate(fout.tell() + sum(GGUFWriter.ggml_pad(p.nbytes, w.data_alignment) for p in plans))
            return crcs
        for p in tqdm(plans, desc=desc or path.name, unit="tensor", disable=not progress, leave=False):
            data = encode(tensor_data(p), p.type, p.hf_name)
            if data.nbytes != p.nbytes:
                raise ExportError(f"{p.name}: {data.nbytes} bytes encoded, {p.nbytes} planned")
            crcs[p.name] = _crc(data)
            w.write_tensor_data(data)
    finally:
        w.close()
    return crcs


class Reader(GGUFReader):
    """GGUFReader over a plain ndarray view of its memory map: the same parse, about 3.5x faster
    on a 152k-token vocabulary (numpy's memmap subclass pays for each of a million slices)."""

    @property
    def data(self) -> np.ndarray:
        return self._plain

    @data.setter
    def data(self, value: np.ndarray) -> None:
        self._plain = np.asarray(value).view(np.ndarray)


def field(reader, key: str, default: Any = None) -> Any:
    f = reader.fields.get(key)
    return default if f is None else f.contents()


def read_back(path: Path, arch: str, expect: dict[str, tuple[tuple[int, ...], GGMLQuantizationType | None]],
              crcs: dict[str, int] | None = None, kv: dict[str, Any] | None = None) -> dict:
    """Open ``path`` with GGUFReader and check every tensor (name, shape, type, and the crc32 of
    its bytes where known) and the key/values in ``kv``. Returns what the manifest records."""
    try:
        reader = Reader(path)
    except (ValueError, OSError) as e:
        raise ExportError(f"{path.name}: does not read back as GGUF: {e}") from None
    problems = []
    if field(reader, "general.architecture") != arch:
        problems.append(f"general.architecture {field(reader, 'general.architecture')!r} != {arch!r}")
    for key, want in (kv or {}).items():
        got = field(reader, key)
        if isinstance(want, float) and isinstance(got, float):
            ok = abs(got - want) <= 1e-6 * max(1.0, abs(want))
        else:
            ok = got == want
        if not ok:
            problems.append(f"{key}: {str(got)[:60]!r} != {str(want)[:60]!r}")
    names = [t.name for t in reader.tensors]
    if sorted(names) != sorted(expect):
        problems.append(f"tensors {sorted(set(names) ^ set(expect))[:4]} differ")
    types: Counter[str] = Counter()
    n_elements = n_bytes = 0
    for t in reader.tensors:
        shape = tuple(int(x) for x in reversed(t.shape.tolist()))  # GGUF stores ne order
        want_shape, want_type = expect.get(t.name, (None, None))
        if want_shape is not None and shape != tuple(want_shape):
            problems.append(f"{t.name}: shape {shape} != {tuple(want_shape)}")
        if want_type is not None and t.tensor_type != want_type:
            problems.append(f"{t.name}: type {t.tensor_type.name} != {want_type.name}")
        if crcs and t.name in crcs and _crc(t.data) != crcs[t.name]:
            problems.append(f"{t.name}: bytes differ from what was written")
        types[t.tensor_type.name] += 1
        n_elements += int(t.n_elements)
        n_bytes += int(t.n_bytes)
    if problems:
        raise ExportError(f"{path.name} failed its read-back check: " + "; ".join(problems[:6]))
    return {"tensors": len(names), "parameters": n_elements, "tensor_bytes": n_bytes,
            "bits_per_weight": round(8 * n_bytes / n_elements, 3), "tensor_types": dict(sorted(types.items())),
            "file_type": field(reader, "general.file_type")}


def file_record(path: Path, info: dict, **extra) -> dict:
    return {"sha256": sha256_file(path), "bytes": path.stat().st_size, **info, **extra,
            "converter": converter_info()}


def converter_info() -> dict:
    import gguf

    info = {"name": "ecqa.export", "version": CONVERTER_VERSION, "gguf": getattr(gguf, "__version__", None)}
    with contextlib.suppress(ImportError):
        import llama_cpp

        info["llama_cpp_python"] = llama_cpp.__version__
    if info["gguf"] is None:
        info["gguf"] = version("gguf")
    return info


def source_fingerprint(model_dir: Path, weight_files: list[Path]) -> dict:
    """sha256 of every file that defines the model, and one sha256 over them all."""
    files = {p.name: sha256_file(p) for p in sorted({*weight_files, *(model_dir / f for f in SOURCE_FILES)})
             if p.is_file()}
    combined = "".join(f"{name} {digest}\n" for name, digest in sorted(files.items()))

    return {"sha256": hashlib.sha256(combined.encode()).hexdigest(), "files": files}


def default_name(model_dir: Path) -> str:
    # RUN/merged and RUN/adapter are named after their run
    path = model_dir.resolve()
    return path.parent.name if path.name in ("merged", "adapter") else path.name


# ---------------------------------------------------------------------------------------------
# Output: a staging directory beside the results, renamed into place at the end.


@contextlib.contextmanager
def staged_outputs(out_dir: Path, names: list[str], force: bool) -> Iterator[Path]:
    """Yield a staging directory inside ``out_dir``; on success move every file in it to
    ``out_dir`` (the manifest last, so a manifest never lists a file that is not there yet).
    ``names`` are the GGUFs to write; an existing manifest.json is not a clash: it is merged."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise OutputExistsError(f"{out_dir} exists and is not a directory")
    clash = [n for n in names if (out_dir / n).exists()]
    if clash and not force:
        raise OutputExistsError(f"{out_dir}: {', '.join(clash)} already exist(s); pass --force to replace")
    created = not out_dir.exists()
    out_dir.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=".export-", suffix=".tmp", dir=out_dir))
    try:
        yield stage
        staged = sorted(stage.iterdir(), key=lambda p: p.name == "manifest.json")
        for p in staged:
            os.replace(p, out_dir / p.name)
            # a confidence calibration fitted on the file replaced is not this file's (ecqa calibrate)
            calibration_path(out_dir / p.name).unlink(missing_ok=True)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        if created:
            with contextlib.suppress(OSError):
                out_dir.rmdir()  # only when empty: we made it and nothing else is there
        raise
    shutil.rmtree(stage, ignore_errors=True)


def write_manifest(stage: Path, out_dir: Path, files: dict[str, dict]) -> dict:
    """manifest.json describes every GGUF in ``out_dir``: this export's files, plus the entries
    of an earlier manifest for files that are still there (a base model and its adapters)."""
    old = {}
    with contextlib.suppress(FileNotFoundError, ValueError, KeyError):
        old = json.loads((out_dir / "manifest.json").read_text())["files"]
    merged = {n: r for n, r in old.items() if n not in files and (out_dir / n).exists()}
    merged.update(files)
    manifest = {"format": "ecqa-gguf-export/1", "updated": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                "files": dict(sorted(merged.items()))}
    atomic_write_text(stage / "manifest.json", json.dumps(manifest, indent=2) + "\n")
    return manifest


def check_tokenizer_in_llama(path: Path, tokenizer, texts: list[str]) -> None:
    """Load the written vocabulary in llama.cpp and compare its ids with HF's: a wrong merge
    list, token type or pre-tokenizer shows here, before the file is trusted."""
    try:
        from llama_cpp import Llama
    except ImportError:
        return
    from ecqa.export.quantize import llama_log

    log: list[str] = []
    with llama_log(log.append):  # a vocab-only load warns about its context; nothing to show a user
        llm = Llama(model_path=str(path), vocab_only=True, verbose=False)
    try:
        for text in texts:
            want = tokenizer.encode(text, add_special_tokens=False)
            got = llm.tokenize(text.encode("utf-8"), add_bos=False, special=True)
            if got != want:
                raise ExportError(f"{path.name}: llama.cpp tokenizes {text[:40]!r} as {got[:10]}, HF as {want[:10]}")
    finally:
        llm.close()


# ---------------------------------------------------------------------------------------------
# The two entry points.


@dataclass
class Prepared:
    """A model read and checked, ready to write in any type."""

    model_dir: Path
    conv: ModelConverter
    source: SafetensorsSource | MetaSource
    vocab: Vocab | None
    tokenizer: Any
    name: str

    def metadata(self, outtype_ftype: int):
        def add(w: GGUFWriter) -> None:
            w.add_type("model")
            w.add_name(self.name)
            w.add_basename(self.name)
            n = sum(int(np.prod(s)) for hf, s in self.source.shapes.items()
                    if tensor_map.gguf_name(hf, self.conv.block_map) and not (self.conv.hp.tied and hf == "lm_head.weight"))
            from gguf.utility import size_label

            w.add_size_label(size_label(n, n, 0, 0))
            w.add_file_type(outtype_ftype)
            w.add_quantization_version(GGML_QUANT_VERSION)  # in every file, as llama.cpp's converter writes it
            self.conv.write_hparams(w)
            if self.vocab is not None:
                self.vocab.write(w)
        return add

    def tensor_data(self, p: TensorPlan) -> np.ndarray:
        return self.conv.transform(p.name, self.source.get(p.hf_name))


def prepare(model_dir: str | Path, name: str | None = None) -> Prepared:
    """Read and check everything a real export needs, before any output exists."""
    model_dir = Path(model_dir)
    config = read_config(model_dir)
    if (model_dir / "adapter_config.json").exists():
        raise ExportError(f"{model_dir}: a LoRA adapter; export it with ecqa.export.lora (or `ecqa merge` it first)")
    conv = converter_for(config, model_dir)
    source = SafetensorsSource(model_dir)
    conv.map_tensors(source.shapes)  # shape errors before the tokenizer's cost
    tok = load_tokenizer(model_dir)
    try:
        vocab = build_vocab(tok, conv.hp.n_vocab, str(model_dir))
    except TokenizerError as e:
        raise ExportError(str(e)) from None
    return Prepared(model_dir, conv, source, vocab, tok, name or default_name(model_dir))


def export(model_dir: str | Path, out_dir: str | Path, outtype: str = "f16", quants: list[str] | tuple = (),
           force: bool = False, progress: bool = True, name: str | None = None, threads: int = 0,
           imatrix: str | Path | None = None) -> dict:
    """Convert HF model ``model_dir`` to ``out_dir/NAME-OUTTYPE.gguf`` and quantize it to
    ``NAME-QUANT.gguf`` for each of ``quants``; write ``manifest.json``. Returns the manifest.
    ``imatrix``: an importance matrix (.npz, ``python -m ecqa.export.imatrix``) for the quantizer."""
    from ecqa.export.imatrix import load_imatrix
    from ecqa.export.quantize import QuantizeError, ftype, parse_quants, quantize

    if outtype not in OUTTYPES:
        raise ExportError(f"unknown outtype {outtype!r}; known: {', '.join(OUTTYPES)}")
    try:
        quants = parse_quants(list(quants))
    except ValueError as e:
        raise ExportError(str(e)) from None
    t0 = time.perf_counter()
    importance, imatrix_rec = None, None
    if imatrix is not None:
        importance = load_imatrix(imatrix)  # fails before any output is staged
        imatrix_rec = {"path": str(imatrix), "sha256": sha256_file(Path(imatrix)), "tensors": len(importance)}
    m = prepare(model_dir, name)
    base_name = f"{m.name}-{outtype}.gguf"
    quant_names = {q: f"{m.name}-{q}.gguf" for q in quants if not (q == "Q8_0" and outtype == "q8_0")}
    out_dir = Path(out_dir)
    source = {"path": str(m.model_dir), "architecture": m.conv.config["architectures"][0],
              **source_fingerprint(m.model_dir, m.source.files)}
    tokenizer = {"pre": m.vocab.pre, "reference_hash": m.vocab.pre_hash, "tokens": m.vocab.n_tokenizer,
                 "vocab_rows": m.conv.hp.n_vocab, "special_ids": m.vocab.special_ids}
    with staged_outputs(out_dir, [base_name, *quant_names.values()], force) as stage:
        plans = m.conv.plan(m.source.shapes, outtype)
        base = stage / base_name
        crcs = write_gguf(base, m.conv.arch, plans, m.metadata(OUTTYPES[outtype][1]),
                          m.tensor_data, progress, desc=base_name)
        expect = {p.name: (p.shape, p.type) for p in plans}
        kv = {"tokenizer.ggml.pre": m.vocab.pre, "general.file_type": int(OUTTYPES[outtype][1]),
              f"{m.conv.arch}.block_count": m.conv.hp.n_layer, "general.name": m.name}
        info = read_back(base, m.conv.arch, expect, crcs, kv)
        check_tokenizer_in_llama(base, m.tokenizer, _tokenizer_probe_texts(m.tokenizer))
        files = {base_name: file_record(base, info, kind="model", type=outtype, source=source, tokenizer=tokenizer)}

        if quant_names:
            # Quantize from a float file, never from an already quantized one: q8_0 output gets a
            # temporary intermediate in the source's own precision (lossless for it).
            qsrc, qsrc_name = base, base_name
            if outtype == "q8_0":
                inter = "f32" if m.source.dtype == "F32" else ("bf16" if m.source.dtype == "BF16" else "f16")
                qsrc = stage / f".{m.name}-{inter}.intermediate"
                qsrc_name = f"{m.name}-{inter} (an intermediate, not kept)"
                iplans = m.conv.plan(m.source.shapes, inter)
                write_gguf(qsrc, m.conv.arch, iplans, m.metadata(OUTTYPES[inter][1]), m.tensor_data, progress,
                           desc=f"{m.name}-{inter} (intermediate)")
            for q, fname in quant_names.items():
                try:
                    types = quantize(qsrc, stage / fname, q, threads=threads, progress=progress, imatrix=importance)
                except QuantizeError as e:
                    raise ExportError(str(e)) from None
                qexpect = {p.name: (p.shape, types.get(p.name)) for p in plans}
                qinfo = read_back(stage / fname, m.conv.arch, qexpect, None,
                                  {"general.file_type": ftype(q), "tokenizer.ggml.pre": m.vocab.pre})
                files[fname] = file_record(stage / fname, qinfo, kind="model", type=q, quantized_from=qsrc_name,
                                           source=source, tokenizer=tokenizer,
                                           **({"imatrix": imatrix_rec} if imatrix_rec else {}))
            if qsrc != base:
                qsrc.unlink()
        for rec in files.values():
            rec["seconds"] = round(time.perf_counter() - t0, 1)
        manifest = write_manifest(stage, out_dir, files)
    return manifest


def _tokenizer_probe_texts(tokenizer) -> list[str]:
    from ecqa.export.tokenizer import REFERENCE_TEXT

    # the reference text, and a prompt in the model's own chat template (its special tokens parsed as specials)
    messages = parse_messages("Where is the red mug?")
    if tokenizer.chat_template:
        return [REFERENCE_TEXT, tokenizer.apply_chat_template(messages, add_generation_prompt=True, tokenize=False)]
    return [REFERENCE_TEXT, "<|im_start|>system\n" + messages[0]["content"] + "<|im_end|>\n"]


# ---------------------------------------------------------------------------------------------
# Dry run: sizes for a config alone.

DRY_RUN_QUANTS = ("Q8_0", "Q6_K", "Q5_K_M", "Q4_K_M", "Q4_0")
GIB = 1024 ** 3


def dry_run(config_path: str | Path, quants: list[str] | tuple = DRY_RUN_QUANTS, outtype: str = "f16",
            n_ctx: tuple[int, ...] | list[int] = (4096,), tokenizer_dir: str | Path | None = None) -> dict:
    """File size and memory of each type for the model ``config_path`` (a config.json or a model
    directory), with no weights: the real converter plans the tensors of the HF model built on
    the meta device and writes a sparse GGUF, and llama.cpp's quantizer runs in dry-run mode over
    it, choosing every tensor's type exactly as a real quantization would."""
    from ecqa.export.quantize import parse_quants, quantize

    config_path = Path(config_path)
    config = read_config(config_path)
    conv = converter_for(config, config_path)
    source = MetaSource(config)
    vocab = None
    if tokenizer_dir is not None:
        vocab = build_vocab(load_tokenizer(tokenizer_dir), conv.hp.n_vocab, str(tokenizer_dir))
    m = Prepared(config_path, conv, source, vocab, None, config.get("_name_or_path") or config_path.stem)
    plans = conv.plan(source.shapes, outtype)
    hp = conv.hp
    kv_per_token = 2 * hp.n_layer * hp.n_head_kv * hp.head_dim * 2  # K and V, f16, every layer
    rows = []
    with tempfile.TemporaryDirectory(prefix="ecqa-dry-run-") as tmp:
        base = Path(tmp) / "sparse.gguf"
        write_gguf(base, conv.arch, plans, m.metadata(OUTTYPES[outtype][1]), None, sparse=True)
        header = base.stat().st_size - sum(GGUFWriter.ggml_pad(p.nbytes, 32) for p in plans)
        candidates = [(outtype, {p.name: p.type for p in plans})]
        for q in parse_quants(list(quants)):
            candidates.append((q, quantize(base, Path(tmp) / "never-written.gguf", q, dry_run=True)))
        shapes = {p.name: p.shape for p in plans}
        n_params = sum(int(np.prod(s)) for s in shapes.values())
        for label, types in candidates:
            tensor_bytes = sum(tensor_nbytes(shapes[n], types[n]) for n in shapes)
            file_bytes = header + sum(GGUFWriter.ggml_pad(tensor_nbytes(shapes[n], types[n]), 32) for n in shapes)
            rows.append({"type": label, "bits_per_weight": round(8 * tensor_bytes / n_params, 2),
                         "file_bytes": file_bytes, "file_gib": round(file_bytes / GIB, 2),
                         "tensor_types": dict(sorted(Counter(t.name for t in types.values()).items())),
                         "tensors": {n: types[n].name for n in shapes},
                         "memory_gib": {str(c): round((tensor_bytes + c * kv_per_token) / GIB, 2) for c in n_ctx}})
    return {"model": str(config_path), "architecture": config["architectures"][0], "parameters": n_params,
            "hparams": dataclasses.asdict(hp), "kv_cache_bytes_per_token": kv_per_token, "n_ctx": list(n_ctx),
            "metadata_bytes": header, "rows": rows}


def format_dry_run(result: dict) -> str:
    ctxs = result["n_ctx"]
    head = "| type | bits/weight | file (GiB) | " + " | ".join(f"weights + KV @ {c} (GiB)" for c in ctxs) + " |"
    lines = [f"{result['model']}: {result['architecture']}, {result['parameters'] / 1e9:.2f} B parameters, "
             f"KV cache {result['kv_cache_bytes_per_token'] / 1024:.0f} KiB/token (f16)", "", head,
             "|" + "---|" * (3 + len(ctxs))]
    for r in result["rows"]:
        mem = " | ".join(f"{r['memory_gib'][str(c)]:.2f}" for c in ctxs)
        lines.append(f"| {r['type']} | {r['bits_per_weight']:.2f} | {r['file_gib']:.2f} | {mem} |")
    return "\n".join(lines)
