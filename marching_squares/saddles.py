"""Saddle cells: deciding cases 5 and 10.

A saddle cell has its two inside corners on one diagonal and its two outside
corners on the other.  The corners alone cannot tell whether the inside
region passes through the cell (the inside corners are *joined*) or the
outside region does (they are *separate*).  The rules of
:class:`~marching_squares._options.SaddleRule`:

``"separate"``  never join (scikit-image's ``fully_connected="low"``);
``"join"``      always join (``fully_connected="high"``);
``"mean"``      join when the mean of the four corners is above iso: the
                blog's "virtual centre pixel", and contourpy's rule;
``"asymptotic"`` join when the saddle point of the bilinear interpolant is
                above iso (Nielson and Hamann's asymptotic decider).  With
                ``w = value - iso`` this is ``w_in1 * w_in2 > w_out1 * w_out2``,
                the products of the inside and the outside diagonal, so no
                division is needed.

A saddle cell with a NaN or masked corner is always kept separate: a missing
value cannot connect anything.
"""

from __future__ import annotations

import numpy as np

from ._options import SaddleRule, as_option

__all__ = ["SaddleRule", "resolve_saddles", "SADDLE_RULES"]

#: The valid saddle rule names.
SADDLE_RULES = tuple(rule.value for rule in SaddleRule)


def resolve_saddles(cases, a, b, c, d, iso, rule="mean") -> np.ndarray:
    """Decide for each saddle cell whether its inside corners are joined.

    Parameters
    ----------
    cases : array_like of int, shape (K,)
        5 or 10 for each cell.
    a, b, c, d : array_like of float, shape (K,)
        Values at the corners A (lower left, as displayed), B, C and D.
        NaN marks a missing value.
    iso : float
        The iso value.
    rule : {"separate", "join", "mean", "asymptotic"}
        The rule; see the module docstring.

    Returns
    -------
    joined : ndarray of bool, shape (K,)

    Raises
    ------
    ValueError
        For an unknown rule, or a case that is not a saddle.

    Examples
    --------
    >>> resolve_saddles([5, 5], [0, 0], [2, 2], [0, 0], [2, 1.5], 0.9, "mean")
    array([ True, False])
    """
    rule = as_option(rule, SaddleRule, "saddle")
    cases = np.asarray(cases)
    if np.any((cases != 5) & (cases != 10)):
        raise ValueError(
            f"resolve_saddles takes saddle cases 5 and 10 only, got {np.unique(cases)}"
        )
    a, b, c, d = (np.asarray(v, dtype=np.float64) for v in (a, b, c, d))
    any_nan = np.isnan(a) | np.isnan(b) | np.isnan(c) | np.isnan(d)
    if rule is SaddleRule.SEPARATE:
        joined = np.zeros(cases.shape, dtype=bool)
    elif rule is SaddleRule.JOIN:
        joined = np.ones(cases.shape, dtype=bool)
    elif rule is SaddleRule.MEAN:
        with np.errstate(invalid="ignore", over="ignore"):
            joined = (a + b + c + d) / 4.0 > iso
    else:  # asymptotic decider
        with np.errstate(invalid="ignore", over="ignore"):
            wa, wb, wc, wd = a - iso, b - iso, c - iso, d - iso
            bd, ac = wb * wd, wa * wc
        # case 5: B and D inside; case 10: A and C inside
        joined = np.where(cases == 5, bd > ac, ac > bd)
    return joined & ~any_nan
