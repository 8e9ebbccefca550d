"""The case table, derived geometrically, and golden tiny images for all 16 cases.

The table is checked against geometry computed here, never against a copy
of itself: in the (x, y) = (column, row) frame of one cell every edge of a
case must have the inside end of each cell side it crosses strictly on its
left and the outside end strictly on its right (a cross product), a saddle's
two edges must leave the cell centre inside when joined and outside when
separate, and neighbouring cells must hand their shared vertex on (one ends
where the other starts).  The blog post's two wrong entries fail these
checks, which shows the checks can fail.

The golden images put each case in a 2x2 image (the cell alone) and in the
middle of a 4x4 image surrounded by outside pixels.  The expected rings are
built by hand geometry: the inside corners and the interpolated crossings,
in counter-clockwise order around the cell.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from geometry import (
    CORNERS,
    POSITIVE_WALK,
    bilinear_saddle_value,
    crossing_point,
    inside_area,
    same_cycle,
    shoelace,
)

from marching_squares import marching_squares
from marching_squares.case_table import (
    BOTTOM,
    CASE_EDGES,
    CORNER_WEIGHTS,
    LEFT,
    RIGHT,
    SADDLE_CASES,
    SIDE_NAMES,
    TOP,
    case_edges,
    segment_tables,
)

# Unit cell in (x, y): D upper left (0, 0), C (1, 0), B (1, 1), A (0, 1).
CORNER_XY = {name: (dc, dr) for name, (dr, dc, _) in CORNERS.items()}
#: The two corners at the ends of each side (derived from the picture in the
#: module docstring: bottom joins A and B, right B and C, top C and D, left D and A).
SIDE_CORNERS = {BOTTOM: ("A", "B"), RIGHT: ("B", "C"), TOP: ("C", "D"), LEFT: ("D", "A")}
CENTRE = (0.5, 0.5)


def inside_corners(case):
    """Corners that are inside for a case: those that do *not* add their weight."""
    return {name for name, (_, _, weight) in CORNERS.items() if not case & weight}


def side_midpoint(side):
    (x0, y0), (x1, y1) = (CORNER_XY[k] for k in SIDE_CORNERS[side])
    return ((x0 + x1) / 2, (y0 + y1) / 2)


def cross(origin, direction_end, point):
    (ox, oy), (ex, ey), (px, py) = origin, direction_end, point
    return (ex - ox) * (py - oy) - (ey - oy) * (px - ox)


def edge_problems(case, edges, joined=None):
    """Everything geometrically wrong with `edges` as the table entry of `case`."""
    problems = []
    inside = inside_corners(case)
    crossed = {s for s, (p, q) in SIDE_CORNERS.items() if (p in inside) != (q in inside)}
    used = [s for edge in edges for s in edge]
    if sorted(used) != sorted(crossed):
        problems.append(f"sides used {sorted(used)} but crossed sides are {sorted(crossed)}")
    for start, end in edges:
        if start == end:
            problems.append(f"edge {start}->{end} is degenerate")
            continue
        a, b = side_midpoint(start), side_midpoint(end)
        for side in (start, end):
            if side not in crossed:
                continue
            for corner in SIDE_CORNERS[side]:
                sign = cross(a, b, CORNER_XY[corner])
                if corner in inside and not sign > 0:
                    problems.append(f"inside corner {corner} not left of {start}->{end}")
                if corner not in inside and not sign < 0:
                    problems.append(f"outside corner {corner} not right of {start}->{end}")
        if joined is not None:
            centre_left = cross(a, b, CENTRE) > 0
            if centre_left != joined:
                problems.append(f"centre {'not ' * joined}left of {start}->{end}")
    return problems


def entries():
    for case in range(16):
        for joined in (False, True):
            yield case, joined


# ----------------------------------------------------------------------------
# the table itself
# ----------------------------------------------------------------------------


def test_corner_weights_and_sides_follow_the_picture():
    assert {k: w for k, (_, _, w) in CORNER_WEIGHTS.items()} == {"A": 1, "B": 2, "C": 4, "D": 8}
    assert {k: (dr, dc) for k, (dr, dc, _) in CORNER_WEIGHTS.items()} == {
        "A": (1, 0),
        "B": (1, 1),
        "C": (0, 1),
        "D": (0, 0),
    }
    # Side k runs from corner k to corner k + 1 in the order A, B, C, D.
    order = "ABCD"
    for side in (BOTTOM, RIGHT, TOP, LEFT):
        assert SIDE_CORNERS[side] == (order[side], order[(side + 1) % 4])
    assert SIDE_NAMES == ("bottom", "right", "top", "left")
    assert SADDLE_CASES == (5, 10)


@pytest.mark.parametrize(("case", "joined"), list(entries()))
def test_every_edge_keeps_the_inside_on_its_left(case, joined):
    edges = case_edges(case, joined)
    saddle = case in (5, 10)
    assert edge_problems(case, edges, joined if saddle else None) == []
    assert len(edges) == (2 if saddle else 0 if case in (0, 15) else 1)


def test_saddles_are_exactly_the_diagonal_cases():
    for case in range(16):
        inside = inside_corners(case)
        diagonal = inside in ({"A", "C"}, {"B", "D"})
        assert (case in SADDLE_CASES) == diagonal
        assert isinstance(CASE_EDGES[case], dict) == diagonal


def test_joined_is_ignored_outside_saddles():
    for case in set(range(16)) - {5, 10}:
        assert case_edges(case, False) == case_edges(case, True) == tuple(CASE_EDGES[case])


def test_separate_saddle_edges_cut_off_the_inside_corners():
    for case in SADDLE_CASES:
        for start, end in case_edges(case, joined=False):
            (corner,) = set(SIDE_CORNERS[start]) & set(SIDE_CORNERS[end])
            assert corner in inside_corners(case)
        for start, end in case_edges(case, joined=True):
            (corner,) = set(SIDE_CORNERS[start]) & set(SIDE_CORNERS[end])
            assert corner not in inside_corners(case)


def test_neighbouring_cells_hand_the_shared_vertex_on():
    """Across every shared cell side, one cell's edge ends where the other's starts.

    For every pair of cases that agree on the two shared corners (and every
    saddle decision), the shared side is an edge end in exactly one of the
    cells and an edge start in the other, or in neither when not crossed.
    """
    pairs = [
        # (first cell's side, second cell's side, corner pairs that coincide)
        (RIGHT, LEFT, {"B": "A", "C": "D"}),  # second cell to the right
        (BOTTOM, TOP, {"A": "D", "B": "C"}),  # second cell below
    ]
    for (side1, side2, same), (c1, j1), (c2, j2) in itertools.product(pairs, entries(), entries()):
        in1, in2 = inside_corners(c1), inside_corners(c2)
        if any((k1 in in1) != (k2 in in2) for k1, k2 in same.items()):
            continue
        e1, e2 = case_edges(c1, j1), case_edges(c2, j2)
        ends1 = sum(end == side1 for _, end in e1)
        starts1 = sum(start == side1 for start, _ in e1)
        ends2 = sum(end == side2 for _, end in e2)
        starts2 = sum(start == side2 for start, _ in e2)
        assert (ends1, starts1) == (starts2, ends2)
        assert ends1 + starts1 <= 1


def test_the_blog_table_errors_are_caught():
    """The blog's case 4 (a copy of case 11) and case 5 (bottom to top) fail."""
    assert edge_problems(4, ((RIGHT, TOP),)) != []
    assert edge_problems(5, ((TOP, LEFT), (BOTTOM, TOP)), joined=False) != []
    assert edge_problems(5, ((TOP, LEFT), (BOTTOM, TOP)), joined=True) != []
    # ... and so does any reversed edge.
    assert edge_problems(1, ((LEFT, BOTTOM),)) != []


