"""Every exercise solution runs on its own and passes its own checks."""

from __future__ import annotations

import runpy
from pathlib import Path

import matplotlib
import pytest

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
SOLUTIONS = sorted((NOTEBOOKS / "solutions").glob("*.py"))


def test_every_notebook_offers_its_solutions():
    """Each solution file is loaded by some notebook, so none is orphaned."""
    text = "".join(path.read_text(encoding="utf-8") for path in NOTEBOOKS.glob("*.ipynb"))
    for solution in SOLUTIONS:
        assert f"solutions/{solution.name}" in text, f"{solution.name} is loaded by no notebook"


@pytest.mark.parametrize("path", SOLUTIONS, ids=[p.name for p in SOLUTIONS])
def test_solution_runs(path, monkeypatch):
    matplotlib.use("Agg")
    monkeypatch.chdir(NOTEBOOKS)
    source = path.read_text(encoding="utf-8")
    assert "assert" in source, f"{path.name} checks nothing"
    runpy.run_path(str(path), run_name="__main__")
    import matplotlib.pyplot as plt

    plt.close("all")
