"""Independent geometry for the tests: nothing here calls the library.

Seeded smooth test fields, generic plane geometry (shoelace area, winding
numbers, segment crossings, cyclic comparison of rings) and a slow,
cell-by-cell re-derivation of what marching squares must produce (corner
inside tests, crossing positions, saddle decisions from the bilinear
interpolant, the area of the inside region of every cell).  Everything is
written with plain Python loops or exact rational arithmetic where that
keeps it obviously right; the images the tests feed it are small.

Conventions are the project's: points are (x, y) = (column, row), pixel
centres at integer coordinates, inside means value > iso (strictly), NaN is
outside, outer rings have positive shoelace area.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from scipy.ndimage import gaussian_filter

# ----------------------------------------------------------------------------
# test data
# ----------------------------------------------------------------------------


def make_smooth_field(shape, seed, sigma=1.5):
    """Gaussian-filtered seeded noise, scaled to unit standard deviation.

    The values are continuous, so no pixel is exactly at a typical iso value
    and no saddle is an exact tie: the data on which independent
    implementations must agree to rounding.
    """
    rng = np.random.default_rng(seed)
    field = gaussian_filter(rng.standard_normal(shape), sigma, mode="reflect")
    return field / (field.std() or 1.0)


# ----------------------------------------------------------------------------
# plane geometry
# ----------------------------------------------------------------------------


def shoelace(ring) -> float:
    """Signed area of a closed polygon given without its closing point."""
    ring = np.asarray(ring, dtype=np.float64).reshape(-1, 2)
    if len(ring) < 3:
        return 0.0
    total = 0.0
    for k in range(len(ring)):
        x0, y0 = ring[k]
        x1, y1 = ring[(k + 1) % len(ring)]
        total += x0 * y1 - x1 * y0
    return 0.5 * total


def ring_segments(rings, closed=None) -> np.ndarray:
    """All edges of the rings as an (E, 2, 2) array of (start, end) points.

    Closed rings get their closing edge; open chains (``closed[k]`` False) do
    not.
    """
    segments = []
    for k, ring in enumerate(rings):
        ring = np.asarray(ring, dtype=np.float64)
        is_closed = True if closed is None else bool(closed[k])
        count = len(ring) if is_closed else len(ring) - 1
        for i in range(max(count, 0)):
            segments.append((ring[i], ring[(i + 1) % len(ring)]))
    if not segments:
        return np.zeros((0, 2, 2))
    return np.asarray(segments, dtype=np.float64)


def winding_numbers(rings, points) -> np.ndarray:
    """Winding number of all closed `rings` together around each point.

    Counts the signed crossings of a ray from the point towards +x: an edge
    going up (in y) with the point strictly on its left adds one, an edge
    going down with the point strictly on its right subtracts one.  Points
    on an edge get an arbitrary value; callers exclude them with
    :func:`distance_to_segments`.
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    segments = ring_segments(rings)
    if len(segments) == 0:
        return np.zeros(len(points), dtype=np.int64)
    px, py = points[:, 0][:, None], points[:, 1][:, None]
    x0, y0 = segments[:, 0, 0][None, :], segments[:, 0, 1][None, :]
    x1, y1 = segments[:, 1, 0][None, :], segments[:, 1, 1][None, :]
    side = (x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)  # > 0: point on the left
    upward = (y0 <= py) & (y1 > py) & (side > 0)
    downward = (y0 > py) & (y1 <= py) & (side < 0)
    return upward.sum(axis=1) - downward.sum(axis=1)


