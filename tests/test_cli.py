"""The ``marching-squares`` command, run as a separate process."""

from __future__ import annotations

import importlib.metadata
import os
import subprocess
import sys
from pathlib import Path

import pytest

import marching_squares
from marching_squares import cli

ROOT = Path(__file__).resolve().parent.parent


def run(*args, timeout=60):
    env = dict(os.environ, PYTHONIOENCODING="utf-8", MPLBACKEND="Agg")
    return subprocess.run(
        [sys.executable, "-m", "marching_squares", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=ROOT,
        env=env,
    )


def test_versions_agree():
    assert marching_squares.__version__ == importlib.metadata.version("marching-squares")


def test_version_is_written_once():
    """pyproject.toml takes the version from marching_squares.__version__."""
    tomllib = pytest.importorskip("tomllib" if sys.version_info >= (3, 11) else "tomli")
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert "version" not in pyproject["project"]
    assert "version" in pyproject["project"]["dynamic"]
    dynamic = pyproject["tool"]["setuptools"]["dynamic"]["version"]
    assert dynamic == {"attr": "marching_squares.__version__"}


def test_version():
    result = run("--version")
    assert result.returncode == 0, result.stderr
    output = result.stdout + result.stderr
    assert marching_squares.__version__ in output
    assert importlib.metadata.version("marching-squares") in output
    assert "marching-squares" in output


@pytest.mark.parametrize("args", [("--help",), ()])
def test_help(args):
    result = run(*args)
    assert result.returncode == 0, result.stderr
    assert "usage: marching-squares" in result.stdout
    assert "--version" in result.stdout
    for command in cli.SUBCOMMANDS:
        assert command in result.stdout, f"--help does not list {command!r}"


def test_unknown_option_fails_with_usage():
    result = run("--no-such-option")
    assert result.returncode == 2
    assert "usage:" in result.stderr and "--no-such-option" in result.stderr


def test_console_script_entry_point():
    entry_points = importlib.metadata.entry_points(group="console_scripts")
    (entry,) = [ep for ep in entry_points if ep.name == "marching-squares"]
    assert entry.value == "marching_squares.cli:main"
    assert entry.load() is cli.main
