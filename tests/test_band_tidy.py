"""The bands' fast clean-up of re-linked rings gives what the shared clean-up gives.

:func:`marching_squares.bands._tidy` skips the spike removal of
:func:`~marching_squares._kernel.cleanup.tidy_rings` when no vertex repeats
the next one or tips a spike, and tests for zero area with the cheap
filter.  The oracle is ``tidy_rings`` itself, on rings drawn so that
repeats, spikes, collinear runs, strips of zero width and near-slivers are
common (coordinates on a coarse lattice, some moved a few ulps).
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares._kernel.cleanup import _spike_candidates, tidy_rings
from marching_squares.bands import _tidy, _turning_back

BANDS = __import__("marching_squares.bands", fromlist=["_tidy"])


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
    turns meeting at a crossing; sometimes one corner moved a few ulps."""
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


@settings(max_examples=120, derandomize=True)
@given(rings)
def test_fuzz_the_fast_tidy_equals_tidy_rings(ring_list):
    vertices, offsets = flat(ring_list)
    assert (
        _turning_back(vertices, offsets).tolist() == _spike_candidates(vertices, offsets).tolist()
    )
    fast_keep, fast_offsets = _tidy(vertices, offsets)
    keep, tidy_offsets = tidy_rings(vertices, offsets)
    assert fast_offsets.tolist() == tidy_offsets.tolist()
    if keep is None:
        assert fast_keep is None
    else:
        assert fast_keep is not None and fast_keep.tolist() == keep.tolist()


def test_the_fast_path_is_taken_when_nothing_turns_back(monkeypatch):
    # A square, and a bow tie: zero area with no repeat and no spike tip
    # (a strip of zero width always turns back at its ends).
    square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    bow_tie = [(0.0, 2.0), (1.0, 3.0), (1.0, 2.0), (0.0, 3.0)]
    vertices, offsets = flat([square, bow_tie])
    assert _turning_back(vertices, offsets).size == 0

    def refuse(*args):  # pragma: no cover - the assertion is that it is not called
        raise AssertionError("tidy_rings called on rings with nothing to remove")

    monkeypatch.setattr(BANDS, "tidy_rings", refuse)
    keep, new_offsets = _tidy(vertices, offsets)
    assert keep.tolist() == [True] * 4 + [False] * 4
    assert new_offsets.tolist() == [0, 4]
