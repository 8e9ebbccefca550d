"""The sample images: deterministic, the documented iso crosses them, checked shapes."""

from __future__ import annotations

import numpy as np
import pytest

from marching_squares import marching_squares, samples

IMAGES = [
    (samples.bunny, samples.BUNNY_ISO),
    (samples.border_shapes, samples.BORDER_SHAPES_ISO),
    (samples.gallery_drawing, samples.GALLERY_ISO),
    (samples.worked_example, samples.WORKED_EXAMPLE_ISO),
]


@pytest.mark.parametrize(("make", "iso"), IMAGES)
def test_images_are_deterministic_and_crossed_by_their_iso(make, iso):
    image = make()
    np.testing.assert_array_equal(image, make())
    assert image.dtype == np.float64
    assert len(marching_squares(image, iso)) > 0


@pytest.mark.parametrize("bad", [(1, 64), (64, 2.5), "64"])
def test_bad_shapes_are_refused(bad):
    with pytest.raises((TypeError, ValueError), match="shape"):
        samples.bunny(bad)


def test_bump_level_set_is_a_circle_of_bump_radius():
    size, iso = 64, 0.5
    contours = marching_squares(samples.bump_field(size), iso)
    scale = size - 1
    centre = np.array(samples.BUMP_CENTRE) * scale
    distance = np.hypot(*(contours.vertices - centre).T)
    # Linear interpolation of a smooth field: errors far below a pixel.
    assert np.abs(distance - samples.bump_radius(iso) * scale).max() < 0.05


@pytest.mark.parametrize("name", sorted(samples.BENCHMARK_FIELDS))
def test_benchmark_fields_are_seeded(name):
    image, iso = samples.benchmark_field(name, 32)
    again, _ = samples.benchmark_field(name, 32)
    np.testing.assert_array_equal(image, again)
    assert iso == samples.BENCHMARK_ISO[name]
    assert (image > iso).any() and (image <= iso).any()


def test_unknown_benchmark_field_is_named():
    with pytest.raises(ValueError, match="unknown field 'waves'"):
        samples.benchmark_field("waves", 32)