def test_segment_tables_match_case_edges():
    from_side, to_side = segment_tables()
    assert from_side.shape == to_side.shape == (16, 2, 2)
    assert from_side.dtype == to_side.dtype == np.int8
    for case, joined in entries():
        edges = case_edges(case, joined)
        for slot in range(2):
            if slot < len(edges):
                assert (from_side[case, int(joined), slot], to_side[case, int(joined), slot]) == (
                    edges[slot]
                )
            else:
                assert from_side[case, int(joined), slot] == to_side[case, int(joined), slot] == -1


@pytest.mark.parametrize("bad", [-1, 16, 1.5, "3", None, np.nan])
def test_case_edges_rejects_bad_case(bad):
    with pytest.raises(ValueError, match="0 to 15"):
        case_edges(bad)


def test_case_edges_accepts_numpy_integers():
    assert case_edges(np.uint8(14)) == case_edges(14) == ((LEFT, BOTTOM),)
    assert case_edges(np.int64(5), joined=np.True_) == case_edges(5, True)


# ----------------------------------------------------------------------------
# golden tiny images
# ----------------------------------------------------------------------------

#: Inside and outside values, all different, so interpolation is not symmetric.
INSIDE_VALUES = {"A": 2.0, "B": 3.5, "C": 1.2, "D": 5.0}
OUTSIDE_VALUES = {"A": -1.0, "B": 0.1, "C": -3.0, "D": 0.0}
ISO = 0.7


