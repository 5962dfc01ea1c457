"""The ECQA-style instruction dataset: procedural homes, question families, splits."""
