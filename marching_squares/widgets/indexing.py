"""Experiments and helpers for notebook 04: one id per vertex.

A vertex of marching squares lies on a *grid edge*, the segment between two
neighbouring pixel centres.  :mod:`marching_squares.indexing` numbers the
grid edges with a closed formula; the experiment here lets the reader pick a
cell and one of its sides and see which grid edge that is, its id, its two
pixels and the neighbouring cell that computes the same id.

The module also holds small helpers that notebooks 04 and 06 share:

=============================  ===================================================
function                       does
=============================  ===================================================
:func:`pixel_pair_edge_id`     grid edge id of two neighbouring pixels
:func:`vertex_edge_ids`        grid edge id of every vertex of a Contours
:func:`oriented_grid_edges`    every oriented edge of every cell, as grid edge ids
:func:`plot_edge_ids`          write each grid edge's id at its middle
:func:`edge_id_explorer`       the experiment (cell and side -> grid edge)
=============================  ===================================================
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from .. import plotting as msp
from ..case_table import BOTTOM, LEFT, RIGHT, SIDE_NAMES, TOP, segment_tables
from ..dual_grid import cell_cases
from ..indexing import cell_side_edge, edge_count, edge_pixels
from ..pipeline import marching_squares
from ..saddles import resolve_saddles
from ..shapes import WORKED_EXAMPLE_ISO, worked_example
from ..threshold import threshold
from ._base import Experiment

__all__ = [
    "pixel_pair_edge_id",
    "vertex_edge_ids",
    "oriented_grid_edges",
    "plot_edge_ids",
    "EdgeIdResult",
    "EdgeIdExplorer",
    "edge_id_explorer",
]

_FROM_SIDE, _TO_SIDE = segment_tables()


# -- helpers -----------------------------------------------------------------


def pixel_pair_edge_id(first, second, shape) -> np.ndarray:
    """Grid edge id of the segment between two neighbouring pixels.

    Parameters
    ----------
    first, second : array_like of int
        Flat pixel indices ``row * W + column``, in either order.
    shape : (int, int)
        Shape (H, W) of the pixel grid.

    Returns
    -------
    ndarray of int64
        The ids of :func:`marching_squares.indexing.horizontal_edge_id` and
        :func:`~marching_squares.indexing.vertical_edge_id`.

    Raises
    ------
    ValueError
        If a pair is not two horizontally or vertically neighbouring pixels
        of the grid.

    Examples
    --------
    >>> pixel_pair_edge_id([8, 1], [7, 8], (6, 7))     # (1, 0)-(1, 1) and (0, 1)-(1, 1)
    array([ 6, 37])
    """
    height, width = (int(n) for n in shape)
    low = np.minimum(first, second).astype(np.int64)
    high = np.maximum(first, second).astype(np.int64)
    row, col = np.divmod(low, width)
    horizontal = (high - low == 1) & (col < width - 1)
    vertical = high - low == width
    bad = ~(horizontal | vertical) | (low < 0) | (high >= height * width)
    if np.any(bad):
        k = int(np.flatnonzero(np.ravel(bad))[0])
        raise ValueError(
            f"pixels {np.ravel(low)[k]} and {np.ravel(high)[k]} are not neighbours "
            f"in a grid of shape {(height, width)}"
        )
    return np.where(
        horizontal,
        row * (width - 1) + col,
        height * (width - 1) + row * width + col,
    ).astype(np.int64)


def vertex_edge_ids(contours) -> np.ndarray:
    """Grid edge id of every vertex of a :class:`~marching_squares.Contours`.

    Uses :attr:`~marching_squares.Contours.vertex_pixels`.  A vertex that
    lies on a pixel centre because it closes a ring along the image border
    (both of its pixels are the same pixel) lies on no grid edge and gets -1.

    Parameters
    ----------
    contours : Contours

    Returns
    -------
    ndarray of int64, shape (N,)

    Examples
    --------
    >>> from marching_squares import marching_squares
    >>> from marching_squares.shapes import worked_example
    >>> vertex_edge_ids(marching_squares(worked_example(), 1.5))[:3].tolist()
    [6, 37, 38]
    """
    pixels = np.asarray(contours.vertex_pixels, dtype=np.int64).reshape(-1, 2)
    ids = np.full(len(pixels), -1, dtype=np.int64)
    real = pixels[:, 0] != pixels[:, 1]
    ids[real] = pixel_pair_edge_id(pixels[real, 0], pixels[real, 1], contours.shape)
    return ids


def oriented_grid_edges(image, iso, *, saddle="mean"):
    """Every oriented edge of every cell, named by the grid edges it joins.

    This is step 3 of the method with the closed-form vertex ids of
    :mod:`marching_squares.indexing`: each crossed cell contributes the
    edges of its case (two for a saddle cell, decided by `saddle` as in
    :func:`marching_squares.marching_squares`), and each edge is the pair
    (grid edge it starts on, grid edge it ends on).  The image is *not*
    padded, so rings that reach the image border are open chains.

    Parameters
    ----------
    image : array_like of float, shape (H, W)
    iso : float
    saddle : {"mean", "separate", "join", "asymptotic"}, optional

    Returns
    -------
    tails, heads : ndarray of int64, shape (E,)
        Grid edge ids of each edge's start and end, in cell order (row by
        row, left to right; a saddle cell's two edges one after the other).

    Examples
    --------
    >>> tails, heads = oriented_grid_edges([[0, 0, 0], [0, 1, 0], [0, 0, 0]], 0.5)
    >>> tails.tolist(), heads.tolist()
    ([2, 7, 10, 3], [7, 3, 2, 10])
    """
    values = np.asarray(image, dtype=np.float64)
    inside = threshold(values, iso)
    cases = cell_cases(inside)
    rows, cols = np.nonzero((cases != 0) & (cases != 15))
    kase = cases[rows, cols]
    joined = np.zeros(kase.size, dtype=np.intp)
    saddle_at = np.flatnonzero((kase == 5) | (kase == 10))
    if saddle_at.size:
        r, c = rows[saddle_at], cols[saddle_at]
        corners = (values[r + 1, c], values[r + 1, c + 1], values[r, c + 1], values[r, c])
        joined[saddle_at] = resolve_saddles(kase[saddle_at], *corners, iso, saddle)
    # Slot 0 of every crossed cell, slot 1 of the saddle cells, in cell order.
    cell = np.concatenate([np.arange(kase.size), saddle_at])
    slot = np.concatenate([np.zeros(kase.size, np.intp), np.ones(saddle_at.size, np.intp)])
    order = np.lexsort((slot, cell))
    cell, slot = cell[order], slot[order]
    from_side = _FROM_SIDE[kase[cell], joined[cell], slot]
    to_side = _TO_SIDE[kase[cell], joined[cell], slot]
    shape = values.shape
    tails = cell_side_edge(rows[cell], cols[cell], from_side, shape)
    heads = cell_side_edge(rows[cell], cols[cell], to_side, shape)
    return tails.astype(np.int64), heads.astype(np.int64)


# -- drawing -----------------------------------------------------------------


def plot_edge_ids(ax, shape, *, which=None, fontsize=7.0, color="0.25", **kwargs):
    """Write the id of every grid edge at its middle.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes in the pixel-centre frame (see
        :func:`marching_squares.plotting.image_axes`).
    shape : (int, int)
        Shape (H, W) of the pixel grid.
    which : array_like of int, optional
        Ids to write; default all ``edge_count(shape)`` of them.
    fontsize : float, optional
    color : color, optional
    **kwargs
        Passed to :meth:`~matplotlib.axes.Axes.text`.

    Returns
    -------
    list of matplotlib.text.Text

    Examples
    --------
    >>> ax = Figure().add_subplot()
    >>> len(plot_edge_ids(ax, (3, 4)))
    17
    """
    ids = np.arange(edge_count(shape)) if which is None else np.asarray(which, dtype=np.int64)
    (r0, c0), (r1, c1) = edge_pixels(ids, shape)
    kwargs.setdefault("ha", "center")
    kwargs.setdefault("va", "center")
    kwargs.setdefault("zorder", 5)
    box = dict(boxstyle="round,pad=0.1", facecolor="white", edgecolor="none", alpha=0.8)
    kwargs.setdefault("bbox", box)
    texts = []
    for k, x, y in zip(ids.tolist(), (c0 + c1) / 2.0, (r0 + r1) / 2.0, strict=True):
        texts.append(ax.text(x, y, str(k), fontsize=fontsize, color=color, **kwargs))
    return texts


# -- the experiment ----------------------------------------------------------

#: The cell across each side, as (row step, column step, the side seen from there).
_ACROSS = {BOTTOM: (1, 0, TOP), RIGHT: (0, 1, LEFT), TOP: (-1, 0, BOTTOM), LEFT: (0, -1, RIGHT)}


@dataclass(frozen=True)
class EdgeIdResult:
    """What :meth:`EdgeIdExplorer.compute` finds for one cell side."""

    cell: tuple[int, int]
    side: int
    edge_id: int
    horizontal: bool
    pixels: tuple[tuple[int, int], tuple[int, int]]
    flat_pixels: tuple[int, int]
    neighbour: tuple[int, int] | None
    neighbour_side: int | None
    neighbour_edge_id: int | None
    crossed: bool
    vertex: int | None
    position: tuple[float, float] | None
    text: str


class EdgeIdExplorer(Experiment):
    """Pick a cell and a side; see its grid edge, id, pixels and neighbour.

    Parameters
    ----------
    image : array_like, shape (H, W), optional
        Default :func:`marching_squares.shapes.worked_example`.
    iso : float, optional
        Default :data:`~marching_squares.shapes.WORKED_EXAMPLE_ISO`.
    row, col, side : int, optional
        The cell and side selected first.
    """

    def __init__(self, image=None, iso=None, *, row=1, col=2, side=RIGHT):
        if image is None:
            image = worked_example()
            iso = WORKED_EXAMPLE_ISO if iso is None else iso
        if iso is None:
            raise ValueError("give iso together with image")
        self.image = np.asarray(image, dtype=np.float64)
        if self.image.ndim != 2 or min(self.image.shape) < 2:
            raise ValueError(f"image must be 2-D and at least 2 x 2, got {self.image.shape}")
        self.iso = float(iso)
        self.inside = threshold(self.image, self.iso)
        self.contours = marching_squares(self.image, self.iso)
        self.vertex_ids = vertex_edge_ids(self.contours)
        height, width = self.image.shape
        controls = {
            "row": ipywidgets.IntSlider(
                value=min(row, height - 2), min=0, max=height - 2, description="cell row"
            ),
            "col": ipywidgets.IntSlider(
                value=min(col, width - 2), min=0, max=width - 2, description="cell column"
            ),
            "side": ipywidgets.Dropdown(
                options=[(name, k) for k, name in enumerate(SIDE_NAMES)],
                value=side,
                description="side",
            ),
        }
        figure = self._build_figure()
        super().__init__(controls, figure)

    def _build_figure(self):
        shape = self.image.shape
        fig = Figure(figsize=(9.0, 4.0), layout="constrained")
        grid = fig.add_gridspec(1, 2, width_ratios=(1.25, 1.0))
        ax = fig.add_subplot(grid[0])
        text_ax = fig.add_subplot(grid[1])
        text_ax.set_axis_off()
        msp.image_axes(ax, shape, margin=0.6)
        msp.plot_dual_grid(ax, shape, color="0.75")
        msp.plot_contours(ax, self.contours, alpha=0.25, edgecolor=msp.INSIDE_COLOR,
                          linewidth=1.5, vertices=True, vertex_size=14,
                          vertex_color="#1f3f6e")
        msp.plot_mask(ax, self.inside, size=40, inside_color="0.45", edgecolor="0.45")
        msp.plot_pixel_indices(ax, shape, fontsize=7, offset=(-0.1, -0.12), ha="right",
                               va="bottom")
        self._cell = Rectangle((0, 0), 1, 1, facecolor="#fdd49e", edgecolor="#e6550d",
                               linewidth=2.0, alpha=0.6, zorder=0.8)
        self._other = Rectangle((0, 0), 1, 1, facecolor="#c7e9c0", edgecolor="#31a354",
                                linewidth=2.0, linestyle="--", alpha=0.6, zorder=0.8)
        ax.add_patch(self._cell)
        ax.add_patch(self._other)
        (self._edge,) = ax.plot([], [], color=msp.HIGHLIGHT_COLOR, linewidth=4.0,
                                solid_capstyle="round", zorder=3.5)
        self._ends = ax.scatter([], [], s=110, facecolors="none",
                                edgecolors=msp.HIGHLIGHT_COLOR, linewidths=2.0, zorder=4)
        self._vertex = ax.scatter([], [], s=70, marker="s", color=msp.HIGHLIGHT_COLOR,
                                  edgecolors="black", zorder=4.5)
        self._id_label = ax.text(0, 0, "", fontsize=10, fontweight="bold", ha="center",
                                 va="center", color="white", zorder=6,
                                 bbox=dict(boxstyle="round,pad=0.2",
                                           facecolor=msp.HIGHLIGHT_COLOR, edgecolor="none"))
        self._text = text_ax.text(0.0, 1.0, "", family="monospace", fontsize=9.5,
                                  ha="left", va="top", transform=text_ax.transAxes)
        self.axes = ax
        return fig

    def compute(self, row, col, side):
        """Find the grid edge of side `side` of cell (`row`, `col`)."""
        shape = self.image.shape
        height, width = shape
        row, col, side = int(row), int(col), int(side)
        if not (0 <= row < height - 1 and 0 <= col < width - 1):
            raise ValueError(f"cell ({row}, {col}) is outside the {height - 1} x {width - 1} cells")
        edge = int(cell_side_edge(row, col, side, shape))
        (r0, c0), (r1, c1) = (tuple(int(v[0]) for v in end) for end in edge_pixels([edge], shape))
        horizontal = edge < height * (width - 1)
        dr, dc, other_side = _ACROSS[side]
        other = (row + dr, col + dc)
        if 0 <= other[0] < height - 1 and 0 <= other[1] < width - 1:
            other_edge = int(cell_side_edge(other[0], other[1], other_side, shape))
        else:
            other, other_side, other_edge = None, None, None
        crossed = bool(self.inside[r0, c0] != self.inside[r1, c1])
        hits = np.flatnonzero(self.vertex_ids == edge)
        vertex = int(hits[0]) if hits.size else None
        position = None
        if vertex is not None:
            position = tuple(float(v) for v in self.contours.vertices[vertex])
        flat = (r0 * width + c0, r1 * width + c1)

        if horizontal:
            formula = ["r*(W-1) + c", f"{r0}*{width - 1} + {c0}"]
        else:
            formula = ["H*(W-1) + r*W + c", f"{height}*{width - 1} + {r0}*{width} + {c0}"]
        lines = [
            f"cell (r, c) = ({row}, {col}), side {SIDE_NAMES[side]}",
            "",
            f"grid edge: {'horizontal' if horizontal else 'vertical'}",
            f"  from pixel ({r0}, {c0}) to ({r1}, {c1})",
            f"  flat pixel pair ({flat[0]}, {flat[1]})",
            f"id = {formula[0]}",
            f"   = {formula[1]}",
            f"   = {edge}",
            "",
        ]
        if other is None:
            lines.append("no cell on the other side (border)")
        else:
            lines.append(f"cell ({other[0]}, {other[1]}), side {SIDE_NAMES[other_side]}:")
            lines.append(f"  same formula -> id {other_edge}")
        lines.append("")
        if vertex is None:
            lines.append("not crossed: both pixels are " + ("inside" if self.inside[r0, c0]
                                                            else "outside"))
        else:
            lines.append(f"crossed: library vertex {vertex}")
            lines.append(f"  at (x, y) = ({position[0]:.2f}, {position[1]:.2f})")
        return EdgeIdResult(
            cell=(row, col), side=side, edge_id=edge, horizontal=bool(horizontal),
            pixels=((r0, c0), (r1, c1)), flat_pixels=flat, neighbour=other,
            neighbour_side=other_side, neighbour_edge_id=other_edge, crossed=crossed,
            vertex=vertex, position=position, text="\n".join(lines),
        )

    def draw(self, result):
        (r0, c0), (r1, c1) = result.pixels
        row, col = result.cell
        self._cell.set_xy((col, row))
        if result.neighbour is None:
            self._other.set_visible(False)
        else:
            self._other.set_visible(True)
            self._other.set_xy((result.neighbour[1], result.neighbour[0]))
        self._edge.set_data([c0, c1], [r0, r1])
        self._ends.set_offsets([[c0, r0], [c1, r1]])
        if result.position is None:
            self._vertex.set_offsets(np.zeros((0, 2)))
        else:
            self._vertex.set_offsets([result.position])
        # The id label sits just off the edge, away from the vertex marker.
        shift = (0.0, -0.28) if result.horizontal else (-0.3, 0.0)
        self._id_label.set_position(((c0 + c1) / 2 + shift[0], (r0 + r1) / 2 + shift[1]))
        self._id_label.set_text(str(result.edge_id))
        self._text.set_text(result.text)


def edge_id_explorer(image=None, iso=None, **kwargs) -> EdgeIdExplorer:
    """Build the experiment of notebook 04: a cell side and its grid edge id.

    Parameters
    ----------
    image : array_like, optional
        Default: the worked example.
    iso : float, optional
        Needed with `image`.
    **kwargs
        ``row``, ``col``, ``side``: the first selection.

    Returns
    -------
    EdgeIdExplorer
        Display it (last expression of a cell) to get the controls and figure.

    Examples
    --------
    >>> explorer = edge_id_explorer()                # doctest: +SKIP
    >>> explorer.controls["side"].value = 0          # doctest: +SKIP
    >>> explorer.result.edge_id, explorer.result.neighbour_edge_id  # doctest: +SKIP
    (14, 14)
    """
    return EdgeIdExplorer(image, iso, **kwargs)
