"""Smoke test of the benchmark suite and a check of the blog's algorithm.

The benchmark's timings are never asserted (they depend on the machine);
what is checked is that ``benchmarks/run.py --quick`` runs every tool (the
single-level calls, the many-level calls and the exports) and writes its
report, and that :mod:`marching_squares.tutorial.blog` (the blog
post's algorithm, which the suite times) is a correct marching squares: it
must agree with contourpy's filled contours, an independent implementation,
on total signed area and number of rings.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import ndimage

REPO = Path(__file__).resolve().parent.parent
BENCHMARKS = REPO / "benchmarks"
sys.path.insert(0, str(BENCHMARKS))

import fields  # noqa: E402

from marching_squares.tutorial import blog  # noqa: E402

contourpy = pytest.importorskip("contourpy")

#: Every tool the suite must run (the benchmark's specification).
EXPECTED_TOOLS = [
    "ours-separate",
    "ours-join",
    "ours-mean",
    "ours-asymptotic",
    "ours-mean-nesting",
    "skimage",
    "contourpy-serial-lines",
    "contourpy-serial-filled",
    "contourpy-threaded-lines",
    "contourpy-threaded-filled",
    "ours-dask-threaded",
    "blog",
    "floor",
    # Many levels in one call (the ratios of issue 12) ...
    "isolines-11",
    "bands-11",
    "contourpy-serial-multi-lines-11",
    "contourpy-serial-multi-filled-11",
    # ... and the writers of a result.
    "export-geojson-dumps",
    "export-geojson-string",
    "export-geojson-string-p6",
    "export-svg",
    "export-shapely-geojson",
]
QUICK_SIZES = [32, 48]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    """Run the quick suite once into a temporary folder."""
    out = tmp_path_factory.mktemp("bench")
    completed = subprocess.run(
        [sys.executable, str(BENCHMARKS / "run.py"), "--quick", "--strict", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=str(out),
    )
    assert completed.returncode == 0, completed.stderr[-3000:]
    return out, completed


def _single(folder: Path, suffix: str) -> Path:
    found = sorted(folder.glob(f"*{suffix}"))
    assert len(found) == 1, f"expected one {suffix} file in {folder}, found {found}"
    return found[0]


def test_quick_run_writes_markdown_with_every_tool(quick_run):
    out, completed = quick_run
    markdown = _single(out, ".md").read_text()
    for tool in EXPECTED_TOOLS:
        assert f"| {tool} |" in markdown, f"{tool} has no row in the markdown"
    for field_name in fields.FIELDS:
        assert f"## Field `{field_name}`" in markdown
    for size in QUICK_SIZES:
        assert f"{size} × {size}" in markdown
    assert "## Summary" in markdown
    assert "## Many levels: 11 levels in one call" in markdown
    assert "| `isolines-11` s | / cp multi_lines | `bands-11` s | / cp multi_filled |" in markdown
    assert "## Exports" in markdown and "geojson-string / shapely" in markdown
    # The table is also printed.
    assert "## Summary" in completed.stdout


def test_quick_run_writes_png_naming_every_tool(quick_run):
    out, _ = quick_run
    png = _single(out, ".png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    from PIL import Image

    with Image.open(png) as picture:
        assert picture.size[0] > 300 and picture.size[1] > 200
        description = picture.text.get("Description", "")
    listed = description.removeprefix("tools: ").split(", ")
    assert sorted(listed) == sorted(EXPECTED_TOOLS)


def test_replot_draws_the_png_again_from_the_json_without_timing(quick_run, tmp_path):
    out, _ = quick_run
    run_json = tmp_path / "again.json"
    run_json.write_text(_single(out, ".json").read_text())
    completed = subprocess.run(
        [sys.executable, str(BENCHMARKS / "run.py"), "--replot", str(run_json)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert completed.returncode == 0, completed.stderr[-3000:]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["again.json", "again.png"]
    from PIL import Image

    with Image.open(tmp_path / "again.png") as picture:
        listed = picture.text.get("Description", "").removeprefix("tools: ").split(", ")
    assert sorted(listed) == sorted(EXPECTED_TOOLS)


def test_quick_run_measures_every_tool_at_every_size(quick_run):
    out, _ = quick_run
    payload = json.loads(_single(out, ".json").read_text())
    records = payload["records"]
    for field_name in fields.FIELDS:
        for size in QUICK_SIZES:
            here = {r["tool"]: r for r in records if r["field"] == field_name and r["size"] == size}
            assert sorted(here) == sorted(EXPECTED_TOOLS), (field_name, size)
            for record in here.values():
                assert len(record["times"]) == 1 and record["median"] > 0
                assert record["memory_multiple"] is not None and record["memory_multiple"] >= 0
            ratios = payload["ratios"][field_name][str(size)]
            assert ratios["floor"]["floor"] == pytest.approx(1.0)
            # The levels of the many-level tools lie inside the image's range, so
            # every level has contours; isolines returns one result per level.
            assert here["isolines-11"]["rings"] >= 11
            assert here["contourpy-serial-multi-lines-11"]["vertices"] > 0
            assert here["bands-11"]["vertices"] > 0
            assert here["export-svg"]["suite"] == "export"
            # Tools that return closed rings (pad on, or filled contours) find
            # the same regions when no saddle cell makes the rule matter.
            if here["floor"]["saddle_cells"] == 0:
                closed = [t for t in EXPECTED_TOOLS if t.startswith("ours-")]
                closed += ["blog", "contourpy-serial-filled"]
                assert len({here[t]["rings"] for t in closed}) == 1, {
                    t: here[t]["rings"] for t in closed
                }


# ---------------------------------------------------------------------------
# The blog's algorithm against contourpy
# ---------------------------------------------------------------------------


def _contourpy_filled(image, iso):
    """Return (total signed area, ring count) of contourpy's filled(iso, inf)."""
    generator = contourpy.contour_generator(
        z=image, name="serial", fill_type=contourpy.FillType.ChunkCombinedOffsetOffset
    )
    points, offsets, _outer = generator.filled(iso, np.inf)
    if points[0] is None:
        return 0.0, 0
    pts, offs = points[0], offsets[0]
    area = sum(blog.signed_area(pts[offs[k] : offs[k + 1]]) for k in range(len(offs) - 1))
    return area, len(offs) - 1


