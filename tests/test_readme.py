"""The README's claims hold: its example runs and its commands are the CI's."""

from __future__ import annotations

import re
import shlex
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
