"""Experiments and helpers for notebook 11: how fast, and how accurate.

Timing helpers measure wall times the way ``benchmarks/run.py`` does (one
warm-up call, then the median of a few calls, with the tools interleaved),
but small enough for a notebook.  :func:`step_times` takes the library's
pipeline apart and times every step on one image.  The drawing helpers plot
those timings and the convergence tables of :mod:`marching_squares.accuracy`,
and :func:`accuracy_explorer` is the notebook's experiment: a sampled circle
at a chosen resolution, contoured with or without interpolation.

==============================  ==================================================
function                        does
==============================  ==================================================
:func:`median_time`             median wall time of a call, after a warm-up
:func:`time_tools`              interleaved median times of several tools by size
:func:`step_times`              the pipeline's steps timed one by one
:func:`benchmark_table`         a markdown table from a committed benchmark run
:func:`plot_scaling`            time against image size, log-log
:func:`plot_step_times`         the step times as horizontal bars
:func:`plot_convergence`        errors against resolution, log-log
:func:`accuracy_explorer`       the experiment (resolution, interpolation)
==============================  ==================================================
"""

from __future__ import annotations

import gc
import json
import statistics
import time
from dataclasses import dataclass
from pathlib import Path

import ipywidgets
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from .. import plotting as msp
from ..accuracy import (
    CENTRE_OFFSET,
    RADIUS_FRACTION,
    circle_errors,
    convergence,
    sampled_circle,
)
from ..pipeline import STEPS, marching_squares, traced_marching_squares
from ._base import Experiment

