"""The experiment of notebook 03: one cell, four corners, the case table.

:func:`case_explorer` has a toggle button per corner (pressed = the corner is
inside) and a checkbox for the saddle choice; it shows the cell as
:func:`marching_squares.plotting.plot_case_glyph` draws it, the case number
the corners make and the oriented edges that
:func:`marching_squares.case_table.case_edges` gives for it.

The drawing section has two helpers for the notebook's static figures:
:func:`plot_case_table`, all 16 cases at once, :func:`draw_side_edges`,
arrows between side midpoints for any list of edges (used to show the blog
post's two wrong table entries next to the right ones), and
:func:`cell_axes`, which frames one cell.
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np
from matplotlib.patches import FancyArrowPatch

from .. import plotting
from ..case_table import CORNER_WEIGHTS, SADDLE_CASES, SIDE_NAMES, case_edges
from ._base import Experiment

__all__ = [
    "CaseResult",
    "CaseExplorer",
    "case_explorer",
    "case_number",
    "cell_axes",
    "side_midpoints",
    "draw_side_edges",
    "plot_case_table",
]

CORNERS = ("A", "B", "C", "D")


def case_number(inside: dict) -> int:
    """The case number of a cell from which of its corners are inside.

    Parameters
    ----------
    inside : dict of str -> bool
        ``inside["A"]`` ... ``inside["D"]``: is that corner inside
        (value above iso)?

    Returns
    -------
    int
        The sum of the weights (A = 1, B = 2, C = 4, D = 8) of the corners
        that are *not* inside.

    Examples
    --------
    >>> case_number({"A": True, "B": False, "C": False, "D": False})
    14
    """
    return int(sum(CORNER_WEIGHTS[name][2] for name in CORNERS if not inside[name]))


@dataclass(frozen=True)
class CaseResult:
    """What :class:`CaseExplorer` computes for one corner setting.

    Attributes
    ----------
    inside : dict of str -> bool
        Which corners are inside.
    joined : bool
        The saddle choice (only used by cases 5 and 10).
    case : int
    edges : tuple of (int, int)
        The oriented edges ``(from_side, to_side)`` of the case.
    """

    inside: dict
    joined: bool
    case: int
    edges: tuple

    @property
    def saddle(self) -> bool:
        """Is this one of the two ambiguous cases?"""
        return self.case in SADDLE_CASES

    @property
    def outside_corners(self) -> tuple[str, ...]:
        """The corners that add their weight, in the order D, C, B, A."""
        return tuple(name for name in reversed(CORNERS) if not self.inside[name])

    def describe(self) -> list[str]:
        """Lines of text: the case number worked out, the edges, the saddle."""
        outside = self.outside_corners
        if outside:
            names = " + ".join(outside)
            weights = " + ".join(str(CORNER_WEIGHTS[n][2]) for n in outside)
            sum_line = f"outside: {names} = {weights} = {self.case}"
        else:
            sum_line = "outside: none, so 0"
        if self.edges:
            edge_line = ",  ".join(
                f"{SIDE_NAMES[a]} \u2192 {SIDE_NAMES[b]}" for a, b in self.edges
            )
        else:
            edge_line = "none (no crossing)"
        rule = "joined" if self.joined else "separate"
        if self.saddle:
            saddle_line = f"saddle: yes, the inside corners are {rule}"
        else:
            saddle_line = f"saddle: no ('{rule}' has no effect)"
        return [
            f"case {self.case} = {self.case:04b} in binary (D C B A)",
            sum_line,
            f"edges: {edge_line}",
            saddle_line,
        ]


class CaseExplorer(Experiment):
    """Toggle the corners of one cell and watch its case and edges.

    Parameters
    ----------
    inside : str, optional
        The corners inside at the start, e.g. ``"A"`` (default) or ``"BD"``.
    joined : bool, optional
        Starting saddle choice; default False.

    Attributes
    ----------
    controls : dict
        ``"A"``, ``"B"``, ``"C"``, ``"D"`` (ToggleButtons, pressed = inside)
        and ``"joined"`` (Checkbox).
    """

    def __init__(self, inside="A", joined=False):
        import matplotlib.pyplot as plt

        start = set(str(inside).upper())
        if not start <= set(CORNERS):
            raise ValueError(f"inside must name corners among A, B, C, D, got {inside!r}")
        controls = {
            name: ipywidgets.ToggleButton(
                value=name in start,
                description=f"{name} inside",
                tooltip=f"corner {name} (weight {CORNER_WEIGHTS[name][2]}) is above iso",
            )
            for name in CORNERS
        }
        controls["joined"] = ipywidgets.Checkbox(
            value=bool(joined), description="saddles: joined"
        )
        figure, (ax_cell, ax_text) = plt.subplots(
            1, 2, figsize=(7.0, 3.0), layout="constrained", width_ratios=(1.0, 1.5)
        )
        cell_axes(ax_cell)
        ax_text.set_axis_off()
        self.texts = [
            ax_text.text(0.0, 0.85 - 0.22 * k, "", transform=ax_text.transAxes, fontsize=11,
                         ha="left", va="center", fontweight="bold" if k == 0 else "normal")
            for k in range(4)
        ]
        self.ax_cell = ax_cell
        self.glyph = None
        super().__init__(controls, figure)

    def compute(self, A, B, C, D, joined=False) -> CaseResult:  # noqa: N803 - corner names
        """The case of a cell whose inside corners are the True ones."""
        inside = {"A": bool(A), "B": bool(B), "C": bool(C), "D": bool(D)}
        case = case_number(inside)
        return CaseResult(inside=inside, joined=bool(joined), case=case,
                          edges=case_edges(case, joined=bool(joined)))

    def draw(self, result: CaseResult) -> None:
        """Redraw the cell glyph and rewrite the text."""
        if self.glyph is not None:
            for artist in _glyph_artists(self.glyph):
                artist.remove()
        self.glyph = plotting.plot_case_glyph(
            self.ax_cell, result.case, joined=result.joined, corner_labels=True,
            dot_size=160, linewidth=2.5, fontsize=12,
        )
        for text, line in zip(self.texts, result.describe(), strict=True):
            text.set_text(line)


def _glyph_artists(glyph: dict) -> list:
    """Every artist in a dict returned by ``plot_case_glyph``."""
    artists = []
    for value in glyph.values():
        if isinstance(value, list | tuple):
            artists.extend(value)
        elif value is not None:
            artists.append(value)
    return artists


def case_explorer(inside="A", joined=False) -> CaseExplorer:
    """Return the corner-toggling experiment of notebook 03.

    Parameters
    ----------
    inside : str, optional
        The corners inside at the start; default ``"A"`` (case 14).
    joined : bool, optional
        Starting saddle choice; default False.

    Returns
    -------
    CaseExplorer
        Display it (leave it last in a cell) to get the controls and figure.

    Examples
    --------
    >>> experiment = case_explorer("BD")        # doctest: +SKIP
    >>> experiment.result.case, experiment.result.edges  # doctest: +SKIP
    (5, ((0, 1), (2, 3)))
    """
    return CaseExplorer(inside, joined)


# -- drawing helpers -----------------------------------------------------------


def cell_axes(ax, *, origin=(0.0, 0.0), size=1.0, margin=0.35, title=None):
    """Set up `ax` to show one cell: y pointing down, equal scales, no frame.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    origin, size
        Position of corner D and side length of the cell.
    margin : float, optional
        Space around the cell, as a fraction of `size`.
    title : str, optional

    Returns
    -------
    matplotlib.axes.Axes
        `ax`, for chaining.

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = cell_axes(matplotlib.figure.Figure().add_subplot())
    >>> [float(y) for y in ax.get_ylim()]              # y points down
    [1.35, -0.35]
    """
    x0, y0 = origin
    pad = margin * size
    ax.set_xlim(x0 - pad, x0 + size + pad)
    ax.set_ylim(y0 + size + pad, y0 - pad)
    ax.set_aspect("equal")
    ax.set_axis_off()
    if title is not None:
        ax.set_title(title)
    return ax


def side_midpoints(origin=(0.0, 0.0), size=1.0) -> np.ndarray:
    """Midpoints of the sides bottom, right, top, left of a cell, as displayed.

    Corner D is at `origin` (upper left) and y points down, as in
    :func:`marching_squares.plotting.plot_case_glyph`.

    Returns
    -------
    ndarray, shape (4, 2)
        Row ``s`` is the midpoint of side ``s`` (0 bottom, 1 right, 2 top,
        3 left) in (x, y).

    Examples
    --------
    >>> side_midpoints().tolist()
    [[0.5, 1.0], [1.0, 0.5], [0.5, 0.0], [0.0, 0.5]]
    """
    x0, y0 = origin
    unit = np.array([[0.5, 1.0], [1.0, 0.5], [0.5, 0.0], [0.0, 0.5]])
    return np.array([x0, y0]) + size * unit


def draw_side_edges(
    ax,
    edges,
    *,
    origin=(0.0, 0.0),
    size=1.0,
    color=plotting.HIGHLIGHT_COLOR,
    linestyle="--",
    linewidth=2.0,
    offset=0.0,
    zorder=4,
):
    """Draw edges given as ``(from_side, to_side)`` as arrows between side midpoints.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    edges : sequence of (int, int)
        Sides 0 bottom, 1 right, 2 top, 3 left.
    origin, size
        Position of corner D and side length, as in ``plot_case_glyph``.
    color, linestyle, linewidth
        Style of the arrows.
    offset : float, optional
        Shift every arrow sideways by this fraction of `size`, to the right
        of its direction as displayed, so it does not hide an edge drawn
        under it.
    zorder : float, optional

    Returns
    -------
    list of matplotlib.patches.FancyArrowPatch
    """
    mids = side_midpoints(origin, size)
    arrows = []
    for start, end in edges:
        p0, p1 = mids[int(start)], mids[int(end)]
        direction = (p1 - p0) / np.hypot(*(p1 - p0))
        # Right of the direction on screen (y down) is (-dy, dx).
        shift = offset * size * np.array([-direction[1], direction[0]])
        arrow = FancyArrowPatch(
            p0 + shift,
            p1 + shift,
            arrowstyle="-|>,head_length=0.5,head_width=0.25",
            mutation_scale=6 * linewidth,
            color=color,
            linewidth=linewidth,
            linestyle=linestyle,
            shrinkA=0,
            shrinkB=0,
            zorder=zorder,
        )
        ax.add_patch(arrow)
        arrows.append(arrow)
    return arrows


def plot_case_table(ax, *, joined=False, columns=4, step=1.6, fontsize=9, dot_size=30):
    """Draw all 16 cases in a grid of cells, case ``columns * row + column``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Its limits, aspect and frame are set here.
    joined : bool, optional
        Which option the saddle cases 5 and 10 show.
    columns : int, optional
        Cells per row: 4 (default) gives a 4 x 4 table, 8 a wide 2 x 8 one.
    step : float, optional
        Distance between neighbouring cells of a row (the cells have size
        1); rows are 0.3 further apart, to leave room for two-line labels.
    fontsize : float, optional
    dot_size : float, optional

    Returns
    -------
    list of dict
        The artists of each case, as ``plot_case_glyph`` returns them.
    """
    if columns not in (1, 2, 4, 8, 16):
        raise ValueError(f"columns must divide 16, got {columns!r}")
    rows = 16 // columns
    row_step = step + 0.3
    glyphs = []
    for case in range(16):
        row, col = divmod(case, columns)
        label = f"{case} = {case:04b}"
        if case in SADDLE_CASES:
            label += "\njoined" if joined else "\nseparate"
        glyphs.append(
            plotting.plot_case_glyph(
                ax, case, joined=joined, origin=(col * step, row * row_step), label=label,
                fontsize=fontsize, dot_size=dot_size, linewidth=1.6,
            )
        )
    ax.set_xlim(-0.3, (columns - 1) * step + 1.3)
    ax.set_ylim((rows - 1) * row_step + 1.2, -0.75)
    ax.set_aspect("equal")
    ax.set_axis_off()
    return glyphs
