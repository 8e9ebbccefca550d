"""Checks at the boundary: turn user input into arrays the kernels can trust."""

from __future__ import annotations

import numbers

import numpy as np

__all__ = ["as_image", "as_iso"]


def as_image(image) -> tuple[np.ndarray, np.ndarray | None]:
    """Return `image` as a real 2-D ndarray and its mask of invalid pixels.

    The data is not copied when it is already an ndarray of a supported
    dtype, and it is never modified.

    Parameters
    ----------
    image : array_like
        Real 2-D data: bool, any integer or floating dtype, a masked array or
        nested lists.

    Returns
    -------
    values : ndarray, shape (H, W)
        The data (for a masked array, its data).
    invalid : ndarray of bool, shape (H, W), or None
        The mask of a masked array with at least one masked pixel, else None.
        NaN pixels are not listed here; the kernels treat them like masked
        pixels.

    Raises
    ------
    TypeError
        For complex, object, string or other non-real dtypes.
    ValueError
        If the data is not two-dimensional.
    """
    invalid = None
    if isinstance(image, np.ma.MaskedArray):
        mask = np.ma.getmaskarray(image)
        values = np.asarray(image.data)
        if mask.any():
            invalid = mask
    else:
        try:
            values = np.asarray(image)
        except ValueError as exc:  # ragged nested lists
            raise ValueError(f"image must be a rectangular 2-D array: {exc}") from None
    dtype = values.dtype
    if dtype.kind == "c":
        raise TypeError(
            f"image must be real-valued, got complex dtype {dtype}; "
            "pass image.real, image.imag or abs(image)"
        )
    if dtype.kind not in "biuf":
        raise TypeError(
            f"image must have a boolean, integer or floating dtype, got dtype {dtype!r}"
        )
    if values.ndim != 2:
        raise ValueError(
            f"image must be two-dimensional, got an array with ndim={values.ndim} "
            f"and shape {values.shape}"
        )
    return values, invalid


def as_iso(iso) -> float:
    """Return the iso value as a Python float.

    Raises
    ------
    TypeError
        If `iso` is not a real number (a string, complex, None, ...).
    ValueError
        If `iso` is not a scalar (an array or sequence of several values), or
        is NaN.
    """
    if isinstance(iso, (list, tuple)) or (isinstance(iso, np.ndarray) and iso.ndim != 0):
        shape = np.shape(iso)
        raise ValueError(
            f"iso must be a single scalar value, got a sequence of shape {shape}; "
            "call marching_squares once per level"
        )
    if isinstance(iso, np.ndarray):
        iso = iso[()]
    if isinstance(iso, np.bool_):
        iso = bool(iso)
    if not isinstance(iso, numbers.Real):
        raise TypeError(f"iso must be a real scalar, got {iso!r} of type {type(iso).__name__}")
    value = float(iso)
    if np.isnan(value):
        raise ValueError("iso must not be NaN: no pixel is above NaN, so no contour exists")
    return value
