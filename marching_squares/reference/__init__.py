"""A readable marching squares: the algorithm the tutorial teaches, step by step.

This package computes exactly the rings of the fast kernel
(:func:`marching_squares.marching_squares`) with short functions, loops
where they teach, and one module per step in the tutorial's order:

====  ===========================  ============================================  ========
step  module                       does                                          notebook
====  ===========================  ============================================  ========
1     :mod:`.threshold`            ``value > iso`` into a mask of inside pixels  01
2     :mod:`.cells`                the dual grid and every cell's case number    02
3     :mod:`.edges`                the case table's oriented edges; saddles      03, 08
4     :mod:`.vertex_ids`           one id per grid edge, in closed form          04
5     :mod:`.interpolation`        each vertex's position on its grid edge       05
6     :mod:`.gluing`               follow the edges from vertex to vertex        06
7     :mod:`.border`               pad the mask; cut rings open for pad=False    07
8     :mod:`.cleanup`              merge repeated vertices, drop tiny rings      07
====  ===========================  ============================================  ========

It is the answer key of the tutorial's build-it-yourself thread and the
oracle the kernel is tested against (``tests/test_kernel_matches_reference.py``).
"""

from __future__ import annotations

import numpy as np

from .._options import SaddleRule, as_option
from .._validation import as_flag, as_image, as_iso, geometry_frame
from ..contours import Contours
from .border import cut_at_border, pad_outside, padded_edge_ends, padded_vertex_positions
from .cells import cell_cases, cell_corner_pixels
from .cleanup import clean_ring, close_returning_chain, drop_repeated_vertices
from .edges import cell_edges, grid_edges_of, oriented_grid_edges, saddle_joins
from .gluing import glue_rings, successors_from_edges
from .interpolation import edge_fraction, grid_edge_positions, interpolate_vertices
from .threshold import outside_mask, threshold, values_with_gaps
from .vertex_ids import (
    cell_side_edge,
    edge_count,
    edge_pixels,
    horizontal_edge_id,
    pixel_pair_edge_id,
    vertex_edge_ids,
    vertical_edge_id,
)

__all__ = [
    "marching_squares",
    "threshold", "outside_mask", "values_with_gaps",
    "cell_cases", "cell_corner_pixels",
    "saddle_joins", "cell_edges", "grid_edges_of", "oriented_grid_edges",
    "edge_count", "horizontal_edge_id", "vertical_edge_id", "cell_side_edge", "edge_pixels",
    "pixel_pair_edge_id", "vertex_edge_ids",
    "edge_fraction", "interpolate_vertices", "grid_edge_positions",
    "successors_from_edges", "glue_rings",
    "pad_outside", "padded_edge_ends", "padded_vertex_positions", "cut_at_border",
    "drop_repeated_vertices", "close_returning_chain", "clean_ring",
]  # fmt: skip


def marching_squares(image, iso, *, interpolate=True, pad=True, saddle="mean") -> Contours:
    """Extract the iso contours of a 2-D image, one readable step after another.

    Same parameters and result as :func:`marching_squares.marching_squares`,
    which returns exactly the same rings (up to ring order and start vertex).

    Examples
    --------
    >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1.0
    >>> c = marching_squares(image, 0.5)
    >>> len(c), c.signed_areas()
    (1, array([3.5]))
    """
    values, _ = as_image(image)
    iso = as_iso(iso)
    rule = as_option(saddle, SaddleRule, "saddle")
    interpolate, pad = as_flag(interpolate, "interpolate"), as_flag(pad, "pad")
    if values.shape[0] < 2 or values.shape[1] < 2:
        return Contours.empty(values.shape, iso, rule.value)
    inside = threshold(image, iso)  # 1
    padded_outside = pad_outside(inside)  # 7: every ring closes
    padded_cases = cell_cases(padded_outside == 0)  # 2
    # Values beyond 2**53 are measured from iso (float64 keeps their sign).
    frame_values, frame_iso = geometry_frame(values, iso)
    gaps = values_with_gaps(image if frame_values is values else _masked_like(image, frame_values))
    padded_values = np.pad(gaps, 1, constant_values=np.nan)
    joined = saddle_joins(padded_cases, padded_values, frame_iso, rule)  # 3 (and 8)
    edges = cell_edges(padded_cases, joined)  # 3
    tails, heads = grid_edges_of(edges, padded_outside.shape)  # 4
    positions, pixels, on_padding = padded_vertex_positions(
        tails, padded_outside, padded_values[1:-1, 1:-1], frame_iso, interpolate
    )  # 5
    rings = _rings_from_edges(tails, heads)  # 6
    points = [tuple(xy) for xy in positions.tolist()]
    if not pad:  # 7: the padded result cut open; a ring it drops leaves no pieces
        rings = [
            chain
            for ring, _ in rings
            if clean_ring(ring, True, points) is not None
            for chain in cut_at_border(ring, on_padding)
        ]
    cleaned = [clean_ring(ring, closed, points) for ring, closed in rings]  # 8
    cleaned = [ring for ring in cleaned if ring is not None]
    return _as_contours(cleaned, positions, pixels, cell_cases(inside), iso, values.shape, rule)


def _masked_like(image, values):
    """`values` with the mask of `image`, if it is a masked array."""
    if isinstance(image, np.ma.MaskedArray):
        return np.ma.masked_array(values, np.ma.getmaskarray(image))
    return values


def _rings_from_edges(tails, heads) -> list[tuple[list[int], bool]]:
    """Glue the cell edges into rings of vertices; vertex i is edge i's tail.

    Edge i is followed by the edge that starts on the grid edge where edge i
    ends.
    """
    edge_starting_on = {tail: edge for edge, tail in enumerate(tails.tolist())}
    next_edge = [edge_starting_on[head] for head in heads.tolist()]
    successor = successors_from_edges(range(len(next_edge)), next_edge, len(next_edge))
    order, offsets, closed = glue_rings(successor)
    return [
        (order[start:stop].tolist(), bool(is_closed))
        for start, stop, is_closed in zip(offsets[:-1], offsets[1:], closed, strict=True)
    ]


def _as_contours(rings, positions, pixels, cases, iso, shape, rule) -> Contours:
    """Put the rings' vertices one ring after another into a Contours."""
    order = np.array([vertex for ring, _ in rings for vertex in ring], dtype=np.int64)
    lengths = [len(ring) for ring, _ in rings]
    offsets = np.concatenate([[0], np.cumsum(lengths, dtype=np.int64)])
    closed = np.array([is_closed for _, is_closed in rings], dtype=bool)
    return Contours(
        positions[order].reshape(-1, 2),
        offsets,
        closed,
        pixels[order].reshape(-1, 2),
        cases,
        iso,
        shape,
        rule.value,
    )
