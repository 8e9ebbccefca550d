"""The fast path of :func:`marching_squares.marching_squares` (private).

The same method as :mod:`marching_squares.reference`, written for speed:
vectorized over all cells, edges and vertices, with no Python loop over
them.  ``tests/test_kernel_matches_reference.py`` holds the two equal, ring
for ring.  One module per concern, composed by :func:`contour` below:

==================  =====================================================
:mod:`.cells`       the padded mask, the crossed cells, their cases, saddles
:mod:`.edge_codes`  an oriented edge as one integer: its cell and table entry
:mod:`.linking`     the successor of every edge
:mod:`.gluing`      the rings: the cycles of the successor array
:mod:`.vertices`    every vertex on its grid edge, in ring order
:mod:`.border`      ``pad=False``: rings cut open at the border
:mod:`.cleanup`     coincident vertices merged, collapsed rings dropped
:mod:`.pixels`      ``vertex_pixels``, derived on demand
:mod:`.blocks`      long arrays taken in cache-sized blocks
==================  =====================================================
"""

from __future__ import annotations

import numpy as np

from .._validation import geometry_frame
from ..contours import Contours
from .border import split_at_border
from .cells import PackedCases, crossed_cases, crossed_cells, padded_inside, saddle_joins
from .cleanup import centre_positions, clean_rings, collapsed_rings, compact, kept_positions
from .edge_codes import CASE_STRIDE, ENTRY_BITS, JOINED_STRIDE, SLOT_STRIDE, SplitCodes
from .gluing import cycle_buffer, glue_linked, ring_seeds
from .linking import link_edges
from .pixels import VertexPixels, pixel_pairs
from .vertices import place_vertices

__all__ = ["contour", "contour_levels", "STEPS"]

#: The steps of :func:`contour`, in order; it reports the end of each.
STEPS = (
    "check input",  # marching_squares: as_image, as_iso, the saddle rule
    "threshold",  # cells.padded_inside: values > iso into a padded mask
    "crossed cells",  # cells.crossed_cells: cells with one to three inside corners
    "cases",  # cells.crossed_cases: case numbers of the crossed cells
    "saddles",  # cells.saddle_joins: cases 5 and 10 decided by the rule
    "case table",  # edge_codes: every edge as one code, its cell and table entry
    "link edges",  # linking.link_edges: the successor of every edge
    "glue rings",  # gluing.glue_cycles: the cycles of the successor array
    "interpolation",  # vertices.place_vertices: the vertices, in ring order
    "border",  # border.split_at_border (pad=False): rings cut open
    "clean up",  # cleanup.clean_rings: coincident vertices, collapsed rings
    "result",  # the Contours, with vertex_pixels and cases made on demand
)


#: Padded images up to this many pixels keep their edge codes as
#: :class:`.edge_codes.SplitCodes` (int32 cells: 5 bytes an edge, not 8).
_SPLIT_CODES_PIXELS = 2**31


