"""Importance matrices: measured with the HF model, read by llama.cpp's quantizer."""

from __future__ import annotations

import numpy as np
import pytest

from ecqa.export.convert import Reader, export
from ecqa.export.imatrix import compute_imatrix, load_imatrix, save_imatrix
from ecqa.training.data import parse_example

ROWS = [{"question": q, "pattern": p, "family": "t"} for q, p in [
    ("What color is the sofa in the living room?", "V2 living room > V3 sofa > A color"),
    ("Where are my scissors?", "V4 scissors > V3 ?"),
    ("How many cups are on the table?", "V3 table > V4 cup > A count"),
]]


@pytest.fixture(scope="module")
def imatrix(tiny_qwen2_dir):
    return compute_imatrix(tiny_qwen2_dir, [parse_example(r) for r in ROWS], batch_size=2)


def test_one_entry_per_linear_weight_one_value_per_input_column(imatrix, tiny_qwen2_dir):
    import json

    cfg = json.loads((tiny_qwen2_dir / "config.json").read_text())
    h, inter, n = cfg["hidden_size"], cfg["intermediate_size"], cfg["num_hidden_layers"]
    want = {f"blk.{i}.{t}.weight": h for i in range(n) for t in ("attn_q", "attn_k", "attn_v", "attn_output",
                                                                    "ffn_gate", "ffn_up")}
    want |= {f"blk.{i}.ffn_down.weight": inter for i in range(n)}
    assert {k: v.shape[0] for k, v in imatrix.items()} == want
    for v in imatrix.values():
        assert v.dtype == np.float32 and np.isfinite(v).all() and (v >= 0).all() and v.max() > 0


def test_padding_is_left_out(imatrix, tiny_qwen2_dir):
    one_by_one = compute_imatrix(tiny_qwen2_dir, [parse_example(r) for r in ROWS], batch_size=1)
    for name, v in imatrix.items():
        np.testing.assert_allclose(one_by_one[name], v, rtol=1e-4, err_msg=name)


def test_save_load_and_bad_files(imatrix, tmp_path):
    save_imatrix(tmp_path / "im.npz", imatrix)
    back = load_imatrix(tmp_path / "im.npz")
    assert back.keys() == imatrix.keys() and all(np.array_equal(back[k], imatrix[k]) for k in back)
    with pytest.raises(FileNotFoundError, match="no such importance matrix"):
        load_imatrix(tmp_path / "missing.npz")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="not an importance matrix"):
        load_imatrix(tmp_path / "junk.npz")
    np.savez(tmp_path / "neg.npz", x=np.array([-1.0], dtype=np.float32))
    with pytest.raises(ValueError, match="non-negative float32"):
        load_imatrix(tmp_path / "neg.npz")


@pytest.mark.slow
@pytest.mark.llama
def test_the_quantizer_uses_it(imatrix, tiny_qwen2_dir, tmp_path):
    """The same export with and without the matrix: llama.cpp rounds differently with it, and the
    manifest records which matrix was used."""
    save_imatrix(tmp_path / "im.npz", imatrix)
    plain = export(tiny_qwen2_dir, tmp_path / "plain", "f16", ["Q4_0"], progress=False, name="t")
    weighted = export(tiny_qwen2_dir, tmp_path / "im", "f16", ["Q4_0"], progress=False, name="t",
                      imatrix=tmp_path / "im.npz")
    assert "imatrix" not in plain["files"]["t-Q4_0.gguf"]
    assert weighted["files"]["t-Q4_0.gguf"]["imatrix"]["tensors"] == len(imatrix)

    def data(path, name):
        return next(t.data for t in Reader(path).tensors if t.name == name).tobytes()

    name = "blk.0.ffn_down.weight"
    assert data(tmp_path / "plain/t-Q4_0.gguf", name) != data(tmp_path / "im/t-Q4_0.gguf", name)
    assert data(tmp_path / "plain/t-f16.gguf", name) == data(tmp_path / "im/t-f16.gguf", name)
