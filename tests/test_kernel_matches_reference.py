"""The fast kernel returns exactly the rings of the readable reference.

:func:`marching_squares.marching_squares` (the kernel) and
:func:`marching_squares.reference.marching_squares` are compared for every
option, ring for ring and bit for bit: coordinates, vertex pixels, which
rings are closed, the case array, and the metadata.  Ring order and each
closed ring's start vertex are free, so rings are compared as a sorted list
with every closed ring rotated to its smallest rotation.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from geometry import make_smooth_field
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import marching_squares as kernel_marching_squares
from marching_squares.reference import marching_squares as reference_marching_squares
from marching_squares.saddles import SADDLE_RULES

OPTIONS = [
    {"interpolate": interpolate, "pad": pad, "saddle": saddle}
    for interpolate, pad, saddle in itertools.product((True, False), (True, False), SADDLE_RULES)
]


def ring_multiset(contours):
    """Each ring as (closed, ((x, y, pixel0, pixel1), ...)), canonically rotated, sorted."""
    rings = []
    for k in range(len(contours.offsets) - 1):
        start, stop = contours.offsets[k], contours.offsets[k + 1]
        xy = contours.vertices[start:stop].tolist()
        pixels = contours.vertex_pixels[start:stop].tolist()
        sequence = [(x, y, p, q) for (x, y), (p, q) in zip(xy, pixels, strict=True)]
        if contours.closed[k]:
            sequence = min(sequence[i:] + sequence[:i] for i in range(len(sequence)))
        rings.append((bool(contours.closed[k]), tuple(sequence)))
    return sorted(rings)


def assert_same_contours(image, iso, **options):
    kernel = kernel_marching_squares(image, iso, **options)
    reference = reference_marching_squares(image, iso, **options)
    context = f"iso={iso!r}, options={options}, image=\n{image!r}"
    assert kernel.shape == reference.shape, context
    assert kernel.iso == reference.iso, context
    assert kernel.saddle == reference.saddle, context
    assert kernel.cases.dtype == reference.cases.dtype == np.uint8, context
    np.testing.assert_array_equal(kernel.cases, reference.cases, err_msg=context)
    assert ring_multiset(kernel) == ring_multiset(reference), context


def assert_same_for_every_option(image, iso):
    for options in OPTIONS:
        assert_same_contours(image, iso, **options)


# -- random images ------------------------------------------------------------

ISOS = (0.0, 0.5, 1.0, -2.5, 1e300)


def float_palette(iso):
    """Values that stress the special cases around `iso`."""
    return [
        iso, np.nextafter(iso, np.inf), np.nextafter(iso, -np.inf), iso - 1.0, iso + 1.0,
        0.0, 1.0, np.nan, np.inf, -np.inf, 1e300, -1e300, 3.0e38, -6.0e4, 1e-300,
    ]  # fmt: skip


INTEGER_PALETTES = {
    "int64": ([0, 1, 2, 3, -(2**62), 2**62, 2**63 - 1], (0.0, 1.0, 1.5, 2.0, -1.0)),
    "uint8": ([0, 1, 2, 3, 254, 255], (0.0, 1.0, 1.5, 254.0, 255.0, -1.0)),
    "bool": ([False, True], (0.0, 0.5, 1.0, -1.0)),
}


@st.composite
def images(draw):
    """A small image of a random dtype, maybe masked, and its iso value."""
    height, width = draw(st.integers(1, 10)), draw(st.integers(1, 10))
    dtype = draw(st.sampled_from(["float64", "float32", "float16", "int64", "uint8", "bool"]))
    if dtype in INTEGER_PALETTES:
        palette, isos = INTEGER_PALETTES[dtype]
        iso = draw(st.sampled_from(isos))
    else:
        iso = draw(st.sampled_from(ISOS))
        palette = float_palette(iso)
    values = draw(st.lists(st.sampled_from(palette), min_size=height * width,
                           max_size=height * width))  # fmt: skip
    with np.errstate(over="ignore"):  # large values become inf in float32/float16
        image = np.array(values, dtype=object).reshape(height, width).astype(dtype)
    if draw(st.booleans()):
        mask = draw(st.lists(st.booleans(), min_size=image.size, max_size=image.size))
        image = np.ma.masked_array(image, np.reshape(mask, image.shape))
    return image, iso


@settings(max_examples=400, deadline=None)
@given(images())
def test_random_images(image_and_iso):
    image, iso = image_and_iso
    assert_same_for_every_option(image, iso)


# -- fixed inputs ---------------------------------------------------------------


def fixed_inputs():
    rng = np.random.default_rng(20240610)
    noise = make_smooth_field((48, 48), seed=7)
    integers = rng.integers(0, 3, (24, 31))
    checkerboard = (np.indices((12, 13)).sum(axis=0) % 2).astype(float)
    masked_noise = np.ma.masked_array(noise, rng.random(noise.shape) < 0.1)
    return {
        "noise-0": (noise, 0.0),
        "noise-0.7": (noise, 0.7),
        "noise--1.2": (noise, -1.2),
        "masked-noise": (masked_noise, 0.3),
        "noise-float32": (noise.astype(np.float32), 0.1),
        "integers-at-iso": (integers, 1),
        "integers-at-iso-float": (integers.astype(float), 1.0),
        "checkerboard": (checkerboard, 0.5),
        "checkerboard-scaled": (checkerboard * 3 - 1, 0.5),
        "constant-at-iso": (np.full((5, 6), 2.0), 2.0),
        "constant-above": (np.full((5, 6), 3.0), 2.0),
        "constant-below": (np.full((5, 6), 1.0), 2.0),
        "iso-below-range": (noise, -100.0),
        "iso-above-range": (noise, 100.0),
        "iso-minus-inf": (noise, -np.inf),
        "one-row": (noise[:1], 0.0),
        "two-by-two-saddle": (np.array([[1.0, 0.0], [0.0, 1.0]]), 0.5),
    }


FIXED = fixed_inputs()


@pytest.mark.parametrize("name", sorted(FIXED))
def test_fixed_inputs(name):
    image, iso = FIXED[name]
    assert_same_for_every_option(image, iso)


def test_overflowing_differences():
    # iso - v_out and v_in - v_out both overflow to inf: both compute the
    # crossing (t = 0.8) on halved values.
    image = np.array([[-1e308, 1.5e308, -1e308], [-1e308, -1e308, -1e308]])
    assert_same_contours(image, 1e308)
