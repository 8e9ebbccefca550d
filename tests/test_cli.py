"""The ``marching-squares`` command, run as a separate process."""

from __future__ import annotations

import importlib.metadata
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from geometry import shoelace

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
    """pyproject.toml takes the version from marching_squares/_version.py, its one place."""
    tomllib = pytest.importorskip("tomllib" if sys.version_info >= (3, 11) else "tomli")
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert "version" not in pyproject["project"]
    assert "version" in pyproject["project"]["dynamic"]
    dynamic = pyproject["tool"]["setuptools"]["dynamic"]["version"]
    assert dynamic == {"attr": "marching_squares._version.__version__"}
    assert marching_squares.__version__ is marching_squares._version.__version__
    written = [
        path.relative_to(ROOT).as_posix()
        for path in (ROOT / "marching_squares").rglob("*.py")
        if "__version__ = " in path.read_text(encoding="utf-8")
    ]
    assert written == ["marching_squares/_version.py"]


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


def test_trace_help_documents_the_dem_options():
    result = run("trace", "--help")
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("usage: marching-squares trace")
    for option in ("--raw", "--levels", "--bands", "--pixel-coordinates", ".gpkg", ".fgb"):
        assert option in result.stdout, option
    assert "exit status" in result.stdout


def test_trace_help_documents_chunked_tracing():
    from marching_squares import trace

    text = " ".join(run("trace", "--help").stdout.split())
    for option in ("--chunks N", "--progress, --no-progress", ".zarr", "window by window"):
        assert option in text, option
    assert f"{trace.CHUNKED_PIXELS:,} pixels" in text and f"{trace.AUTO_CHUNK_SIDE}" in text


def test_trace_in_process_through_the_main_command(tmp_path, capsys):
    """``marching-squares trace`` forwards its arguments: a 16-bit DEM traced --raw."""
    np = pytest.importorskip("numpy")
    Image = pytest.importorskip("PIL.Image")
    elevation = np.add.outer(np.arange(6), np.arange(8)).astype(np.uint16) * 100 + 900
    source = tmp_path / "ramp.png"
    Image.frombytes("I;16", (8, 6), elevation.astype("<u2").tobytes()).save(source)
    target = tmp_path / "ramp.geojson"
    argv = ["trace", str(source), "--raw", "--levels", "1250,1650", "-o", str(target)]
    assert cli.main(argv) == 0
    assert "2 levels" in capsys.readouterr().out
    features = json.loads(target.read_text())["features"]
    assert [f["properties"]["level"] for f in features] == [1250.0, 1650.0]
    for feature in features:
        level = feature["properties"]["level"]
        expected = marching_squares.marching_squares(elevation.astype(float), level)
        rings = [np.array(r)[:-1] for p in feature["geometry"]["coordinates"] for r in p]
        area = sum(shoelace(ring) for ring in rings)
        assert area == pytest.approx(expected.signed_areas().sum(), rel=1e-12)


def test_trace_errors_through_the_main_command(tmp_path, capsys):
    assert cli.main(["trace", str(tmp_path / "missing.png"), "-o", str(tmp_path / "o.svg")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("marching-squares trace: error:")
