"""Importance matrices for llama.cpp's quantizer, computed with the HF model on the task's data.

llama.cpp quantizes each row of a weight matrix to minimise a weighted squared error; with an
importance matrix the weight of column j is the mean square of that column's input activation
(what ``llama-imatrix`` measures over a calibration text), so the columns that carry signal keep
their precision. We measure the same statistic with forward hooks on every ``nn.Linear`` of the
merged HF model, over the task's own conversations (prompt and answer, rendered by the model's
chat template, as in training), and hand it to ``llama_model_quantize`` through
``llama_model_quantize_params.imatrix`` (an array of {name, data, size}, ended by a NULL name).

A tuned model's task is narrow: a calibration set of a few hundred of its own examples matches
what it will see far better than generic text.

    imatrix = compute_imatrix("checkpoints/demo/merged", load_examples("data/ecqa", "train", 512, 64, 0))
"""

from __future__ import annotations

import argparse
import ctypes
import io
from pathlib import Path

import numpy as np
from tqdm import tqdm

from ecqa.export.tensor_map import gguf_name
from ecqa.io import atomic_write_bytes
from ecqa.training.data import load_examples


def compute_imatrix(model_dir: str | Path, examples: list[dict], batch_size: int = 16,
                    progress: bool = False) -> dict[str, np.ndarray]:
    """GGUF weight name -> mean square of each input column over the examples' tokens (float32).

    ``examples``: ``{"prompt": messages, "completion": messages}`` (ecqa.training.data). Padding
    tokens are left out of the mean. The embedding and the output layer get no entry: llama.cpp
    reads rows of the first, and quantizes the second by its own rule.
    """
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    if not examples:
        raise ValueError("compute_imatrix: no calibration examples")
    tok = AutoTokenizer.from_pretrained(model_dir)
    model = AutoModelForCausalLM.from_pretrained(model_dir, dtype=torch.float32)
    model.eval()
    sums: dict[str, torch.Tensor] = {}
    counts: dict[str, int] = {}
    mask: list[torch.Tensor] = []  # the current batch's non-padding positions, flattened

    def hook(name: str):
        def record(module, inputs, output):
            x = inputs[0].reshape(-1, inputs[0].shape[-1])[mask[0]].double()
            sums[name] = sums.get(name, 0) + (x * x).sum(0)
            counts[name] = counts.get(name, 0) + x.shape[0]
        return record

    handles = []
    for module_name, module in model.named_modules():
        if isinstance(module, torch.nn.Linear) and module_name != "lm_head":
            handles.append(module.register_forward_hook(hook(gguf_name(module_name + ".weight"))))
    texts = [tok.apply_chat_template(e["prompt"] + e["completion"], tokenize=False) for e in examples]
    if tok.pad_token is None:
        tok.pad_token = tok.eos_token
    try:
        with torch.inference_mode():
            for i in tqdm(range(0, len(texts), batch_size), desc="imatrix", unit="batch", disable=not progress):
                batch = tok(texts[i:i + batch_size], return_tensors="pt", padding=True, add_special_tokens=False)
                mask[:] = [batch["attention_mask"].reshape(-1).bool()]
                model(**batch)
    finally:
        for h in handles:
            h.remove()
    return {name: (sums[name] / counts[name]).float().numpy() for name in sums}


class ImatrixParam:
    """The ``llama_model_quantize_params.imatrix`` array for ``imatrix``; keeps its buffers alive
    while the quantizer reads them (hold the object until llama_model_quantize returns)."""

    def __init__(self, imatrix: dict[str, np.ndarray]):
        import llama_cpp

        self.arrays = [np.ascontiguousarray(v, dtype=np.float32) for v in imatrix.values()]
        self.names = [name.encode() for name in imatrix]
        entries = (llama_cpp.llama_model_imatrix_data * (len(self.arrays) + 1))()
        for entry, name, data in zip(entries, self.names, self.arrays):
            entry.name = name
            entry.data = data.ctypes.data_as(ctypes.POINTER(ctypes.c_float))
            entry.size = data.size
        entries[len(self.arrays)].name = None  # the end
        self.entries = entries

    def pointer(self):
        import llama_cpp

        return ctypes.cast(self.entries, ctypes.POINTER(llama_cpp.llama_model_imatrix_data))


def save_imatrix(path: str | Path, imatrix: dict[str, np.ndarray]) -> None:
    """An .npz beside the exports, so a requantization reuses it (written atomically)."""

    buf = io.BytesIO()
    np.savez(buf, **imatrix)
    atomic_write_bytes(path, buf.getvalue())


def load_imatrix(path: str | Path) -> dict[str, np.ndarray]:
    """An .npz written by :func:`save_imatrix`; a clear error for anything else."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such importance matrix (python -m ecqa.export.imatrix writes one)")
    try:
        with np.load(path, allow_pickle=False) as f:
            out = {k: f[k] for k in f.files}
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: not an importance matrix .npz ({e})") from None
    for name, v in out.items():
        if v.ndim != 1 or v.dtype != np.float32 or not np.isfinite(v).all() or (v < 0).any():
            raise ValueError(f"{path}: {name}: expected finite non-negative float32 values, one per input column")
    if not out:
        raise ValueError(f"{path}: the importance matrix is empty")
    return out


def main(argv: list[str] | None = None) -> int:
    """python -m ecqa.export.imatrix --model MERGED_DIR --data DATA_DIR --out FILE.npz"""

    parser = argparse.ArgumentParser(prog="python -m ecqa.export.imatrix", description=__doc__.split("\n")[0])
    parser.add_argument("--model", required=True, help="the merged HF model the GGUF is exported from")
    parser.add_argument("--data", required=True, help="the dataset directory (ecqa data generate)")
    parser.add_argument("--split", default="train")
    parser.add_argument("--parse", type=int, default=512, help="question examples")
    parser.add_argument("--perceive", type=int, default=64, help="perception examples")
    parser.add_argument("--out", required=True)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    examples = load_examples(args.data, args.split, args.parse, args.perceive, args.seed)
    imatrix = compute_imatrix(args.model, examples, progress=True)
    save_imatrix(args.out, imatrix)
    print(f"{args.out}: {len(imatrix)} tensors from {len(examples)} examples")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
