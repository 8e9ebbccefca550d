"""The experiment of notebook 03: one cell, four corners, the case table.

:func:`case_explorer` has a toggle button per corner (pressed = the corner is
inside) and a checkbox for the saddle choice; it shows the cell as
:func:`marching_squares.viz.plot_case_glyph` draws it, the case number
the corners make and the oriented edges that
:func:`marching_squares.case_table.case_edges` gives for it.

The notebook's static figures (all 16 cases, the blog post's two wrong
table entries) are drawn by :mod:`marching_squares.viz`
(:func:`~marching_squares.viz.plot_case_table`,
:func:`~marching_squares.viz.draw_side_edges`,
:func:`~marching_squares.viz.cell_axes`).
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets

from .. import viz
from ..case_table import CORNER_WEIGHTS, SADDLE_CASES, SIDE_NAMES, case_edges
from ._base import Experiment

__all__ = [
    "CaseResult",
    "CaseExplorer",
    "case_explorer",
    "case_number",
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
            edge_line = ",  ".join(f"{SIDE_NAMES[a]} \u2192 {SIDE_NAMES[b]}" for a, b in self.edges)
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
        controls["joined"] = ipywidgets.Checkbox(value=bool(joined), description="saddles: joined")
        figure, (ax_cell, ax_text) = plt.subplots(
            1, 2, figsize=(7.0, 3.0), layout="constrained", width_ratios=(1.0, 1.5)
        )
        viz.cell_axes(ax_cell)
        ax_text.set_axis_off()
        self.texts = [
            ax_text.text(
                0.0,
                0.85 - 0.22 * k,
                "",
                transform=ax_text.transAxes,
                fontsize=11,
                ha="left",
                va="center",
                fontweight="bold" if k == 0 else "normal",
            )
            for k in range(4)
        ]
        self.ax_cell = ax_cell
        self.glyph = None
        super().__init__(controls, figure)

    def compute(self, A, B, C, D, joined=False) -> CaseResult:  # noqa: N803 - corner names
        """The case of a cell whose inside corners are the True ones."""
        inside = {"A": bool(A), "B": bool(B), "C": bool(C), "D": bool(D)}
        case = case_number(inside)
        return CaseResult(
            inside=inside,
            joined=bool(joined),
            case=case,
            edges=case_edges(case, joined=bool(joined)),
        )

    def draw(self, result: CaseResult) -> None:
        """Redraw the cell glyph and rewrite the text."""
        viz.remove_artists(self.glyph)
        self.glyph = viz.plot_case_glyph(
            self.ax_cell,
            result.case,
            joined=result.joined,
            corner_labels=True,
            dot_size=160,
            linewidth=2.5,
            fontsize=12,
        )
        for text, line in zip(self.texts, result.describe(), strict=True):
            text.set_text(line)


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
