"""Arguments are checked, never coerced: booleans, indices and iso values.

A truthy string (``pad="False"``) or a float index (``holes_of(0.5)``) used to
be silently read as something else; an iso beyond the float64 range raised a
bare OverflowError.  Each now gives an error that names the argument.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

from marching_squares import Band, bands, marching_squares, reference
from marching_squares._validation import as_flag, as_index, as_iso, as_levels

NOT_FLAGS = ["False", "no", "", 0, 1, 1.0, None, [True], np.array([True, False])]


def nested_squares():
    image = np.zeros((7, 7))
    image[1:6, 1:6] = 1.0
    image[2:5, 2:5] = 0.0
    image[3, 3] = 1.0
    return marching_squares(image, 0.5)


@pytest.mark.parametrize("value", [True, False, np.True_, np.False_, np.bool_(1)])
def test_as_flag_accepts_python_and_numpy_booleans(value):
    flag = as_flag(value, "pad")
    assert type(flag) is bool and flag == bool(value)


@pytest.mark.parametrize("value", NOT_FLAGS, ids=repr)
def test_as_flag_refuses_everything_else_and_names_the_argument(value):
    with pytest.raises(TypeError, match="^interpolate must be True or False"):
        as_flag(value, "interpolate")


@pytest.mark.parametrize("name", ["interpolate", "pad"])
@pytest.mark.parametrize("value", ["False", "no", 1])
def test_reference_refuses_non_boolean_options(name, value):
    with pytest.raises(TypeError, match=f"^{name} must be True or False"):
        reference.marching_squares(np.eye(3), 0.5, **{name: value})


@pytest.mark.parametrize("value", ["no", 0, None])
def test_bands_refuses_a_non_boolean_interpolate(value):
    with pytest.raises(TypeError, match="^interpolate must be True or False"):
        bands(np.eye(3), 0.25, 0.75, interpolate=value)


@pytest.mark.parametrize("name", ["interpolate", "pad"])
@pytest.mark.parametrize("value", ["False", "no"])
def test_marching_squares_refuses_truthy_strings(name, value):
    with pytest.raises(TypeError, match=f"^{name} must be True or False"):
        marching_squares(np.eye(3), 0.5, **{name: value})


@pytest.mark.parametrize("index", [0, 2, -1, -3, np.int64(1), np.uint8(2)])
def test_as_index_takes_integers_and_counts_negative_ones_from_the_end(index):
    assert as_index(index, 3) == list(range(3))[index]


@pytest.mark.parametrize("index", [1.7, 0.5, 1.0, "1", None, True, np.float64(1.0)], ids=repr)
def test_as_index_refuses_non_integers(index):
    with pytest.raises(TypeError, match="^ring index must be an integer"):
        as_index(index, 3)


@pytest.mark.parametrize("index", [3, -4, 10**30])
def test_as_index_says_out_of_range(index):
    with pytest.raises(IndexError, match="out of range for 3 rings"):
        as_index(index, 3)


def test_holes_of_refuses_a_float_ring():
    contours = nested_squares()
    assert contours.holes_of(0).tolist() == [1]
    with pytest.raises(TypeError, match="ring index must be an integer"):
        contours.holes_of(0.5)
    with pytest.raises(TypeError, match="ring index must be an integer"):
        contours.holes_of(np.float64(0.0))


def test_ring_item_refuses_a_float_index():
    contours = nested_squares()
    assert contours[-1].shape[1] == 2
    with pytest.raises(TypeError, match="integer"):
        contours[1.7]


@pytest.mark.parametrize("iso", [10**400, -(10**400), Fraction(10**400, 3)], ids=str)
def test_an_iso_beyond_float64_is_a_value_error_that_says_so(iso):
    with pytest.raises(ValueError, match="does not fit a float64"):
        as_iso(iso)
    with pytest.raises(ValueError, match="does not fit a float64"):
        marching_squares(np.eye(3), iso)
    with pytest.raises(ValueError, match=r"levels\[1\].*does not fit a float64"):
        as_levels([0.5, iso])


def test_the_largest_finite_iso_and_infinity_still_work():
    largest = np.finfo(np.float64).max
    assert as_iso(int(largest)) == largest
    assert len(marching_squares(np.eye(3), float("inf"))) == 0
    assert len(marching_squares(np.eye(3), -float("inf"))) == 1


@pytest.mark.parametrize(
    "option, value, message",
    [
        ("--iso", "1e400", "--iso must be a finite number"),
        ("--iso", "inf", "--iso must be a finite number"),
        ("--iso", "nan", "--iso must be a finite number"),
        ("--levels", "0.5,1e400", "--levels must be finite numbers"),
        ("--levels=-1e400,0.5", None, "--levels must be finite numbers"),
    ],
)
def test_the_cli_refuses_a_level_that_is_not_a_finite_float(
    tmp_path, capsys, option, value, message
):
    pytest.importorskip("PIL")
    from PIL import Image

    from marching_squares.trace import main

    png = tmp_path / "eye.png"
    Image.fromarray((np.eye(8) * 255).astype(np.uint8)).save(png)
    argv = [str(png), "-o", str(tmp_path / "out.svg"), option] + ([value] if value else [])
    assert main(argv) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and message in error[0]


@pytest.mark.parametrize(
    ("indices", "error", "match"),
    [
        ([0.5], TypeError, "1-D array of integers"),
        ([[1]], TypeError, "1-D array of integers"),
        ([9], ValueError, "below 9"),
        ([-1], ValueError, "below 9"),
    ],
)
def test_a_band_checks_its_centres_above_upper(indices, error, match):
    empty = Band.empty((3, 3), 0.0, upper=1.0)
    arguments, keywords = empty._constructor_arguments()
    with pytest.raises(error, match=match):
        Band(*arguments, **{**keywords, "centres_above_upper": indices})