def _reference_totals(image, iso, saddle):
    result = blog.blog_marching_squares(image, iso, saddle=saddle)
    assert all(result.closed)
    area = sum(blog.signed_area(ring) for ring in result.ring_coordinates())
    return area, len(result.rings), result


def _smoothed(seed, size, sigma):
    rng = np.random.default_rng(seed)
    return ndimage.gaussian_filter(rng.standard_normal((size, size)), sigma)


SMOOTH_FIELDS = {
    "metaballs-40": (lambda: fields.metaballs(40, seed=3), 1.0),
    "metaballs-off-centre-iso": (lambda: fields.metaballs(33, seed=5), 1.7),
    "noise-48": (lambda: fields.smoothed_noise(48, seed=1), 0.0),
    "noise-48-positive-iso": (lambda: fields.smoothed_noise(48, seed=2), 0.05),
    "gaussian-bump-touching-border": (
        lambda: np.exp(-((np.arange(30)[None, :] - 3.0) ** 2 + (np.arange(25)[:, None]) ** 2) / 60),
        0.3,
    ),
}


@pytest.mark.parametrize("name", sorted(SMOOTH_FIELDS))
def test_blog_algorithm_matches_contourpy_filled(name):
    make, iso = SMOOTH_FIELDS[name]
    image = make()
    expected_area, expected_rings = _contourpy_filled(image, iso)
    assert expected_rings > 0
    for saddle in ("separate", "join", "mean"):
        area, rings, result = _reference_totals(image, iso, saddle)
        if saddle == "mean" or not np.isin(result.cases, (5, 10)).any():
            assert rings == expected_rings, saddle
            assert area == pytest.approx(expected_area, rel=1e-9, abs=1e-9), saddle


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_blog_algorithm_mean_rule_matches_contourpy_on_saddles(seed):
    # sigma 1 noise has saddle cells; contourpy resolves them by the mean of
    # the four corners, as the reference's "mean" rule does.
    image = _smoothed(seed, 48, 1.0)
    expected_area, expected_rings = _contourpy_filled(image, 0.0)
    area, rings, result = _reference_totals(image, 0.0, "mean")
    assert np.isin(result.cases, (5, 10)).sum() > 0
    assert rings == expected_rings
    assert area == pytest.approx(expected_area, rel=1e-9)
    # The other rules give other regions there, so the comparison has teeth.
    other = [_reference_totals(image, 0.0, rule)[0] for rule in ("separate", "join")]
    assert min(abs(a - expected_area) for a in other) > 1e-6


