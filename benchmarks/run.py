#!/usr/bin/env python
"""Benchmark marching_squares against scikit-image, contourpy and the blog.

Run from a checkout (the repository root is put on ``sys.path``, so the
library does not need to be installed)::

    python benchmarks/run.py                       # full suite, several minutes
    python benchmarks/run.py --quick               # tiny sizes, a smoke test
    python benchmarks/run.py --sizes 256 512 --fields noise --tools ours skimage

For every field and size, each tool is run once to warm up, then ``--repeats``
times with the order of the tools rotated by one place every repeat, so that
slow drifts of a shared machine spread over all tools.  The median of the
repeats is reported, with the ratio of every tool's median to every other's.
Peak extra memory is measured in a separate run of each tool under
:mod:`tracemalloc` (tracing slows code down, so it is never timed) and given
as a multiple of the image's size in bytes.  The numbers of rings and
vertices each tool returns are reported too.

Results go to ``<out>/<machine>.md`` (tables, also printed),
``<out>/<machine>.png`` (time against size, log-log) and
``<out>/<machine>.json`` (every measurement).  See ``benchmarks/README.md``.
"""

from __future__ import annotations

import argparse
import datetime
import gc
import importlib
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time
import tracemalloc
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
# Benchmarks run from a checkout: the library is imported from the repository
# root, and the benchmark's own modules from this folder.
for _path in (str(HERE), str(REPO)):
    if _path not in sys.path:
        sys.path.insert(0, _path)

import fields as test_fields  # noqa: E402
import numpy as np  # noqa: E402

DEFAULT_SIZES = [64, 128, 256, 512, 1024, 2048, 4096]
QUICK_SIZES = [32, 48]
SADDLE_RULES = ("separate", "join", "mean", "asymptotic")


# --------------------------------------------------------------------------
# Tools
# --------------------------------------------------------------------------


@dataclass
class Tool:
    """One contouring call to benchmark.

    Attributes
    ----------
    name : str
        Short name used on the command line and in the tables.
    description : str
        The exact call, for the README and the results header.
    group : str
        ``"ours"``, ``"peer"``, ``"blog"`` or ``"floor"``.
    load : callable
        ``load() -> run`` imports what the tool needs and returns
        ``run(image, iso) -> result``; raises ImportError when unavailable.
    count : callable
        ``count(result) -> (rings, vertices)`` or None when not applicable.
    max_size : int or None
        Largest image side the tool is run on (None: no limit).
    suite : str
        ``"single"`` (one level, ``run(image, iso)``), ``"levels"`` (many
        levels, ``run(image, levels)``) or ``"export"`` (writing a result,
        ``run(image, prepared)``).
    prepare : callable or None
        ``prepare(image, iso) -> argument``: what the tool gets instead of
        `iso`, made before the clock starts (the levels, or the contours to
        export).  Tools with the same `prepare` share its result.
    """

    name: str
    description: str
    group: str
    load: Callable[[], Callable]
    count: Callable[[object], tuple[int, int] | None]
    max_size: int | None = None
    suite: str = "single"
    prepare: Callable | None = None
    run: Callable | None = field(default=None, repr=False)


def _load_ours(rule: str) -> Callable[[], Callable]:
    def load():
        module = importlib.import_module("marching_squares")
        function = module.marching_squares

        def run(image, iso):
            return function(image, iso, saddle=rule)

        return run

    return load


def _load_ours_nesting():
    module = importlib.import_module("marching_squares")
    function = module.marching_squares

    def run(image, iso):
        contours = function(image, iso, saddle="mean")
        _ = contours.depth  # parents and depth, computed (and cached) on first use
        return contours

    return run


def _load_ours_dask(threads: int) -> Callable[[], Callable]:
    def load():
        import dask
        import dask.array as da

        function = importlib.import_module("marching_squares").marching_squares
        made: dict = {}  # id(image) -> (image, its dask array)

        def run(image, iso):
            # Made once per image, in the warm-up run: from_array copies its
            # input, which is dask's work, not contouring (a raster read from
            # zarr or made by map_blocks never pays it).  Four chunks a side
            # (two threads): 16 tiles keep both threads busy; fewer tiles than
            # that, and one thread may wait for the other's last.
            if id(image) not in made:
                chunks = dask_chunk_side(image.shape, threads)
                made.clear()
                made[id(image)] = (image, da.from_array(image, chunks=chunks))
            _, lazy = made[id(image)]
            with dask.config.set(scheduler="threads", num_workers=threads):
                return function(lazy, iso, saddle="mean")

        return run

    return load