def cell_values(case):
    inside = inside_corners(case)
    return {k: (INSIDE_VALUES[k] if k in inside else OUTSIDE_VALUES[k]) for k in CORNERS}


def image_2x2(values):
    image = np.empty((2, 2))
    for name, (dr, dc, _) in CORNERS.items():
        image[dr, dc] = values[name]
    return image


def expected_rings_2x2(values, iso, joined):
    """The rings of a 2x2 image by hand: a walk around the cell, with padding.

    With pad=True the region is closed along the cell sides between inside
    corners, so the ring is the inside corners and the crossings in
    counter-clockwise order; separate saddles give one triangle per inside
    corner.
    """
    inside = {k for k, v in values.items() if v > iso}
    pos = CORNER_XY

    def crossing(k_in, k_out):
        return crossing_point(pos[k_out], pos[k_in], values[k_out], values[k_in], iso)

    walk = POSITIVE_WALK
    if not inside:
        return []
    if len(inside) == 4:
        return [[pos[k] for k in walk]]
    saddle = inside in ({"A", "C"}, {"B", "D"})
    if saddle and not joined:
        rings = []
        for i, k in enumerate(walk):
            if k in inside:
                before, after = walk[(i - 1) % 4], walk[(i + 1) % 4]
                rings.append([crossing(k, before), pos[k], crossing(k, after)])
        return rings
    ring = []
    for i, k in enumerate(walk):
        nxt = walk[(i + 1) % 4]
        if k in inside:
            ring.append(pos[k])
        if (k in inside) != (nxt in inside):
            ring.append(crossing(k, nxt) if k in inside else crossing(nxt, k))
    return [ring]


def match_rings(actual, expected):
    assert len(actual) == len(expected)
    remaining = list(expected)
    for ring in actual:
        hits = [e for e in remaining if same_cycle(ring, e, atol=1e-12)]
        assert hits, f"unexpected ring {ring.tolist()}"
        remaining.remove(hits[0])


@pytest.mark.parametrize("case", range(16))
def test_golden_2x2_image(case):
    values = cell_values(case)
    image = image_2x2(values)
    for saddle in ("separate", "join", "mean", "asymptotic"):
        contours = marching_squares(image, ISO, saddle=saddle)
        assert contours.cases.tolist() == [[case]]
        joined = {"separate": False, "join": True}.get(saddle)
        if case in (5, 10) and joined is None:
            w = {k: v - ISO for k, v in values.items()}
            if saddle == "mean":
                joined = sum(w.values()) > 0
            else:
                centre = bilinear_saddle_value(values["D"], values["C"], values["A"], values["B"])
                joined = centre > ISO
        expected = expected_rings_2x2(values, ISO, joined)
        match_rings(contours.rings(), expected)
        areas = sorted(contours.signed_areas())
        assert areas == pytest.approx(sorted(shoelace(r) for r in expected), abs=1e-12)
        assert all(a > 0 for a in areas)