def test_blog_algorithm_cases_match_direct_computation():
    image = _smoothed(7, 20, 1.0)
    result = blog.blog_marching_squares(image, 0.1)
    outside = (image <= 0.1).astype(np.uint8)
    direct = (
        outside[1:, :-1] * 1 + outside[1:, 1:] * 2 + outside[:-1, 1:] * 4 + outside[:-1, :-1] * 8
    )
    np.testing.assert_array_equal(result.cases, direct)


def test_blog_algorithm_rings_are_oriented_and_lie_in_the_image():
    image = _smoothed(3, 40, 1.5)
    result = blog.blog_marching_squares(image, 0.0, saddle="mean")
    inside = image > 0.0
    areas = np.array([blog.signed_area(ring) for ring in result.ring_coordinates()])
    assert (areas != 0).all()
    # Inside pixels minus holes: the total is positive and close to the count
    # of inside pixels for a smooth field.
    assert areas.sum() > 0
    assert abs(areas.sum() - inside.sum()) < 0.15 * inside.sum()
    assert result.vertices.min() >= 0
    assert (result.vertices.max(axis=0) <= np.array(image.shape[::-1]) - 1).all()


def test_levels_and_exports_of_the_benchmark():
    """The many-level levels and the export writers, on a small field, without timing."""
    sys.path.insert(0, str(BENCHMARKS))
    import run

    image, iso = fields.make_field("noise", 40, 0)
    levels = run.field_levels(image)
    assert len(levels) == run.LEVEL_COUNT and np.all(np.diff(levels) > 0)
    assert np.percentile(image, 5) == pytest.approx(levels[0])
    tools = {t.name: t for t in run.select_tools(run.make_tools(2, 0), ["levels", "exports"])}
    assert sorted(tools) == sorted(
        name for name in EXPECTED_TOOLS if "-11" in name or "export" in name
    )
    arguments = run.prepared_arguments(list(tools.values()), image, iso)
    assert arguments["export-svg"] is arguments["export-geojson-string"]  # prepared once
    texts = {name: tools[name].load()(image, arguments[name]) for name in tools if "export" in name}
    assert json.loads(texts["export-geojson-string"]) == json.loads(texts["export-geojson-dumps"])
    import shapely

    ours = shapely.from_geojson(texts["export-geojson-string"])
    assert ours.equals(shapely.from_geojson(texts["export-shapely-geojson"]))
    lines = tools["isolines-11"].load()(image, arguments["isolines-11"])
    assert len(lines) == run.LEVEL_COUNT


def test_simplify_benchmark_runs_on_a_small_field(capsys):
    import importlib.util

    path = Path(__file__).resolve().parent.parent / "benchmarks" / "simplify.py"
    spec = importlib.util.spec_from_file_location("simplify_benchmark", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.main(["--size", "64", "--tolerances", "0", "1"])
    rows = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| 1 |")]
    assert len(rows) == 3
    (ours,) = [row for row in rows if "ours" in row]
    assert ours.endswith("| True |")  # our simplified result is valid


def test_chunked_benchmark_splits_the_cpu_time_of_the_tiles_and_the_stitch():
    pytest.importorskip("dask")
    import chunked  # noqa: E402 - benchmarks/ is on sys.path

    image, iso = fields.make_field("noise", 96)
    split = chunked.cpu_split(image, iso, 32)
    assert split["tiles"] == 9 and split["fragment_vertices"] > 0
    assert 0 <= split["traversal_cpu"] <= split["tasks_cpu"]
    assert split["stitch_cpu"] > 0 and split["in_memory_cpu"] > 0
    assert split["tasks_wall_1t"] > 0 and split["tasks_wall_2t"] > 0 and split["tasks_wall_2p"] > 0
    report = chunked.markdown(
        {"machine": "m", "date": "d", "commit": "c", "python": "3"}
        | {"load_average_start": [0], "load_average_end": [0]},
        [],
        [],
        [],
        [dict(split, size=96)],
    )
    assert "| 32 | 9 |" in report
    assert "plain `ThreadPoolExecutor` of two threads" in report
    assert "two forked processes (no GIL at all)" in report
