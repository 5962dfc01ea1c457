"""The planner: scene graph, simulated home, tools, the sequential loop and a one-step baseline.

Light on purpose: only the core ``ecqa`` package and the standard library (no torch, no
transformers, no llama_cpp), so that it runs on a robot next to a remote parsing server.
"""
