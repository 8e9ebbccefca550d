"""Error-free floating-point transforms: sums and products with their exact errors.

The exact decisions of the package (the saddle rules in
:mod:`marching_squares.saddles`, the orientation tests of
:mod:`marching_squares.simplify`, the shortest decimals of
:mod:`marching_squares._decimal_text`) rest on three classical pieces,
written once here and vectorized over NumPy arrays:

* :func:`two_sum` (Knuth): ``a + b == total + error`` exactly;
* :func:`two_product` (Dekker, with Veltkamp's :func:`split`):
  ``a * b == product + error`` exactly, when nothing overflows or
  underflows;
* :func:`sign_of_sum` (Shewchuk's grow-expansion): the exact sign of a sum
  of several arrays.

The few cases that the floating-point filters cannot decide go to rational
arithmetic, also written once here: :func:`rational_orientation` of three
points and :func:`rational_twice_area` of a ring.  :data:`EPS` and
:data:`UNDERFLOW` are the constants the filters' error bounds are made of.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

__all__ = [
    "EPS",
    "UNDERFLOW",
    "two_sum",
    "split",
    "two_product",
    "sign_of_sum",
    "rational_orientation",
    "rational_twice_area",
]

#: Machine epsilon of float64, 2**-52.
EPS = float(np.finfo(np.float64).eps)
#: Above the absolute error of two products that underflow (2 * 2**-1075), with room.
UNDERFLOW = 2.0**-1070

#: Veltkamp's splitter for float64, 2**27 + 1.
_SPLITTER = 134217729.0


def two_sum(a, b):
    """``a + b`` as ``(total, error)`` with ``total + error`` exactly the sum.

    Examples
    --------
    >>> total, error = two_sum(np.array([1.0]), np.array([1e-17]))
    >>> total.tolist(), error.tolist()
    ([1.0], [1e-17])
    """
    total = a + b
    b_part = total - a
    return total, (a - (total - b_part)) + (b - b_part)


def split(values):
    """Veltkamp's split: ``values == high + low``, each with at most 26 significant bits.

    Exact for magnitudes below about 2**996.

    Examples
    --------
    >>> high, low = split(np.array([1.0 + 2.0**-40]))
    >>> bool(high[0] + low[0] == 1.0 + 2.0**-40), high.tolist()
    (True, [1.0])
    """
    scaled = _SPLITTER * values
    high = scaled - (scaled - values)
    return high, values - high


def two_product(a, b):
    """``a * b`` as ``(product, error)`` with ``product + error`` exactly the product.

    Exact when no intermediate result overflows or underflows.

    Examples
    --------
    >>> product, error = two_product(np.array([1.0 + 2.0**-30]), np.array([1.0 + 2.0**-30]))
    >>> error.tolist() == [2.0**-60]
    True
    """
    product = a * b
    a_high, a_low = split(a)
    b_high, b_low = split(b)
    error = ((a_high * b_high - product) + a_high * b_low + a_low * b_high) + a_low * b_low
    return product, error


def sign_of_sum(terms) -> np.ndarray:
    """The exact sign (-1, 0 or 1, int8) of the sum of the float arrays `terms`.

    Shewchuk's grow-expansion: the terms are added one by one to an
    expansion of non-overlapping components, of increasing magnitude, whose
    exact sum is the sum so far; its sign is that of its largest non-zero
    component.  Exact as long as no partial sum overflows.

    Examples
    --------
    >>> sign_of_sum([np.array([1e16]), np.array([1.0]), np.array([-1e16])]).tolist()
    [1]
    """
    expansion = [np.asarray(terms[0], dtype=np.float64)]
    for term in terms[1:]:
        carry, grown = term, []
        for component in expansion:
            carry, error = two_sum(carry, component)
            grown.append(error)
        expansion = [*grown, carry]
    sign = np.zeros(np.shape(terms[0]), dtype=np.int8)
    for component in expansion:
        sign = np.where(component != 0, np.sign(component), sign).astype(np.int8)
    return sign


def rational_orientation(a, b, c) -> int:
    """The exact sign (-1, 0 or 1) of the orientation of the points `a`, `b`, `c`.

    Positive when they turn counter-clockwise with the y axis up, zero when
    they lie on one line; computed in rational arithmetic from the floats.

    Examples
    --------
    >>> rational_orientation((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))
    1
    >>> rational_orientation((0.0, 0.0), (0.1, 0.1), (0.3, 0.3))
    0
    """
    ax, ay, bx, by, cx, cy = (Fraction(float(v)) for v in (*a, *b, *c))
    det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx)
    return (det > 0) - (det < 0)


def rational_twice_area(points) -> Fraction:
    """Twice the signed area of the closed ring through `points`, exactly.

    The shoelace sum in rational arithmetic: no rounding at all.

    Examples
    --------
    >>> rational_twice_area([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])
    Fraction(1, 1)
    """
    exact = [(Fraction(float(x)), Fraction(float(y))) for x, y in points]
    twice = Fraction(0)
    for (x0, y0), (x1, y1) in zip(exact, exact[1:] + exact[:1], strict=True):
        twice += x0 * y1 - x1 * y0
    return twice