__all__ = [
    "STEP_NAMES",
    "StepTimes",
    "median_time",
    "time_tools",
    "step_times",
    "benchmark_table",
    "plot_scaling",
    "plot_step_times",
    "plot_convergence",
    "AccuracyResult",
    "AccuracyExplorer",
    "accuracy_explorer",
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
                samples[name].append(median_time(runs[name], image, iso, repeats=1,
                                                 warmup=False))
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
    medians = {
        (r["size"], r["tool"]): r["median"] for r in run["records"] if r["field"] == field
    }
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


# -- drawing -----------------------------------------------------------------

_TOOL_STYLES = ({"marker": "o"}, {"marker": "s"}, {"marker": "^"}, {"marker": "D"},
                {"marker": "v"}, {"marker": "P"})


def plot_scaling(ax, timings, *, fit_last=3):
    """Plot median time against image side on log-log axes, one line per tool.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    timings : dict of str -> (sizes, seconds)
        As returned by :func:`time_tools`.
    fit_last : int, optional
        The legend gives each tool's exponent k of ``time ~ n**k``, fitted
        on its last `fit_last` sizes (where the fixed cost of a call matters
        least); 0 leaves it out.

    Returns
    -------
    list of matplotlib.lines.Line2D

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> lines = plot_scaling(ax, {"a": (np.array([8, 16]), np.array([1e-3, 4e-3]))})
    >>> lines[0].get_label()
    'a (n^2.0)'
    """
    lines = []
    for index, (name, (sizes, seconds)) in enumerate(timings.items()):
        sizes = np.asarray(sizes, dtype=float)
        seconds = np.asarray(seconds, dtype=float)
        label = name
        count = min(int(fit_last), sizes.size)
        if count >= 2:
            exponent = np.polyfit(np.log(sizes[-count:]), np.log(seconds[-count:]), 1)[0]
            label = f"{name} (n^{exponent:.1f})"
        (line,) = ax.loglog(sizes, seconds, label=label, linewidth=1.5, markersize=4,
                            **_TOOL_STYLES[index % len(_TOOL_STYLES)])
        lines.append(line)
    ax.set_xlabel("image side n (n x n pixels)")
    ax.set_ylabel("median seconds")
    ax.grid(True, which="both", color="0.9", linewidth=0.6)
    ax.legend(fontsize=8, frameon=False)
    return lines


def plot_step_times(ax, timed, *, labels=None):
    """Draw step times as horizontal bars, in milliseconds, first step on top.

    The legend gives, for every measurement, the sum of its steps and the
    median time of a full call.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    timed : StepTimes or dict of str -> StepTimes
        One measurement, or several (e.g. one per image) drawn as groups of
        bars side by side.
    labels : sequence of str, optional
        Legend label when `timed` is a single measurement.

    Returns
    -------
    list of matplotlib.container.BarContainer

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> image = np.zeros((6, 6)); image[2:4, 2:4] = 1.0
    >>> bars = plot_step_times(ax, step_times(image, 0.5, repeats=1))
    >>> len(bars), len(bars[0])
    (1, 12)
    """
    groups = timed if isinstance(timed, dict) else {(labels or [""])[0]: timed}
    count = len(groups)
    height = 0.8 / count
    containers = []
    names = next(iter(groups.values())).names
    positions = np.arange(len(names), dtype=float)
    for index, (label, measured) in enumerate(groups.items()):
        offset = (index - (count - 1) / 2) * height
        summary = (f"steps {1000 * measured.seconds.sum():.1f} ms, "
                   f"full call {1000 * measured.total:.1f} ms")
        bars = ax.barh(positions + offset, 1000 * measured.seconds, height=height,
                       label=f"{label}: {summary}" if label else summary)
        containers.append(bars)
    ax.set_yticks(positions, names)
    ax.set_ylim(len(names) - 0.5, -0.5)  # first step on top (also with shared axes)
    ax.set_xlabel("median milliseconds")
    ax.grid(True, axis="x", color="0.9", linewidth=0.6)
    ax.legend(fontsize=8, frameon=False, loc="best")
    return containers


def plot_convergence(ax, sizes, series, *, orders=(1, 2)):
    """Plot absolute errors against resolution on log-log axes.

    Negative values (a signed area error) are drawn with hollow markers at
    their absolute value, so sign changes stay visible.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    sizes : array_like, shape (K,)
        Resolutions n.
    series : dict of str -> array_like, shape (K,)
        Label -> errors.
    orders : sequence of int, or dict of int -> str, optional
        Dashed reference lines ``n**-p`` for these orders p.  Each starts at
        half the first error of a series (so that it runs parallel to the
        data, just below it): of the series named in the dict, or of the
        first series.

    Returns
    -------
    list of matplotlib.lines.Line2D
        The data lines, in the order of `series`.

    Raises
    ------
    KeyError
        If `orders` names a series that is not in `series`.

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> lines = plot_convergence(ax, [8, 16], {"e": [0.1, -0.025]}, orders={2: "e"})
    >>> [line.get_label() for line in lines], ax.texts[0].get_text()
    (['e'], 'order 2')
    """
    sizes = np.asarray(sizes, dtype=float)
    lines = []
    for index, (label, errors) in enumerate(series.items()):
        errors = np.asarray(errors, dtype=float)
        style = _TOOL_STYLES[index % len(_TOOL_STYLES)]
        (line,) = ax.loglog(sizes, np.abs(errors), label=label, linewidth=1.3, markersize=4,
                            zorder=3, **style)
        negative = errors < 0
        if negative.any():
            ax.loglog(sizes[negative], -errors[negative], linestyle="", markersize=6,
                      markerfacecolor="white", markeredgecolor=line.get_color(),
                      marker=style["marker"], zorder=3.5)
        lines.append(line)
    if not isinstance(orders, dict):
        first = next(iter(series), None)
        orders = {order: first for order in orders} if first is not None else {}
    for order, anchor in orders.items():
        if anchor not in series:
            raise KeyError(f"orders names the series {anchor!r}, not one of {list(series)}")
        start = 0.5 * abs(float(np.asarray(series[anchor], dtype=float)[0]))
        reference = start * (sizes / sizes[0]) ** -float(order)
        ax.loglog(sizes, reference, color="0.55", linestyle="--", linewidth=0.9, zorder=2)
        ax.annotate(f"order {order}", (sizes[-1], reference[-1]), fontsize=8, color="0.35",
                    xytext=(0, -3), textcoords="offset points", ha="right", va="top")
    ax.set_xlabel("pixels per side n")
    ax.grid(True, which="both", color="0.9", linewidth=0.6)
    ax.legend(fontsize=8, frameon=False)
    return lines


# -- the experiment ----------------------------------------------------------


@dataclass(frozen=True)
class AccuracyResult:
    """What :meth:`AccuracyExplorer.compute` returns."""

    size: int
    interpolate: bool
    circle: object  # SampledCircle
    contours: object  # Contours
    errors: object  # CircleErrors
    text: str


class AccuracyExplorer(Experiment):
    """Change the resolution and switch interpolation; watch the circle's error.

    The left panel shows the sampled signed distance, the true circle
    (dashed) and the extracted polygon with its vertices.  The right panel
    shows the largest vertex distance from the circle (as a fraction of the
    radius) against the resolution, for interpolated vertices and for
    midpoints, with the current setting marked.

    Parameters
    ----------
    size : int, optional
        Initial pixels per side, in [MIN_SIZE, MAX_SIZE].
    interpolate : bool, optional
        Initial state of the interpolation switch.
    radius_fraction, centre_offset
        Passed to :func:`~marching_squares.accuracy.sampled_circle`.
    """

    MIN_SIZE = 6
    MAX_SIZE = 64

    def __init__(self, size=12, interpolate=True, radius_fraction=RADIUS_FRACTION,
                 centre_offset=CENTRE_OFFSET):
        size = int(size)
        if not self.MIN_SIZE <= size <= self.MAX_SIZE:
            raise ValueError(
                f"size must be between {self.MIN_SIZE} and {self.MAX_SIZE}, got {size}"
            )
        self.radius_fraction = radius_fraction
        self.centre_offset = centre_offset
        self.sizes = np.arange(self.MIN_SIZE, self.MAX_SIZE + 1)
        self.curves = {
            flag: convergence(self.sizes, interpolate=flag, radius_fraction=radius_fraction,
                              centre_offset=centre_offset)["max_vertex_distance"]
            for flag in (True, False)
        }
        controls = {
            "size": ipywidgets.IntSlider(value=size, min=self.MIN_SIZE, max=self.MAX_SIZE,
                                         step=1, description="pixels",
                                         continuous_update=False),
            "interpolate": ipywidgets.Checkbox(value=bool(interpolate),
                                               description="interpolate"),
        }
        super().__init__(controls, self._build_figure())

    def _build_figure(self):
        fig = Figure(figsize=(9.5, 4.0), layout="constrained")
        grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 1.2))
        ax = fig.add_subplot(grid[0])
        curve_ax = fig.add_subplot(grid[1])
        self._image = msp.plot_field(ax, np.zeros((2, 2)), cmap="RdBu_r", vmin=-1.0, vmax=1.0)
        (self._circle,) = ax.plot([], [], color=msp.HIGHLIGHT_COLOR, linewidth=1.5,
                                  linestyle="--", label="true circle", zorder=3)
        (self._polygon,) = ax.plot([], [], color="black", linewidth=1.5, label="polygon",
                                   zorder=3.5)
        self._vertices = ax.scatter([], [], s=12, marker="s", color="black", zorder=4)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2, frameon=False,
                  fontsize=9)
        for flag, label, style in ((True, "interpolated", "-"), (False, "midpoints", "--")):
            curve_ax.loglog(self.sizes, self.curves[flag], linestyle=style, color="0.45",
                            linewidth=1.2, label=label)
        (self._marker,) = curve_ax.loglog([], [], marker="o", markersize=9, linestyle="",
                                          color=msp.HIGHLIGHT_COLOR, label="this setting")
        ticks = [6, 8, 12, 16, 24, 32, 48, 64]
        curve_ax.set_xticks(ticks, [str(t) for t in ticks])
        curve_ax.xaxis.set_minor_formatter(NullFormatter())
        curve_ax.set_xlabel("pixels per side n")
        curve_ax.set_ylabel("largest vertex distance / radius")
        curve_ax.grid(True, which="both", color="0.9", linewidth=0.6)
        curve_ax.legend(fontsize=8, frameon=False, loc="lower left")
        self._title = curve_ax.set_title("", fontsize=9)
        self.axes, self.curve_axes = ax, curve_ax
        return fig

    def compute(self, size, interpolate):
        """Sample the circle at `size`, contour it and measure the errors."""
        size, interpolate = int(size), bool(interpolate)
        circle = sampled_circle(size, self.radius_fraction, self.centre_offset)
        contours = marching_squares(circle.image, circle.iso, interpolate=interpolate)
        errors = circle_errors(contours, circle.centre, circle.radius)
        name = "interpolated" if interpolate else "midpoints"
        text = (
            f"n = {size}, {name}: largest vertex distance {errors.max_vertex_distance:.3f} px"
            f" = {errors.max_vertex_distance / circle.radius:.4f} r\n"
            f"mean {errors.mean_vertex_distance:.3f} px, "
            f"area error {100 * errors.area_error:+.3f} %"
        )
        return AccuracyResult(size=size, interpolate=interpolate, circle=circle,
                              contours=contours, errors=errors, text=text)

    def draw(self, result):
        circle = result.circle
        size = result.size
        self._image.set_data(circle.image)
        self._image.set_extent((-0.5, size - 0.5, size - 0.5, -0.5))
        limit = float(np.abs(circle.image).max())
        self._image.set_clim(-limit, limit)
        msp.image_axes(self.axes, circle.image.shape)
        angle = np.linspace(0.0, 2.0 * np.pi, 240)
        self._circle.set_data(circle.centre[0] + circle.radius * np.cos(angle),
                              circle.centre[1] + circle.radius * np.sin(angle))
        vertices = result.contours.vertices
        ring = np.vstack([vertices, vertices[:1]])
        self._polygon.set_data(ring[:, 0], ring[:, 1])
        self._vertices.set_offsets(vertices)
        self._vertices.set_sizes([max(3.0, 14.0 * 12 / size)])
        index = size - self.MIN_SIZE
        self._marker.set_data([size], [self.curves[result.interpolate][index]])
        self._title.set_text(result.text)


def accuracy_explorer(size=12, interpolate=True) -> AccuracyExplorer:
    """Build the experiment of notebook 11: a sampled circle and its polygon.

    Parameters
    ----------
    size : int, optional
        Pixels per side of the sampled circle, 6 to 64.
    interpolate : bool, optional
        Interpolated vertices (True) or grid edge midpoints (False).

    Returns
    -------
    AccuracyExplorer
        Display it (last expression of a cell) to get the controls and figure.

    Examples
    --------
    >>> explorer = accuracy_explorer()                    # doctest: +SKIP
    >>> explorer.controls["interpolate"].value = False     # doctest: +SKIP
    >>> explorer.result.errors.max_vertex_distance > 0.1  # doctest: +SKIP
    True
    """
    return AccuracyExplorer(size, interpolate)
