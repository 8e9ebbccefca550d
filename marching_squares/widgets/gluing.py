"""Experiments and helpers for notebook 06: gluing edges into rings.

Two ways of turning the list of oriented edges into rings are traced step
by step, so that a slider can replay them edge by edge:

* ``"scan"``: the blog post's method, with its orientation bug fixed.  A
  chain starts from the last remaining edge and grows at both ends; each
  new edge is found by scanning the list of remaining edges for one whose
  tail is the chain's head (append) or whose head is the chain's tail
  (prepend).  The scans make it quadratic in the number of edges.
* ``"successor"``: every edge looks its follower up in the successor array
  (:func:`marching_squares.gluing.successors_from_edges`), one array access
  per edge, so the whole gluing is linear.

=============================  ===================================================
function                       does
=============================  ===================================================
:func:`scan_trace`             the steps of the (corrected) blog method
:func:`successor_trace`        the steps of the successor-array walk
:func:`trace_rings`            the rings, as lists of edges, after some steps
:func:`gluing_stepper`         the experiment (a slider through the steps)
=============================  ===================================================

The traces loop over the edges in Python on purpose: they replay a method
for the reader and record what it does at every step.  The library's own
gluing (:func:`marching_squares.gluing.glue_rings`) has no such loop.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import ipywidgets
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrowPatch

from .. import plotting as msp
from ..gluing import successors_from_edges
from ..indexing import edge_pixels
from ..interpolation import interpolate_vertices
from ..shapes import WORKED_EXAMPLE_ISO, worked_example
from ..threshold import threshold
from ._base import Experiment
from .indexing import oriented_grid_edges

__all__ = [
    "GlueStep",
    "METHODS",
    "scan_trace",
    "successor_trace",
    "trace_rings",
    "grid_edge_positions",
    "GluingState",
    "GluingStepper",
    "gluing_stepper",
]

#: The two gluing methods the stepper can replay.
METHODS = ("scan", "successor")


@dataclass(frozen=True)
class GlueStep:
    """One step of a gluing trace.

    Attributes
    ----------
    edge : int
        The edge placed in this step (an index into the edge list).
    ring : int
        The ring (or open chain) it belongs to, numbered in order of start.
    where : {"start", "append", "prepend"}
        Whether the edge starts a new ring, or goes after the chain's head
        or before its tail.
    examined : int
        How many edges the method has looked at so far, this step included.
    """

    edge: int
    ring: int
    where: str
    examined: int


def _as_edges(tails, heads):
    tails = np.asarray(tails, dtype=np.int64).ravel()
    heads = np.asarray(heads, dtype=np.int64).ravel()
    if tails.shape != heads.shape:
        raise ValueError(
            f"tails and heads must have the same length, got {tails.size} and {heads.size}"
        )
    return tails, heads


def scan_trace(tails, heads) -> list[GlueStep]:
    """Replay the blog post's gluing, with its orientation bug fixed.

    A chain starts with the last remaining edge, as in the blog.  Then the
    remaining edges are scanned from the front for one whose tail is the chain's head
    (it is appended) or whose head is the chain's tail (it is prepended);
    the scan restarts after every edge found.  The chain is finished when it
    closes (its head is its tail) or when no edge fits (an open chain).

    The blog's version also accepts an edge whose head meets the chain's
    head, or whose tail meets its tail, and stores it unreversed.  With a
    consistent case table such an edge never exists (every vertex has one
    edge in and one out); accepting it only hides a wrong table entry behind
    a ring whose edges do not follow each other.  Here it is not accepted.

    Parameters
    ----------
    tails, heads : array_like of int, shape (E,)
        Vertex ids (any integers) of each edge's start and end.

    Returns
    -------
    list of GlueStep
        One step per edge, in the order the edges are placed.

    Examples
    --------
    >>> [(s.edge, s.where, s.examined) for s in scan_trace([0, 2, 1], [1, 0, 2])]
    [(2, 'start', 0), (0, 'prepend', 1), (1, 'append', 2)]
    """
    tails, heads = _as_edges(tails, heads)
    tail_of, head_of = tails.tolist(), heads.tolist()
    remaining = list(range(len(tail_of)))
    steps, examined, ring = [], 0, -1
    while remaining:
        first = remaining.pop()
        ring += 1
        tail, head = tail_of[first], head_of[first]
        steps.append(GlueStep(first, ring, "start", examined))
        while head != tail and remaining:
            found = None
            for i, edge in enumerate(remaining):
                examined += 1
                if tail_of[edge] == head:
                    found, where, head = i, "append", head_of[edge]
                    break
                if head_of[edge] == tail:
                    found, where, tail = i, "prepend", tail_of[edge]
                    break
            if found is None:  # an open chain: nothing fits at either end
                break
            steps.append(GlueStep(remaining.pop(found), ring, where, examined))
    return steps


def successor_trace(tails, heads) -> list[GlueStep]:
    """Replay the gluing by the successor array: one look-up per edge.

    The vertex ids are relabelled ``0..N-1`` with :func:`numpy.unique`, the
    successor array is built with
    :func:`marching_squares.gluing.successors_from_edges`, and each ring is
    walked from its first edge by following it.  Open chains are walked
    from their first edge (the one whose tail no edge arrives at).

    Parameters
    ----------
    tails, heads : array_like of int, shape (E,)

    Returns
    -------
    list of GlueStep

    Raises
    ------
    ValueError
        If a vertex has two outgoing or two incoming edges.

    Examples
    --------
    >>> [(s.edge, s.where, s.examined) for s in successor_trace([0, 2, 1], [1, 0, 2])]
    [(0, 'start', 1), (2, 'append', 2), (1, 'append', 3)]
    """
    tails, heads = _as_edges(tails, heads)
    if tails.size == 0:
        return []
    ids, dense = np.unique(np.concatenate([tails, heads]), return_inverse=True)
    tail_d, head_d = dense[: tails.size], dense[tails.size :]
    successor = successors_from_edges(tail_d, head_d, ids.size)
    edge_from_vertex = np.full(ids.size, -1, dtype=np.int64)
    edge_from_vertex[tail_d] = np.arange(tails.size)
    next_edge = np.where(successor[tail_d] >= 0, edge_from_vertex[head_d], -1).tolist()
    has_incoming = np.zeros(ids.size, dtype=bool)
    has_incoming[head_d] = True
    chain_starts = np.flatnonzero(~has_incoming[tail_d]).tolist()
    visited = [False] * tails.size
    steps, examined, ring = [], 0, -1
    for start in chain_starts + list(range(tails.size)):
        if visited[start]:
            continue
        ring += 1
        edge, where = start, "start"
        while edge >= 0 and not visited[edge]:
            visited[edge] = True
            examined += 1
            steps.append(GlueStep(edge, ring, where, examined))
            edge, where = next_edge[edge], "append"
    return steps


def trace_rings(steps, count=None) -> list[list[int]]:
    """The rings (lists of edge indices, in order) after the first `count` steps.

    Parameters
    ----------
    steps : list of GlueStep
    count : int, optional
        Number of steps to replay; default all.

    Returns
    -------
    list of list of int

    Examples
    --------
    >>> trace_rings(scan_trace([0, 2, 1], [1, 0, 2]))
    [[0, 2, 1]]
    """
    rings: list[deque] = []
    for step in steps[:count]:
        if step.where == "start":
            rings.append(deque([step.edge]))
        elif step.where == "append":
            rings[step.ring].append(step.edge)
        else:
            rings[step.ring].appendleft(step.edge)
    return [list(ring) for ring in rings]


def grid_edge_positions(image, iso, edge_ids, *, interpolate=True) -> np.ndarray:
    """Positions (x, y) of the vertices on the given grid edges.

    Parameters
    ----------
    image : array_like, shape (H, W)
    iso : float
    edge_ids : array_like of int
        Grid edge ids (see :mod:`marching_squares.indexing`) of edges that
        the contour crosses.
    interpolate : bool, optional

    Returns
    -------
    ndarray of float64, shape (K, 2)

    Examples
    --------
    >>> grid_edge_positions([[0.0, 1.0]], 0.25, [0])
    array([[0.25, 0.  ]])
    """
    values = np.asarray(image, dtype=np.float64)
    ids = np.asarray(edge_ids, dtype=np.int64).ravel()
    (r0, c0), (r1, c1) = edge_pixels(ids, values.shape)
    p0 = np.column_stack([c0, r0])
    p1 = np.column_stack([c1, r1])
    return interpolate_vertices(p0, p1, values[r0, c0], values[r1, c1], iso,
                                interpolate=interpolate)


@dataclass(frozen=True)
class GluingState:
    """What :meth:`GluingStepper.compute` returns: the gluing after some steps."""

    step: int
    method: str
    ring_of: np.ndarray  # ring of each edge, -1 while not placed
    last_edge: int | None
    examined: int
    rings: list
    text: str


class GluingStepper(Experiment):
    """Step through the gluing of the oriented edges, one edge at a time.

    Parameters
    ----------
    image : array_like, shape (H, W), optional
        Default :func:`marching_squares.shapes.worked_example`.
    iso : float, optional
        Needed with `image`.
    step : int, optional
        The step shown first; default half the edges.
    method : {"scan", "successor"}, optional
    """

    _COLORS = {"todo": "0.72", "done": "#1f3f6e", "current": "#e6550d",
               "last": msp.HIGHLIGHT_COLOR}

    def __init__(self, image=None, iso=None, *, step=None, method="scan"):
        if image is None:
            image = worked_example()
            iso = WORKED_EXAMPLE_ISO if iso is None else iso
        if iso is None:
            raise ValueError("give iso together with image")
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        self.image = np.asarray(image, dtype=np.float64)
        self.iso = float(iso)
        self.tails, self.heads = oriented_grid_edges(self.image, self.iso)
        ids, dense = np.unique(np.concatenate([self.tails, self.heads]), return_inverse=True)
        #: Dense vertex ids 0..N-1 of each edge's tail and head.
        self.tail_vertex = dense[: self.tails.size]
        self.head_vertex = dense[self.tails.size :]
        self.vertex_positions = grid_edge_positions(self.image, self.iso, ids)
        self.traces = {"scan": scan_trace(self.tails, self.heads),
                       "successor": successor_trace(self.tails, self.heads)}
        n_edges = self.tails.size
        controls = {
            "step": ipywidgets.IntSlider(
                value=n_edges // 2 if step is None else step, min=0, max=n_edges,
                description="edges placed",
                style={"description_width": "initial"},
            ),
            "method": ipywidgets.Dropdown(
                options=[("scan the edge list (blog)", "scan"),
                         ("follow the successor array", "successor")],
                value=method, description="method",
            ),
        }
        figure = self._build_figure()
        super().__init__(controls, figure)

    def _build_figure(self):
        shape = self.image.shape
        fig = Figure(figsize=(7.0, 4.6), layout="constrained")
        ax = fig.add_subplot()
        msp.image_axes(ax, shape, margin=0.6)
        msp.plot_dual_grid(ax, shape, color="0.85")
        msp.plot_mask(ax, threshold(self.image, self.iso), size=30, inside_color="0.6",
                      edgecolor="0.6")
        self._arrows = []
        start = self.vertex_positions[self.tail_vertex]
        end = self.vertex_positions[self.head_vertex]
        for p0, p1 in zip(start, end, strict=True):
            arrow = FancyArrowPatch(p0, p1, arrowstyle="-|>,head_length=0.45,head_width=0.22",
                                    mutation_scale=13, color=self._COLORS["todo"],
                                    linewidth=1.5, shrinkA=2, shrinkB=2, zorder=3)
            ax.add_patch(arrow)
            self._arrows.append(arrow)
        # Vertex numbers (the dense ids used in the text), just off each vertex.
        for k, (x, y) in enumerate(self.vertex_positions):
            ax.text(x + 0.1, y - 0.1, str(k), fontsize=7, color="0.3", ha="left",
                    va="bottom", zorder=5)
        self._title = ax.set_title("", fontsize=10, family="monospace", loc="left")
        self.axes = ax
        return fig

    def compute(self, step, method):
        """The state of the gluing after `step` edges have been placed."""
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        trace = self.traces[method]
        step = int(step)
        if not 0 <= step <= len(trace):
            raise ValueError(f"step must lie in [0, {len(trace)}], got {step}")
        done = trace[:step]
        ring_of = np.full(self.tails.size, -1, dtype=np.int64)
        for s in done:
            ring_of[s.edge] = s.ring
        rings = trace_rings(trace, step)
        examined = done[-1].examined if done else 0
        last = done[-1] if done else None
        if last is None:
            action = "nothing placed yet"
        else:
            verb = {"start": "starts ring", "append": "appended to ring",
                    "prepend": "prepended to ring"}[last.where]
            action = (f"edge {last.edge} ({self.tail_vertex[last.edge]} -> "
                      f"{self.head_vertex[last.edge]}) {verb} {last.ring}")
        text = (f"step {step} of {len(trace)}: {action}\n"
                f"edges examined so far: {examined}")
        return GluingState(step=step, method=method, ring_of=ring_of,
                           last_edge=None if last is None else last.edge,
                           examined=examined, rings=rings, text=text)

    def draw(self, state):
        current = state.ring_of[state.last_edge] if state.last_edge is not None else -2
        for edge, arrow in enumerate(self._arrows):
            ring = state.ring_of[edge]
            if edge == state.last_edge:
                key, width, z = "last", 3.2, 4.5
            elif ring == current:
                key, width, z = "current", 2.0, 4
            elif ring >= 0:
                key, width, z = "done", 1.8, 3.5
            else:
                key, width, z = "todo", 1.0, 3
            arrow.set_color(self._COLORS[key])
            arrow.set_linewidth(width)
            arrow.set_zorder(z)
        self._title.set_text(state.text)


def gluing_stepper(image=None, iso=None, **kwargs) -> GluingStepper:
    """Build the experiment of notebook 06: a slider through the gluing.

    Parameters
    ----------
    image : array_like, optional
        Default: the worked example.
    iso : float, optional
        Needed with `image`.
    **kwargs
        ``step`` and ``method`` ("scan" or "successor") shown first.

    Returns
    -------
    GluingStepper
        Display it (last expression of a cell) to get the controls and figure.

    Examples
    --------
    >>> stepper = gluing_stepper()                    # doctest: +SKIP
    >>> stepper.controls["step"].value = 18           # doctest: +SKIP
    >>> len(stepper.result.rings)                     # doctest: +SKIP
    1
    """
    return GluingStepper(image, iso, **kwargs)
