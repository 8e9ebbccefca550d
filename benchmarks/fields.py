"""Seeded test fields for the benchmarks.

Two fields stress opposite ends of the workload:

``metaballs``
    Eight large blobs: a few long rings and almost no saddles.  The work is
    dominated by the per-pixel passes (threshold, cases), so it shows the
    fixed cost of a tool per pixel.
``noise``
    White noise smoothed by a Gaussian of sigma 2 pixels, contoured at 0:
    tens of thousands of rings at 4096 x 4096 (about one per 460 pixels),
    millions of vertices and thousands of saddle cells.  The work is
    dominated by vertices and gluing, so it shows the cost per vertex.

Both are deterministic for a given seed and size.  The metaballs are defined
in coordinates relative to the image size, so every size shows the same
picture at a finer sampling; the noise is a new sample for each size (its
features have a fixed size in pixels, so larger images hold more of them).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

__all__ = ["FIELDS", "ISO", "make_field", "metaballs", "smoothed_noise"]

#: Iso value used for each field.
ISO = {"metaballs": 1.0, "noise": 0.0}


def metaballs(size: int, seed: int = 0, n_balls: int = 8) -> np.ndarray:
    """Return a metaball field of shape (size, size), float64.

    The field is ``sum_i rho_i**2 / |p - c_i|**2`` with `n_balls` centres
    ``c_i`` and radii ``rho_i`` drawn from a generator seeded with `seed`, in
    coordinates where the image spans the unit square.  An isolated ball
    reaches 1 at distance ``rho_i`` from its centre, so at iso 1 the field
    has a few large rings (balls that are close merge into one blob).

    Parameters
    ----------
    size : int
        Side of the square image in pixels, at least 2.
    seed : int, optional
        Seed of the centres and radii.
    n_balls : int, optional
        Number of balls.

    Returns
    -------
    ndarray of float64, shape (size, size)

    Examples
    --------
    >>> z = metaballs(64)
    >>> z.shape, bool((z > 1).any()), bool((z <= 1).any())
    ((64, 64), True, True)
    """
    if int(size) != size or size < 2:
        raise ValueError(f"size must be an integer of at least 2, got {size!r}")
    rng = np.random.default_rng(seed)
    centres = rng.uniform(0.2, 0.8, size=(n_balls, 2))
    radii = rng.uniform(0.05, 0.09, size=n_balls)
    coords = np.linspace(0.0, 1.0, int(size))
    field = np.zeros((int(size), int(size)))
    # A tiny floor keeps the field finite if a pixel centre hits a ball centre.
    tiny = 1e-12
    for (cx, cy), rho in zip(centres, radii, strict=True):
        dx2 = (coords - cx) ** 2
        dy2 = (coords - cy) ** 2
        field += rho**2 / (dy2[:, None] + dx2[None, :] + tiny)
    return field


def smoothed_noise(size: int, seed: int = 0, sigma: float = 2.0) -> np.ndarray:
    """Return Gaussian-smoothed white noise of shape (size, size), float64.

    Standard normal noise from a generator seeded with ``(seed, size)`` is
    smoothed with :func:`scipy.ndimage.gaussian_filter` of width `sigma`
    pixels.  Contoured at 0 it gives about one ring per 460 pixels, a
    vertex per 4.5 pixels and a saddle cell per 3,800 cells.

    Parameters
    ----------
    size : int
        Side of the square image in pixels, at least 2.
    seed : int, optional
        Seed of the noise.
    sigma : float, optional
        Standard deviation of the Gaussian in pixels.

    Returns
    -------
    ndarray of float64, shape (size, size)

    Examples
    --------
    >>> z = smoothed_noise(64)
    >>> z.shape, bool(np.array_equal(z, smoothed_noise(64)))
    ((64, 64), True)
    """
    if int(size) != size or size < 2:
        raise ValueError(f"size must be an integer of at least 2, got {size!r}")
    rng = np.random.default_rng([int(seed), int(size)])
    noise = rng.standard_normal((int(size), int(size)))
    return ndimage.gaussian_filter(noise, sigma=sigma)


FIELDS = {"metaballs": metaballs, "noise": smoothed_noise}


def make_field(name: str, size: int, seed: int = 0) -> tuple[np.ndarray, float]:
    """Return ``(image, iso)`` for the field called `name`.

    Raises
    ------
    ValueError
        If `name` is not one of :data:`FIELDS`.

    Examples
    --------
    >>> image, iso = make_field("noise", 32)
    >>> image.shape, iso
    ((32, 32), 0.0)
    """
    if name not in FIELDS:
        raise ValueError(f"unknown field {name!r}; choose from {sorted(FIELDS)}")
    return FIELDS[name](size, seed), ISO[name]
