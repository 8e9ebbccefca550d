"""The experiment of notebook 00: the whole method on the bunny, one iso slider.

:func:`bunny_explorer` shows a scalar field next to the polygons that
:func:`marching_squares.marching_squares` extracts from it, and counts the
rings as the iso value moves.  The polygons are one patch whose path comes
from :func:`marching_squares.export.to_path`, and their outlines one line
collection (:func:`marching_squares.viz.contour_segments`), both updated in
place.
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np

from .. import marching_squares, viz
from ..contours import Contours
from ..export import to_path
from ..reference.threshold import threshold
from ..samples import BUNNY_ISO, bunny
from ..tutorial import plural, ring_summary
from ._base import Experiment, iso_slider

__all__ = [
    "BunnyResult",
    "BunnyExplorer",
    "bunny_explorer",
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


# -- the experiment ------------------------------------------------------------


class BunnyExplorer(Experiment):
    """Move the iso value over a field and watch the polygons change.

    Left: the field with the iso line(s) on top.  Right: the filled polygons
    (holes left empty), optionally over the thresholded mask.

    Parameters
    ----------
    image : ndarray, shape (H, W), optional
        The field; default :func:`marching_squares.samples.bunny` (64 x 64).
    iso : float, optional
        Starting iso value; default :data:`~marching_squares.samples.BUNNY_ISO`.

    Attributes
    ----------
    controls : dict
        ``"iso"`` (FloatSlider) and ``"show_mask"`` (Checkbox).
    """

    def __init__(self, image=None, iso=None):
        import matplotlib.pyplot as plt

        self.image = bunny() if image is None else np.asarray(image, dtype=float)
        controls = {
            "iso": iso_slider(self.image, BUNNY_ISO if iso is None else float(iso)),
            "show_mask": ipywidgets.Checkbox(value=False, description="show the mask"),
        }
        figure, (ax_field, ax_shape) = plt.subplots(1, 2, figsize=(8.0, 4.2), layout="constrained")
        for ax in (ax_field, ax_shape):
            viz.image_axes(ax, self.image.shape)
        viz.plot_field(ax_field, self.image, cmap="magma")
        ax_field.set_title("field and iso line")
        ax_shape.set_title("polygons (inside filled)")
        from matplotlib.collections import LineCollection
        from matplotlib.patches import PathPatch

        self.mask_image = viz.plot_mask(
            ax_shape,
            np.zeros(self.image.shape, dtype=bool),
            style="image",
            inside_color="0.55",
            outside_color="white",
        )[0]
        self.fill = PathPatch(
            to_path(Contours.empty(self.image.shape, iso=0.0)),
            facecolor=viz.INSIDE_COLOR,
            edgecolor="none",
            alpha=0.85,
            zorder=2,
        )
        ax_shape.add_patch(self.fill)
        self.outline = LineCollection([], colors="black", linewidths=1.2, zorder=3)
        ax_shape.add_collection(self.outline, autolim=False)
        self.iso_lines = LineCollection([], colors="white", linewidths=1.5, zorder=3)
        ax_field.add_collection(self.iso_lines, autolim=False)
        viz.draw_image_outline(ax_shape, self.image.shape, linewidth=1.0)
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
        segments = viz.contour_segments(result.contours)
        self.iso_lines.set_segments(segments)
        self.outline.set_segments(segments)
        self.fill.set_path(to_path(result.contours))
        self.mask_image.set_data(result.inside.astype(np.uint8))
        self.mask_image.set_visible(result.show_mask)
        self.caption.set_text(
            f"iso = {result.iso:.2f}:  {plural(result.rings, 'ring')} "
            f"({result.outer} outer, {plural(result.holes, 'hole')}),  "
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
