"""The Contours result type: immutability, accessors, container protocol, repr.

An annulus (one outer ring, one hole) and two separate blobs give results
whose structure is known by construction; the accessors must all describe
the same rings, and the areas are measured by the test's own shoelace.
"""

from __future__ import annotations

import numpy as np
import pytest
from geometry import shoelace, winding_numbers

from marching_squares import Contours, marching_squares


@pytest.fixture
def annulus():
    rows, cols = np.mgrid[:20, :24]
    radius = np.hypot(cols - 11.3, rows - 9.6)
    image = np.exp(-((radius - 6.0) ** 2) / 4.0)  # a ring-shaped ridge
    return marching_squares(image, 0.5)


@pytest.fixture
def blobs():
    image = np.zeros((6, 9))
    image[1:3, 1:3] = 1.0
    image[2:6, 5:8] = 2.0  # reaches the bottom border
    return marching_squares(image, 0.5, pad=False)


def test_annulus_is_one_outer_ring_and_one_hole(annulus):
    assert len(annulus) == 2
    areas = annulus.signed_areas()
    assert sorted(np.sign(areas)) == [-1.0, 1.0]
    outer, hole = annulus[int(np.argmax(areas))], annulus[int(np.argmin(areas))]
    # The hole lies inside the outer ring, and the centre is outside both together.
    assert winding_numbers([outer], hole).min() == 1
    assert winding_numbers(annulus.rings(), [[11.3, 9.6]]).tolist() == [0]


def test_accessors_describe_the_same_rings(annulus):
    rings = annulus.rings()
    assert len(rings) == len(annulus) == annulus.offsets.size - 1
    assert len(annulus.polygons) == len(annulus)
    for k, (ring, poly) in enumerate(zip(rings, annulus.polygons, strict=True)):
        start, stop = annulus.offsets[k], annulus.offsets[k + 1]
        np.testing.assert_array_equal(ring, annulus.vertices[start:stop])
        np.testing.assert_array_equal(poly, np.arange(start, stop))
        assert poly.dtype == np.int64
        np.testing.assert_array_equal(annulus[k], ring)
        np.testing.assert_array_equal(annulus[k - len(annulus)], ring)  # negative index
        assert ring.shape[1] == 2 and ring.dtype == np.float64
    for ring, iterated in zip(rings, annulus, strict=True):
        np.testing.assert_array_equal(ring, iterated)
    np.testing.assert_allclose(annulus.signed_areas(), [shoelace(r) for r in rings], rtol=1e-12)
    assert annulus.signed_areas().dtype == np.float64


def test_shapes_and_dtypes(annulus):
    n = len(annulus.vertices)
    assert annulus.vertices.shape == (n, 2) and annulus.vertices.dtype == np.float64
    assert annulus.offsets.dtype == np.int64 and annulus.offsets[0] == 0
    assert annulus.offsets[-1] == n
    assert annulus.closed.shape == (2,) and annulus.closed.dtype == bool
    assert annulus.closed.all()
    assert annulus.vertex_pixels.shape == (n, 2) and annulus.vertex_pixels.dtype == np.int64
    assert annulus.cases.shape == (19, 23) and annulus.cases.dtype == np.uint8
    assert annulus.shape == (20, 24) and all(type(v) is int for v in annulus.shape)
    assert annulus.iso == 0.5 and type(annulus.iso) is float
    assert annulus.saddle == "mean"


def test_open_chains(blobs):
    assert len(blobs) == 2
    assert sorted(blobs.closed.tolist()) == [False, True]
    chain = blobs[int(np.flatnonzero(~blobs.closed)[0])]
    assert chain[0][1] == chain[-1][1] == 5  # starts and ends on the bottom border
    # The inside is on the left: the chain leaves the border at x = 4.25
    # (interpolated: 4 + 0.5 / 2), goes round the blob counter-clockwise in
    # (x, y) and comes back at x = 7.75.
    assert chain[0][0] == 4.25 and chain[-1][0] == 7.75
    assert chain[1][1] < 5  # first step away from the border, towards smaller y
    assert "1 open" in repr(blobs)


def test_arrays_are_read_only(annulus):
    for name in ("vertices", "offsets", "closed", "vertex_pixels", "cases"):
        array = getattr(annulus, name)
        assert not array.flags.writeable, name
        with pytest.raises(ValueError, match="read-only"):
            array[...] = 0
    for ring in annulus.rings():
        with pytest.raises(ValueError, match="read-only"):
            ring[0, 0] = 99.0
    with pytest.raises(ValueError, match="read-only"):
        annulus[0][0, 0] = 99.0
    for poly in annulus.polygons:
        with pytest.raises(ValueError, match="read-only"):
            poly[0] = 0


