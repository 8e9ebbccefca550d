"""Ring hierarchy: Contours.parents, .depth, .holes_of(), .shapes().

Oracles, none of which uses the library's hierarchy code:

* nested shapes built so that every ring's parent and depth are known;
* shapely containment (winding numbers) on smooth random fields, where no
  two rings touch;
* the pixel topology on quantized fields, where rings touch at pixel centres
  all the time: the connected components of the inside and outside pixels
  (4-neighbours, plus the diagonal that the saddle rule joins) form a tree
  rooted at the outside around the image, and every ring is an edge of that
  tree.  A ring's parent is the tree edge above it, its depth the depth of
  its upper end.
"""

from __future__ import annotations

import collections

import numpy as np
import pytest
from geometry import make_smooth_field, saddle_joined, shoelace, winding_numbers
from scipy.ndimage import label

from marching_squares import marching_squares
from marching_squares.hierarchy import holes_of, ring_hierarchy, shape_groups, shape_index, shapes

SADDLE_RULES = ("separate", "join", "mean", "asymptotic")

# ----------------------------------------------------------------------------
# oracles
# ----------------------------------------------------------------------------


def containment_parents(contours):
    """Nearest enclosing ring by brute force: O(R^2) winding numbers.

    Each ring is represented by the midpoint of its first edge; the smallest
    ring (by absolute area) whose winding number there is non-zero is its
    parent.
    """
    rings = contours.rings()
    areas = np.abs([shoelace(r) for r in rings])
    parents = []
    for k, ring in enumerate(rings):
        point = 0.5 * (ring[0] + ring[1])
        enclosing = [
            j for j in range(len(rings)) if j != k and winding_numbers([rings[j]], [point])[0] != 0
        ]
        parents.append(min(enclosing, key=lambda j: areas[j]) if enclosing else -1)
    return np.array(parents, dtype=np.int64)


def topology_oracle(image, iso, rule):
    """Expected (parents, depth) from the pixel topology, or None if undecided.

    Components: inside pixels (value > iso) and outside pixels (the rest,
    NaN included, and a padding ring of outside all round) joined through
    4-neighbours; in each saddle cell the inside diagonal is joined if the
    saddle rule joins it, else the outside diagonal.  Each ring separates the
    component of the inside pixel and the component of the outside pixel of
    its vertices (``vertex_pixels``; a border vertex names the padding).
    """
    values = np.asarray(image, dtype=np.float64)
    height, width = values.shape
    inside = np.zeros((height + 2, width + 2), dtype=bool)
    with np.errstate(invalid="ignore"):
        inside[1:-1, 1:-1] = values > iso
    parent = list(range(inside.size))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    def union(a, b):
        parent[find(a)] = find(b)

    flat = np.arange(inside.size).reshape(inside.shape)
    for status in (True, False):
        labels, _ = label(inside == status)  # 4-connectivity
        for lab in np.unique(labels[labels > 0]):
            members = flat[labels == lab]
            for m in members[1:]:
                union(int(m), int(members[0]))
    for r in range(height - 1):
        for c in range(width - 1):
            d, cc, a, b = (
                inside[r + 1, c + 1],
                inside[r + 1, c + 2],
                inside[r + 2, c + 1],
                inside[r + 2, c + 2],
            )
            if d == b and cc == a and d != cc:
                corners = {
                    "D": values[r, c],
                    "C": values[r, c + 1],
                    "A": values[r + 1, c],
                    "B": values[r + 1, c + 1],
                }
                joined = saddle_joined(corners, iso, rule)
                if joined is None:
                    return None
                main_diagonal = (flat[r + 1, c + 1], flat[r + 2, c + 2])  # D, B
                other_diagonal = (flat[r + 1, c + 2], flat[r + 2, c + 1])  # C, A
                inside_diagonal = main_diagonal if d else other_diagonal
                outside_diagonal = other_diagonal if d else main_diagonal
                union(*map(int, inside_diagonal if joined else outside_diagonal))
    comp = np.array([find(i) for i in range(inside.size)]).reshape(inside.shape)
    adjacency = collections.defaultdict(set)
    for axis in (0, 1):
        a = comp[:, :-1] if axis else comp[:-1, :]
        b = comp[:, 1:] if axis else comp[1:, :]
        differ = (inside[:, :-1] != inside[:, 1:]) if axis else (inside[:-1, :] != inside[1:, :])
        for x, y in zip(a[differ], b[differ], strict=True):
            adjacency[x].add(y)
            adjacency[y].add(x)
    root = comp[0, 0]
    level, up, queue = {root: 0}, {root: None}, collections.deque([root])
    while queue:
        u = queue.popleft()
        for w in adjacency[u]:
            if w not in level:
                level[w], up[w] = level[u] + 1, u
                queue.append(w)

    contours = marching_squares(values, iso, saddle=rule)

    def component(pixel):
        r, c = divmod(int(pixel), width)
        return comp[r + 1, c + 1], inside[r + 1, c + 1]

    ends = []
    for k in range(len(contours)):
        pixels = contours.vertex_pixels[contours.offsets[k] : contours.offsets[k + 1]]
        comp_in, comp_out = None, root
        for p, q in pixels:
            (cp, ip), (cq, iq) = component(p), component(q)
            comp_in = cp if ip else cq if iq else comp_in
            if p != q:
                comp_out = cq if ip else cp
        ends.append((comp_in, comp_out))
    ring_of = {edge: k for k, edge in enumerate(ends)}
    assert len(ring_of) == len(ends), "two rings bound the same pair of components"
    parents, depth = [], []
    for comp_in, comp_out in ends:
        upper = comp_in if level[comp_in] < level[comp_out] else comp_out
        depth.append(level[upper])
        if up[upper] is None:
            parents.append(-1)
        else:
            edge = (upper, up[upper]) if upper == comp_in else (up[upper], upper)
            parents.append(ring_of[edge])
    return contours, np.array(parents, np.int64), np.array(depth, np.int64)


