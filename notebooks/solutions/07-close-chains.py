"""Exercise 07: close the open chains yourself, by walking along the border.

With ``pad=False`` every outline that reaches the border is an open chain
that starts and ends on the border.  The inside lies on the left of every
chain, and the image rectangle, walked in the direction of positive signed
area, (0, 0) -> (W-1, 0) -> (W-1, H-1) -> (0, H-1), also has the image on
its left.  So from the end of a chain we walk along the border in that
direction until we meet the start of the next chain, add the image corners
that we pass, and continue with that chain, until we are back at the chain
we started from.
"""

import numpy as np

from marching_squares import marching_squares
from marching_squares.samples import BORDER_SHAPES_ISO, border_shapes

image = border_shapes()
height, width = image.shape
chains = marching_squares(image, BORDER_SHAPES_ISO, pad=False)


def perimeter_position(point):
    """Distance along the border from (0, 0), walking (0, 0) -> (W-1, 0) -> ..."""
    x, y = point
    right, bottom = width - 1, height - 1
    if y == 0:
        return x
    if x == right:
        return right + y
    if y == bottom:
        return right + bottom + (right - x)
    return 2 * right + bottom + (bottom - y)  # x == 0


perimeter = 2 * (width - 1) + 2 * (height - 1)
# The image corners with their perimeter positions.
corners = np.array([[0, 0], [width - 1, 0], [width - 1, height - 1], [0, height - 1]], float)
corner_positions = np.array([perimeter_position(p) for p in corners])

open_ids = [k for k in range(len(chains)) if not chains.closed[k]]
starts = {k: perimeter_position(chains[k][0]) for k in open_ids}

rings = [chains[k] for k in range(len(chains)) if chains.closed[k]]
unused = set(open_ids)
while unused:
    first = min(unused)
    pieces, k = [], first
    while True:
        unused.discard(k)
        pieces.append(chains[k])
        end = perimeter_position(chains[k][-1])
        # The next chain start ahead of this end, going round the border.
        ahead = {j: (s - end) % perimeter for j, s in starts.items()}
        following = min(ahead, key=ahead.get)
        # The corners passed on the way, in order.
        passed = (corner_positions - end) % perimeter
        on_the_way = np.flatnonzero((passed > 0) & (passed < ahead[following]))
        pieces.append(corners[on_the_way[np.argsort(passed[on_the_way])]])
        k = following
        if k == first:
            break
    rings.append(np.vstack(pieces))


def shoelace(ring):
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


my_areas = sorted(shoelace(ring) for ring in rings)
padded = marching_squares(image, BORDER_SHAPES_ISO, pad=True)
library_areas = sorted(padded.signed_areas())
print(f"{len(chains)} chains ({len(open_ids)} open) closed into {len(rings)} rings")
print("areas by hand:  ", np.round(my_areas, 2))
print("areas, pad=True:", np.round(library_areas, 2))

assert len(rings) == len(padded)
assert np.allclose(my_areas, library_areas)
assert all(area > 0 for area in my_areas)  # every shape touching the border is an outer ring
