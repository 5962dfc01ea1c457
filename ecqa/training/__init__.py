"""Base models, LoRA instruction tuning and merging."""
