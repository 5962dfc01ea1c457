"""A HF model under transformers: greedy generation in left-padded batches of similar length.
The engine of a training run before export (``ecqa eval --model RUN``) and of ``ecqa serve
engine=transformers``; ``generate(conversations, progress, task)`` is the interface
``ecqa.inference.llama.LlamaModel`` shares."""

from __future__ import annotations

from pathlib import Path

from ecqa.adapters import adapter_base, adapter_dir_of


def check_hf_model(path: Path) -> tuple[Path | None, Path]:
    """(adapter or None, base model directory) of a run, adapter or model directory; else a
    FileNotFoundError (or a ConfigError for a broken adapter_config.json) that names it."""
    adapter = adapter_dir_of(path)
    base = Path(adapter_base(adapter)) if adapter else path
    if not (base / "config.json").exists():
        raise FileNotFoundError(f"{path}: not a model, adapter or run directory (no config.json); pass a HF model "
                                "directory (config.json), a training run or a PEFT adapter directory")
    return adapter, base


class HFGenerator:
    """Greedy generation with transformers: left-padded batches of similar length."""

    def __init__(self, path: str | Path, dtype: str = "float32", batch_size: int = 32, max_new_tokens: int = 64,
                 device: str | None = None):
        path = Path(path)
        self.name = str(path)
        adapter, base = check_hf_model(path)
        import torch
        from transformers import AutoModelForCausalLM, AutoTokenizer

        self.device = device or ("cuda" if torch.cuda.is_available() else "cpu")
        self.tokenizer = AutoTokenizer.from_pretrained(adapter or base)
        self.tokenizer.padding_side = "left"
        model = AutoModelForCausalLM.from_pretrained(base, dtype=getattr(torch, dtype))
        if adapter:
            from peft import PeftModel

            model = PeftModel.from_pretrained(model, adapter)
        self.model = model.to(self.device).eval()
        self.batch_size, self.max_new_tokens = batch_size, max_new_tokens

    def generate(self, conversations: list[list[dict]], progress=None, task: str = "parse") -> list[str]:
        import torch

        tok = self.tokenizer
        prompts = [tok.apply_chat_template(c, add_generation_prompt=True, tokenize=False) for c in conversations]
        # Longest first, so a batch holds prompts of about one length and the first batch
        # shows at once whether memory suffices.
        order = sorted(range(len(prompts)), key=lambda i: -len(prompts[i]))
        out: list[str] = [""] * len(prompts)
        for start in range(0, len(order), self.batch_size):
            idx = order[start:start + self.batch_size]
            enc = tok([prompts[i] for i in idx], return_tensors="pt", padding=True, add_special_tokens=False)
            enc = enc.to(self.device)
            with torch.no_grad():
                gen = self.model.generate(**enc, do_sample=False, max_new_tokens=self.max_new_tokens,
                                          eos_token_id=tok.eos_token_id, pad_token_id=tok.pad_token_id)
            texts = tok.batch_decode(gen[:, enc["input_ids"].shape[1]:], skip_special_tokens=True)
            for i, text in zip(idx, texts):
                out[i] = text.strip()
            if progress is not None:
                progress.update(len(idx))
        return out