def towers_image():
    """Towers of nested square frames side by side, some on the border.

    Returns the image and, per tower, the (x0, y0, x1, y1) pixel boxes of its
    frames from the outside in: frame k of a tower is ring depth k.
    """
    image = np.zeros((40, 110))
    towers = []
    specs = [  # (top, left, size, levels)
        (4, 3, 31, 4),  # free standing, depth 0..3
        (0, 38, 27, 3),  # touching the top border
        (13, 70, 27, 2),  # touching the bottom border
        (5, 99, 11, 2),  # touching the right border
        (30, 40, 9, 1),  # a lone square
    ]
    for top, left, size, levels in specs:
        boxes = []
        for k in range(levels):
            t, l, s = top + 3 * k, left + 3 * k, size - 6 * k
            image[t : t + s, l : l + s] = 1.0 if k % 2 == 0 else 0.0
            boxes.append((l, t, l + s - 1, t + s - 1))
        towers.append(boxes)
    return image, towers


# ----------------------------------------------------------------------------
# tests
# ----------------------------------------------------------------------------


def test_towers_side_by_side_and_on_the_border():
    image, towers = towers_image()
    contours = marching_squares(image, 0.5)
    parents, depth = contours.parents, contours.depth
    # Identify every ring by the frame whose box its bounding box matches.
    found = {}
    for k, ring in enumerate(contours.rings()):
        lo, hi = ring.min(axis=0), ring.max(axis=0)
        for t, boxes in enumerate(towers):
            for level, (x0, y0, x1, y1) in enumerate(boxes):
                # A ring around frame (x0..x1, y0..y1) lies within half a pixel
                # of it (the outer ring outside, a hole ring inside the frame).
                outer_fit = np.all(np.abs(lo - (x0, y0)) <= 0.5) and np.all(
                    np.abs(hi - (x1, y1)) <= 0.5
                )
                if outer_fit:
                    found[(t, level)] = k
    expected_count = sum(len(b) for b in towers)
    assert len(contours) == expected_count
    assert len(found) == expected_count
    for (t, level), k in found.items():
        assert depth[k] == level
        assert parents[k] == (found[(t, level - 1)] if level else -1)
        assert (contours.signed_areas()[k] > 0) == (level % 2 == 0)


