"""Greedy decoding on llama.cpp, shared by the evaluation and the server through ``ecqa.inference.llama``
(``ecqa.serving.engine``), so a GGUF is scored with the very loop that serves it.

llama-cpp-python's ``create_completion`` is not used: it keeps one prompt per ``Llama``, and its
speculative path computes the output layer for every prompt token (``logits_all``), which made
prompt lookup slower than plain decoding here. This loop evaluates what follows the cached
prefix, verifies prompt-lookup drafts in one batch, runs the grammar with llguidance (the
choice under a whole vocabulary's mask in 0.1-0.4 ms a token), and writes the tokens the grammar forces without a
choice, in the next pass. With ``parallel`` decoders (:class:`BatchedContext`) the same loop runs
once per request on its own thread, and the passes of all of them are one pass.

The modules, one job each: ``grammars`` (the choosers and the grammars they run), ``contexts``
(llama.cpp contexts and KV slots), ``drafting`` (prompt-lookup drafts and whether they pay here),
``loop`` (the decode loop and the redo of an answer by the readings, ``ecqa.readings``). Import
from them: this package holds nothing else, so that a module that needs one name (the server's
settings need ``drafting.DEFAULT_DRAFT``) loads no more than it.
"""
