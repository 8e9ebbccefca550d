"""Experiments and helpers for notebook 05: where on its grid edge a vertex goes.

The test field is a sampled Gaussian bump, whose level sets are circles of a
known radius, so the distance of every vertex from the true curve can be
measured.  The experiment moves the iso value, switches interpolation on and
off and changes the sampling resolution, and shows the vertices against the
true circle together with the error of every vertex.

=============================  ===================================================
function                       does
=============================  ===================================================
:func:`bump_field`             the Gaussian bump sampled on a square image
:func:`bump_radius`            radius of its level set at an iso value
:func:`radial_errors`          signed distance of vertices from a circle
:func:`plot_edge_profile`      the values along one grid edge and where t lands
:func:`plot_power_laws`        quantities against a size on log-log axes
:func:`interpolation_explorer` the experiment (iso, interpolate, resolution)
=============================  ===================================================
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np
from matplotlib.figure import Figure

from .. import plotting as msp
from ..pipeline import marching_squares
from ._base import Experiment

__all__ = [
    "BUMP_CENTRE",
    "BUMP_WIDTH",
    "bump_field",
    "bump_radius",
    "radial_errors",
    "plot_edge_profile",
    "plot_power_laws",
    "InterpolationResult",
    "InterpolationExplorer",
    "interpolation_explorer",
]

#: Centre (x, y) of the bump, as fractions of the image side (off the pixel
#: grid's symmetry axes, so that no two vertices have the same error by luck).
BUMP_CENTRE = (0.47, 0.53)
#: Standard deviation of the bump, as a fraction of the image side.
BUMP_WIDTH = 0.2


def bump_field(size, *, centre=BUMP_CENTRE, width=BUMP_WIDTH) -> np.ndarray:
    """A Gaussian bump ``exp(-d^2 / (2 width^2))`` sampled on a square image.

    The image covers the unit square: pixel (r, c) samples the point
    ``(c, r) / (size - 1)``, so that the first and last pixel centres lie on
    the square's sides.

    Parameters
    ----------
    size : int
        Number of pixels along each side, at least 2.
    centre : (float, float), optional
        Centre (x, y) in the unit square.
    width : float, optional
        Standard deviation in the unit square; positive.

    Returns
    -------
    ndarray of float64, shape (size, size)
        Values in (0, 1]; the level set at iso is a circle of radius
        :func:`bump_radius` ``(iso, width)``.

    Raises
    ------
    ValueError
        If `size` is below 2 or `width` is not positive.

    Examples
    --------
    >>> field = bump_field(5, centre=(0.5, 0.5))
    >>> float(field[2, 2]), field.shape
    (1.0, (5, 5))
    """
    size = int(size)
    if size < 2:
        raise ValueError(f"size must be at least 2, got {size}")
    if not width > 0:
        raise ValueError(f"width must be positive, got {width}")
    t = np.linspace(0.0, 1.0, size)
    cx, cy = centre
    squared = (t[None, :] - cx) ** 2 + (t[:, None] - cy) ** 2
    return np.exp(-squared / (2.0 * width**2))


def bump_radius(iso, width=BUMP_WIDTH) -> float:
    """Radius, in the unit square, of the bump's level set at `iso`.

    Solves ``exp(-r^2 / (2 width^2)) = iso`` for r.

    Parameters
    ----------
    iso : float
        Strictly between 0 and 1.
    width : float, optional

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If `iso` is not in (0, 1).

    Examples
    --------
    >>> round(bump_radius(np.exp(-0.5), width=0.2), 12)
    0.2
    """
    iso = float(iso)
    if not 0.0 < iso < 1.0:
        raise ValueError(f"iso must lie strictly between 0 and 1, got {iso}")
    return float(width * np.sqrt(-2.0 * np.log(iso)))


def radial_errors(points, centre, radius) -> np.ndarray:
    """Signed distance of points from a circle: positive outside, negative inside.

    Parameters
    ----------
    points : array_like, shape (N, 2)
    centre : (float, float)
    radius : float

    Returns
    -------
    ndarray of float64, shape (N,)

    Examples
    --------
    >>> radial_errors([[3.0, 4.0], [0.0, 1.0]], (0.0, 0.0), 2.0)
    array([ 3., -1.])
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    return np.hypot(points[:, 0] - centre[0], points[:, 1] - centre[1]) - radius


# -- drawing -----------------------------------------------------------------