def distance_to_segments(points, segments) -> np.ndarray:
    """Distance from each point to the nearest of the segments."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    segments = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 2)
    if len(segments) == 0:
        return np.full(len(points), np.inf)
    a = segments[None, :, 0, :]
    b = segments[None, :, 1, :]
    p = points[:, None, :]
    ab = b - a
    length2 = np.sum(ab * ab, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(length2 > 0, np.sum((p - a) * ab, axis=-1) / length2, 0.0)
    t = np.clip(t, 0.0, 1.0)
    nearest = a + t[..., None] * ab
    return np.sqrt(np.sum((p - nearest) ** 2, axis=-1)).min(axis=1)


def proper_crossings(segments, tol: float = 1e-12) -> list[tuple[int, int]]:
    """Pairs of segments whose interiors cross transversally.

    Two segments cross properly when each one's end points lie strictly on
    opposite sides of the other's line.  Touching at an end point, or
    overlapping collinearly, is not a proper crossing.  Orientation values
    within `tol` (relative to the segment lengths) of zero count as "on the
    line", so rounding never produces a false alarm.
    """
    s = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 2)
    n = len(s)
    if n < 2:
        return []
    i, j = np.triu_indices(n, k=1)
    p, p2 = s[i, 0], s[i, 1]
    q, q2 = s[j, 0], s[j, 1]

    def orient(a, b, c):
        return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])

    scale = (np.abs(s).max() + 1.0) ** 2 * tol
    o1, o2 = orient(p, p2, q), orient(p, p2, q2)
    o3, o4 = orient(q, q2, p), orient(q, q2, p2)
    cross = (((o1 > scale) & (o2 < -scale)) | ((o1 < -scale) & (o2 > scale))) & (
        ((o3 > scale) & (o4 < -scale)) | ((o3 < -scale) & (o4 > scale))
    )
    return [(int(a), int(b)) for a, b in zip(i[cross], j[cross], strict=True)]


def same_cycle(a, b, *, allow_reverse: bool = False, atol: float = 1e-9) -> bool:
    """Whether two rings (no closing point) are the same cyclic sequence."""
    a = np.asarray(a, dtype=np.float64).reshape(-1, 2)
    b = np.asarray(b, dtype=np.float64).reshape(-1, 2)
    if a.shape != b.shape:
        return False
    if len(a) == 0:
        return True
    candidates = [b, b[::-1]] if allow_reverse else [b]
    for cand in candidates:
        for shift in np.flatnonzero(np.all(np.abs(cand - a[0]) <= atol, axis=1)):
            if np.allclose(np.roll(cand, -shift, axis=0), a, rtol=0, atol=atol):
                return True
    return False


# ----------------------------------------------------------------------------
# marching squares re-derived one cell at a time
# ----------------------------------------------------------------------------

#: Cell corners relative to the cell's upper-left pixel, as (row, col), and
#: their case weights (a corner adds its weight when it is outside).
CORNERS = {"A": (1, 0, 1), "B": (1, 1, 2), "C": (0, 1, 4), "D": (0, 0, 8)}
#: Corner order around the cell with positive orientation in (x, y).
POSITIVE_WALK = ("D", "C", "B", "A")


def is_inside(value, iso) -> bool:
    """value > iso; NaN (and masked, passed as NaN) is outside."""
    value = float(value)
    return not math.isnan(value) and value > float(iso)


def crossing_fraction(value_out, value_in, iso, interpolate=True) -> float:
    """Where the iso line crosses a grid edge, measured from its outside end.

    The documented rules, written out case by case: a NaN outside end puts
    the vertex on the inside pixel (1); without interpolation the vertex is
    the midpoint; an outside end exactly at iso gives 0; an outside end at
    -inf gives 1 (0.5 against +inf); an inside end at +inf gives 0; else
    linear interpolation.
    """
    vo, vi, iso = float(value_out), float(value_in), float(iso)
    if math.isnan(vo):
        return 1.0
    if not interpolate:
        return 0.5
    if vo == iso:
        return 0.0
    if vo == -math.inf:
        return 0.5 if vi == math.inf else 1.0
    if vi == math.inf:
        return 0.0
    return (iso - vo) / (vi - vo)


def crossing_point(p_out, p_in, value_out, value_in, iso, interpolate=True):
    """The vertex on the grid edge from pixel `p_out` to `p_in`, both (x, y)."""
    t = crossing_fraction(value_out, value_in, iso, interpolate)
    return (p_out[0] + t * (p_in[0] - p_out[0]), p_out[1] + t * (p_in[1] - p_out[1]))


def bilinear_saddle_value(d, c, a, b) -> float:
    """Value at the saddle point of the bilinear interpolant of one cell.

    With f(u, v) = d (1-u)(1-v) + c u (1-v) + a (1-u) v + b u v on the unit
    square (u along columns, v along rows, D upper left), the gradient
    vanishes where f = (d b - c a) / (d + b - c - a).
    """
    return (d * b - c * a) / (d + b - c - a)


def saddle_joined(values, iso, rule, margin: float = 1e-9):
    """Expected decision for a saddle cell, or None when it is not determined.

    `values` maps corner names to values.  NaN anywhere: separate (False).
    "mean" and "asymptotic" are decided in exact rational arithmetic; when a
    corner is infinite, or the decision is within `margin` (relative) of a
    tie, the float computation of any implementation may legitimately differ
    and None is returned.
    """
    vals = {k: float(v) for k, v in values.items()}
    if any(math.isnan(v) for v in vals.values()):
        return False
    if rule == "separate":
        return False
    if rule == "join":
        return True
    if any(math.isinf(v) for v in vals.values()) or math.isinf(iso):
        return None
    exact = {k: Fraction(v) for k, v in vals.items()}
    level = Fraction(float(iso))
    scale = sum(abs(v) for v in vals.values()) + abs(float(iso)) + 1.0
    if rule == "mean":
        excess = sum(exact.values()) / 4 - level
    elif rule == "asymptotic":
        d, c, a, b = exact["D"], exact["C"], exact["A"], exact["B"]
        excess = (d * b - c * a) / (d + b - c - a) - level
        scale = scale * scale
    else:
        raise ValueError(rule)
    if excess == 0:
        return False  # strict comparison: a tie is not above iso
    if abs(float(excess)) <= margin * scale:
        return None
    return excess > 0


def slow_cases(image, iso) -> np.ndarray:
    """Case number of every cell, one cell at a time."""
    image = np.asarray(image, dtype=np.float64)
    height, width = image.shape
    cases = np.zeros((max(height - 1, 0), max(width - 1, 0)), dtype=np.uint8)
    for r in range(height - 1):
        for c in range(width - 1):
            case = 0
            for dr, dc, weight in CORNERS.values():
                if not is_inside(image[r + dr, c + dc], iso):
                    case += weight
            cases[r, c] = case
    return cases


def cell_inside_area(image, iso, r, c, rule="mean", interpolate=True):
    """Area of the inside region within cell (r, c), or None if undetermined.

    The inside region of one cell is bounded by the cell sides between
    inside corners and by the contour's straight pieces between crossings.
    Walking the four corners with positive orientation and emitting every
    inside corner and every crossing gives it directly for the non-saddle
    cases (and the joined saddle); a separate saddle is two triangles, one
    per inside corner.
    """
    image = np.asarray(image, dtype=np.float64)
    pos = {k: (c + dc, r + dr) for k, (dr, dc, _) in CORNERS.items()}  # (x, y)
    val = {k: image[r + dr, c + dc] for k, (dr, dc, _) in CORNERS.items()}
    ins = {k: is_inside(v, iso) for k, v in val.items()}
    count = sum(ins.values())
    if count == 0:
        return 0.0

    def crossing(k_in, k_out):
        return crossing_point(pos[k_out], pos[k_in], val[k_out], val[k_in], iso, interpolate)

    walk = POSITIVE_WALK
    saddle = count == 2 and ins["A"] == ins["C"]
    joined = True
    if saddle:
        joined = saddle_joined(val, iso, rule)
        if joined is None:
            return None
    if joined:
        polygon = []
        for i, k in enumerate(walk):
            nxt = walk[(i + 1) % 4]
            if ins[k]:
                polygon.append(pos[k])
            if ins[k] != ins[nxt]:
                polygon.append(crossing(k, nxt) if ins[k] else crossing(nxt, k))
        return shoelace(polygon)
    total = 0.0
    for i, k in enumerate(walk):
        if ins[k]:
            before, after = walk[(i - 1) % 4], walk[(i + 1) % 4]
            total += shoelace([crossing(k, before), pos[k], crossing(k, after)])
    return total


def inside_area(image, iso, rule="mean", interpolate=True):
    """Total area of the inside region (sum over cells), or None if undetermined."""
    image = np.asarray(image, dtype=np.float64)
    height, width = image.shape
    total = 0.0
    for r in range(height - 1):
        for c in range(width - 1):
            area = cell_inside_area(image, iso, r, c, rule, interpolate)
            if area is None:
                return None
            total += area
    return total
