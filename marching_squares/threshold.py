"""Step 1 of the method: threshold the image into a binary mask.

The library's mask marks the pixels *inside* the contour, those whose value
is strictly greater than iso.  NaN, masked pixels and -inf are outside, +inf
is inside.  The blog post (and therefore the case numbers) uses the inverted
mask, 1 where a pixel is at or below iso: :func:`outside_mask` gives that one.
"""

from __future__ import annotations

import numpy as np

from ._validation import as_image, as_iso

__all__ = ["threshold", "outside_mask"]


def _inside(values: np.ndarray, iso: float, invalid: np.ndarray | None) -> np.ndarray:
    """Kernel of :func:`threshold` for checked input."""
    # Compare against a float64 scalar so that every dtype is compared in
    # float64 (a Python float would be rounded to float16 for a float16 image).
    inside = np.greater(values, np.float64(iso))
    if invalid is not None:
        inside &= ~invalid
    return inside


def threshold(image, iso) -> np.ndarray:
    """Return the mask of pixels inside the iso contour, ``image > iso``.

    Parameters
    ----------
    image : array_like, shape (H, W)
        Real 2-D data of any boolean, integer or floating dtype, or a masked
        array.
    iso : float
        The iso value.

    Returns
    -------
    inside : ndarray of bool, shape (H, W)
        True where the value is strictly above `iso`.  NaN and masked pixels
        are False (outside); +inf is inside, -inf outside.

    Raises
    ------
    TypeError
        For complex, object or string data, or a non-numeric `iso`.
    ValueError
        If `image` is not 2-D or `iso` is NaN or not a scalar.

    Notes
    -----
    The comparison is strict, as in scikit-image and contourpy: a pixel
    exactly at `iso` is outside.  It is done in float64 whatever the dtype,
    so integer images never overflow and float16 images are not compared
    against a rounded iso.

    Examples
    --------
    >>> threshold([[0, 1, 2], [3, 4, 5]], 2).astype(int)
    array([[0, 0, 0],
           [1, 1, 1]])
    """
    values, invalid = as_image(image)
    return _inside(values, as_iso(iso), invalid)


def outside_mask(image, iso) -> np.ndarray:
    """Return the blog's inverted mask: 1 where a pixel is at or below iso.

    This is the mask whose corner bits form the case numbers (see
    :mod:`marching_squares.case_table`).  NaN and masked pixels count as
    outside, so they are 1 here.

    Returns
    -------
    ndarray of uint8, shape (H, W)

    Examples
    --------
    >>> outside_mask([[1.0, 2.0], [3.0, float("nan")]], 1.5)
    array([[1, 0],
           [0, 1]], dtype=uint8)
    """
    return (~threshold(image, iso)).view(np.uint8)
