"""Results survive pickle, copy.copy and copy.deepcopy, and process pools.

The oracle is the original object: every field of the round-tripped result
must equal it, the arrays must stay read-only, and derived results (areas,
hierarchy, shapes) must come out the same.
"""

from __future__ import annotations

import copy
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from geometry import make_smooth_field

from marching_squares import Band, Contours, bands, marching_squares

ARRAY_FIELDS = ("vertices", "offsets", "closed", "cases", "vertex_pixels")
SCALAR_FIELDS = ("iso", "shape", "saddle")


def fresh_results():
    """A Contours, one with open chains, a Band and empty ones, freshly made.

    Fresh, so that the lazily built ``cases`` and ``vertex_pixels`` have
    not been read yet when the test pickles them.
    """
    field = make_smooth_field((20, 24), 3)
    field[4, 5] = np.nan
    return {
        "contours": marching_squares(field, 0.2, saddle="asymptotic"),
        "open chains": marching_squares(field, 0.2, pad=False),
        "band": bands(field, -0.3, 0.4, saddle="join"),
        "empty contours": marching_squares(np.zeros((3, 3)), 1.0),
        "empty band": bands(np.zeros((3, 3)), 1.0, 2.0),
    }


def assert_same_result(copied, original):
    assert type(copied) is type(original)
    for name in ARRAY_FIELDS:
        got, expected = getattr(copied, name), getattr(original, name)
        assert got.dtype == expected.dtype and got.shape == expected.shape, name
        np.testing.assert_array_equal(got, expected, err_msg=name)
        assert not got.flags.writeable, name
    for name in SCALAR_FIELDS:
        assert getattr(copied, name) == getattr(original, name), name
    if isinstance(original, Band):
        assert (copied.lower, copied.upper) == (original.lower, original.upper)
    np.testing.assert_array_equal(copied.signed_areas(), original.signed_areas())
    if original.closed.all():
        np.testing.assert_array_equal(copied.parents, original.parents)
        np.testing.assert_array_equal(copied.depth, original.depth)
    assert repr(copied) == repr(original)


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_pickle_round_trip_every_protocol(protocol):
    for result in fresh_results().values():
        restored = pickle.loads(pickle.dumps(result, protocol=protocol))
        assert_same_result(restored, result)


@pytest.mark.parametrize("duplicate", [copy.copy, copy.deepcopy])
def test_copies_are_equal_and_immutable(duplicate):
    for result in fresh_results().values():
        copied = duplicate(result)
        assert_same_result(copied, result)
        with pytest.raises(AttributeError, match="immutable"):
            copied.iso = 3.0
        with pytest.raises(ValueError, match="read-only"):
            copied.vertices[...] = 0.0


def test_deepcopy_owns_its_arrays():
    result = fresh_results()["contours"]
    copied = copy.deepcopy(result)
    for name in ARRAY_FIELDS:
        assert not np.shares_memory(getattr(copied, name), getattr(result, name)), name


def test_band_keeps_the_one_constructor_contract():
    band = fresh_results()["band"]
    arguments = [getattr(band, name) for name in (*ARRAY_FIELDS[:3], "vertex_pixels", "cases")]
    rebuilt = Band(*arguments, band.iso, band.shape, band.saddle, upper=band.upper)
    assert_same_result(rebuilt, band)
    assert isinstance(band, Contours)
    with pytest.raises(ValueError, match="upper must be above"):
        Band.empty((3, 3), 1.0, upper=0.5)


def contour_in_worker(seed):
    """Run in a worker process: a result to send back."""
    return marching_squares(make_smooth_field((16, 18), seed), 0.1)


def echo(result):
    return result


def test_results_travel_through_a_process_pool():
    seeds = [1, 2, 3]
    with ProcessPoolExecutor(max_workers=2) as pool:
        from_workers = list(pool.map(contour_in_worker, seeds))
        sent = fresh_results()
        echoed = list(pool.map(echo, sent.values()))
    for seed, result in zip(seeds, from_workers, strict=True):
        assert_same_result(result, contour_in_worker(seed))
    for original, back in zip(fresh_results().values(), echoed, strict=True):
        assert_same_result(back, original)


def test_a_band_keeps_its_centres_above_upper_through_pickle_copy_and_subset():
    image = np.array(
        [
            [0.0, 0.0, np.nan, 0.0, 0.0],
            [5e-324, np.nan, 0.0, 5e-324, 0.0],
            [-1.0, 0.0, 0.0, 5e-324, 0.0],
        ]
    )
    band = bands(image, -1.0, 0.0, saddle="separate")
    assert band.centres_above_upper.tolist() == [5]  # the pixel (0, 1) at 5e-324
    for other in (pickle.loads(pickle.dumps(band)), copy.copy(band), copy.deepcopy(band)):
        assert other.centres_above_upper.tolist() == [5]
        assert other.depth.tolist() == band.depth.tolist() == [0, 0, 0]
    assert not band.centres_above_upper.flags.writeable
