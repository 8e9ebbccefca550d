# Exercise of notebook 10: shapes minus holes is the Euler number of the image.
#
# Every ring of even depth is an outer boundary (one shape), every ring of odd
# depth a hole, so the Euler number is (number of even depths) - (number of odd
# depths).  scikit-image computes it from the pixels alone, by counting 2 x 2
# pixel patterns: an independent check.
#
# The saddle rule decides whether two ink pixels that touch only at a corner
# belong to one shape: "separate" keeps them apart (the ink is 4-connected,
# skimage's connectivity=1), "join" merges them (8-connected, connectivity=2).
import numpy as np
from scipy.ndimage import gaussian_filter
from skimage.measure import euler_number

from marching_squares import marching_squares
from marching_squares.samples import gallery_drawing


def euler_from_rings(contours):
    """Shapes minus holes, from the depths of the rings."""
    odd = np.count_nonzero(contours.depth % 2)
    return (len(contours) - odd) - odd


drawing = gallery_drawing()
print("blur  iso   separate (skimage 4)   join (skimage 8)")
for blur in (0.0, 1.0, 2.0):
    field = gaussian_filter(drawing, blur) if blur else drawing
    for iso in (0.3, 0.5, 0.7):
        row = []
        for saddle, connectivity in (("separate", 1), ("join", 2)):
            ours = euler_from_rings(marching_squares(field, iso, saddle=saddle))
            theirs = euler_number(field > iso, connectivity=connectivity)
            assert ours == theirs, (blur, iso, saddle, ours, theirs)
            row.append(f"{ours:4d} ({theirs:4d})")
        print(f"{blur:4.1f}  {iso:.1f}  {row[0]:>18}   {row[1]:>14}")

# On the sharp drawing the rules differ a lot: the diagonal line of pixels and
# the checkerboard touch only at corners.  "separate" counts every pixel of
# them as a shape of its own, "join" makes one shape of each (and the
# checkerboard's corner contacts enclose no hole).
separate = euler_from_rings(marching_squares(drawing, 0.5, saddle="separate"))
join = euler_from_rings(marching_squares(drawing, 0.5, saddle="join"))
print(f"sharp drawing at iso 0.5: separate {separate}, join {join}")
assert separate > join