@pytest.mark.parametrize(
    "name",
    [
        "vertices",
        "offsets",
        "closed",
        "vertex_pixels",
        "cases",
        "iso",
        "shape",
        "saddle",
        "polygons",
        "new_attribute",
        "_vertices",
        "_cache",
    ],
)
def test_attributes_cannot_be_set(annulus, name):
    with pytest.raises(AttributeError):
        setattr(annulus, name, None)
    if not name.startswith("_"):
        with pytest.raises(AttributeError):
            delattr(annulus, name)


def test_mutating_returned_lists_does_not_change_the_result(annulus):
    polygons = annulus.polygons
    polygons.clear()
    assert len(annulus.polygons) == 2
    rings = annulus.rings()
    rings.pop()
    assert len(annulus.rings()) == 2


@pytest.mark.parametrize("index", [2, -3, 100])
def test_getitem_out_of_range(annulus, index):
    with pytest.raises(IndexError, match="out of range"):
        annulus[index]


def test_getitem_on_empty_result():
    empty = marching_squares(np.zeros((3, 3)), 1.0)
    with pytest.raises(IndexError):
        empty[0]


def test_repr_is_informative(annulus):
    text = repr(annulus)
    assert text.startswith("<Contours")
    assert "2 rings" in text
    assert f"{len(annulus.vertices)} vertices" in text
    assert "iso=0.5" in text and "(20, 24)" in text and "'mean'" in text
    assert "open" not in text


def test_result_does_not_alias_the_input():
    image = np.eye(5)
    result = marching_squares(image, 0.5)
    snapshot = {name: getattr(result, name).copy() for name in ("vertices", "cases")}
    image[...] = 7.0
    for name, before in snapshot.items():
        np.testing.assert_array_equal(getattr(result, name), before)


def test_constructor_freezes_copies_of_its_input():
    vertices = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    offsets = np.array([0, 3])
    contours = Contours(
        vertices,
        offsets,
        np.array([True]),
        np.zeros((3, 2), np.int64),
        np.zeros((1, 1), np.uint8),
        0.5,
        (2, 2),
        "mean",
    )
    vertices[0, 0] = 42.0  # the caller's array stays writable ...
    assert vertices.flags.writeable
    assert contours.signed_areas().tolist() == [0.5]  # ... and the result unchanged
    assert contours.vertices[0, 0] == 0.0


@pytest.mark.parametrize(
    ("offsets", "closed", "pixels", "match"),
    [
        ([1, 3], [True], (3, 2), "start"),
        ([0, 2], [True], (3, 2), "end at the vertex count"),
        ([0, 2, 1, 3], [True] * 3, (3, 2), "non-decreasing"),
        ([0, 3], [True, False], (3, 2), "one entry per ring"),
        ([0, 3], [True], (2, 2), "vertex_pixels"),
    ],
)
def test_constructor_validates(offsets, closed, pixels, match):
    with pytest.raises(ValueError, match=match):
        Contours(
            np.zeros((3, 2)),
            np.array(offsets),
            np.array(closed),
            np.zeros(pixels, np.int64),
            np.zeros((1, 1), np.uint8),
            0.5,
            (2, 2),
            "mean",
        )


def test_empty_classmethod():
    empty = Contours.empty((4, 6), 0.25, "join")
    assert len(empty) == 0 and empty.cases.shape == (3, 5) and np.all(empty.cases == 15)
    assert empty.iso == 0.25 and empty.saddle == "join" and empty.shape == (4, 6)


def test_vertex_pixels_next_to_a_missing_pixel_name_the_grid_edge():
    """Next to NaN: the valid and the missing pixel; on the border: one pixel twice."""
    image = np.zeros((4, 4))
    image[1:3, 1:3] = 1.0
    image[1, 2] = np.nan  # flat index 6
    contours = marching_squares(image, 0.5)
    width = image.shape[1]
    next_to_missing = 0
    for (x, y), (p, q) in zip(contours.vertices, contours.vertex_pixels, strict=True):
        if 6 in (p, q):
            next_to_missing += 1
            valid = q if p == 6 else p
            assert valid != 6 and abs(valid - 6) in (1, width)  # a 4-neighbour
            assert (x, y) == (valid % width, valid // width)  # on the valid centre
        else:
            assert p != q  # this image has no border closures
    assert next_to_missing == 2  # the grid edges (1, 1)-(1, 2) and (1, 2)-(2, 2)
    # A border closure names its pixel twice.
    edge = np.ones((3, 3))
    closures = marching_squares(edge, 0.5)
    assert np.all(closures.vertex_pixels[:, 0] == closures.vertex_pixels[:, 1])
