"""The public functions on dask input: dispatched to the chunked engine, located, checked.

The engine itself is tested in ``tests/test_chunked.py``; here the public
face: the same result as the in-memory call through ``marching_squares``
and ``isolines``, a dask-backed DataArray's coordinates, and the checks.
"""

from __future__ import annotations

import numpy as np
import pytest

from marching_squares import bands, isolines, marching_squares
from tests.geometry import make_smooth_field
from tests.test_robust_bands import STRIP_ABOVE_HI

da = pytest.importorskip("dask.array")


def canonical(contours):
    """The rings as a sorted list of vertex tuples, each from its smallest vertex."""
    rings = []
    for ring in contours.rings():
        points = [tuple(p) for p in ring.tolist()]
        start = points.index(min(points))
        rings.append(tuple(points[start:] + points[:start]))
    return sorted(rings)


@pytest.mark.parametrize("chunks", [(7, 9), (1, 40), (40, 1), (13, 40)])
@pytest.mark.parametrize("pad", [True, False])
def test_marching_squares_on_a_dask_array_equals_the_in_memory_call(chunks, pad):
    image = make_smooth_field((29, 40), 2, sigma=1.5)
    image[3, 4] = np.nan
    lazy = da.from_array(image, chunks=chunks)
    ours = marching_squares(lazy, 0.1, pad=pad, saddle="asymptotic")
    expected = marching_squares(image, 0.1, pad=pad, saddle="asymptotic")
    if pad:
        assert canonical(ours) == canonical(expected)
        np.testing.assert_allclose(
            np.sort(ours.signed_areas()), np.sort(expected.signed_areas()), rtol=1e-12
        )
    else:
        assert sorted(map(tuple, ours.vertices.tolist())) == sorted(
            map(tuple, expected.vertices.tolist())
        )
    np.testing.assert_array_equal(ours.cases, expected.cases)


def test_isolines_on_a_dask_backed_dataarray_use_its_coordinates():
    xr = pytest.importorskip("xarray")
    image = make_smooth_field((24, 31), 5, sigma=2.0)
    lon = np.linspace(-84.4, -84.1, 31)
    lat = np.linspace(36.4, 36.2, 24)
    array = xr.DataArray(
        da.from_array(image, chunks=(8, 10)), dims=("lat", "lon"), coords={"lat": lat, "lon": lon}
    )
    lazy = isolines(array, [-0.2, 0.0, 0.2])
    eager = isolines(image, [-0.2, 0.0, 0.2], x=lon, y=lat)
    for ours, expected in zip(lazy, eager, strict=True):
        assert ours.coordinates is not None
        assert canonical(ours) == canonical(expected)
        assert np.all(ours.signed_areas()[ours.depth % 2 == 0] > 0)
    single = marching_squares(array, 0.0, x=np.arange(31.0), y=np.arange(24.0))
    assert canonical(single) == canonical(marching_squares(image, 0.0))


def test_dask_input_is_checked_like_any_other():
    cube = da.zeros((3, 4, 5), chunks=2)
    with pytest.raises(ValueError, match="two-dimensional"):
        marching_squares(cube, 0.5)
    flat = da.zeros((4, 5), chunks=2)
    with pytest.raises(ValueError, match="saddle must be one of"):
        marching_squares(flat, 0.5, saddle="middle")
    with pytest.raises(TypeError, match="pad"):
        marching_squares(flat, 0.5, pad="no")
    with pytest.raises(ValueError, match="x must have length W"):
        isolines(flat, [0.5], x=np.arange(4.0))
    strings = da.from_array(np.array([["a", "b"], ["c", "d"]]), chunks=1)
    with pytest.raises(TypeError, match="dtype"):
        marching_squares(strings, 0.5)


@pytest.mark.parametrize("chunks", [(9, 13), (1, 30), (30, 1)])
@pytest.mark.parametrize("saddle", ["mean", "separate"])
def test_bands_on_a_dask_array_equal_the_in_memory_bands(chunks, saddle):
    image = make_smooth_field((26, 30), 7, sigma=1.5)
    image[4, 5] = np.nan
    levels = [-0.6, -0.1, 0.2, 0.9]
    lazy = bands(da.from_array(image, chunks=chunks), levels=levels, saddle=saddle)
    eager = bands(image, levels=levels, saddle=saddle)
    for ours, expected in zip(lazy, eager, strict=True):
        assert canonical(ours) == canonical(expected)
        np.testing.assert_array_equal(ours.cases, expected.cases)
        assert (ours.lower, ours.upper) == (expected.lower, expected.upper)
    single = bands(da.from_array(image, chunks=chunks), -0.1, 0.2, saddle=saddle)
    assert canonical(single) == canonical(eager[1])


def test_bands_on_a_masked_dask_array_honour_the_mask():
    image = make_smooth_field((20, 24), 3, sigma=1.5)
    mask = np.zeros(image.shape, dtype=bool)
    mask[6:9, 10:12] = True
    masked = np.ma.masked_array(image, mask)
    lazy = da.ma.masked_array(da.from_array(image, chunks=7), da.from_array(mask, chunks=7))
    ours = bands(lazy, -0.2, 0.4)
    assert canonical(ours) == canonical(bands(masked, -0.2, 0.4))


@pytest.mark.parametrize("chunks", [1, 2, 3])
def test_a_chunked_band_knows_its_centres_above_hi_as_in_memory(chunks):
    # The band beside a spike (tests/test_polygon_contract.py): the pixel at
    # 5e-324 above hi = 0 must be known to the nesting, chunked or not.
    nan = np.nan
    image = np.array(
        [[0.0, 0.0, nan, 0.0, 0.0], [5e-324, nan, 0.0, 5e-324, 0.0], [-1.0, 0.0, 0.0, 5e-324, 0.0]]
    )
    expected = bands(image, -1.0, 0.0, saddle="separate")
    chunked = bands(da.from_array(image, chunks=chunks), -1.0, 0.0, saddle="separate")
    assert chunked.centres_above_upper.tolist() == expected.centres_above_upper.tolist() == [5]
    assert chunked.depth.tolist() == expected.depth.tolist() == [0, 0, 0]


@pytest.mark.parametrize("chunks", [1, 2, 3])
def test_a_chunked_band_cuts_a_strip_above_hi_out_as_in_memory(chunks):
    # tests/test_robust_bands.py: the levels keep their rings of zero area.
    image = STRIP_ABOVE_HI
    expected = bands(image, 0.0, 1.0, interpolate=False)
    chunked = bands(da.from_array(image, chunks=chunks), 0.0, 1.0, interpolate=False)
    assert sorted(ring.tolist() for ring in chunked.rings()) == sorted(
        ring.tolist() for ring in expected.rings()
    )
    assert chunked.depth.tolist() == expected.depth.tolist() == [0, 0]