@pytest.mark.parametrize("case", range(16))
def test_golden_case_in_padded_context(case):
    """The case in the middle cell of a 4x4 (and a 3x3) image of outside pixels."""
    values = cell_values(case)
    inside = inside_corners(case)
    for size in (3, 4):
        image = np.full((size, size), -2.0)
        r0 = size // 2 - 1  # 4x4: the middle cell; 3x3: the upper left one
        for name, (dr, dc, _) in CORNERS.items():
            image[r0 + dr, r0 + dc] = values[name]
        for saddle in ("separate", "join"):
            contours = marching_squares(image, ISO, saddle=saddle)
            assert contours.cases[r0, r0] == case
            # Inside pixels not 4-connected to each other each get one ring;
            # only the diagonal pair of a saddle can join, and only through
            # the middle cell.
            if case in (5, 10):
                expected_count = 1 if saddle == "join" else 2
            else:
                expected_count = 1 if inside else 0
            assert len(contours) == expected_count
            assert contours.signed_areas().sum() == pytest.approx(
                inside_area(image, ISO, saddle), abs=1e-12
            )
            assert np.all(contours.signed_areas() > 0)


@pytest.mark.parametrize("case", [5, 10])
def test_saddle_rules_where_mean_and_asymptotic_disagree(case):
    """Two value sets per saddle: mean joins and asymptotic does not, and back.

    The expected topology comes from the mean and from the bilinear saddle
    value computed here; the values are chosen so the two rules differ.
    """
    inside = sorted(inside_corners(case))
    outside = sorted(set(CORNERS) - set(inside))
    iso = 0.0
    # w = value - iso.  Mean joins when the sum is positive, asymptotic when
    # the inside diagonal's product beats the outside diagonal's.
    value_sets = [
        # mean joins, asymptotic does not:
        dict(zip(inside + outside, [4.0, 0.01, -0.5, -0.5], strict=True)),
        # asymptotic joins, mean does not:
        dict(zip(inside + outside, [1.0, 1.0, -0.01, -5.0], strict=True)),
    ]
    for values in value_sets:
        mean_joins = sum(values.values()) / 4 > iso
        saddle_value = bilinear_saddle_value(values["D"], values["C"], values["A"], values["B"])
        asymptotic_joins = saddle_value > iso
        assert mean_joins != asymptotic_joins  # the test's own premise
        image = np.full((4, 4), -3.0)
        for name, (dr, dc, _) in CORNERS.items():
            image[1 + dr, 1 + dc] = values[name]
        for saddle, joined in (
            ("separate", False),
            ("join", True),
            ("mean", mean_joins),
            ("asymptotic", asymptotic_joins),
        ):
            contours = marching_squares(image, iso, saddle=saddle)
            assert contours.cases[1, 1] == case
            assert len(contours) == (1 if joined else 2), saddle
            assert contours.signed_areas().sum() == pytest.approx(
                inside_area(image, iso, saddle), abs=1e-12
            )
            # The 2x2 image alone gives the hand-built rings exactly.
            alone = marching_squares(image[1:3, 1:3], iso, saddle=saddle)
            match_rings(alone.rings(), expected_rings_2x2(values, iso, joined))


@pytest.mark.parametrize("case", [5, 10])
@pytest.mark.parametrize("saddle", ["separate", "join", "mean", "asymptotic"])
@pytest.mark.parametrize("missing", ["nan", "masked"])
def test_saddle_with_a_missing_corner_is_always_separate(case, saddle, missing):
    inside = sorted(inside_corners(case))
    outside = sorted(set(CORNERS) - set(inside))
    # Values that every rule but "separate" would join: big inside values.
    values = dict(zip(inside + outside, [9.0, 9.0, -0.1, -0.1], strict=True))
    image = np.full((4, 4), -3.0)
    for name, (dr, dc, _) in CORNERS.items():
        image[1 + dr, 1 + dc] = values[name]
    joined_without = marching_squares(image, 0.0, saddle=saddle)
    assert len(joined_without) == (2 if saddle == "separate" else 1)
    dr, dc, _ = CORNERS[outside[0]]
    if missing == "nan":
        image[1 + dr, 1 + dc] = np.nan
    else:
        mask = np.zeros(image.shape, bool)
        mask[1 + dr, 1 + dc] = True
        image = np.ma.masked_array(image, mask)
    contours = marching_squares(image, 0.0, saddle=saddle)
    assert contours.cases[1, 1] == case
    assert len(contours) == 2
    filled = np.ma.filled(image.astype(float), np.nan) if missing == "masked" else image
    assert contours.signed_areas().sum() == pytest.approx(
        inside_area(filled, 0.0, saddle), abs=1e-12
    )
