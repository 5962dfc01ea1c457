"""The planner is light: it runs on a robot without torch, transformers or llama.cpp."""

from __future__ import annotations

import subprocess
import sys

from conftest import REPO


def test_planner_imports_no_heavy_package():
    code = ("import sys, ecqa.planner.plan, ecqa.planner.bench, ecqa.planner.ask, ecqa.planner.sim\n"
            "from ecqa.planner.plan import run_question\n"
            "heavy = {'torch', 'transformers', 'llama_cpp', 'matplotlib', 'httpx', 'ecqa.client'}\n"
            "print(sorted(m for m in sys.modules if m in heavy or m.split('.')[0] in heavy))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, check=True)
    assert out.stdout.strip() == "[]"
