"""crossed_cells_and_cases: the crossed cells and their cases in one pass.

The oracle is the pair of steps it replaces, :func:`crossed_cells` then
:func:`crossed_cases`, and a slow loop over the cells; band boundaries are
exercised by making the bands a few rows high.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares._kernel import cells


def slow_crossed(mask):
    height, width = mask.shape
    found, cases = [], []
    for r in range(height - 1):
        for c in range(width - 1):
            d, cc, a, b = mask[r, c], mask[r, c + 1], mask[r + 1, c], mask[r + 1, c + 1]
            inside = int(a) + 2 * int(b) + 4 * int(cc) + 8 * int(d)
            if 0 < inside < 15:
                found.append(r * width + c)
                cases.append(15 - inside)
    return found, cases


@settings(max_examples=150, derandomize=True)
@given(
    st.integers(2, 9),
    st.integers(2, 9),
    st.integers(0, 2**32 - 1),
    st.floats(0.0, 1.0),
    st.sampled_from([1, 7, 20, 1 << 18]),
)
def test_fuzz_one_pass_equals_the_two_steps(height, width, seed, density, band_pixels):
    mask = (np.random.default_rng(seed).random((height, width)) < density).astype(np.uint8)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(cells, "_BAND_PIXELS", band_pixels)
        got_cells, got_cases = cells.crossed_cells_and_cases(mask)
        want_cells = cells.crossed_cells(mask)
    assert got_cells.tolist() == want_cells.tolist()
    assert got_cases.tolist() == cells.crossed_cases(mask, want_cells).tolist()
    assert (got_cells.tolist(), got_cases.tolist()) == slow_crossed(mask)
    assert got_cells.dtype == want_cells.dtype and got_cases.dtype == np.uint8


def test_a_padded_bool_mask_and_a_uniform_one():
    padded = np.pad(np.array([[True, False], [False, True]]), 1)
    found, cases = cells.crossed_cells_and_cases(padded)
    assert (found.tolist(), cases.tolist()) == slow_crossed(padded.astype(np.uint8))
    found, cases = cells.crossed_cells_and_cases(np.ones((4, 5), dtype=np.uint8))
    assert found.size == 0 and cases.size == 0
