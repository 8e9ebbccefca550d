"""Notebook 11, exercise: is the accuracy the method's or the implementation's?

Contour the sampled circle with scikit-image's find_contours at several
resolutions, measure its line with circle_errors, fit the order of
convergence and compare with this library.  Run from notebooks/:
``python solutions/11-skimage-accuracy.py``.
"""

from types import SimpleNamespace

import numpy as np
from skimage import measure

from marching_squares import marching_squares
from marching_squares.accuracy import circle_errors, convergence_order, sampled_circle

sizes = np.array([12, 16, 24, 32, 48, 64, 96, 128, 192, 256])
theirs, ours = [], []
for n in sizes:
    circle = sampled_circle(n)
    lines = measure.find_contours(circle.image, circle.iso)
    assert len(lines) == 1, f"expected one line at n = {n}, got {len(lines)}"
    line = lines[0]
    assert np.array_equal(line[0], line[-1])  # closed: the first point is repeated
    xy = line[:-1, ::-1]  # drop the repeated point; (row, column) -> (x, y)
    polygon = SimpleNamespace(vertices=xy, offsets=np.array([0, len(xy)]), closed=np.array([True]))
    theirs.append(circle_errors(polygon, circle.centre, circle.radius))
    ours.append(
        circle_errors(marching_squares(circle.image, circle.iso), circle.centre, circle.radius)
    )

radius = 0.35 * (sizes - 1)
their_distance = np.array([e.max_vertex_distance for e in theirs]) / radius
our_distance = np.array([e.max_vertex_distance for e in ours]) / radius
their_area = np.array([e.area_error for e in theirs])
our_area = np.array([e.area_error for e in ours])
distance_fit = convergence_order(sizes, their_distance)
area_fit = convergence_order(sizes, their_area)
print(f"scikit-image: distance order {distance_fit.order:.2f}, area order {area_fit.order:.2f}")
print(
    "largest relative difference from the library's errors:",
    f"{np.max(np.abs(their_distance / our_distance - 1)):.1e} (distance),",
    f"{np.max(np.abs(their_area / our_area - 1)):.1e} (area)",
)

# Same method, same accuracy: scikit-image interpolates linearly along the grid
# edges too, so it finds the same vertices (its line just starts elsewhere and
# repeats its first point), and converges at second order like the library.
assert 1.8 < distance_fit.order < 2.2 and 1.8 < area_fit.order < 2.2
assert np.allclose(their_distance, our_distance, rtol=1e-9, atol=0)
assert np.allclose(their_area, our_area, rtol=1e-9, atol=0)
assert all(e.area > 0 for e in theirs)  # also counter-clockwise in (x, y): positive area
