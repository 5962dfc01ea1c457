"""ecqa: embodied complex-question answering (Lan et al., IEEE TCSVT 2025), made runnable."""

__version__ = "0.1.0"