def test_documented_example():
    image = np.zeros((7, 7))
    image[1:6, 1:6] = 1
    image[2:5, 2:5] = 0
    image[3, 3] = 1
    contours = marching_squares(image, 0.5)
    assert contours.parents.tolist() == [-1, 0, 1]
    assert contours.depth.tolist() == [0, 1, 2]
    assert contours.holes_of(0).tolist() == [1]
    assert contours.holes_of(2).tolist() == []
    assert [(o, h.tolist()) for o, h in contours.shapes()] == [(0, [1]), (2, [])]
    with pytest.raises(ValueError, match="ring 1 is a hole"):
        contours.holes_of(1)
    with pytest.raises(IndexError, match="out of range"):
        contours.holes_of(3)


@pytest.mark.parametrize("saddle_rule", SADDLE_RULES)
@pytest.mark.parametrize("seed", range(6))
def test_against_containment_on_smooth_fields(seed, saddle_rule):
    # Concentric waves roughened by noise: deep nesting and many saddles.
    yy, xx = np.mgrid[:36, :44]
    waves = np.cos(np.hypot(xx - 20.3, yy - 17.6) / 2.2)
    field = waves + 0.6 * make_smooth_field((36, 44), seed, sigma=1.0)
    contours = marching_squares(field, 0.2 * (seed % 3 - 1), saddle=saddle_rule)
    assert len(contours) > 5 and contours.depth.max() >= 1
    np.testing.assert_array_equal(contours.parents, containment_parents(contours))


@pytest.mark.parametrize("seed", range(40))
def test_against_pixel_topology_on_quantized_fields(seed):
    """Values exactly at iso and missing pixels make rings touch everywhere."""
    rng = np.random.default_rng(seed)
    shape = tuple(int(n) for n in rng.integers(3, 13, 2))
    image = rng.integers(0, 4, shape).astype(float)
    if seed % 2:
        image[rng.random(shape) < 0.15] = np.nan
    iso = float(rng.integers(0, 3))
    for rule in SADDLE_RULES:
        oracle = topology_oracle(image, iso, rule)
        if oracle is None:
            continue
        contours, parents, depth = oracle
        np.testing.assert_array_equal(contours.parents, parents, err_msg=rule)
        np.testing.assert_array_equal(contours.depth, depth, err_msg=rule)


@pytest.mark.parametrize("saddle_rule", SADDLE_RULES)
@pytest.mark.parametrize("seed", range(8))
def test_invariants(seed, saddle_rule):
    rng = np.random.default_rng(100 + seed)
    image = rng.integers(0, 3, (25, 30)).astype(float)
    contours = marching_squares(image, 1.0, saddle=saddle_rule, interpolate=bool(seed % 2))
    parents, depth = contours.parents, contours.depth
    areas = contours.signed_areas()
    has_parent = parents >= 0
    assert np.all(depth[has_parent] == depth[parents[has_parent]] + 1)
    assert np.all(depth[~has_parent] == 0)
    nonzero = areas != 0
    assert np.all((depth[nonzero] % 2 == 0) == (areas[nonzero] > 0))
    # Every ring is in exactly one shape; the shapes' areas add up.
    listed = []
    for outer, holes in contours.shapes():
        assert depth[outer] % 2 == 0
        assert np.all(parents[holes] == outer)
        listed += [outer, *holes.tolist()]
    assert sorted(listed) == list(range(len(contours)))
    outers, shape = shape_index(parents, depth)
    assert np.all(np.isin(outers, np.flatnonzero(depth % 2 == 0)))
    assert np.all(outers[shape] == np.where(depth % 2 == 0, np.arange(len(depth)), parents))


