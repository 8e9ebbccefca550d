"""The shared clean-up of re-linked rings against a slow oracle.

:func:`~marching_squares._kernel.cleanup.tidy_rings` (which the filled bands
call on the rings they re-link) removes the vertices that repeat the next one
or tip a spike and drops the rings left with fewer than three vertices or
zero area, with a fast path when nothing turns back.  The oracle here cleans
one ring at a time in plain Python: it removes one such vertex at a time
until none is left, and measures areas exactly with fractions.  The rings are
drawn so that repeats, spikes, collinear runs, strips of zero width and
near-slivers are common (coordinates on a coarse lattice, some moved an ulp).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares._kernel import cleanup
from marching_squares._kernel.cleanup import tidy_rings


@st.composite
def coarse_points(draw):
    x = draw(st.integers(0, 4)) / 2
    y = draw(st.integers(0, 4)) / 2
    ulps = draw(st.sampled_from([0, 0, 0, 1, -1]))
    if ulps:
        y = float(np.nextafter(y, np.inf * ulps))
    return (x, y)


@st.composite
def bow_ties(draw):
    """Zero area without a repeat or a spike tip: two triangles of opposite
    turns meeting at a crossing; sometimes one corner moved an ulp."""
    (x, y), w, h = draw(coarse_points()), draw(st.integers(1, 3)), draw(st.integers(1, 3))
    ring = [(x, y), (x + w, y + h), (x + w, y), (x, y + h)]
    if draw(st.booleans()):
        x0, y0 = ring[0]
        ring[0] = (x0, float(np.nextafter(y0, np.inf)))
    return ring


rings = st.lists(
    st.one_of(st.lists(coarse_points(), min_size=1, max_size=7), bow_ties()),
    min_size=1,
    max_size=5,
)


def flat(ring_list):
    vertices = np.array([p for ring in ring_list for p in ring], dtype=np.float64).reshape(-1, 2)
    offsets = np.cumsum([0] + [len(ring) for ring in ring_list]).astype(np.int64)
    return vertices, offsets


# -- the oracle: one ring at a time, exact arithmetic ---------------------------------


def exact_area_twice(points):
    exact = [(Fraction(x), Fraction(y)) for x, y in points]
    following = exact[1:] + exact[:1]
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(exact, following, strict=True))


def turns_back(before, at, after):
    """A repeat of a neighbour, or the tip of a spike: the two edges exactly
    on one line and pointing opposite ways."""
    (ax, ay), (bx, by), (cx, cy) = (tuple(map(Fraction, p)) for p in (before, at, after))
    ix, iy, ox, oy = bx - ax, by - ay, cx - bx, cy - by
    if (ix, iy) == (0, 0) or (ox, oy) == (0, 0):
        return True
    return ix * oy - iy * ox == 0 and ix * ox + iy * oy < 0


def oracle_ring(points):
    """The ring cleaned, or None if it goes.

    Zero area is the exact area rounded once to a float64, as
    ``signed_areas`` reports it: a ring narrower than the smallest subnormal
    (an ulp of 0.0 high) has an exact area below 2**-1074 that rounds to 0.0,
    and goes.
    """
    points = list(points)
    removed = True
    while removed and len(points) >= 2:
        removed = False
        for k in range(len(points)):
            if turns_back(points[k - 1], points[k], points[(k + 1) % len(points)]):
                del points[k]
                removed = True
                break
    if len(points) < 3 or float(exact_area_twice(points) / 2) == 0.0:
        return None
    return points


def cleaned_rings(vertices, keep, offsets):
    kept = vertices if keep is None else vertices[keep]
    return [
        [tuple(p) for p in kept[a:b].tolist()]
        for a, b in zip(offsets[:-1].tolist(), offsets[1:].tolist(), strict=True)
    ]


def check_against_the_oracle(ring_list):
    vertices, offsets = flat(ring_list)
    keep, tidy_offsets = tidy_rings(vertices, offsets)
    assert keep is None or (keep.dtype == bool and keep.shape == (len(vertices),))
    assert tidy_offsets[0] == 0 and np.all(np.diff(tidy_offsets) >= 3)
    expected = [ring for ring in map(oracle_ring, ring_list) if ring is not None]
    got = cleaned_rings(vertices, keep, tidy_offsets)
    assert len(got) == len(expected)
    # Which vertex of a run goes first can leave different (equally clean)
    # rings: compare what the contract fixes, not the vertices.
    for ring, want in zip(got, expected, strict=True):
        assert exact_area_twice(ring) == exact_area_twice(want) != 0  # no area lost
        assert not any(
            turns_back(ring[k - 1], ring[k], ring[(k + 1) % len(ring)]) for k in range(len(ring))
        )
    if keep is None:
        assert len(expected) == len(ring_list)
    return keep


@settings(max_examples=300, derandomize=True)
@given(rings)
def test_fuzz_tidy_rings_matches_the_slow_oracle(ring_list):
    check_against_the_oracle(ring_list)


def test_rings_that_need_each_kind_of_clean_up():
    square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    repeat = [(0.0, 0.0), (1.0, 0.0), (1.0, 0.0), (1.0, 1.0)]
    spike = [(0.0, 0.0), (2.0, 0.0), (3.0, 0.0), (2.0, 0.0), (2.0, 1.0)]
    strip = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (1.0, 0.0)]
    bow_tie = [(0.0, 2.0), (1.0, 3.0), (1.0, 2.0), (0.0, 3.0)]
    ulp = float(np.nextafter(0.0, 1.0))
    sliver = [(0.0, 0.0), (1.0, ulp), (2.0, 0.0)]
    two = [(0.0, 0.0), (1.0, 1.0)]
    # Every vertex repeats a neighbour: some must go even so.
    pairs = [(0.5, 0.5), (0.5, 0.0), (0.5, 0.0), (0.0, 0.0), (0.0, 0.0), (0.5, 0.5)]
    # Measured about its first vertex, y = 0.5 + 2**-53 rounds to 1.5 below it:
    # the sliver's area (2**-55) must not be taken from the rounded coordinates.
    rounded = [(0.0, 2.0), (0.5, 1.5), (1.5, 0.5000000000000001)]
    cases = [square, repeat, spike, strip, bow_tie, sliver, two, pairs, rounded]
    keep = check_against_the_oracle(cases)
    assert keep is not None


def test_the_fast_path_skips_spike_removal(monkeypatch):
    # A square, and a bow tie: zero area with no repeat and no spike tip
    # (a strip of zero width always turns back at its ends).
    square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    bow_tie = [(0.0, 2.0), (1.0, 3.0), (1.0, 2.0), (0.0, 3.0)]

    def refuse(*args):  # pragma: no cover - the assertion is that it is not called
        raise AssertionError("remove_spikes called on rings with nothing to remove")

    monkeypatch.setattr(cleanup, "remove_spikes", refuse)
    keep = check_against_the_oracle([square, bow_tie])
    assert keep.tolist() == [True] * 4 + [False] * 4
    assert tidy_rings(*flat([square]))[0] is None


@settings(max_examples=100, derandomize=True)
@given(rings)
def test_the_sliced_candidates_are_those_of_a_pass_over_the_successors(ring_list):
    # Each vertex's neighbours through the successor array, every vertex
    # tested: the sliced search of tidy_rings finds the same ones.
    vertices, offsets = flat(ring_list)
    following = cleanup.successors(offsets)
    preceding = np.empty_like(following)
    preceding[following] = np.arange(following.size)
    triples = preceding, np.arange(following.size), following
    edges = vertices - vertices[preceding], vertices[following] - vertices
    plain = np.flatnonzero(cleanup._turns_back(vertices, triples, *edges))
    assert cleanup._turning_back(vertices, offsets).tolist() == plain.tolist()


def test_a_turn_the_float_cross_product_misses_is_kept():
    # At (0.5, 0) the ring turns by a subnormal: the float cross product of
    # its edges underflows to zero, but the turn is real and bounds area.
    tiny = float(np.nextafter(0.0, 1.0))
    ring = [(0.0, 0.0), (0.5, 0.0), (0.0, 0.5), (0.0, tiny), (0.5, 0.0)]
    vertices, offsets = flat([ring])
    incoming = vertices[4] - vertices[3]
    outgoing = vertices[0] - vertices[4]
    assert incoming[0] * outgoing[1] - incoming[1] * outgoing[0] == 0
    check_against_the_oracle([ring])
