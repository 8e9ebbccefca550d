"""Exercise 09: at which iso value do two metaballs merge?

Two balls of radius rho at distance D.  On the segment between them the
field U = rho**2 / r1**2 + rho**2 / r2**2 is smallest at the midpoint, where
it is 2 rho**2 / (D / 2)**2 = 8 rho**2 / D**2; across the segment the field
is largest there.  The midpoint is the saddle point of U, so the two blobs
are one shape for iso below 8 rho**2 / D**2 and two shapes above it.

With the midpoint on a pixel centre, the sampled field shows the same
threshold, and a bisection on the number of blobs finds it.
"""

from marching_squares import marching_squares
from marching_squares.metaballs import metaball_field
from marching_squares.tutorial import count_blobs

rho, distance = 5.0, 20.0
shape = (48, 64)
centres = [[20.0, 24.0], [20.0 + distance, 24.0]]  # midpoint (30, 24) is a pixel centre
field = metaball_field(centres, shape, radius=rho)
predicted = 8 * rho**2 / distance**2


def blobs(iso):
    return count_blobs(marching_squares(field, iso))


low, high = 0.1, 2.0  # one blob at low, two at high
assert blobs(low) == 1 and blobs(high) == 2
for _ in range(40):
    middle = 0.5 * (low + high)
    if blobs(middle) == 1:
        low = middle
    else:
        high = middle

print(f"predicted merge iso 8 rho^2 / D^2 = {predicted:.6f}")
print(f"bisection on the blob count:      {0.5 * (low + high):.6f}")
assert abs(0.5 * (low + high) - predicted) < 1e-6
assert blobs(predicted - 0.01) == 1 and blobs(predicted + 0.01) == 2
