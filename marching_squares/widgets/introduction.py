"""The experiment of notebook 00: the whole method on the bunny, one iso slider.

:func:`bunny_explorer` shows a scalar field next to the polygons that
:func:`marching_squares.marching_squares` extracts from it, and counts the
rings as the iso value moves.  The drawing section at the end holds two
small helpers, :func:`contour_path` and :func:`contour_segments`, that turn a
:class:`~marching_squares.Contours` into Matplotlib data so that an experiment
can update one patch and one line collection in place; the other experiments
of the tutorial reuse them.
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np
from matplotlib.path import Path

from .. import plotting
from ..contours import Contours
from ..pipeline import marching_squares
from ..shapes import BUNNY_ISO, bunny
from ..threshold import threshold
from ._base import Experiment

__all__ = [
    "BunnyResult",
    "BunnyExplorer",
    "bunny_explorer",
    "ring_summary",
    "contour_path",
    "contour_segments",
]


# -- computation ---------------------------------------------------------------


@dataclass(frozen=True)
class BunnyResult:
    """What :class:`BunnyExplorer` computes for one iso value.

    Attributes
    ----------
    iso : float
    inside : ndarray of bool, shape (H, W)
        The thresholded mask, ``image > iso``.
    contours : Contours
        The rings from :func:`marching_squares.marching_squares`.
    outer, holes : int
        Number of rings with positive and negative signed area.
    area : float
        Sum of the signed areas: the area enclosed, holes subtracted.
    show_mask : bool
        Whether the drawing shows the mask under the polygons.
    """

    iso: float
    inside: np.ndarray
    contours: Contours
    outer: int
    holes: int
    area: float
    show_mask: bool = False

    @property
    def rings(self) -> int:
        """Number of rings."""
        return len(self.contours)


def ring_summary(contours) -> tuple[int, int, float]:
    """Count outer rings and holes, and add up the signed areas.

    Parameters
    ----------
    contours : Contours

    Returns
    -------
    outer, holes : int
        Rings with positive and with negative signed area.
    area : float
        The total signed area (outer area minus hole area).

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> ring = np.zeros((7, 7)); ring[1:6, 1:6] = 1; ring[3, 3] = 0
    >>> outer, holes, area = ring_summary(marching_squares(ring, 0.5))
    >>> outer, holes, float(area)
    (1, 1, 24.0)
    """
    areas = np.asarray(contours.signed_areas(), dtype=float)
    return int(np.count_nonzero(areas > 0)), int(np.count_nonzero(areas < 0)), float(areas.sum())


def _count(number: int, noun: str) -> str:
    """``"1 ring"``, ``"2 rings"``."""
    return f"{number} {noun}" if number == 1 else f"{number} {noun}s"


# -- drawing helpers -----------------------------------------------------------


def contour_path(contours) -> Path:
    """All closed rings of `contours` as one compound Matplotlib path.

    Holes run the other way round from their outer ring, so a patch drawn
    from this path with the default non-zero fill rule leaves them empty.

    Parameters
    ----------
    contours : Contours

    Returns
    -------
    matplotlib.path.Path
        Empty (no vertices) when there is no closed ring of 3 or more vertices.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> square = np.zeros((4, 4)); square[1:3, 1:3] = 1
    >>> len(contour_path(marching_squares(square, 0.5)).vertices)   # 8 + closing
    9
    """
    vertices = np.asarray(contours.vertices, dtype=float).reshape(-1, 2)
    offsets = np.asarray(contours.offsets, dtype=np.int64)
    closed = np.asarray(contours.closed, dtype=bool)
    pieces, codes = [], []
    for k in np.flatnonzero(closed):
        ring = vertices[offsets[k] : offsets[k + 1]]
        if len(ring) < 3:
            continue
        pieces.append(np.vstack([ring, ring[:1]]))
        code = np.full(len(ring) + 1, Path.LINETO, dtype=Path.code_type)
        code[0], code[-1] = Path.MOVETO, Path.CLOSEPOLY
        codes.append(code)
    if not pieces:
        return Path(np.empty((0, 2)))
    return Path(np.vstack(pieces), np.concatenate(codes))


def contour_segments(contours) -> list[np.ndarray]:
    """Every ring as a polyline for a LineCollection, closed rings closed.

    Parameters
    ----------
    contours : Contours

    Returns
    -------
    list of ndarray, shape (K, 2)
        One polyline per ring; a closed ring repeats its first vertex at
        the end.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> square = np.zeros((4, 4)); square[1:3, 1:3] = 1
    >>> [len(line) for line in contour_segments(marching_squares(square, 0.5))]
    [9]
    """
    vertices = np.asarray(contours.vertices, dtype=float).reshape(-1, 2)
    offsets = np.asarray(contours.offsets, dtype=np.int64)
    closed = np.asarray(contours.closed, dtype=bool)
    lines = []
    for k in range(len(offsets) - 1):
        ring = vertices[offsets[k] : offsets[k + 1]]
        lines.append(np.vstack([ring, ring[:1]]) if closed[k] else ring)
    return lines


# -- the experiment ------------------------------------------------------------


class BunnyExplorer(Experiment):
    """Move the iso value over a field and watch the polygons change.

    Left: the field with the iso line(s) on top.  Right: the filled polygons
    (holes left empty), optionally over the thresholded mask.

    Parameters
    ----------
    image : ndarray, shape (H, W), optional
        The field; default :func:`marching_squares.shapes.bunny` (64 x 64).
    iso : float, optional
        Starting iso value; default :data:`~marching_squares.shapes.BUNNY_ISO`.

    Attributes
    ----------
    controls : dict
        ``"iso"`` (FloatSlider) and ``"show_mask"`` (Checkbox).
    """

    def __init__(self, image=None, iso=None):
        import matplotlib.pyplot as plt

        self.image = bunny() if image is None else np.asarray(image, dtype=float)
        finite = self.image[np.isfinite(self.image)]
        low, high = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
        if high <= low:
            high = low + 1.0
        step = float(10.0 ** np.floor(np.log10((high - low) / 100.0)))
        start = BUNNY_ISO if iso is None else float(iso)
        start = float(np.clip(start, low, high))
        controls = {
            "iso": ipywidgets.FloatSlider(
                value=start,
                min=low,
                max=high,
                step=step,
                description="iso",
                readout_format=".2f",
                continuous_update=False,
            ),
            "show_mask": ipywidgets.Checkbox(value=False, description="show the mask"),
        }
        figure, (ax_field, ax_shape) = plt.subplots(1, 2, figsize=(8.0, 4.2), layout="constrained")
        for ax in (ax_field, ax_shape):
            plotting.image_axes(ax, self.image.shape)
        plotting.plot_field(ax_field, self.image, cmap="magma")
        ax_field.set_title("field and iso line")
        ax_shape.set_title("polygons (inside filled)")
        from matplotlib.collections import LineCollection
        from matplotlib.patches import PathPatch

        self.mask_image = plotting.plot_mask(
            ax_shape,
            np.zeros(self.image.shape, dtype=bool),
            style="image",
            inside_color="0.55",
            outside_color="white",
        )[0]
        self.fill = PathPatch(
            Path(np.empty((0, 2))),
            facecolor=plotting.INSIDE_COLOR,
            edgecolor="none",
            alpha=0.85,
            zorder=2,
        )
        ax_shape.add_patch(self.fill)
        self.outline = LineCollection([], colors="black", linewidths=1.2, zorder=3)
        ax_shape.add_collection(self.outline, autolim=False)
        self.iso_lines = LineCollection([], colors="white", linewidths=1.5, zorder=3)
        ax_field.add_collection(self.iso_lines, autolim=False)
        plotting.draw_image_outline(ax_shape, self.image.shape, linewidth=1.0)
        self.caption = figure.suptitle("")
        self.axes = (ax_field, ax_shape)
        super().__init__(controls, figure)

    def compute(self, iso, show_mask=False) -> BunnyResult:
        """Threshold and contour the image at `iso`."""
        contours = marching_squares(self.image, iso)
        outer, holes, area = ring_summary(contours)
        return BunnyResult(
            iso=float(iso),
            inside=threshold(self.image, iso),
            contours=contours,
            outer=outer,
            holes=holes,
            area=area,
            show_mask=bool(show_mask),
        )

    def draw(self, result: BunnyResult) -> None:
        """Update the iso lines, the filled polygons, the mask and the caption."""
        segments = contour_segments(result.contours)
        self.iso_lines.set_segments(segments)
        self.outline.set_segments(segments)
        self.fill.set_path(contour_path(result.contours))
        self.mask_image.set_data(result.inside.astype(np.uint8))
        self.mask_image.set_visible(result.show_mask)
        self.caption.set_text(
            f"iso = {result.iso:.2f}:  {_count(result.rings, 'ring')} "
            f"({result.outer} outer, {_count(result.holes, 'hole')}),  "
            f"area {result.area:.1f} px\u00b2"
        )


def bunny_explorer(image=None, iso=None) -> BunnyExplorer:
    """Return the iso-slider experiment of notebook 00.

    Parameters
    ----------
    image : array_like, shape (H, W), optional
        The field; default the 64 x 64 bunny.
    iso : float, optional
        The starting iso value; default 0.5, the bunny's outline.

    Returns
    -------
    BunnyExplorer
        Display it (leave it last in a cell) to get the controls and figure.

    Examples
    --------
    >>> experiment = bunny_explorer()          # doctest: +SKIP
    >>> experiment.result.rings                # doctest: +SKIP
    1
    """
    return BunnyExplorer(image, iso)