def dask_chunk_side(shape, threads: int) -> int:
    """The chunk side of the dask tool: ``2 * threads`` chunks along the longer side.

    >>> dask_chunk_side((4096, 4096), 2)
    1024
    """
    return max(2, -(-max(shape) // (2 * threads)))


def _count_ours(result):
    return len(result), int(result.vertices.shape[0])


def _load_skimage():
    from skimage import measure

    def run(image, iso):
        return measure.find_contours(image, iso)

    return run


def _count_list_of_arrays(result):
    return len(result), int(sum(len(part) for part in result))


def _load_contourpy(name: str, kind: str, threads: int) -> Callable[[], Callable]:
    def load():
        import contourpy

        options = {
            "name": name,
            "line_type": contourpy.LineType.ChunkCombinedOffset,
            "fill_type": contourpy.FillType.ChunkCombinedOffsetOffset,
        }
        if name == "threaded":
            # The threaded algorithm only runs chunks in parallel: two chunks
            # per thread (a 2x2 split for 2 threads) keeps the threads busy.
            options.update(thread_count=threads, total_chunk_count=2 * threads)
        if kind == "lines":

            def run(image, iso):
                return contourpy.contour_generator(z=image, **options).lines(iso)

        else:

            def run(image, iso):
                return contourpy.contour_generator(z=image, **options).filled(iso, np.inf)

        return run

    return load


def _count_contourpy(result):
    # ChunkCombinedOffset: (points per chunk, offsets per chunk); filled with
    # ChunkCombinedOffsetOffset adds outer offsets.  Empty chunks are None.
    points, offsets = result[0], result[1]
    rings = sum(len(o) - 1 for o in offsets if o is not None)
    vertices = sum(len(p) for p in points if p is not None)
    return rings, vertices


def _load_blog():
    from marching_squares.tutorial.blog import blog_marching_squares

    def run(image, iso):
        return blog_marching_squares(image, iso)

    return run


def _count_blog(result):
    return len(result.rings), int(result.vertices.shape[0])


def _load_floor():
    def run(image, iso):
        return image > iso

    return run


#: Levels of the many-level tools: evenly spaced from the 5th to the 95th percentile.
LEVEL_COUNT = 11


def field_levels(image, iso=None) -> np.ndarray:
    """The :data:`LEVEL_COUNT` levels of the many-level tools for `image`."""
    low, high = np.nanpercentile(image, [5, 95])
    return np.linspace(low, high, LEVEL_COUNT)


def _load_isolines():
    function = importlib.import_module("marching_squares").isolines

    def run(image, levels):
        return function(image, levels)

    return run


def _load_bands():
    function = importlib.import_module("marching_squares").bands

    def run(image, levels):
        return function(image, levels=levels)

    return run


def _load_contourpy_multi(kind: str) -> Callable[[], Callable]:
    def load():
        import contourpy

        if not hasattr(contourpy.ContourGenerator, "multi_lines"):
            raise ImportError(f"contourpy {contourpy.__version__} has no multi_lines (needs 1.3)")
        options = {
            "name": "serial",
            "line_type": contourpy.LineType.ChunkCombinedOffset,
            "fill_type": contourpy.FillType.ChunkCombinedOffsetOffset,
        }

        def run(image, levels):
            generator = contourpy.contour_generator(z=image, **options)
            if kind == "lines":
                return generator.multi_lines(levels)
            return generator.multi_filled(levels)

        return run

    return load


def _count_levels_ours(result):
    return sum(len(item) for item in result), sum(int(item.vertices.shape[0]) for item in result)


def _count_levels_contourpy(result):
    counts = [_count_contourpy(item) for item in result]
    return sum(c[0] for c in counts), sum(c[1] for c in counts)


def prepare_contours(image, iso):
    """The result the export tools write: ``marching_squares(image, iso)``, hierarchy made."""
    contours = importlib.import_module("marching_squares").marching_squares(image, iso)
    _ = contours.depth
    return contours


def prepare_shapely(image, iso):
    """The same result as a shapely geometry, for ``shapely.to_geojson``."""
    return prepare_contours(image, iso).to_shapely()


def _load_export(kind: str) -> Callable[[], Callable]:
    def load():
        importlib.import_module("shapely")  # to_geojson repairs touching shapes with it

        def run(image, contours):
            if kind == "dumps":
                return json.dumps(contours.to_geojson())
            if kind == "string":
                return contours.to_geojson_string()
            if kind == "string-p6":
                return contours.to_geojson_string(precision=6)
            return contours.to_svg()

        return run

    return load


def _load_shapely_geojson():
    import shapely

    def run(image, geometry):
        return shapely.to_geojson(geometry)

    return run


def _level_tools() -> list[Tool]:
    n = LEVEL_COUNT
    cp = 'contour_generator(z=image, name="serial", {}=ChunkCombinedOffset{})'
    return [
        Tool(
            f"isolines-{n}",
            f"marching_squares.isolines(image, levels) ({n} levels)",
            "ours",
            _load_isolines,
            _count_levels_ours,
            suite="levels",
            prepare=field_levels,
        ),
        Tool(
            f"bands-{n}",
            f"marching_squares.bands(image, levels=levels) ({n} levels)",
            "ours",
            _load_bands,
            _count_levels_ours,
            suite="levels",
            prepare=field_levels,
        ),
        Tool(
            f"contourpy-serial-multi-lines-{n}",
            cp.format("line_type", "") + ".multi_lines(levels)",
            "peer",
            _load_contourpy_multi("lines"),
            _count_levels_contourpy,
            suite="levels",
            prepare=field_levels,
        ),
        Tool(
            f"contourpy-serial-multi-filled-{n}",
            cp.format("fill_type", "Offset") + ".multi_filled(levels)",
            "peer",
            _load_contourpy_multi("filled"),
            _count_levels_contourpy,
            suite="levels",
            prepare=field_levels,
        ),
    ]


def _export_tools() -> list[Tool]:
    def export(name, description, kind):
        return Tool(
            name,
            description,
            "ours",
            _load_export(kind),
            lambda result: None,
            suite="export",
            prepare=prepare_contours,
        )

    return [
        export("export-geojson-dumps", "json.dumps(contours.to_geojson())", "dumps"),
        export("export-geojson-string", "contours.to_geojson_string()", "string"),
        export("export-geojson-string-p6", "contours.to_geojson_string(precision=6)", "string-p6"),
        export("export-svg", "contours.to_svg()", "svg"),
        Tool(
            "export-shapely-geojson",
            "shapely.to_geojson(contours.to_shapely())",
            "peer",
            _load_shapely_geojson,
            lambda result: None,
            suite="export",
            prepare=prepare_shapely,
        ),
    ]


def make_tools(threads: int, blog_max_size: int) -> list[Tool]:
    """Return every tool the suite knows, in table order."""
    tools = [
        Tool(
            f"ours-{rule}",
            f'marching_squares.marching_squares(image, iso, saddle="{rule}")',
            "ours",
            _load_ours(rule),
            _count_ours,
        )
        for rule in SADDLE_RULES
    ]
    tools.append(
        Tool(
            "ours-mean-nesting",
            'marching_squares(image, iso, saddle="mean"), then .parents and .depth',
            "ours",
            _load_ours_nesting,
            _count_ours,
        )
    )
    tools += [
        Tool(
            "skimage",
            "skimage.measure.find_contours(image, iso)",
            "peer",
            _load_skimage,
            _count_list_of_arrays,
        ),
        Tool(
            "contourpy-serial-lines",
            'contour_generator(z=image, name="serial", line_type=ChunkCombinedOffset).lines(iso)',
            "peer",
            _load_contourpy("serial", "lines", threads),
            _count_contourpy,
        ),
        Tool(
            "contourpy-serial-filled",
            'contour_generator(z=image, name="serial", fill_type=ChunkCombinedOffsetOffset)'
            ".filled(iso, inf)",
            "peer",
            _load_contourpy("serial", "filled", threads),
            _count_contourpy,
        ),
        Tool(
            "contourpy-threaded-lines",
            f'contour_generator(z=image, name="threaded", thread_count={threads}, '
            f"total_chunk_count={2 * threads}, line_type=ChunkCombinedOffset).lines(iso)",
            "peer",
            _load_contourpy("threaded", "lines", threads),
            _count_contourpy,
        ),
        Tool(
            "contourpy-threaded-filled",
            f'contour_generator(z=image, name="threaded", thread_count={threads}, '
            f"total_chunk_count={2 * threads}, fill_type=ChunkCombinedOffsetOffset)"
            ".filled(iso, inf)",
            "peer",
            _load_contourpy("threaded", "filled", threads),
            _count_contourpy,
        ),
        Tool(
            "ours-dask-threaded",
            "marching_squares(lazy, iso) in "
            f'dask.config.set(scheduler="threads", num_workers={threads}), with '
            f"lazy = dask.array.from_array(image, chunks=ceil(side / {2 * threads})) "
            "made once per image, before the timed runs",
            "ours",
            _load_ours_dask(threads),
            _count_ours,
        ),
        Tool(
            "blog",
            "marching_squares.tutorial.blog.blog_marching_squares(image, iso)",
            "blog",
            _load_blog,
            _count_blog,
            max_size=blog_max_size,
        ),
        Tool("floor", "image > iso", "floor", _load_floor, lambda result: None),
    ]
    return tools + _level_tools() + _export_tools()


def select_tools(all_tools: list[Tool], names: list[str]) -> list[Tool]:
    """Return the tools named in `names` (tool names or groups), in table order.

    ``all`` selects everything, ``ours`` every single-level call of this
    library, ``contourpy`` its single-level variants, ``levels`` the
    many-level calls and ``exports`` the writers.
    """
    wanted = set()
    known = {tool.name for tool in all_tools}
    single = [t for t in all_tools if t.suite == "single"]
    for name in names:
        if name == "all":
            wanted |= known
        elif name == "ours":
            wanted |= {t.name for t in single if t.group == "ours"}
        elif name == "contourpy":
            wanted |= {t.name for t in single if t.name.startswith("contourpy")}
        elif name in ("levels", "exports"):
            suite = name.removesuffix("s") if name == "exports" else name
            wanted |= {t.name for t in all_tools if t.suite == suite}
        elif name in known:
            wanted.add(name)
        else:
            choices = ", ".join(["all", "ours", "contourpy", "levels", "exports", *sorted(known)])
            raise SystemExit(f"unknown tool {name!r}; choose from {choices}")
    return [tool for tool in all_tools if tool.name in wanted]


# --------------------------------------------------------------------------
# Machine and environment
# --------------------------------------------------------------------------


def cpu_model() -> str:
    """Return the CPU's model name as the OS reports it."""
    try:
        text = Path("/proc/cpuinfo").read_text()
        match = re.search(r"^model name\s*:\s*(.+)$", text, re.MULTILINE)
        if match:
            return match.group(1).strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown-cpu"


def usable_cores() -> int:
    """Return the number of cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def machine_name() -> str:
    """Return a file-name-safe machine name from OS, CPU model and cores."""
    cpu = re.sub(r"\((r|tm)\)", "", cpu_model(), flags=re.IGNORECASE)
    cpu = re.sub(r"\b(cpu|processor)\b", "", cpu, flags=re.IGNORECASE)
    parts = [platform.system(), platform.machine(), cpu, f"{usable_cores()}cores"]
    slug = "-".join(parts).lower()
    slug = re.sub(r"[^a-z0-9_]+", "-", slug).strip("-")
    return re.sub(r"-+", "-", slug)


def _version(module_name: str) -> str:
    try:
        module = importlib.import_module(module_name)
    except Exception as error:  # noqa: BLE001 - any import failure means "absent"
        return f"not importable ({type(error).__name__})"
    return str(getattr(module, "__version__", "unknown"))


def _load_average() -> list[float] | None:
    try:
        return [round(value, 2) for value in os.getloadavg()]
    except (AttributeError, OSError):
        return None


def environment() -> dict:
    """Return machine, versions and date for the results header."""
    try:
        commit = subprocess.run(
            ["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(  # changes to the code, not to earlier results
            [
                "git",
                "-C",
                str(REPO),
                "status",
                "--porcelain",
                "--untracked-files=no",
                "--",
                ".",
                ":(exclude)benchmarks/results",
            ],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        commit += " (with uncommitted changes)" if dirty else ""
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown (no commit yet or not a git checkout)"
    return {
        "machine": machine_name(),
        "cpu": cpu_model(),
        "cores_usable": usable_cores(),
        "cores_total": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "versions": {
            name: _version(name)
            for name in ("marching_squares", "numpy", "scipy", "skimage", "contourpy")
        },
        "commit": commit,
        "load_average_start": _load_average(),
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
    }


# --------------------------------------------------------------------------
# Measuring
# --------------------------------------------------------------------------


def saddle_cell_count(image: np.ndarray, iso: float) -> int:
    """Return the number of cells of case 5 or 10 (diagonal inside corners)."""
    inside = image > iso
    diagonal = inside[:-1, :-1] & inside[1:, 1:] & ~inside[:-1, 1:] & ~inside[1:, :-1]
    anti = ~inside[:-1, :-1] & ~inside[1:, 1:] & inside[:-1, 1:] & inside[1:, :-1]
    return int(np.count_nonzero(diagonal | anti))


def time_once(run: Callable, image: np.ndarray, argument) -> float:
    """Return the wall time of one call ``run(image, argument)``, after a garbage collection."""
    gc.collect()
    start = time.perf_counter()
    result = run(image, argument)
    elapsed = time.perf_counter() - start
    del result
    return elapsed


def peak_memory(run: Callable, image: np.ndarray, argument) -> int:
    """Return the peak bytes traced by :mod:`tracemalloc` during one call.

    Only allocations made during the call count (the image was allocated
    before tracing started), including the result while it is alive.
    Memory that a C or C++ extension allocates without Python's or NumPy's
    allocators (for example contourpy's internal C++ buffers) is not seen.
    """
    gc.collect()
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        base = tracemalloc.get_traced_memory()[0]
        result = run(image, argument)
        peak = tracemalloc.get_traced_memory()[1]
        del result
    finally:
        tracemalloc.stop()
    return max(0, peak - base)


def prepared_arguments(tools, image, iso) -> dict:
    """What each tool is called with besides the image: `iso`, or its prepared argument.

    Tools with the same ``prepare`` share one (untimed) result.
    """
    shared: dict = {}
    arguments = {}
    for tool in tools:
        if tool.prepare is None:
            arguments[tool.name] = iso
            continue
        if tool.prepare not in shared:
            shared[tool.prepare] = tool.prepare(image, iso)
        arguments[tool.name] = shared[tool.prepare]
    return arguments


def measure(tools, field_names, sizes, repeats, seed, memory, log) -> list[dict]:
    """Run the suite and return one record per (field, size, tool)."""
    records = []
    for field_name in field_names:
        for size in sizes:
            image, iso = test_fields.make_field(field_name, size, seed)
            here = [t for t in tools if t.max_size is None or size <= t.max_size]
            if not here:
                continue
            saddles = saddle_cell_count(image, iso)
            log(f"{field_name} {size}x{size}: {saddles} saddle cells; warm-up")
            arguments = prepared_arguments(here, image, iso)
            counts = {}
            for tool in here:
                result = tool.run(image, arguments[tool.name])
                counts[tool.name] = tool.count(result)
                del result
            times = {tool.name: [] for tool in here}
            for repeat in range(repeats):
                shift = repeat % len(here)
                order = here[shift:] + here[:shift]
                for tool in order:
                    times[tool.name].append(time_once(tool.run, image, arguments[tool.name]))
                log(f"  repeat {repeat + 1}/{repeats} done")
            peaks = {}
            if memory:
                for tool in here:
                    peaks[tool.name] = peak_memory(tool.run, image, arguments[tool.name])
                log("  memory done")
            for tool in here:
                count = counts[tool.name]
                peak = peaks.get(tool.name)
                records.append(
                    {
                        "field": field_name,
                        "size": size,
                        "iso": iso,
                        "tool": tool.name,
                        "group": tool.group,
                        "suite": tool.suite,
                        "times": times[tool.name],
                        "median": statistics.median(times[tool.name]),
                        "min": min(times[tool.name]),
                        "peak_bytes": peak,
                        "memory_multiple": None if peak is None else peak / image.nbytes,
                        "image_bytes": image.nbytes,
                        "saddle_cells": saddles,
                        "rings": None if count is None else count[0],
                        "vertices": None if count is None else count[1],
                    }
                )
            del image, arguments
    return records


def ratio_matrix(records: list[dict]) -> dict:
    """Return ``{field: {size: {tool: {peer: median_tool / median_peer}}}}``."""
    matrix: dict = {}
    for record in records:
        matrix.setdefault(record["field"], {}).setdefault(record["size"], {})
    for field_name, by_size in matrix.items():
        for size in by_size:
            here = {
                r["tool"]: r["median"]
                for r in records
                if r["field"] == field_name and r["size"] == size
            }
            by_size[size] = {
                tool: {peer: here[tool] / here[peer] for peer in here} for tool in here
            }
    return matrix


# --------------------------------------------------------------------------
# Reporting
# --------------------------------------------------------------------------

TOOL_COLOURS = {
    "ours-separate": "#1f77b4",
    "ours-join": "#17becf",
    "ours-mean": "#2ca02c",
    "ours-asymptotic": "#bcbd22",
    "ours-mean-nesting": "#98df8a",
    "skimage": "#9467bd",
    "contourpy-serial-lines": "#8c564b",
    "contourpy-serial-filled": "#e377c2",
    "contourpy-threaded-lines": "#ff7f0e",
    "contourpy-threaded-filled": "#d62728",
    "ours-dask-threaded": "#006400",
    "blog": "black",
    "floor": "0.5",
    f"isolines-{LEVEL_COUNT}": "#2ca02c",
    f"bands-{LEVEL_COUNT}": "#1f77b4",
    f"contourpy-serial-multi-lines-{LEVEL_COUNT}": "#8c564b",
    f"contourpy-serial-multi-filled-{LEVEL_COUNT}": "#e377c2",
    "export-geojson-dumps": "#d62728",
    "export-geojson-string": "#2ca02c",
    "export-geojson-string-p6": "#98df8a",
    "export-svg": "#1f77b4",
    "export-shapely-geojson": "#9467bd",
}

#: The many-level summary: (ours, peer, label) per column pair.
LEVEL_PAIRS = (
    (f"isolines-{LEVEL_COUNT}", f"contourpy-serial-multi-lines-{LEVEL_COUNT}", "cp multi_lines"),
    (f"bands-{LEVEL_COUNT}", f"contourpy-serial-multi-filled-{LEVEL_COUNT}", "cp multi_filled"),
)
EXPORT_PEER = "export-shapely-geojson"
EXPORT_OURS = (
    "export-geojson-dumps",
    "export-geojson-string",
    "export-geojson-string-p6",
    "export-svg",
)

SUMMARY_PEERS = (
    ("skimage", "/ skimage"),
    ("contourpy-serial-lines", "/ cp serial lines"),
    ("contourpy-serial-filled", "/ cp serial filled"),
    ("contourpy-threaded-lines", "/ cp threaded lines"),
    ("floor", "/ floor"),
)


def _seconds(value: float) -> str:
    if value >= 10:
        return f"{value:.1f}"
    if value >= 0.01:
        return f"{value:.3f}"
    return f"{value:.2e}"


def _ratio(value: float | None) -> str:
    if value is None:
        return "-"
    if value >= 100:
        return f"{value:.0f}"
    if value >= 10:
        return f"{value:.1f}"
    if value >= 0.01:
        return f"{value:.2f}"
    return f"{value:.1e}"


def _multiple(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def _count(value: int | None) -> str:
    return "-" if value is None else f"{value:,}"


def _table(header: list[str], rows: list[list[str]], align: list[str] | None = None) -> str:
    align = align or ["l"] + ["r"] * (len(header) - 1)
    rule = ["---:" if a == "r" else "---" for a in align]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(rule) + " |"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def _levels_summary(by_key, matrix, fields_done, sizes_done) -> list[str]:
    """The "many levels" section: our calls and their ratios to contourpy's multi_*."""
    pairs = [p for p in LEVEL_PAIRS if any(key[2] == p[0] for key in by_key)]
    if not pairs:
        return []
    header = ["field", "size"]
    for ours, _peer, label in pairs:
        header += [f"`{ours}` s", f"/ {label}"]
    rows = []
    for field_name in fields_done:
        for size in sizes_done:
            row = [field_name, str(size)]
            for ours, peer, _label in pairs:
                record = by_key.get((field_name, size, ours))
                row.append("-" if record is None else _seconds(record["median"]))
                row.append(_ratio(matrix[field_name][size].get(ours, {}).get(peer)))
            rows.append(row)
    return [
        f"## Many levels: {LEVEL_COUNT} levels in one call",
        "",
        f"{LEVEL_COUNT} levels evenly spaced from the 5th to the 95th percentile of the "
        "image (computed before the clock starts). Each ratio is our median divided by "
        "contourpy's serial `multi_lines` / `multi_filled` on the same levels (below 1: "
        "ours is faster).",
        "",
        _table(header, rows, ["l", "r"] + ["r"] * (len(header) - 2)),
        "",
    ]


def _export_summary(by_key, matrix, fields_done, sizes_done) -> list[str]:
    """The "exports" section: our writers against ``shapely.to_geojson``."""
    ours = [name for name in EXPORT_OURS if any(key[2] == name for key in by_key)]
    if not ours:
        return []
    header = ["field", "size", "vertices", *[f"`{n}` s" for n in ours], f"`{EXPORT_PEER}` s"]
    header += [f"{n.removeprefix('export-')} / shapely" for n in ours]
    rows = []
    for field_name in fields_done:
        for size in sizes_done:
            reference = by_key.get((field_name, size, "ours-mean"))
            row = [field_name, str(size), _count(reference and reference["vertices"])]
            for name in [*ours, EXPORT_PEER]:
                record = by_key.get((field_name, size, name))
                row.append("-" if record is None else _seconds(record["median"]))
            pairs = matrix[field_name][size]
            row += [_ratio(pairs.get(name, {}).get(EXPORT_PEER)) for name in ours]
            rows.append(row)
    return [
        "## Exports: writing the result of `marching_squares(image, iso)`",
        "",
        "The contours (with their hierarchy) and the shapely geometry "
        "(`contours.to_shapely()`) are made before the clock starts; each time is "
        "the writing alone. Ratios are our median divided by `shapely.to_geojson`'s "
        "on the same geometry (below 1: ours is faster).",
        "",
        _table(header, rows, ["l", "r"] + ["r"] * (len(header) - 2)),
        "",
    ]


def render_markdown(env: dict, args: argparse.Namespace, tools, records) -> str:
    """Return the results as a markdown document."""
    by_key = {(r["field"], r["size"], r["tool"]): r for r in records}
    fields_done = list(dict.fromkeys(r["field"] for r in records))
    sizes_done = sorted({r["size"] for r in records})
    tool_names = [t.name for t in tools if any(r["tool"] == t.name for r in records)]
    matrix = ratio_matrix(records)
    versions = ", ".join(f"{k} {v}" for k, v in env["versions"].items())
    out = [
        f"# Benchmark results: `{env['machine']}`",
        "",
        f"- CPU: {env['cpu']}, {env['cores_usable']} usable cores "
        f"({env['cores_total']} in total); {env['platform']}",
        f"- Python {env['python']}; {versions}",
        f"- Repository commit: {env['commit']}",
        f"- Date: {env['date']}; load average (1, 5, 15 min) at start "
        f"{env['load_average_start']}, at end {env.get('load_average_end')}",
        f"- Command: `python benchmarks/run.py {' '.join(args.argv)}`".rstrip(),
        f"- Method: {args.repeats} interleaved repeat(s) after one warm-up run per tool "
        "(tool order rotated by one each repeat); median wall time per tool. Memory is "
        "the peak extra bytes traced by tracemalloc in a separate, untimed run, divided "
        "by the image's bytes (float64). Ratios are medians divided by medians: "
        "below 1 means the first tool is faster.",
        "",
        "Tools:",
        "",
    ]
    out += [f"- `{t.name}`: `{t.description}`" for t in tools if t.name in tool_names]
    out += [""]

    ours = [name for name in tool_names if name.startswith("ours-")]
    if ours:
        out += [
            "## Summary: this library against its peers",
            "",
            "Each ratio is the median time of `ours-<rule>` divided by the peer's "
            "(below 1: ours is faster). Memory is ours'.",
            "",
        ]
        header = ["field", "size", "rule", "ours s"]
        header += [label for peer, label in SUMMARY_PEERS if peer in tool_names]
        header += ["memory × image"]
        rows = []
        for field_name in fields_done:
            for size in sizes_done:
                for name in ours:
                    record = by_key.get((field_name, size, name))
                    if record is None:
                        continue
                    row = [field_name, str(size), name[len("ours-") :], _seconds(record["median"])]
                    for peer, _label in SUMMARY_PEERS:
                        if peer in tool_names:
                            value = matrix[field_name][size][name].get(peer)
                            row.append(_ratio(value))
                    row.append(_multiple(record["memory_multiple"]))
                    rows.append(row)
        out += [_table(header, rows, ["l", "r", "l"] + ["r"] * (len(header) - 3)), ""]

    out += _levels_summary(by_key, matrix, fields_done, sizes_done)
    out += _export_summary(by_key, matrix, fields_done, sizes_done)
    for field_name in fields_done:
        iso = next(r["iso"] for r in records if r["field"] == field_name)
        out += [f"## Field `{field_name}` (iso {iso:g})", "", "Median seconds:", ""]
        rows = []
        for size in sizes_done:
            row = [str(size)]
            for name in tool_names:
                record = by_key.get((field_name, size, name))
                row.append("-" if record is None else _seconds(record["median"]))
            rows.append(row)
        out += [_table(["size", *tool_names], rows), ""]
        for size in sizes_done:
            keys = [(field_name, size, name) for name in tool_names]
            here = [by_key[key] for key in keys if key in by_key]
            if not here:
                continue
            first = here[0]
            out += [
                f"### `{field_name}` {size} × {size} "
                f"(image {first['image_bytes'] / 2**20:.2f} MiB, "
                f"{first['saddle_cells']:,} saddle cells)",
                "",
            ]
            header = ["tool", "median s", "min s", "× floor", "memory × image", "rings", "vertices"]
            rows = []
            for record in here:
                rows.append(
                    [
                        record["tool"],
                        _seconds(record["median"]),
                        _seconds(record["min"]),
                        _ratio(matrix[field_name][size][record["tool"]].get("floor")),
                        _multiple(record["memory_multiple"]),
                        _count(record["rings"]),
                        _count(record["vertices"]),
                    ]
                )
            out += [_table(header, rows), ""]

    out += [
        "## Every ratio",
        "",
        "<details><summary>Median of the row's tool divided by the column's, "
        "per field and size</summary>",
        "",
    ]
    for field_name in fields_done:
        for size in sizes_done:
            pairs = matrix[field_name][size]
            names = [n for n in tool_names if n in pairs]
            out += [f"`{field_name}` {size} × {size}:", ""]
            rows = [[name] + [_ratio(pairs[name][peer]) for peer in names] for name in names]
            out += [_table(["row / column", *names], rows), ""]
    out += ["</details>", ""]
    return "\n".join(out)


#: The panels of the plot, one row per field: a title and its tools.  The
#: single-level panels repeat ``ours-mean`` (the default) as the line to
#: compare with; the many-level and export panels pair ours with the peer
#: they are measured against.  No panel holds more than five lines.
PLOT_PANELS = (
    ("saddle rules", ("ours-mean", "ours-separate", "ours-join", "ours-asymptotic")),
    ("the blog, the hierarchy, the floor", ("ours-mean", "blog", "ours-mean-nesting", "floor")),
    ("serial peers", ("ours-mean", "skimage", "contourpy-serial-lines", "contourpy-serial-filled")),
    (
        "threaded contourpy",
        (
            "ours-mean",
            "ours-dask-threaded",
            "contourpy-threaded-lines",
            "contourpy-threaded-filled",
        ),
    ),
    (
        f"{LEVEL_COUNT} levels",
        tuple(name for pair in LEVEL_PAIRS for name in pair[:2]),
    ),
    ("exports", (*EXPORT_OURS, EXPORT_PEER)),
)

_GROUP_STYLES = {
    "ours": {"linestyle": "-", "linewidth": 2.0, "marker": "o"},
    "peer": {"linestyle": "--", "linewidth": 1.3, "marker": "s"},
    "blog": {"linestyle": ":", "linewidth": 1.8, "marker": "^"},
    "floor": {"linestyle": "-.", "linewidth": 1.3, "marker": "x"},
}


def plot_panels(tool_names: list[str]) -> list[tuple[str, list[str]]]:
    """The panels that have a tool of `tool_names` besides ``ours-mean``.

    A tool in no panel of :data:`PLOT_PANELS` gets a panel of its own, so
    every measured tool is drawn.

    >>> plot_panels(["ours-mean", "skimage", "new-tool"])
    [('serial peers', ['ours-mean', 'skimage']), ('other tools', ['ours-mean', 'new-tool'])]
    """
    panels, placed = [], {"ours-mean"}
    for title, names in PLOT_PANELS:
        here = [name for name in names if name in tool_names]
        placed.update(here)
        if any(name != "ours-mean" for name in here):
            panels.append((title, here))
    rest = [name for name in tool_names if name not in placed]
    if rest:
        panels.append(("other tools", [n for n in ["ours-mean"] if n in tool_names] + rest))
    if not panels and tool_names:
        panels.append(("this library", list(tool_names)))
    return panels


def _draw_panel(axis, field_name, names, records, groups):
    for name in names:
        points = sorted(
            (r["size"], r["median"])
            for r in records
            if r["field"] == field_name and r["tool"] == name
        )
        if points:
            style = {"color": TOOL_COLOURS.get(name, "C0"), **_GROUP_STYLES[groups[name]]}
            axis.plot(*zip(*points, strict=True), label=name, markersize=4, **style)
    axis.set_xscale("log", base=2)
    axis.set_yscale("log")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(fontsize=7.5, frameon=False, loc="upper left")


def render_plot(env: dict, tools, records, path: Path) -> None:
    """Write small multiples of median time against image side, log-log.

    One row per field, one panel per group of :func:`plot_panels`; the
    panels of a row share their y axis.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    fields_done = list(dict.fromkeys(r["field"] for r in records))
    tool_names = [t.name for t in tools if any(r["tool"] == t.name for r in records)]
    groups = {t.name: t.group for t in tools}
    panels = plot_panels(tool_names)
    figure, axes = plt.subplots(
        len(fields_done),
        len(panels),
        figsize=(3.6 * len(panels), 3.3 * len(fields_done) + 0.6),
        squeeze=False,
        sharex=True,
        sharey="row",
        layout="constrained",
    )
    sizes = sorted({r["size"] for r in records})
    for row, field_name in zip(axes, fields_done, strict=True):
        for axis, (title, names) in zip(row, panels, strict=True):
            _draw_panel(axis, field_name, names, records, groups)
            axis.set_title(f"{field_name}: {title}", fontsize=9)
        row[0].set_ylabel("median seconds")
    for axis in axes[-1]:
        axis.set_xticks(sizes, [str(size) for size in sizes], fontsize=7)
        axis.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
        axis.set_xlabel("image side n (n × n pixels)", fontsize=8)
    figure.suptitle(f"{env['machine']}  ({env['date']})", fontsize=10)
    figure.savefig(
        path,
        dpi=110,
        metadata={
            "Title": f"marching squares benchmark, {env['machine']}",
            "Description": "tools: " + ", ".join(tool_names),
        },
    )
    plt.close(figure)


def replot(json_path: Path) -> Path:
    """Draw the plot of a finished run again from its JSON file; nothing is timed.

    The PNG is written next to the JSON, with the same stem.
    """
    payload = json.loads(Path(json_path).read_text(encoding="utf-8"))
    known = {tool.name: tool for tool in make_tools(2, 0)}
    tools = [known[name] for name in payload["tools"] if name in known]
    path = Path(json_path).with_suffix(".png")
    render_plot(payload["environment"], tools, payload["records"], path)
    return path


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------


def parse_args(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--sizes", type=int, nargs="+", help=f"image sides (default {DEFAULT_SIZES})"
    )
    parser.add_argument("--repeats", type=int, help="timed repeats per tool (default 5, quick 1)")
    parser.add_argument(
        "--tools",
        nargs="+",
        default=["all"],
        help="tool names, or the groups all, ours, contourpy (default all)",
    )
    parser.add_argument(
        "--fields",
        nargs="+",
        default=list(test_fields.FIELDS),
        choices=list(test_fields.FIELDS),
        help="test fields (default all)",
    )
    parser.add_argument("--out", type=Path, default=HERE / "results", help="output folder")
    parser.add_argument("--seed", type=int, default=0, help="seed of the fields (default 0)")
    parser.add_argument(
        "--threads", type=int, default=2, help="threads for contourpy threaded (default 2)"
    )
    parser.add_argument(
        "--blog-max-size",
        type=int,
        help="largest side the quadratic blog algorithm runs on (default 256, quick: all)",
    )
    parser.add_argument(
        "--quick", action="store_true", help=f"smoke run: sizes {QUICK_SIZES}, 1 repeat"
    )
    parser.add_argument("--no-memory", action="store_true", help="skip the tracemalloc runs")
    parser.add_argument(
        "--replot",
        type=Path,
        metavar="JSON",
        help="only draw the PNG of a finished run again from its JSON (times nothing)",
    )
    parser.add_argument(
        "--strict",
        action="store_true",
        help="fail when a requested tool cannot be imported instead of skipping it",
    )
    args = parser.parse_args(argv)
    args.argv = list(argv)
    if args.sizes is None:
        args.sizes = QUICK_SIZES if args.quick else DEFAULT_SIZES
    if args.repeats is None:
        args.repeats = 1 if args.quick else 5
    if args.blog_max_size is None:
        args.blog_max_size = max(args.sizes) if args.quick else 256
    if args.repeats < 1:
        parser.error(f"--repeats must be at least 1, got {args.repeats}")
    if min(args.sizes) < 2:
        parser.error(f"--sizes must be at least 2, got {min(args.sizes)}")
    args.sizes = sorted(set(args.sizes))
    return args


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    if args.replot is not None:
        print(f"wrote {replot(args.replot)}")
        return 0

    started = time.perf_counter()

    def log(message: str) -> None:
        print(f"[{time.perf_counter() - started:7.1f} s] {message}", file=sys.stderr, flush=True)

    tools = []
    for tool in select_tools(make_tools(args.threads, args.blog_max_size), args.tools):
        try:
            tool.run = tool.load()
        except (ImportError, AttributeError) as error:
            message = f"tool {tool.name} is unavailable: {type(error).__name__}: {error}"
            if args.strict:
                log(message)
                return 2
            log(message + " (skipped)")
            continue
        tools.append(tool)
    if not tools:
        log("no tool to run")
        return 2

    env = environment()
    log(f"machine {env['machine']}; tools: {', '.join(t.name for t in tools)}")
    records = measure(
        tools, args.fields, args.sizes, args.repeats, args.seed, not args.no_memory, log
    )

    env["load_average_end"] = _load_average()
    args.out.mkdir(parents=True, exist_ok=True)
    stem = args.out / env["machine"]
    markdown = render_markdown(env, args, tools, records)
    stem.with_suffix(".md").write_text(markdown)
    render_plot(env, tools, records, stem.with_suffix(".png"))
    payload = {
        "environment": env,
        "arguments": args.argv,
        "tools": {t.name: t.description for t in tools},
        "records": records,
        "ratios": ratio_matrix(records),
    }
    stem.with_suffix(".json").write_text(json.dumps(payload, indent=1))
    print(markdown)
    log(f"wrote {stem}.md, .png and .json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
