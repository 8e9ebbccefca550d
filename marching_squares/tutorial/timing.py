"""Timing helpers for notebook 11: how fast, measured like the benchmarks.

They measure wall times the way ``benchmarks/run.py`` does (one warm-up call,
then the median of a few calls, with the tools interleaved), but small enough
for a notebook; :func:`step_times` times every step of the library's pipeline
on one image, and :func:`benchmark_table` reads a committed benchmark run.
"""

from __future__ import annotations

import gc
import json
import statistics
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import marching_squares
from ..pipeline import STEPS, traced_marching_squares

__all__ = [
    "STEP_NAMES",
    "StepTimes",
    "median_time",
    "time_tools",
    "step_times",
    "benchmark_table",
]

#: The steps :func:`step_times` times, in pipeline order (the pipeline's own list).
STEP_NAMES = STEPS


# -- timing ------------------------------------------------------------------


def median_time(function, *args, repeats=5, warmup=True) -> float:
    """Median wall time in seconds of ``function(*args)``.

    A garbage collection (not timed) precedes every call, and the result is
    dropped after the clock stops, as in ``benchmarks/run.py``.

    Parameters
    ----------
    function : callable
    *args
        Its arguments.
    repeats : int, optional
        Number of timed calls, at least 1.
    warmup : bool, optional
        Call once untimed first (imports, caches, first-touch of memory).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If `repeats` is below 1.

    Examples
    --------
    >>> median_time(sum, range(10), repeats=3) >= 0.0
    True
    """
    repeats = int(repeats)
    if repeats < 1:
        raise ValueError(f"repeats must be at least 1, got {repeats}")
    if warmup:
        function(*args)
    times = []
    for _ in range(repeats):
        gc.collect()
        start = time.perf_counter()
        result = function(*args)
        times.append(time.perf_counter() - start)
        del result
    return statistics.median(times)


def time_tools(tools, sizes, make_image, iso, *, repeats=3) -> dict:
    """Median times of several contouring tools on images of growing size.

    For every size the image is made once; every tool runs once untimed,
    then `repeats` times with the order of the tools rotated by one place
    each repeat (so that a slow spell of a shared machine hits every tool).

    Parameters
    ----------
    tools : dict of str -> callable or (callable, int or None)
        ``name -> run`` with ``run(image, iso)``, or ``name -> (run,
        max_size)`` to run a tool only up to a size.
    sizes : sequence of int
        Image sides, in increasing order.
    make_image : callable
        ``make_image(size) -> ndarray``, the test image of each size.
    iso : float
    repeats : int, optional
        Timed runs per tool and size, at least 1.

    Returns
    -------
    dict of str -> (ndarray of int, ndarray of float)
        For every tool, the sizes it ran on and its median seconds.

    Raises
    ------
    ValueError
        If `repeats` is below 1 or `tools` is empty.

    Examples
    --------
    >>> times = time_tools({"max": lambda z, iso: z.max()}, [4, 8], np.ones, 0.0)
    >>> times["max"][0]
    array([4, 8])
    """
    repeats = int(repeats)
    if repeats < 1:
        raise ValueError(f"repeats must be at least 1, got {repeats}")
    if not tools:
        raise ValueError("tools is empty: nothing to time")
    runs, limits = {}, {}
    for name, tool in tools.items():
        run, limit = tool if isinstance(tool, tuple) else (tool, None)
        runs[name], limits[name] = run, limit
    measured = {name: ([], []) for name in runs}
    for size in [int(s) for s in sizes]:
        image = make_image(size)
        here = [name for name in runs if limits[name] is None or size <= limits[name]]
        for name in here:
            runs[name](image, iso)
        samples = {name: [] for name in here}
        for repeat in range(repeats):
            shift = repeat % len(here) if here else 0
            for name in here[shift:] + here[:shift]:
                samples[name].append(median_time(runs[name], image, iso, repeats=1, warmup=False))
        for name in here:
            measured[name][0].append(size)
            measured[name][1].append(statistics.median(samples[name]))
    return {
        name: (np.array(s, dtype=np.int64), np.array(t, dtype=np.float64))
        for name, (s, t) in measured.items()
    }


@dataclass(frozen=True)
class StepTimes:
    """What :func:`step_times` returns.

    Attributes
    ----------
    names : tuple of str
        :data:`STEP_NAMES`.
    seconds : ndarray of float64
        Median seconds of each step.
    total : float
        Median seconds of a full :func:`~marching_squares.marching_squares`
        call.  It also checks the input, merges coincident vertices and
        builds the result, but the steps timed one by one pay for a cold
        cache and a function call each, so `total` can be above or below
        the sum of `seconds`.
    vertices : ndarray of float64, shape (N, 2)
        The vertices of the traced calls, ring after ring.
    offsets : ndarray of int64
        Ring boundaries in `vertices`.
    """

    names: tuple
    seconds: np.ndarray
    total: float
    vertices: np.ndarray
    offsets: np.ndarray

    def fractions(self) -> np.ndarray:
        """Each step's share of the sum of the steps' times."""
        whole = float(self.seconds.sum())
        return self.seconds / whole if whole > 0 else np.zeros_like(self.seconds)


