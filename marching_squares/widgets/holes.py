"""Experiment and drawings of notebook 10: holes, nesting, bands and export.

:func:`nesting_explorer` contours a blurred copy of
:func:`~marching_squares.shapes.gallery_drawing` (a drawing with shapes
inside holes inside shapes) and fills every shape, holes left open, in its
own colour or in the colour of its nesting level.  The controls are the iso
value, the colouring and the blur; a line under the controls counts the
rings, shapes and holes and gives the deepest nesting.

The pure helpers describe the hierarchy of a
:class:`~marching_squares.Contours` (:func:`nesting_summary`,
:func:`shape_levels`, :func:`tree_layout`); the drawing helpers draw it:

==========================  ===================================================
function                    draws
==========================  ===================================================
:func:`paint_rings`         every ring filled on its own, in a given order
                            (the painter's algorithm, without a hierarchy)
:func:`fill_shapes`         every shape (outer ring + holes) as one patch,
                            coloured by shape or by nesting level
:func:`fill_bands`          filled bands, one colour per band
:func:`label_rings`         the index of each ring next to its top
:func:`plot_ring_tree`      the rings as a tree: parent above its children
==========================  ===================================================
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Patch, PathPatch, Polygon
from matplotlib.path import Path
from scipy.ndimage import gaussian_filter

from .. import marching_squares
from ..contours import Contours
from ..plotting import INSIDE_COLOR, SHAPE_COLORS, draw_image_outline, image_axes
from ..shapes import GALLERY_ISO, gallery_drawing
from ._base import Experiment

__all__ = [
    "DEPTH_COLORS",
    "NestingSummary",
    "nesting_summary",
    "shape_levels",
    "tree_layout",
    "paint_rings",
    "fill_shapes",
    "fill_bands",
    "label_rings",
    "plot_ring_tree",
    "NestingResult",
    "NestingExperiment",
    "nesting_explorer",
]

#: Colours of the nesting levels 0, 1, 2, ... (cycled): level k is the
#: shapes whose outer ring has depth 2 k.
DEPTH_COLORS = ("#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#b07aa1", "#76b7b2")
#: Colour of holes in the tree diagram and of paper in :func:`paint_rings`.
PAPER_COLOR = "white"
#: Colourings that :func:`fill_shapes` knows.
COLOURINGS = ("shape", "depth")


# ----------------------------------------------------------------------------
# the pure part
# ----------------------------------------------------------------------------


@dataclass(frozen=True)
class NestingSummary:
    """Counts of a ring hierarchy.

    Attributes
    ----------
    rings : int
    shapes : int
        Outer rings (even depth).
    holes : int
        Holes (odd depth).
    max_depth : int
        The largest depth of a ring, -1 without rings.
    """

    rings: int
    shapes: int
    holes: int
    max_depth: int

    def text(self) -> str:
        """One line: rings, shapes, holes and the deepest ring."""
        if self.rings == 0:
            return "no rings"
        return (
            f"{self.rings} rings = {self.shapes} shapes + {self.holes} holes, "
            f"deepest ring at depth {self.max_depth}"
        )


def nesting_summary(contours: Contours) -> NestingSummary:
    """Count the shapes and holes of a result and find its deepest ring.

    Parameters
    ----------
    contours : Contours
        With closed rings (``pad=True``).

    Returns
    -------
    NestingSummary

    Examples
    --------
    >>> image = np.zeros((7, 7)); image[1:6, 1:6] = 1; image[2:5, 2:5] = 0
    >>> image[3, 3] = 1                      # a square, its hole, an island
    >>> nesting_summary(marching_squares(image, 0.5)).text()
    '3 rings = 2 shapes + 1 holes, deepest ring at depth 2'
    """
    depth = np.asarray(contours.depth)
    holes = int(np.count_nonzero(depth % 2))
    max_depth = int(depth.max()) if depth.size else -1
    return NestingSummary(len(contours), len(contours) - holes, holes, max_depth)


def shape_levels(contours: Contours) -> np.ndarray:
    """The nesting level of every shape, in the order of ``contours.shapes()``.

    A shape's level is the number of holes it sits in: its outer ring's
    depth divided by two (0 for a free shape, 1 for a shape inside a hole
    of another shape, ...).

    Parameters
    ----------
    contours : Contours

    Returns
    -------
    ndarray of int64, shape (S,)

    Examples
    --------
    >>> image = np.zeros((7, 7)); image[1:6, 1:6] = 1; image[2:5, 2:5] = 0
    >>> image[3, 3] = 1
    >>> shape_levels(marching_squares(image, 0.5)).tolist()
    [0, 1]
    """
    outers = np.array([outer for outer, _ in contours.shapes()], dtype=np.int64)
    if outers.size == 0:
        return np.zeros(0, dtype=np.int64)
    return np.asarray(contours.depth)[outers] // 2


def tree_layout(parents, rings=None) -> tuple[np.ndarray, np.ndarray]:
    """Positions of the rings in a tree diagram: parents above their children.

    Parameters
    ----------
    parents : array_like of int, shape (R,)
        The parent of every ring, -1 for none (``Contours.parents``).
    rings : sequence of int, optional
        The rings to place (default: all).  A ring whose parent is not among
        them is drawn as a root.

    Returns
    -------
    x, y : ndarray of float64, one value per ring of `rings`, in its order
        ``y`` is the level in the diagram (0 for the roots, 1 for their
        children, ...); the leaves get the columns 0, 1, 2, ... from left to
        right (trees in ring order, children in ring order) and every other
        ring sits above the middle of its children.

    Raises
    ------
    ValueError
        If a ring index is out of range or repeated.

    Examples
    --------
    >>> x, y = tree_layout([-1, 0, 0, -1])
    >>> x.tolist(), y.tolist()
    ([0.5, 0.0, 1.0, 2.0], [0.0, 1.0, 1.0, 0.0])
    """
    parents = np.asarray(parents, dtype=np.int64)
    count = parents.size
    chosen = np.arange(count) if rings is None else np.asarray(rings, dtype=np.int64).ravel()
    if chosen.size and (chosen.min() < 0 or chosen.max() >= count):
        raise ValueError(f"rings must be indices in [0, {count}), got {chosen.tolist()}")
    if np.unique(chosen).size != chosen.size:
        raise ValueError(f"rings must not repeat, got {chosen.tolist()}")
    where = {int(k): i for i, k in enumerate(chosen)}
    children = {int(k): [] for k in chosen}
    roots = []
    for k in sorted(where):
        parent = int(parents[k])
        if parent in where:
            children[parent].append(k)
        else:
            roots.append(k)
    x = np.zeros(chosen.size)
    y = np.zeros(chosen.size)
    next_column = 0.0
    # Depth-first, children in ring order, with an explicit stack.
    for root in roots:
        stack = [(root, 0, False)]
        while stack:
            ring, level, done = stack.pop()
            i = where[ring]
            y[i] = level
            kids = children[ring]
            if not kids:
                x[i] = next_column
                next_column += 1.0
            elif done:
                x[i] = 0.5 * (x[where[kids[0]]] + x[where[kids[-1]]])
            else:
                stack.append((ring, level, True))
                stack.extend((kid, level + 1, False) for kid in reversed(kids))
    return x, y


def _blurred(image, blur: float) -> np.ndarray:
    return gaussian_filter(image, float(blur), mode="nearest") if blur > 0 else image


# ----------------------------------------------------------------------------
# drawing
# ----------------------------------------------------------------------------


def _ring_path(contours, ring_ids) -> Path:
    """One compound Path of the given rings, each closed."""
    vertices = np.asarray(contours.vertices)
    offsets = np.asarray(contours.offsets)
    pieces, codes = [], []
    for k in ring_ids:
        ring = vertices[offsets[k] : offsets[k + 1]]
        pieces.append(np.vstack([ring, ring[:1]]))
        code = np.full(len(ring) + 1, Path.LINETO, dtype=Path.code_type)
        code[0], code[-1] = Path.MOVETO, Path.CLOSEPOLY
        codes.append(code)
    return Path(np.vstack(pieces), np.concatenate(codes))


def paint_rings(ax, contours: Contours, order=None, *, ink=INSIDE_COLOR, paper=PAPER_COLOR,
                edgecolor="none", linewidth=0.8, zorder=2) -> list:
    """Fill every ring on its own, one after the other: no hierarchy.

    This is how a drawing looks when its polygons carry no nesting: an
    outer ring is filled with `ink`, a hole is *painted over* with `paper`,
    and what is drawn last wins.  The picture is right only if every ring
    comes after the ring that encloses it.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    contours : Contours
    order : sequence of int, optional
        The rings in drawing order (default: ring order).
    ink, paper : color, optional
        Fill of outer rings (positive area) and of holes (negative area).
    edgecolor : color, optional
    linewidth : float, optional
    zorder : float, optional
        Of the first ring; every following ring is drawn a little higher.

    Returns
    -------
    list of matplotlib.patches.Polygon
        In drawing order.

    Examples
    --------
    >>> import matplotlib.figure
    >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> [p.get_facecolor()[:3] for p in paint_rings(ax, marching_squares(image, 0.5),
    ...                                              ink="black", paper="white")]
    [(0.0, 0.0, 0.0), (1.0, 1.0, 1.0)]
    """
    order = range(len(contours)) if order is None else [int(k) for k in order]
    areas = contours.signed_areas()
    patches = []
    for step, k in enumerate(order):
        patch = Polygon(
            contours[k], closed=True, facecolor=ink if areas[k] > 0 else paper,
            edgecolor=edgecolor, linewidth=linewidth, zorder=zorder + step * 1e-4,
        )
        ax.add_patch(patch)
        patches.append(patch)
    return patches


def fill_shapes(ax, contours: Contours, *, by="shape", colors=None, alpha=1.0,
                edgecolor="black", linewidth=0.8, zorder=2) -> list:
    """Fill every shape, holes left open, using the ring hierarchy.

    Each shape (an outer ring and its holes, ``contours.shapes()``) becomes
    one :class:`~matplotlib.patches.PathPatch`: its holes run the other way
    round, so they stay empty and show what lies behind.  The order of the
    patches does not matter, since shapes never overlap.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    contours : Contours
        With closed rings.
    by : {"shape", "depth"}, optional
        One colour per shape (cycling), or one per nesting level
        (:func:`shape_levels`).
    colors : sequence of colors, optional
        The palette; default :data:`~marching_squares.plotting.SHAPE_COLORS`
        by shape and :data:`DEPTH_COLORS` by depth.
    alpha : float, optional
    edgecolor : color, optional
        Outline of all rings; ``"none"`` for none.
    linewidth : float, optional
    zorder : float, optional

    Returns
    -------
    list of matplotlib.patches.PathPatch
        One per shape, in the order of ``contours.shapes()``.

    Raises
    ------
    ValueError
        For an unknown `by` or an empty palette.

    Examples
    --------
    >>> import matplotlib.figure
    >>> image = np.zeros((7, 7)); image[1:6, 1:6] = 1; image[2:5, 2:5] = 0
    >>> image[3, 3] = 1
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> patches = fill_shapes(ax, marching_squares(image, 0.5), by="depth")
    >>> len(patches), [len(p.get_path().vertices) for p in patches]
    (2, [34, 5])
    """
    if by not in COLOURINGS:
        raise ValueError(f"by must be one of {COLOURINGS}, got {by!r}")
    palette = list(colors) if colors is not None else list(
        SHAPE_COLORS if by == "shape" else DEPTH_COLORS
    )
    if not palette:
        raise ValueError("colors must not be empty")
    shapes = contours.shapes() if len(contours) else []
    keys = np.arange(len(shapes)) if by == "shape" else shape_levels(contours)
    patches = []
    for (outer, holes), key in zip(shapes, keys, strict=True):
        patch = PathPatch(
            _ring_path(contours, [outer, *holes.tolist()]),
            facecolor=palette[int(key) % len(palette)], edgecolor=edgecolor,
            linewidth=linewidth, alpha=alpha, zorder=zorder,
        )
        ax.add_patch(patch)
        patches.append(patch)
    return patches


def fill_bands(ax, bands, *, cmap="terrain", edgecolor="none", linewidth=0.5,
               zorder=2) -> list:
    """Fill a list of bands, one colour per band, low to high along `cmap`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    bands : list of Band
        As returned by ``bands(image, levels=[...])``.
    cmap : str or Colormap, optional
        Band k of n gets the colour at ``(k + 0.5) / n``.
    edgecolor : color, optional
    linewidth : float, optional
    zorder : float, optional

    Returns
    -------
    list of matplotlib.patches.PathPatch
        One per band (an empty band gets an empty patch).

    Examples
    --------
    >>> import matplotlib.figure
    >>> from marching_squares import bands
    >>> yy, xx = np.mgrid[:9, :9]
    >>> hill = 4.0 - np.hypot(xx - 4, yy - 4)
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> len(fill_bands(ax, bands(hill, levels=[0.0, 1.0, 2.5, 9.0])))
    3
    """
    import matplotlib

    colormap = matplotlib.colormaps[cmap] if isinstance(cmap, str) else cmap
    count = len(bands)
    patches = []
    for k, band in enumerate(bands):
        patch = PathPatch(
            band.to_path(), facecolor=colormap((k + 0.5) / count), edgecolor=edgecolor,
            linewidth=linewidth, zorder=zorder,
        )
        ax.add_patch(patch)
        patches.append(patch)
    return patches


def label_rings(ax, contours: Contours, rings=None, *, fontsize=8, color="black",
                zorder=6) -> list:
    """Write the index of each ring just above its topmost vertex.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    contours : Contours
    rings : sequence of int, optional
        Default: all rings.
    fontsize : float, optional
    color : color, optional
    zorder : float, optional

    Returns
    -------
    list of matplotlib.text.Text
    """
    rings = range(len(contours)) if rings is None else [int(k) for k in rings]
    texts = []
    for k in rings:
        ring = contours[k]
        top = ring[np.lexsort((ring[:, 0], ring[:, 1]))[0]]
        texts.append(ax.text(
            top[0], top[1] - 1.0, str(k), ha="center", va="bottom", fontsize=fontsize,
            color=color, zorder=zorder,
            bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "edgecolor": "none",
                  "alpha": 0.8},
        ))
    return texts


def plot_ring_tree(ax, contours: Contours, rings=None, *, fontsize=9,
                   outer_color=INSIDE_COLOR, hole_color=PAPER_COLOR) -> dict:
    """Draw the ring hierarchy as a tree: every ring below its parent.

    Outer rings are boxes filled with `outer_color`, holes boxes filled with
    `hole_color`; a line joins every ring to its parent.  The rows of the
    diagram are the depths of the rings.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Its axis is turned off and its limits set to the diagram.
    contours : Contours
    rings : sequence of int, optional
        The rings to draw (default: all); see :func:`tree_layout`.
    fontsize : float, optional
    outer_color, hole_color : color, optional

    Returns
    -------
    dict
        ``"nodes"`` (list of Text, one per ring of `rings`), ``"edges"``
        (a LineCollection from each drawn parent to its child), ``"x"`` and
        ``"y"`` (the positions of :func:`tree_layout`, y being the depth).
    """
    parents = np.asarray(contours.parents)
    depth = np.asarray(contours.depth)
    chosen = np.arange(len(contours)) if rings is None else np.asarray(rings, dtype=np.int64)
    x, layer = tree_layout(parents, chosen)
    # Rows by depth, so that a tree whose root is not at depth 0 starts lower.
    y = depth[chosen].astype(float) if chosen.size else layer
    where = {int(k): i for i, k in enumerate(chosen)}
    segments = [
        [(x[where[int(parents[k])]], y[where[int(parents[k])]]), (x[i], y[i])]
        for i, k in enumerate(chosen) if int(parents[k]) in where
    ]
    edges = LineCollection(segments, colors="0.4", linewidths=1.0, zorder=1)
    ax.add_collection(edges)
    nodes = []
    for i, k in enumerate(chosen):
        is_hole = bool(depth[k] % 2)
        nodes.append(ax.text(
            x[i], y[i], str(int(k)), ha="center", va="center", fontsize=fontsize, zorder=3,
            color="black" if is_hole else "white",
            bbox={"boxstyle": "round,pad=0.35", "linewidth": 1.0, "edgecolor": "0.25",
                  "facecolor": hole_color if is_hole else outer_color},
        ))
    if chosen.size:
        ax.set_xlim(x.min() - 1.6, x.max() + 0.6)
        ax.set_ylim(y.max() + 0.6, y.min() - 0.6)
        for level in range(int(y.min()), int(y.max()) + 1):
            ax.text(x.min() - 1.5, level, f"depth {level}", ha="left", va="center",
                    fontsize=fontsize * 0.8, color="0.45")
    ax.set_axis_off()
    return {"nodes": nodes, "edges": edges, "x": x, "y": y}


# ----------------------------------------------------------------------------
# the experiment
# ----------------------------------------------------------------------------


@dataclass(frozen=True)
class NestingResult:
    """What :class:`NestingExperiment` computes for one setting.

    Attributes
    ----------
    field : ndarray, shape (H, W)
        The image blurred with a Gaussian of standard deviation `blur`.
    contours : Contours
        ``marching_squares(field, iso)``.
    by : {"shape", "depth"}
    iso, blur : float
    summary : NestingSummary
    levels : ndarray of int64
        :func:`shape_levels` of the contours.
    """

    field: np.ndarray
    contours: Contours
    by: str
    iso: float
    blur: float
    summary: NestingSummary
    levels: np.ndarray

    def text(self) -> str:
        """One line for the title."""
        return f"iso {self.iso:.2f}, blur {self.blur:g} px: {self.summary.text()}"


class NestingExperiment(Experiment):
    """Move the iso value over a blurred nested drawing; colour by shape or depth.

    Controls: ``iso`` (slider), ``by`` (toggle buttons "shape" / "depth")
    and ``blur`` (slider, the Gaussian's standard deviation in pixels).
    """

    def __init__(self, image=None, *, iso=GALLERY_ISO, blur=1.5, figsize=(6.6, 4.8)):
        self.image = gallery_drawing() if image is None else np.asarray(image, dtype=float)
        if self.image.ndim != 2:
            raise ValueError(f"image must be 2-D, got shape {self.image.shape}")
        self._fields = {}
        controls = {
            "iso": ipywidgets.FloatSlider(
                value=float(iso), min=0.05, max=0.95, step=0.05, description="iso",
                continuous_update=False, readout_format=".2f",
            ),
            "by": ipywidgets.ToggleButtons(
                options=[("colour by shape", "shape"), ("colour by depth", "depth")],
                value="shape", description="",
            ),
            "blur": ipywidgets.FloatSlider(
                value=float(blur), min=0.0, max=4.0, step=0.5, description="blur",
                continuous_update=False, readout_format=".1f",
            ),
        }
        height, width = self.image.shape
        self.figure = Figure(figsize=figsize)
        self.ax = self.figure.add_subplot()
        image_axes(self.ax, self.image.shape, margin=1.5)
        self.background = self.ax.imshow(
            self.image, cmap="Greys", vmin=0.0, vmax=1.0, alpha=0.3, interpolation="nearest",
            extent=(-0.5, width - 0.5, height - 0.5, -0.5), origin="upper", zorder=0,
        )
        draw_image_outline(self.ax, self.image.shape, color="0.3", linewidth=1.0)
        self.title = self.ax.set_title("", fontsize=10)
        self.patches = []
        self.legend = None
        self.figure.subplots_adjust(left=0.02, right=0.98, bottom=0.02, top=0.93)
        super().__init__(controls, self.figure)

    def field(self, blur: float) -> np.ndarray:
        """The image blurred by a Gaussian of `blur` pixels (cached per value).

        The image is extended beyond its border by repeating the border
        pixels (``mode="nearest"``), so blurring adds no dark or bright rim.
        """
        key = round(float(blur), 6)
        if key < 0:
            raise ValueError(f"blur must be non-negative, got {blur!r}")
        if key not in self._fields:
            self._fields[key] = _blurred(self.image, key)
        return self._fields[key]

    def compute(self, iso, by, blur) -> NestingResult:
        """Blur, contour and summarize the hierarchy (pure)."""
        field = self.field(blur)
        contours = marching_squares(field, float(iso))
        return NestingResult(
            field, contours, str(by), float(iso), float(blur), nesting_summary(contours),
            shape_levels(contours),
        )

    def draw(self, result: NestingResult) -> None:
        """Replace the filled shapes, the legend and the title."""
        for patch in self.patches:
            patch.remove()
        if self.legend is not None:
            self.legend.remove()
            self.legend = None
        self.background.set_data(result.field)
        self.patches = fill_shapes(
            self.ax, result.contours, by=result.by, alpha=0.85, linewidth=0.6
        )
        if result.by == "depth" and result.levels.size:
            handles = [
                Patch(facecolor=DEPTH_COLORS[level % len(DEPTH_COLORS)], edgecolor="black",
                      linewidth=0.6, label=f"in {level} hole{'s' if level != 1 else ''}")
                for level in range(int(result.levels.max()) + 1)
            ]
            self.legend = self.ax.legend(handles=handles, loc="lower left", fontsize=8,
                                         framealpha=0.9)
        self.title.set_text(result.text())

    def layout(self):
        """The two sliders on one row, the colouring below them, then the figure."""
        return ipywidgets.VBox([
            ipywidgets.HBox([self.controls["iso"], self.controls["blur"]]),
            self.controls["by"],
            self.output,
        ])


def nesting_explorer(image=None, *, iso=GALLERY_ISO, blur=1.5) -> NestingExperiment:
    """Return the nesting experiment of notebook 10.

    Parameters
    ----------
    image : array_like, shape (H, W), optional
        Default :func:`~marching_squares.shapes.gallery_drawing`.
    iso : float, optional
        Initial iso value (the slider runs from 0.05 to 0.95).
    blur : float, optional
        Initial blur in pixels (0 to 4).

    Returns
    -------
    NestingExperiment
        Display it (leave it as the last expression of a cell).

    Examples
    --------
    >>> experiment = nesting_explorer()  # doctest: +SKIP
    >>> experiment.controls["by"].value = "depth"  # doctest: +SKIP
    >>> experiment.result.summary.max_depth  # doctest: +SKIP
    4
    """
    return NestingExperiment(image, iso=iso, blur=blur)
