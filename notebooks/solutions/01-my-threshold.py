"""Notebook 01, exercise: a threshold of your own, checked against the library."""

import numpy as np

from marching_squares.reference.threshold import outside_mask, threshold


def my_threshold(image, iso):
    """True where the value is strictly above iso; NaN is never above anything."""
    values = np.asarray(image, dtype=np.float64)  # no wrapping, no float16 rounding
    return values > np.float64(iso)


def my_outside_mask(image, iso):
    """The blog's mask, 1 at or below iso, computed as "not inside" so NaN is 1."""
    return (~my_threshold(image, iso)).astype(np.uint8)


cases = [
    (np.array([[0, 100, 200], [255, 127, 128]], dtype=np.uint8), 127.5),
    (np.array([[-300, 0, 300], [-1, 1, 0]], dtype=np.int16), 0),
    (np.array([[0.1, 0.2]], dtype=np.float16), 0.09995),
    (np.array([[np.nan, 1.0], [2.0, np.inf]]), 1.0),
    ([[1, 2], [3, 4]], 2),
]
for image, iso in cases:
    mine, library = my_threshold(image, iso), threshold(image, iso)
    print(np.asarray(image).dtype, "at", iso, "->", mine.astype(int).tolist())
    assert np.array_equal(mine, library)
    assert np.array_equal(my_outside_mask(image, iso), outside_mask(image, iso))

# The points of the exercise, spelled out.
assert my_threshold(cases[2][0], 0.09995)[0, 0]  # float16 0.1 is above 0.09995
assert my_outside_mask(cases[3][0], 1.0)[0, 0] == 1  # NaN is outside
assert not my_threshold(cases[4][0], 2)[0, 1]  # a value equal to iso is outside
print("my_threshold and my_outside_mask agree with the library")
