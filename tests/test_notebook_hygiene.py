"""The committed notebooks are clean, current and listed in the README.

nbval (run by plain ``pytest``) re-executes every notebook and compares its
outputs; these tests check what nbval does not: how the notebooks were
saved.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb"))
IDS = [path.name for path in NOTEBOOKS]


def load(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def code_cells(notebook: dict) -> list[dict]:
    return [cell for cell in notebook["cells"] if cell["cell_type"] == "code"]


def test_the_tutorial_has_its_notebooks():
    numbers = [int(path.name[:2]) for path in NOTEBOOKS]
    assert numbers[:10] == list(range(10)), f"expected notebooks 00-09, found {IDS}"
    assert numbers == sorted(set(numbers)), f"notebook numbers repeat or skip: {IDS}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_kernelspec_is_python3(path):
    spec = load(path)["metadata"].get("kernelspec", {})
    assert spec.get("name") == "python3", f"{path.name}: kernelspec is {spec}"
    assert spec.get("language") == "python"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_executed_top_to_bottom_once(path):
    counts = [cell.get("execution_count") for cell in code_cells(load(path)) if cell["source"]]
    assert counts == list(range(1, len(counts) + 1)), (
        f"{path.name}: execution counts {counts} - re-run it on a fresh kernel, top to bottom"
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_no_error_outputs(path):
    for index, cell in enumerate(code_cells(load(path))):
        for output in cell.get("outputs", []):
            assert output["output_type"] != "error", f"{path.name}: code cell {index} has an error"
            if output["output_type"] == "stream" and output.get("name") == "stderr":
                text = "".join(output.get("text", ""))
                assert "Traceback" not in text and "Warning" not in text, (
                    f"{path.name}: code cell {index} wrote to stderr: {text[:200]}"
                )


ABSOLUTE = re.compile(r"(/root/|/home/|/Users/|/tmp/|/work/|[A-Za-z]:\\\\Users)")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_no_absolute_paths_or_user_names(path):
    text = path.read_text(encoding="utf-8")
    match = ABSOLUTE.search(text)
    assert match is None, f"{path.name}: absolute path {match.group(0)!r} in the notebook"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_every_notebook_runs_a_widget_experiment(path):
    notebook = load(path)
    sources = "".join("".join(cell["source"]) for cell in code_cells(notebook))
    assert "marching_squares.widgets" in sources, f"{path.name}: no experiment from widgets"
    shown = any(
        "application/vnd.jupyter.widget-view+json" in output.get("data", {})
        for cell in code_cells(notebook)
        for output in cell.get("outputs", [])
    )
    assert shown, f"{path.name}: no widget is displayed in the committed outputs"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_structure_follows_the_style_guide(path):
    notebook = load(path)
    markdown = "\n".join(
        "".join(cell["source"]) for cell in notebook["cells"] if cell["cell_type"] == "markdown"
    )
    assert markdown.lstrip().startswith("# "), f"{path.name}: does not open with a title"
    for heading in (
        "What you'll do",
        "What you'll learn",
        "What you'll need",
        "On your own",
        "Further reading",
    ):
        assert heading.lower() in markdown.lower(), f"{path.name}: no '{heading}' section"
    assert "%load solutions/" in "".join(
        "".join(cell["source"]) for cell in code_cells(notebook)
    ), f"{path.name}: no exercise solution to load"
    number = int(path.name[:2])
    following = [p.name for p in NOTEBOOKS if int(p.name[:2]) == number + 1]
    if following:
        assert following[0] in markdown, f"{path.name}: no link to the next notebook"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_listed_in_the_readme(path):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert f"notebooks/{path.name}" in readme, f"{path.name} is not in README's table of contents"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_small_enough_to_review(path):
    assert path.stat().st_size < 2_000_000, f"{path.name} is {path.stat().st_size} bytes"
