# Solution: from two neighbouring pixels to their grid edge id, without a loop.
import numpy as np

from marching_squares import marching_squares
from marching_squares.reference.vertex_ids import cell_side_edge
from marching_squares.samples import WORKED_EXAMPLE_ISO, worked_example


def edge_id_from_pixels(first, second, shape):
    """Grid edge ids of pairs of neighbouring pixels given by flat index, in any order."""
    height, width = shape
    low = np.minimum(first, second)
    high = np.maximum(first, second)
    row, col = np.divmod(low, width)
    horizontal = (high - low == 1) & (col < width - 1)  # not across the end of a row
    vertical = high - low == width
    if np.any(~(horizontal | vertical) | (low < 0) | (high >= height * width)):
        raise ValueError(f"not all pairs are neighbours in a {height} x {width} grid")
    return np.where(horizontal, row * (width - 1) + col, height * (width - 1) + row * width + col)


# 1. Every side of every cell of a 5 x 8 grid, against cell_side_edge.
shape = (5, 8)
height, width = shape
rows, cols = np.mgrid[: height - 1, : width - 1]
corners = {  # flat index of the corners A, B, C, D of every cell
    "A": (rows + 1) * width + cols,
    "B": (rows + 1) * width + cols + 1,
    "C": rows * width + cols + 1,
    "D": rows * width + cols,
}
sides = [("A", "B"), ("B", "C"), ("C", "D"), ("D", "A")]  # bottom, right, top, left
for side, (p, q) in enumerate(sides):
    mine = edge_id_from_pixels(corners[p], corners[q], shape)
    assert np.array_equal(mine, cell_side_edge(rows, cols, side, shape))
    assert np.array_equal(mine, edge_id_from_pixels(corners[q], corners[p], shape))

# 2. The library's vertex pixels of the worked example: one distinct id per vertex.
contours = marching_squares(worked_example(), WORKED_EXAMPLE_ISO)
ids = edge_id_from_pixels(contours.vertex_pixels[:, 0], contours.vertex_pixels[:, 1], (6, 7))
assert len(np.unique(ids)) == len(contours.vertices)

# 3. Pixels that are not neighbours are refused, also across the end of a row.
for bad in [(7, 8), (0, 2), (0, 9), (3, 3)]:
    try:
        edge_id_from_pixels(np.array([bad[0]]), np.array([bad[1]]), shape)
    except ValueError:
        pass
    else:
        raise AssertionError(f"{bad} should have been refused")
print("edge ids of the worked example's vertices:", ids.tolist())
