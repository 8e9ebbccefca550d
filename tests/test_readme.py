"""The README's claims hold: its example runs and its commands are the CI's."""

from __future__ import annotations

import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    tomllib = pytest.importorskip("tomli")

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")
CI = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
TEST_COMMAND = 'pip install -e ".[test]" && pytest'


def ci_commands() -> list[list[str]]:
    """The commands .ci/run runs, split on ``&&``, as argument lists (no comments, no echo)."""
    commands = []
    for line in CI.splitlines():
        words = shlex.split(line, comments=True)
        if not words or words[0] in {"echo", "set", "cd", "export", "source"}:
            continue
        command: list[str] = []
        for word in [*words, "&&"]:
            if word != "&&":
                command.append(word)
            elif command:
                commands.append(command)
                command = []
    return commands


def test_python_examples_run():
    blocks = re.findall(r"```python\n(.*?)```", README, flags=re.S)
    assert blocks, "README has no python example"
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})


def test_quick_start_commands():
    assert 'pip install -e ".[notebooks]" && jupyter lab notebooks/' in README
    assert TEST_COMMAND in README


def test_ci_installs_what_readme_says_then_ruff_then_pytest():
    install, run_tests = (shlex.split(part) for part in TEST_COMMAND.split("&&"))
    commands = ci_commands()
    assert install in commands, f".ci/run must run README's {shlex.join(install)!r}"
    start = commands.index(install)
    after = commands[start + 1 :]
    for step in (["ruff", "check", "."], ["ruff", "format", "--check", "."], run_tests):
        assert step in after, f".ci/run must run {shlex.join(step)!r} after the install"
    order = [after.index(step) for step in (["ruff", "check", "."], run_tests)]
    assert order == sorted(order), "ruff must run before pytest"
    assert "set -euo pipefail" in CI, ".ci/run must stop on the first failure"


def test_extras_named_in_readme_exist():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    named = set(re.findall(r"marching-squares\[([a-z,]+)\]", README))
    named |= set(re.findall(r'-e "\.\[([a-z,]+)\]"', README))
    extras = {extra for group in named for extra in group.split(",")}
    assert extras, "README names no extra"
    unknown = extras - set(project["optional-dependencies"])
    assert not unknown, f"README names extras pyproject.toml lacks: {sorted(unknown)}"


# -- the performance section quotes the committed benchmark run ---------------

PEER_COLUMNS = {
    "/ scikit-image `find_contours`": "skimage",
    "/ contourpy serial `lines`": "contourpy-serial-lines",
    "/ contourpy serial `filled`": "contourpy-serial-filled",
    "/ one `image > iso` pass": "floor",
}


def committed_results() -> dict:
    import json

    names = re.findall(r"\(benchmarks/results/([\w.-]+)\.md\)", README)
    assert names, "README's performance section names no committed result file"
    path = ROOT / "benchmarks" / "results" / f"{names[0]}.json"
    return json.loads(path.read_text(encoding="utf-8"))


def record(results, field, size, tool) -> dict:
    (found,) = [
        r for r in results["records"] if (r["field"], r["size"], r["tool"]) == (field, size, tool)
    ]
    return found


def agrees(text: str, value: float) -> bool:
    """`text` is `value` rounded to the last digit it shows ("0.06", "36,000")."""
    plain = text.replace(",", "")
    if "." in plain:
        step = 10.0 ** -len(plain.split(".")[1])
    else:
        step = 10.0 ** (len(plain) - len(plain.rstrip("0")))
    return abs(float(plain) - value) <= 0.5 * step


def test_performance_table_is_the_committed_run():
    results = committed_results()
    section = README[README.index("## Performance") : README.index("### Memory at the extremes")]
    rows = [line.strip("|").split("|") for line in section.splitlines() if line.startswith("| ")]
    header = [cell.strip() for cell in rows[0]]
    assert len(rows) > 2
    for cells in rows[2:]:
        cells = [cell.strip() for cell in cells]
        field = "noise" if cells[0].startswith("smoothed noise") else cells[0]
        size = int(cells[1])
        ratios = results["ratios"][field][str(size)]["ours-mean"]
        for name, text in zip(header[2:], cells[2:], strict=True):
            if name in PEER_COLUMNS:
                value = ratios[PEER_COLUMNS[name]]
            else:
                assert name.startswith("peak memory"), name
                value = record(results, field, size, "ours-mean")["memory_multiple"]
            assert agrees(text, value), f"README says {text} for {field} {size} {name}: {value:.3g}"


def test_performance_prose_is_the_committed_run():
    results = committed_results()
    section = README[README.index("## Performance") : README.index("### Memory at the extremes")]
    largest = record(results, "noise", 4096, "ours-mean")
    blog = record(results, "noise", 256, "blog")
    ours_256 = record(results, "noise", 256, "ours-mean")
    quoted = {
        r"\(([\d,]+) rings": largest["rings"],
        r"rings, ([\d.]+) million vertices": largest["vertices"] / 1e6,
        r"a call\s+takes ([\d.]+) s": largest["median"],
        r"takes ([\d.]+) s on 256": blog["median"],
        r"about ([\d,]+)\s+times as long": blog["median"] / ours_256["median"],
    }
    for pattern, value in quoted.items():
        match = re.search(pattern, section)
        assert match, f"README's performance prose no longer says {pattern!r}: update this test"
        assert agrees(match.group(1), value), f"README: {match.group(0)!r}, the run: {value:.3g}"


def test_memory_table_is_printed_from_the_committed_json():
    section = README[README.index("### Memory at the extremes") : README.index("## Layout")]
    (name,) = re.findall(r"\(benchmarks/results/(memory-[\w.-]+\.json)\)", section)
    printed = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "memory.py"), "--table"]
        + [str(ROOT / "benchmarks" / "results" / name)],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    assert printed in section, "README's memory table is not the committed run's: paste --table"
    results = json.loads((ROOT / "benchmarks" / "results" / name).read_text(encoding="utf-8"))
    for step in ("contour", "hierarchy"):  # the bounds issue 15 states, in the committed run
        assert results[step]["peak"] <= results[step]["bound"], (step, results[step])