def step_times(image, iso, *, interpolate=True, pad=True, saddle="mean", repeats=5) -> StepTimes:
    """Time the steps of the library's pipeline one by one on one image.

    The pipeline itself reports the end of every step
    (:func:`marching_squares.pipeline.traced_marching_squares`), so what is
    timed is exactly what :func:`~marching_squares.marching_squares` runs;
    each step's median over `repeats` calls is kept.

    Parameters
    ----------
    image : array_like, shape (H, W)
        At least 2 x 2, crossed by the iso line.
    iso : float
    interpolate, pad : bool, optional
    saddle : {"mean", "separate", "join", "asymptotic"}, optional
    repeats : int, optional
        Timed calls, at least 1 (after one untimed warm-up call).

    Returns
    -------
    StepTimes

    Raises
    ------
    ValueError
        If the image is not 2-D or smaller than 2 x 2, `repeats` is below 1,
        or the iso line does not cross the image.

    Examples
    --------
    >>> image = np.zeros((6, 6)); image[2:4, 2:4] = 1.0
    >>> timed = step_times(image, 0.5, repeats=1)
    >>> timed.names[:3], len(timed.seconds), timed.offsets.tolist()
    (('check input', 'threshold', 'crossed cells'), 12, [0, 8])
    """
    shape = np.shape(image)
    if len(shape) != 2 or min(shape) < 2:
        raise ValueError(f"image must be 2-D and at least 2 x 2, got shape {shape}")
    if int(repeats) < 1:
        raise ValueError(f"repeats must be at least 1, got {repeats!r}")
    options = dict(interpolate=interpolate, pad=pad, saddle=saddle)
    samples = {name: [] for name in STEP_NAMES}

    def run(record):
        last = [time.perf_counter()]

        def on_step(name):
            now = time.perf_counter()
            if record:
                samples[name].append(now - last[0])
            last[0] = now

        return traced_marching_squares(image, iso, on_step=on_step, **options)

    contours = run(record=False)  # warm-up
    if len(contours) == 0 and not contours.vertices.size:
        raise ValueError(f"the iso line {iso!r} does not cross the image: nothing to time")
    for _ in range(int(repeats)):
        gc.collect()
        contours = run(record=True)
    seconds = np.array([np.median(samples[name]) for name in STEP_NAMES])
    total = median_time(lambda: marching_squares(image, iso, **options), repeats=repeats)
    return StepTimes(
        names=STEP_NAMES,
        seconds=seconds,
        total=total,
        vertices=contours.vertices,
        offsets=contours.offsets,
    )


def benchmark_table(path, field, tools, *, reference, sizes=None) -> str:
    """A markdown table of a committed run of ``benchmarks/run.py``.

    Parameters
    ----------
    path : str or Path
        The run's JSON file (``benchmarks/results/<machine>.json``).
    field : str
        The test field, ``"metaballs"`` or ``"noise"``.
    tools : sequence of str
        Tool names as in the run (``"ours-mean"``, ``"skimage"``, ...).
    reference : str
        The tool the others are compared with: its column gives its median
        time in milliseconds, the others' columns their median divided by
        its median (above 1: slower than the reference).
    sizes : sequence of int, optional
        Image sides to show; default all of the run's sizes for the field.

    Returns
    -------
    str
        The markdown table; ``-`` where a tool was not run at a size.

    Raises
    ------
    ValueError
        If the field or a tool is not in the run.

    Examples
    --------
    >>> record = {"field": "f", "size": 8, "tool": "a", "median": 0.002}
    >>> import json, tempfile, os
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     run = os.path.join(folder, "run.json")
    ...     with open(run, "w") as file:
    ...         json.dump({"records": [record, {**record, "tool": "b", "median": 0.01}]}, file)
    ...     print(benchmark_table(run, "f", ["a", "b"], reference="a"))
    | size | a (ms) | b / a |
    | ---: | ---: | ---: |
    | 8 | 2.00 | 5.0 |
    """
    run = json.loads(Path(path).read_text(encoding="utf-8"))
    medians = {(r["size"], r["tool"]): r["median"] for r in run["records"] if r["field"] == field}
    if not medians:
        raise ValueError(f"field {field!r} is not in the run {str(path)!r}")
    known = {tool for _, tool in medians}
    missing = [tool for tool in [reference, *tools] if tool not in known]
    if missing:
        raise ValueError(f"tools {missing} are not in the run; it has {sorted(known)}")
    run_sizes = sorted({size for size, _ in medians})
    sizes = run_sizes if sizes is None else [int(s) for s in sizes]
    others = [tool for tool in tools if tool != reference]
    header = ["size", f"{reference} (ms)", *[f"{tool} / {reference}" for tool in others]]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(["---:"] * len(header)) + " |"]
    for size in sizes:
        base = medians.get((size, reference))
        row = [str(size), "-" if base is None else f"{1000 * base:.2f}"]
        for tool in others:
            value = medians.get((size, tool))
            row.append("-" if value is None or base is None else _ratio_text(value / base))
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def _ratio_text(ratio: float) -> str:
    if ratio >= 100:
        return f"{ratio:,.0f}"
    if ratio >= 10:
        return f"{ratio:.0f}"
    return f"{ratio:.1f}" if ratio >= 1 else f"{ratio:.2f}"