def plot_edge_profile(ax, v0, v1, iso, *, labels=("p0", "p1")):
    """Draw the linear interpolant along one grid edge and its crossing of iso.

    The grid edge runs from t = 0 (value `v0`) to t = 1 (value `v1`); the
    straight line through both values crosses the iso line at
    ``t = (iso - v0) / (v1 - v0)``, which is marked.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    v0, v1 : float
        Values at the two ends; they must straddle `iso`.
    iso : float
    labels : (str, str), optional
        Names of the two ends, written under the axis.

    Returns
    -------
    float
        The fraction t.

    Raises
    ------
    ValueError
        If `v0` and `v1` do not straddle `iso`.

    Examples
    --------
    >>> ax = Figure().add_subplot()
    >>> plot_edge_profile(ax, 1.0, 3.0, 1.5)
    0.25
    """
    v0, v1, iso = float(v0), float(v1), float(iso)
    if (v0 > iso) == (v1 > iso):
        raise ValueError(f"the values {v0} and {v1} do not straddle iso = {iso}")
    t = (iso - v0) / (v1 - v0)
    ax.plot([0.0, 1.0], [v0, v1], color="0.3", marker="o", markersize=7, zorder=3)
    ax.axhline(iso, color=msp.HIGHLIGHT_COLOR, linestyle="--", linewidth=1.2)
    ax.plot([t, t], [min(v0, v1, iso), iso], color=msp.INSIDE_COLOR, linewidth=1.2)
    ax.plot([t], [iso], marker="s", color=msp.INSIDE_COLOR, markersize=8, zorder=4)
    ax.annotate(f"t = {t:.3f}", (t, iso), xytext=(8, 8), textcoords="offset points",
                color=msp.INSIDE_COLOR)
    ax.text(1.02, iso, "iso", color=msp.HIGHLIGHT_COLOR, va="center",
            transform=ax.get_yaxis_transform())
    ax.set_xticks([0.0, t, 1.0], [labels[0], "", labels[1]])
    ax.set_xlim(-0.1, 1.1)
    ax.set_ylabel("value")
    return t