def test_many_rings_nest_correctly():
    """A block pattern with 3 rings per block: 21,675 rings, depths 0, 1, 2."""
    block = np.zeros((7, 7))
    block[1:6, 1:6] = 1
    block[2:5, 2:5] = 0
    block[3, 3] = 1
    image = np.tile(block, (85, 85))
    contours = marching_squares(image, 0.5)
    assert len(contours) == 3 * 85 * 85
    parents, depth = contours.parents, contours.depth
    assert np.bincount(depth).tolist() == [85 * 85] * 3
    # Parent and child lie in the same block.
    centre = np.array([ring.mean(axis=0) for ring in contours.rings()])
    block_of = np.floor(centre / 7).astype(int)
    child = np.flatnonzero(parents >= 0)
    np.testing.assert_array_equal(block_of[child], block_of[parents[child]])


def test_open_chains_are_refused():
    image = np.zeros((6, 6))
    image[:3, :3] = 1
    image[4, 4] = 1
    open_result = marching_squares(image, 0.5, pad=False)
    with pytest.raises(ValueError, match="open chains"):
        _ = open_result.parents
    with pytest.raises(ValueError, match="pad=True"):
        ring_hierarchy(open_result)
    # Without a ring on the border, pad=False gives closed rings: fine.
    image[:3, :3] = 0
    assert marching_squares(image, 0.5, pad=False).depth.tolist() == [0]


def test_empty_and_cached_and_read_only():
    empty = marching_squares(np.zeros((4, 4)), 0.5)
    assert empty.parents.shape == (0,) and empty.depth.dtype == np.int64
    assert empty.shapes() == []
    image, _ = towers_image()
    contours = marching_squares(image, 0.5)
    assert contours.parents is contours.parents
    with pytest.raises(ValueError):
        contours.parents[0] = 5
    assert holes_of(contours.parents, contours.depth, 0).dtype.kind == "i"
    assert len(shapes(contours.parents, contours.depth)) == int((contours.depth % 2 == 0).sum())


# ----------------------------------------------------------------------------
# shape_groups
# ----------------------------------------------------------------------------


def contained_in(outer_ring, point) -> bool:
    return bool(winding_numbers([outer_ring], point[None])[0] != 0)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("pad", [True, False])
def test_shape_groups_put_each_hole_in_its_smallest_enclosing_outer_ring(seed, pad):
    field = make_smooth_field((26, 30), seed)
    contours = marching_squares(field, 0.2, pad=pad)
    rings = contours.rings()
    areas = [shoelace(ring) for ring in rings]
    groups = shape_groups(contours)
    listed = [k for group in groups for k in group]
    assert len(listed) == len(set(listed))
    expected = {k for k in range(len(contours)) if contours.closed[k] and areas[k] != 0}
    assert set(listed) == expected
    assert [group[0] for group in groups] == sorted(group[0] for group in groups)
    for group in groups:
        outer, holes = group[0], group[1:]
        assert holes == sorted(holes)
        assert all(areas[h] < 0 for h in holes)
        if areas[outer] < 0:  # a hole with no enclosing outer ring
            assert not holes and not pad
            continue
        for h in holes:
            probe = rings[h][0]
            assert contained_in(rings[outer], probe)
            # No smaller outer ring contains it.
            for k in expected:
                if areas[k] > 0 and k != outer and contained_in(rings[k], probe):
                    assert areas[k] > areas[outer]


def test_shape_groups_with_all_rings_closed_are_the_shapes():
    image = np.zeros((9, 9))
    image[1:8, 1:8] = 1
    image[3:6, 3:6] = 0
    image[4, 4] = 1
    contours = marching_squares(image, 0.5)
    groups = shape_groups(contours)
    assert groups == [[outer, *holes.tolist()] for outer, holes in contours.shapes()]
    assert groups == [[0, 1], [2]]
