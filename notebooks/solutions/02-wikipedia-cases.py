"""Notebook 02, exercise: Wikipedia's case numbers are 15 minus ours."""

import numpy as np

from marching_squares.reference.cells import cell_cases
from marching_squares.reference.threshold import threshold
from marching_squares.samples import WORKED_EXAMPLE_ISO, worked_example


def wikipedia_cases(inside):
    """Case numbers counting the *inside* corners: upper left 8, upper right 4,
    lower right 2, lower left 1."""
    bits = np.asarray(inside, dtype=np.uint8)
    return (
        8 * bits[:-1, :-1]  # upper left (our D)
        + 4 * bits[:-1, 1:]  # upper right (our C)
        + 2 * bits[1:, 1:]  # lower right (our B)
        + 1 * bits[1:, :-1]  # lower left (our A)
    )


inside = threshold(worked_example(), WORKED_EXAMPLE_ISO)
wiki = wikipedia_cases(inside)
print("Wikipedia's numbers for the worked example:")
print(wiki)
assert np.array_equal(wiki, 15 - cell_cases(inside))

# The same on a random image, where all 16 cases occur.
rng = np.random.default_rng(0)
noise = rng.random((40, 50))
random_inside = threshold(noise, 0.5)
assert np.array_equal(wikipedia_cases(random_inside), 15 - cell_cases(random_inside))
assert len(np.unique(cell_cases(random_inside))) == 16
print("wikipedia = 15 - ours, on the worked example and on a random 40 x 50 image")
