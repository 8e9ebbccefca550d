"""Notebook 00, exercise: the rings of an annulus and their areas."""

import numpy as np

from marching_squares import marching_squares

size, outer, inner = 101, 40.0, 15.0
yy, xx = np.mgrid[:size, :size]
distance = np.hypot(xx - 50, yy - 50)
# Positive between the two circles, zero on them, negative elsewhere; it
# changes linearly with the distance, so interpolation finds the circles well.
field = np.minimum(outer - distance, distance - inner)

contours = marching_squares(field, 0.0)
areas = contours.signed_areas()
print("rings:", len(contours))
print("signed areas:", areas.round(1))
print(f"pi * 40^2 = {np.pi * outer**2:.1f}, pi * 15^2 = {np.pi * inner**2:.1f}")

# Prediction: two rings, the outer boundary (positive area) and the hole
# (negative area).  The polygons are inscribed in the circles, so their
# areas are a little smaller than the circles'.
assert len(contours) == 2
assert (areas > 0).sum() == 1 and (areas < 0).sum() == 1
assert np.isclose(areas[areas > 0][0], np.pi * outer**2, rtol=0.01)
assert np.isclose(areas[areas < 0][0], -np.pi * inner**2, rtol=0.01)
assert areas[areas > 0][0] < np.pi * outer**2