def plot_power_laws(ax, sizes, series, *, slopes=(), anchors=None, xlabel="size",
                    ylabel="value", markers="osD^v"):
    """Plot quantities against a size on log-log axes, with reference slopes.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    sizes : array_like of float
        The x values (positive).
    series : dict of str -> array_like of float
        The y values (positive) of each labelled quantity.
    slopes : sequence of float, optional
        Reference power laws ``size ** slope``, drawn as grey lines through
        the first point of a series.
    anchors : sequence of str, optional
        For each slope, the label of the series it starts from; default the
        first series.
    xlabel, ylabel : str, optional
    markers : str, optional
        Marker of each series in turn.

    Returns
    -------
    list of matplotlib.lines.Line2D
        The lines of the series.

    Examples
    --------
    >>> ax = Figure().add_subplot()
    >>> len(plot_power_laws(ax, [1, 2, 4], {"a": [1, 4, 16]}, slopes=(2,)))
    1
    """
    sizes = np.asarray(sizes, dtype=np.float64)
    lines = []
    for k, (label, values) in enumerate(series.items()):
        (line,) = ax.loglog(sizes, np.asarray(values, dtype=np.float64),
                            marker=markers[k % len(markers)], label=label)
        lines.append(line)
    if slopes and series:
        if anchors is None:
            anchors = [next(iter(series))] * len(slopes)
        if len(anchors) != len(slopes):
            raise ValueError(f"give one anchor per slope, got {len(anchors)} for {len(slopes)}")
        for k, (slope, anchor) in enumerate(zip(slopes, anchors, strict=True)):
            y0 = float(np.asarray(series[anchor], dtype=np.float64)[0])
            ax.loglog(sizes, y0 * (sizes / sizes[0]) ** slope, color="0.55",
                      linestyle=(":", "--", "-.")[k % 3], linewidth=1.0,
                      label=f"slope {slope:g}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(frameon=False)
    return lines


@dataclass(frozen=True)
class InterpolationResult:
    """What :meth:`InterpolationExplorer.compute` returns."""

    image: np.ndarray
    contours: object
    centre: tuple[float, float]  # in pixels, (x, y)
    radius: float  # in pixels
    errors: np.ndarray  # signed radial error of each vertex, pixels
    angles: np.ndarray  # angle of each vertex around the centre, degrees
    other_errors: np.ndarray  # the same with interpolation switched the other way
    other_angles: np.ndarray
    max_error: float
    other_max_error: float
    text: str


def _angles(points, centre):
    points = np.asarray(points).reshape(-1, 2)
    # Angle as seen on screen (y down), counter-clockwise from the +x axis.
    return np.degrees(np.arctan2(centre[1] - points[:, 1], points[:, 0] - centre[0]))


class InterpolationExplorer(Experiment):
    """Move iso, switch interpolation, change resolution; watch the vertex errors.

    Parameters
    ----------
    iso : float, optional
        Initial iso value, in [0.15, 0.85].
    interpolate : bool, optional
        Initial state of the interpolation switch.
    size : int, optional
        Initial resolution (pixels per side), in [8, 48].
    """

    def __init__(self, iso=0.5, interpolate=True, size=16):
        controls = {
            "iso": ipywidgets.FloatSlider(
                value=iso, min=0.15, max=0.85, step=0.01, description="iso",
                continuous_update=False,
            ),
            "interpolate": ipywidgets.Checkbox(value=bool(interpolate),
                                               description="interpolate"),
            "size": ipywidgets.IntSlider(
                value=size, min=8, max=48, step=2, description="pixels",
                continuous_update=False,
            ),
        }
        figure = self._build_figure()
        super().__init__(controls, figure)

    def _build_figure(self):
        fig = Figure(figsize=(9.5, 4.0), layout="constrained")
        grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 1.25))
        ax = fig.add_subplot(grid[0])
        err_ax = fig.add_subplot(grid[1])
        self._image = msp.plot_field(ax, np.zeros((2, 2)), cmap="Greys", vmin=0.0, vmax=1.6)
        (self._circle,) = ax.plot([], [], color=msp.HIGHLIGHT_COLOR, linewidth=1.5,
                                  linestyle="--", label="true circle", zorder=3)
        (self._polygon,) = ax.plot([], [], color=msp.INSIDE_COLOR, linewidth=2.0,
                                   label="polygon", zorder=3.5)
        self._vertices = ax.scatter([], [], s=16, marker="s", color="#1f3f6e", zorder=4)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2, frameon=False,
                  fontsize=9)
        (self._other_line,) = err_ax.plot([], [], linestyle="", marker=".", markersize=5,
                                          color="0.7")
        (self._error_line,) = err_ax.plot([], [], linestyle="", marker="s", markersize=4,
                                          color="#1f3f6e")
        err_ax.axhline(0.0, color="0.5", linewidth=0.8)
        err_ax.set_xlim(-180, 180)
        err_ax.set_xticks(range(-180, 181, 90))
        err_ax.set_ylim(-0.55, 0.55)
        err_ax.set_xlabel("angle of the vertex around the centre (degrees)")
        err_ax.set_ylabel("distance from the true circle (pixels)")
        self._title = err_ax.set_title("", fontsize=10)
        self.axes, self.error_axes = ax, err_ax
        return fig

    def compute(self, iso, interpolate, size):
        """Contour the sampled bump and measure each vertex against the circle."""
        size = int(size)
        image = bump_field(size)
        scale = size - 1  # unit square -> pixels
        centre = (BUMP_CENTRE[0] * scale, BUMP_CENTRE[1] * scale)
        radius = bump_radius(iso) * scale
        contours = marching_squares(image, iso, interpolate=bool(interpolate))
        other = marching_squares(image, iso, interpolate=not interpolate)
        errors = radial_errors(contours.vertices, centre, radius)
        other_errors = radial_errors(other.vertices, centre, radius)
        max_error = float(np.abs(errors).max(initial=0.0))
        other_max = float(np.abs(other_errors).max(initial=0.0))
        name, other_name = ("interpolated", "midpoints")[:: 1 if interpolate else -1]
        text = (
            f"{name}: largest error {max_error:.3f} px   "
            f"({other_name}: {other_max:.3f} px, grey)"
        )
        return InterpolationResult(
            image=image, contours=contours, centre=centre, radius=radius, errors=errors,
            angles=_angles(contours.vertices, centre), other_errors=other_errors,
            other_angles=_angles(other.vertices, centre), max_error=max_error,
            other_max_error=other_max, text=text,
        )

    def draw(self, result):
        size = result.image.shape[0]
        self._image.set_data(result.image)
        self._image.set_extent((-0.5, size - 0.5, size - 0.5, -0.5))
        msp.image_axes(self.axes, result.image.shape)
        angle = np.linspace(0.0, 2.0 * np.pi, 200)
        self._circle.set_data(result.centre[0] + result.radius * np.cos(angle),
                              result.centre[1] + result.radius * np.sin(angle))
        vertices = result.contours.vertices
        ring = np.vstack([vertices, vertices[:1]]) if len(vertices) else vertices
        self._polygon.set_data(ring[:, 0], ring[:, 1])
        self._vertices.set_offsets(vertices if len(vertices) else np.zeros((0, 2)))
        self._vertices.set_sizes([max(4.0, 16.0 * 16 / size)])
        self._error_line.set_data(result.angles, result.errors)
        self._other_line.set_data(result.other_angles, result.other_errors)
        self._title.set_text(result.text)


def interpolation_explorer(iso=0.5, interpolate=True, size=16) -> InterpolationExplorer:
    """Build the experiment of notebook 05: vertices on a sampled circle.

    Parameters
    ----------
    iso : float, optional
    interpolate : bool, optional
    size : int, optional
        Pixels per side of the sampled bump.

    Returns
    -------
    InterpolationExplorer
        Display it (last expression of a cell) to get the controls and figure.

    Examples
    --------
    >>> explorer = interpolation_explorer()          # doctest: +SKIP
    >>> explorer.controls["interpolate"].value = False   # doctest: +SKIP
    >>> explorer.result.max_error > explorer.result.other_max_error  # doctest: +SKIP
    True
    """
    return InterpolationExplorer(iso, interpolate, size)
