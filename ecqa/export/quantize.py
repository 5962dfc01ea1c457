"""llama.cpp's own quantizer (``llama_model_quantize`` through llama-cpp-python), with its log
turned into a per-tensor progress bar and a per-tensor record of the types it chose.

Which type each tensor gets is llama.cpp's decision (the K-quant mixes give some attn_v and
ffn_down layers more bits, the output layer Q6_K, and fall back to a 32-block type where a row
is not a multiple of 256). We never re-implement those rules: the dry run asks the same function
with ``dry_run`` set, over a sparse file that has every tensor's shape and none of its data.
"""

from __future__ import annotations

import contextlib
import ctypes
import re
import threading
from collections.abc import Callable, Iterator
from pathlib import Path

from gguf import GGMLQuantizationType
from tqdm import tqdm


class QuantizeError(RuntimeError):
    """llama_model_quantize refused or failed; the message carries its last log lines."""


# The quantizations the exporter offers: name -> llama_cpp constant. Q8_0 is near lossless,
# Q4_K_M the usual edge default; Q6_K and Q5_K_M sit between, Q4_0 is the fastest plain type.
QUANTS = {
    "Q8_0": "LLAMA_FTYPE_MOSTLY_Q8_0",
    "Q6_K": "LLAMA_FTYPE_MOSTLY_Q6_K",
    "Q5_K_M": "LLAMA_FTYPE_MOSTLY_Q5_K_M",
    "Q4_K_M": "LLAMA_FTYPE_MOSTLY_Q4_K_M",
    "Q4_0": "LLAMA_FTYPE_MOSTLY_Q4_0",
}

# One line per tensor; the new type is "converting to T" when quantizing, "(T)" in a dry run,
# absent when the tensor is copied as it is:
# "[  12/ 339] blk.0.attn_q.weight  - [  576,   576,     1,     1], type =    f32, converting to q8_0 .. size = ..."
_TENSOR_LINE = re.compile(r"\[\s*(\d+)/\s*(\d+)\]\s+(\S+)\s+-\s+\[[^\]]*\],\s+type =\s*(\w+),(.*)$")
_NEW_TYPE = re.compile(r"converting to (\w+)|\((\w+)\)\s*$")
_LOG_LOCK = threading.Lock()  # llama.cpp has one global log callback


def parse_quants(text: str | list[str] | tuple[str, ...] | None) -> list[str]:
    """``"Q4_K_M,q8_0"`` -> ``["Q4_K_M", "Q8_0"]``; unknown names are an error listing the known."""
    if not text:
        return []
    items = text.split(",") if isinstance(text, str) else list(text)
    out = []
    for item in items:
        name = item.strip().upper()
        if not name:
            continue
        if name not in QUANTS:
            raise ValueError(f"unknown quantization {item.strip()!r}; known: {', '.join(QUANTS)}")
        if name not in out:
            out.append(name)
    return out


def ftype(quant: str) -> int:
    import llama_cpp

    return int(getattr(llama_cpp, QUANTS[quant]))


def ggml_type(name: str) -> GGMLQuantizationType:
    return GGMLQuantizationType[name.upper()]


@contextlib.contextmanager
def llama_log(on_line: Callable[[str], None]) -> Iterator[None]:
    """Send llama.cpp's log, whole lines only, to ``on_line`` while the block runs; then give it
    back to llama-cpp-python's own handler. llama.cpp has one global log callback."""
    import llama_cpp
    from llama_cpp import _logger

    pending = [""]

    @llama_cpp.llama_log_callback
    def callback(level, text, user_data):
        # a quantizer's tensor line arrives in several pieces
        pending[0] += text.decode("utf-8", errors="replace")
        *whole, pending[0] = pending[0].split("\n")
        for line in whole:
            on_line(line)

    with _LOG_LOCK:
        llama_cpp.llama_log_set(callback, ctypes.c_void_p(0))
        try:
            yield
        finally:
            llama_cpp.llama_log_set(_logger.llama_log_callback, ctypes.c_void_p(0))
            if pending[0]:
                on_line(pending[0])


def quantize(src: str | Path, dst: str | Path, quant: str, threads: int = 0, progress: bool = False,
             dry_run: bool = False, imatrix: dict | None = None) -> dict[str, GGMLQuantizationType]:
    """Quantize GGUF ``src`` into ``dst`` with llama.cpp's ``quant`` mix. Returns the type llama.cpp
    chose for every tensor. With ``dry_run`` nothing is written and no tensor data is read.
    ``imatrix``: GGUF weight name -> importance per input column (``ecqa.export.imatrix``)."""
    import llama_cpp

    from ecqa.export.imatrix import ImatrixParam

    params = llama_cpp.llama_model_quantize_default_params()
    params.ftype = ftype(quant)
    params.nthread = threads
    params.dry_run = dry_run
    held = ImatrixParam(imatrix) if imatrix else None  # alive until the quantizer returns
    if held is not None:
        params.imatrix = held.pointer()
    lines: list[str] = []
    types: dict[str, GGMLQuantizationType] = {}
    bar = tqdm(desc=f"{Path(dst).name}", unit="tensor", disable=not progress or dry_run, leave=False)

    waiting: list[str] = []  # a tensor whose line broke off (with an imatrix, a note comes in between)

    def on_line(line: str) -> None:
        lines.append(line)
        m = _TENSOR_LINE.search(line)
        if not m:
            if waiting and (cont := re.match(r"converting to (\w+)", line)):
                types[waiting.pop()] = ggml_type(cont.group(1))
            return
        done, total, name, old, rest = m.groups()
        new = _NEW_TYPE.search(rest)
        types[name] = ggml_type(next(g for g in new.groups() if g) if new else old)
        waiting[:] = [name] if not new and "size =" not in rest else []
        bar.total = int(total)
        bar.update(1)

    try:
        with llama_log(on_line):
            rc = llama_cpp.llama_model_quantize(str(src).encode(), str(dst).encode(), ctypes.byref(params))
    finally:
        bar.close()
    if rc != 0:
        tail = "\n".join(line for line in lines[-8:] if line.strip())
        raise QuantizeError(f"llama_model_quantize {Path(src).name} -> {quant} failed (code {rc}):\n{tail}")
    if not types:
        raise QuantizeError(f"llama_model_quantize {Path(src).name} -> {quant}: no tensor was reported")
    return types