def contour(values, invalid, iso, rule, interpolate, pad, on_step, keep_flat=False) -> Contours:
    """Run the kernel on checked input; see :func:`marching_squares.marching_squares`.

    `values` is a C-contiguous (H, W) array with H, W >= 2, `invalid` its
    mask of missing pixels or None, `rule` a :class:`~marching_squares.SaddleRule`.
    ``on_step(name)`` is called after each of :data:`STEPS` but the first.
    `keep_flat` keeps the closed rings of zero area (for filled bands:
    :func:`.cleanup.clean_rings`).
    """
    height, width = values.shape
    inside = padded_inside(values, iso, invalid)
    # The saddle rules and the interpolation read values measured from iso
    # where float64 cannot hold the image's integers (beyond 2**53).
    frame_values, frame_iso = geometry_frame(values, iso)
    flat_values = frame_values.reshape(-1)
    cases_of_cells = PackedCases(inside)
    on_step("threshold")
    cells = crossed_cells(inside)
    on_step("crossed cells")
    if cells.size == 0:
        return Contours.empty(values.shape, iso, rule.value, cases=cases_of_cells)
    cases = crossed_cases(inside, cells)
    del inside
    on_step("cases")
    saddle_at, joined = saddle_joins(cases, cells, flat_values, invalid, frame_iso, rule, width + 2)
    on_step("saddles")
    code: SplitCodes | np.ndarray
    if (height + 2) * (width + 2) <= _SPLIT_CODES_PIXELS:
        code = _split_edge_codes(cells, cases, saddle_at, joined)  # 5 bytes an edge, not 8
    else:
        code = _edge_codes(cells, cases, saddle_at, joined)
    del joined
    on_step("case table")
    # The successors go straight into the traversal's buffer, and the cells
    # and cases die before it runs: the traversal is the kernel's peak.
    seeds = ring_seeds(cases, code, saddle_at)
    del cases, saddle_at
    successor_and_spine = cycle_buffer(code.size, seeds.size)
    link_edges(code, cells, width + 2, out=successor_and_spine[: code.size])
    del cells
    on_step("link edges")
    order, offsets = glue_linked(successor_and_spine, code.size, seeds)
    del successor_and_spine, seeds
    on_step("glue rings")
    vertices, near_centre, on_padding = place_vertices(
        code, order, flat_values, invalid, frame_iso, interpolate, width, height
    )
    on_step("interpolation")
    if pad:
        closed = np.ones(offsets.size - 1, dtype=bool)
    else:
        # The padded result cut at the border: a ring it drops leaves no pieces.
        dropped = collapsed_rings(
            vertices, centre_positions(vertices, near_centre), offsets, width, height
        )
        index, offsets, closed = split_at_border(offsets, on_padding, dropped)
        vertices, near_centre, order = (
            vertices.take(index, axis=0),
            near_centre[index],
            order[index],
        )
        del index
    del on_padding
    on_step("border")
    centre_at = centre_positions(vertices, near_centre)
    del near_centre
    centre_pixels = pixel_pairs(code.take(order[centre_at]), width, height)
    del code, order  # the clean-up needs neither
    kept, offsets, closed = clean_rings(
        vertices, centre_at, offsets, closed, width, height, keep_flat
    )
    if kept is not None:
        vertices = compact(vertices, kept)
        survives, centre_at = kept_positions(centre_at, kept)
        centre_pixels = centre_pixels[survives]
    on_step("clean up")
    pixels = VertexPixels(vertices, centre_at, centre_pixels, width)
    result = Contours._from_kernel(
        vertices, offsets, closed, pixels, cases_of_cells, iso, values.shape, rule.value
    )
    on_step("result")
    return result


def contour_levels(values, invalid, levels, rule, interpolate, pad, keep_flat=False):
    """The results of :func:`contour` at each of `levels` in turn, one at a time.

    A generator over checked input (`values` of any layout, H or W may be
    below 2): the image is made contiguous once for all levels, and a
    caller that needs two levels at a time (filled bands) can let each
    result go before the next is made.  `keep_flat` as for :func:`contour`.

    Examples
    --------
    >>> from marching_squares import SaddleRule
    >>> image = np.array([[0.0, 1.0], [2.0, 3.0]])
    >>> results = contour_levels(image, None, [0.5, 2.5], SaddleRule.MEAN, True, True)
    >>> [len(c.vertices) for c in results]
    [5, 3]
    """
    if values.shape[0] < 2 or values.shape[1] < 2:
        for iso in levels:
            yield Contours.empty(values.shape, iso, rule.value)
        return
    values = np.ascontiguousarray(values)
    for iso in levels:
        yield contour(values, invalid, iso, rule, interpolate, pad, _ignore_step, keep_flat)


def _ignore_step(name) -> None:
    pass


def _edge_codes(cells, cases, saddle_at, joined) -> np.ndarray:
    """Every edge as one code (:mod:`.edge_codes`): slot 0 of each crossed
    cell, in cell order, then slot 1 of each saddle cell."""
    n_cells = cells.size
    code = np.empty(n_cells + saddle_at.size, dtype=np.int64)
    slot0 = np.left_shift(cells, ENTRY_BITS, out=code[:n_cells])
    slot0 += cases * np.uint8(CASE_STRIDE)
    slot0[saddle_at] += JOINED_STRIDE * joined
    code[n_cells:] = slot0[saddle_at] + SLOT_STRIDE
    return code


def _split_edge_codes(cells, cases, saddle_at, joined) -> SplitCodes:
    """:func:`_edge_codes` as :class:`.edge_codes.SplitCodes`, with no int64 codes made."""
    n_cells = cells.size
    cell = np.empty(n_cells + saddle_at.size, dtype=np.int32)
    cell[:n_cells] = cells
    cell[n_cells:] = cells[saddle_at]
    entry = np.empty(cell.size, dtype=np.uint8)
    slot0 = np.multiply(cases, np.uint8(CASE_STRIDE), out=entry[:n_cells])
    slot0[saddle_at] += np.uint8(JOINED_STRIDE) * joined
    entry[n_cells:] = slot0[saddle_at] + np.uint8(SLOT_STRIDE)
    return SplitCodes(cell, entry)
