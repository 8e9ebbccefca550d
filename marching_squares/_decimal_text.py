"""Vectorized decimal text of many coordinates: the engine of the text exports.

Python's ``%``-formatting and :func:`json.dumps` turn every float into a string one at a
time, at about a microsecond each: a million vertices cost seconds.  Here the digits are
computed in NumPy instead.  Each number becomes an integer ``k`` and a count of decimals
``d`` (the number is ``k / 10**d``); the digits of ``k`` are looked up four at a time in a
table and laid out in a fixed-width row of bytes, the bytes a number does not use (leading
zeros, an absent sign) set to NUL.  The structure around the numbers (brackets,
separators) takes other columns of the same rows, and deleting the NUL bytes of the whole
array leaves the text.  The decimals are written as the digits
of ``10**d + (k mod 10**d)`` whose leading 1 the table shows as the decimal point.

Two ways of choosing ``k`` and ``d``:

* ``precision=p``: ``k = rint(x * 10**p)``, the digits of ``numpy.round(x, p)``
  (:func:`round_decimals`), so the text parses back to exactly that;
* ``precision=None``: the shortest of the 15-, 16- and 17-significant-digit roundings of
  ``x`` that parses back to ``x`` exactly.  Fifteen digits recover every decimal of at most
  15 digits, and the 17-digit rounding always parses back (its spacing is below 0.91
  ulp).  The 17 digits are computed exactly (Dekker's product); the tests of 16 and 15
  digits are exact in float64 (``k < 2**53``, a correctly rounded division).  A 16-digit
  decimal from ``2**53`` on is not tried, so a few per cent of values take a digit more
  than Python's ``repr``; they parse back exactly all the same.

Either way trailing zeros are dropped (``2.5``, ``3``) and there is no exponent.  Numbers
outside the fast path (magnitude below 0.01 with 17 digits, or from 1e15 on) are written
by Python's ``repr`` (which may use an exponent, valid in JSON and in SVG): their rows
hold one marker byte instead (rows as wide as the longest repr would triple the bytes of
every row for a single small number), and their texts are spliced in at the markers once
the text is decoded.
"""

from __future__ import annotations

import numpy as np

from ._exact import two_product

_EXACT_INTEGERS = 2.0**53
_NUL = 0  # the filler byte, deleted at the end
_MARKER = 1  # where the text of a number outside the fast path goes
_MARKER_TEXT = chr(_MARKER)
_POW10 = 10 ** np.arange(19, dtype=np.uint64)
#: Powers of ten, exact in float64 up to 1e22.
_POW10_FLOAT = 10.0 ** np.arange(23)
_TEN_THOUSAND = np.uint64(10000)
_LOG10_2 = 0.30102999566398120
#: Powers of ten 10**-6 .. 10**16 as floats, for the exponents of the fast path's range.
_POW10_SIGNED_FROM = -6
_POW10_SIGNED = 10.0 ** np.arange(-6, 17, dtype=np.float64)
_LEADING, _UNITS, _POINT = 1, 2, 3  # the kinds of digit groups, besides 0 (plain)


def _group_text(value: int, kind: int) -> bytes:
    """The four bytes of a group of digits: plain, or the first nonzero group of a number.

    A first group (`kind` not 0) has NUL for its leading zeros; the units group of an
    integer keeps its last "0"; the first group of a marked fraction (1 followed by
    the decimals) shows the marker 1 as the decimal point.
    """
    text = f"{value:04d}"
    if kind == 0:
        return text.encode()
    stripped = text.lstrip("0")
    if kind == _UNITS and not stripped:
        stripped = "0"
    if kind == _POINT and stripped:
        stripped = "." + stripped[1:]
    return stripped.rjust(4, "\0").encode()


#: The bytes of every group 0..9999 of each kind, at ``10000 * kind + value``, as uint32.
_GROUPS = np.frombuffer(
    b"".join(_group_text(value, kind) for kind in range(4) for value in range(10000)),
    dtype=np.uint32,
)


def round_decimals(values, precision: int) -> np.ndarray:
    """``numpy.round(values, precision)``, but whole numbers stay exactly as they are.

    (``numpy.round(78279222567223.0, 3)`` is 78279222567223.02: it divides by 1000.)
    The text of :func:`pair_text` with `precision` parses back to these values.

    Examples
    --------
    >>> round_decimals(np.array([2.0004, -1.25, 78279222567223.0]), 3).tolist()
    [2.0, -1.25, 78279222567223.0]
    """
    values = np.asarray(values, dtype=np.float64)
    return np.where(values == np.floor(values), values, np.round(values, precision)) + 0.0


def _strip_zeros(k: np.ndarray, d: np.ndarray) -> None:
    """Drop trailing zero decimals in place: (2500, 3) -> (25, 1)."""
    for step, power in ((4, np.uint64(10000)), (1, np.uint64(10))):
        where = np.flatnonzero((d >= step) & (k - (k // power) * power == 0))
        while where.size:
            k[where] //= power
            d[where] -= step
            rest = k[where]
            where = where[(d[where] >= step) & (rest - (rest // power) * power == 0)]


def _digit_groups(values: np.ndarray, groups: int, first_kind: int, out=None) -> np.ndarray:
    """The digits of unsigned integers in `groups` groups of four bytes (uint32).

    Leading zeros are NUL; the first nonzero group is of `first_kind` (see
    :func:`_group_text`), and with ``_UNITS`` a zero integer shows "0".  Written
    into `out` (shape (n, groups), uint32) when given.
    """
    rest = values.astype(np.uint64)
    columns = []
    for _ in range(groups):
        quotient = rest // _TEN_THOUSAND
        columns.append((rest - quotient * _TEN_THOUSAND).view(np.intp))
        rest = quotient
    columns.reverse()
    out = np.empty((values.size, groups), dtype=np.uint32) if out is None else out
    leading = None
    for number, group in enumerate(columns):
        kind = _LEADING if first_kind == _UNITS and number < groups - 1 else first_kind
        if leading is None:
            out[:, number] = _GROUPS[group + 10000 * kind]
            leading = group == 0
        else:
            out[:, number] = _GROUPS[group + (10000 * kind) * leading]
            leading &= group == 0
    return out


def _fixed_decimals(values: np.ndarray, precision: int):
    """``(k, d, fast)`` of ``numpy.round(values, precision)``."""
    scaled = np.rint(values * 10.0**precision)
    fast = np.abs(scaled) < _EXACT_INTEGERS
    k = np.abs(np.where(fast, scaled, 0.0)).astype(np.uint64)
    return k, np.full(values.size, precision, dtype=np.int64), fast


def _rounded_scaled(magnitude: np.ndarray, decimals: np.ndarray) -> np.ndarray:
    """``rint(magnitude * 10**decimals)`` computed exactly, as int64 (for results < 2**62)."""
    product, error = two_product(magnitude, _POW10_FLOAT[decimals])
    whole = np.rint(product)
    return whole.astype(np.int64) + np.rint((product - whole) + error).astype(np.int64)


def _decimal_exponent(positive: np.ndarray) -> np.ndarray:
    """``floor(log10(x))`` of positive normal floats, give or take one near a power of ten.

    From the binary exponent ``e`` (``2**e <= x < 2**(e + 1)``): ``floor(e log10 2)``
    is the decimal exponent or one less, decided by a comparison with a power of ten.
    (Many times faster than ``numpy.log10``; powers below 1 are rounded, so the result
    can be one off for x within an ulp of a power of ten.)
    """
    binary = (positive.view(np.int64) >> 52) - 1023
    lower = np.floor(binary * _LOG10_2).astype(np.int64)
    return lower + (positive >= _POW10_SIGNED[lower + 1 - _POW10_SIGNED_FROM])


def _shortest_decimals(values: np.ndarray):
    """``(k, d, fast)``: the shortest decimal of each value that parses back to it.

    ``k`` is first the 17-digit rounding of the value (the product by a power of ten is
    computed exactly with Dekker's algorithm), then rounded to 16 and to 15 digits; the
    shortest of these that parses back exactly is kept (the test is exact in float64 for
    ``k < 2**53``).  A value with a decimal of at most 15 digits gets that decimal: its
    17-digit rounding is the same decimal within a few units of the 17th digit.
    """
    magnitude = np.abs(values)
    in_range = (magnitude >= 1e-5) & (magnitude < 1e15)
    safe = np.where(in_range, magnitude, 1.0)
    d = 16 - _decimal_exponent(safe)
    k = _rounded_scaled(safe, d)
    # The exponent may be one off near a power of ten: then k has a digit too few or
    # too many (not both: one correction suffices).
    for off, wrong in ((1, k < 10**16), (-1, k >= 10**17)):
        where = np.flatnonzero(wrong)
        d[where] += off
        k[where] = _rounded_scaled(safe[where], d[where])
    k17, d17 = k.astype(np.uint64), d
    k = k17
    for fewer in (1, 2):  # 16 digits, then 15 (which wins where both parse back)
        power = _POW10[fewer]
        candidate = (k17 + power // np.uint64(2)) // power
        shorter = candidate.astype(np.float64)
        parses = (shorter < _EXACT_INTEGERS) & (shorter / _POW10_FLOAT[d17 - fewer] == safe)
        k = np.where(parses, candidate, k)
        d = np.where(parses, d17 - fewer, d)
    k[~in_range], d[~in_range] = 0, 0
    return k, d, in_range | (magnitude == 0)


def number_width(values, precision=None) -> tuple:
    """The decimal parts of `values` and the width of their rows: ``(parts, width)``."""
    values = np.asarray(values, dtype=np.float64).reshape(-1)
    # Whole numbers (one coordinate of most marching squares vertices) are their own
    # integer part, without decimals; only the others (`rest`) are taken apart.
    magnitude = np.abs(values)
    whole = (magnitude == np.floor(magnitude)) & (magnitude < _EXACT_INTEGERS)
    integer = np.where(whole, magnitude, 0.0).astype(np.uint64)
    fast = whole.copy()
    rest = np.flatnonzero(~whole)
    marked = np.zeros(0, dtype=np.uint64)  # of the `rest` only
    most_decimals = 0
    if rest.size:
        integer[rest], marked, fast[rest], most_decimals = _integer_and_fraction(
            values[rest], precision
        )
    int_groups = -(-len(str(int(integer.max(initial=0)))) // 4)
    fraction_groups = -(-(most_decimals + 1) // 4) if most_decimals else 0
    slow = np.flatnonzero(~fast)
    # A sign column only where some number needs one (not for -0, nor -0.0001 at 3).
    negative = values < 0
    if negative.any():
        negative &= integer > 0
        negative[rest] |= (values[rest] < 0) & (marked > 0)
    sign = int(negative.any())
    width = sign + 4 * (int_groups + fraction_groups) + (1 if slow.size else 0)
    parts = (values, precision, integer, rest, marked, negative, slow, int_groups, fraction_groups)
    return parts, width


def _integer_and_fraction(values, precision):
    """``(integer, marked, fast, most_decimals)`` of numbers that are not whole.

    `marked` is ``10**d`` plus the `d` decimals (its leading 1 becomes the decimal
    point), 0 for a number without decimals; numbers outside the fast path are 0 and 0.
    """
    if precision is None:
        k, d, fast = _shortest_decimals(values)
    else:
        k, d, fast = _fixed_decimals(values, precision)
    _strip_zeros(k, d)
    fast &= d <= 18  # the marked fraction 10**d + decimals must fit in uint64
    d[~fast], k[~fast] = 0, 0  # written by repr: their digits take no columns
    power = _POW10[d]
    integer = k // power
    marked = np.where(d > 0, power + (k - integer * power), 0)
    return integer, marked, fast, int(d.max(initial=0))


def write_numbers(out: np.ndarray, parts) -> tuple[np.ndarray, list[str]]:
    """Write the numbers of :func:`number_width` into the columns `out` (n, width).

    Returns the rows of the numbers outside the fast path and their texts: the rows
    hold a marker byte (``"\\x01"``) where :func:`splice_slow` puts the texts.
    """
    values, precision, integer, rest, marked, negative, slow, int_groups, fraction_groups = parts
    n, groups = values.size, int_groups + fraction_groups
    sign = int(negative.any())
    if sign:
        out[:, 0] = np.where(negative, ord("-"), _NUL)
    # The digit groups of each number side by side, copied into `out` as one item a row.
    digits = np.empty((n, groups), dtype=np.uint32)
    _digit_groups(integer, int_groups, _UNITS, digits[:, :int_groups])
    if fraction_groups:
        # Whole numbers get NUL groups; a marked 0 (no decimals) gives NUL groups too.
        digits[:, int_groups:] = 0
        digits[rest, int_groups:] = _digit_groups(marked, fraction_groups, _POINT)
    row_item = f"V{4 * groups}"
    out[:, sign : sign + 4 * groups].view(row_item)[:, 0] = digits.view(row_item)[:, 0]
    if not slow.size:
        return slow, []
    out[:, -1] = _NUL
    out[slow] = _NUL
    out[slow, -1] = _MARKER
    return slow, _slow_texts(values[slow], precision)


def _slow_texts(values, precision) -> list[str]:
    """The numbers outside the fast path, through Python's repr."""
    exact = values if precision is None else round_decimals(values, precision)
    texts = [repr(value) for value in exact.tolist()]
    return [text[:-2] if text.endswith(".0") else text for text in texts]


def splice_slow(text: str, texts: list[str]) -> str:
    """`text` with its marker bytes replaced by `texts`, in order."""
    if not texts:
        return text
    pieces = text.split(_MARKER_TEXT)
    spliced = [""] * (2 * len(pieces) - 1)
    spliced[::2], spliced[1::2] = pieces, texts
    return "".join(spliced)


def _without_nul(out: np.ndarray) -> str:
    """The text of the rows of bytes `out` with every NUL byte left out."""
    return out.tobytes().translate(None, b"\0").decode("ascii")


def token_table(tokens) -> np.ndarray:
    """Strings as rows of bytes padded with NUL: shape (len(tokens), width)."""
    width = max(1, max(len(token) for token in tokens))
    table = np.array([token.encode("ascii") for token in tokens], dtype=f"S{width}")
    return table.view(np.uint8).reshape(len(tokens), width)


def _token_rows(table: np.ndarray, codes: np.ndarray) -> np.ndarray:
    """``table[codes]``, gathered as one 8-byte word per row where the rows fit."""
    count, width = table.shape
    if width > 8:
        return table[codes]
    words = np.zeros((count, 8), dtype=np.uint8)
    words[:, :width] = table
    return words.view(np.uint64)[:, 0][codes].view(np.uint8).reshape(-1, 8)[:, :width]


def numbers_text(values, precision=None, separator=" ") -> str:
    """The text of each number followed by `separator`.

    Examples
    --------
    >>> numbers_text(np.array([2.5, -0.125, 3.0, 0.1, -0.0]))
    '2.5 -0.125 3 0.1 0 '
    >>> numbers_text(np.array([2.5, 1 / 3]), 3, ",")
    '2.5,0.333,'
    """
    parts, width = number_width(values, precision)
    ending = token_table([separator])
    out = np.empty((len(parts[0]), width + ending.shape[1]), dtype=np.uint8)
    out[:, width:] = ending[0]
    _, texts = write_numbers(out[:, :width], parts)
    return splice_slow(_without_nul(out), texts)


def pair_text(points, precision, prefix, middle, suffix, *, head="", tail="", chunk=1 << 17) -> str:
    """The text ``prefix[i] + x + middle + y + suffix[i]`` of every point, concatenated.

    Parameters
    ----------
    points : ndarray of float64, shape (n, 2)
    precision : int or None
        Decimals to round to, or None for the shortest text that parses back exactly.
    prefix, suffix : (tokens, codes)
        The strings before and after each point: ``tokens[codes[i]]``.
    middle : str
        Between the two numbers of a point.
    head, tail : str, optional
        Text before the first point and after the last.
    chunk : int, optional
        Points per block (bounds the memory used: about 60 bytes per point).

    Examples
    --------
    >>> pair_text(np.array([[0.5, 1.0], [2.0, -3.25]]), None,
    ...           (["[", ",["], np.array([0, 1])), ",", (["]"], np.array([0, 0])))
    '[0.5,1],[2,-3.25]'
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    before, between, after = (token_table(t) for t in (prefix[0], [middle], suffix[0]))
    pieces = [head]
    buffer = np.empty(0, dtype=np.uint8)  # reused: fresh memory would fault page by page
    for start in range(0, len(points), chunk):
        stop = min(start + chunk, len(points))
        xs, x_width = number_width(points[start:stop, 0], precision)
        ys, y_width = number_width(points[start:stop, 1], precision)
        widths = np.cumsum([0, before.shape[1], x_width, between.shape[1], y_width, after.shape[1]])
        if buffer.size < (stop - start) * widths[-1]:
            buffer = np.empty((stop - start) * widths[-1], dtype=np.uint8)
        out = buffer[: (stop - start) * widths[-1]].reshape(stop - start, widths[-1])
        out[:, : widths[1]] = _token_rows(before, prefix[1][start:stop])
        x_slow, x_texts = write_numbers(out[:, widths[1] : widths[2]], xs)
        out[:, widths[2] : widths[3]] = between[0]
        y_slow, y_texts = write_numbers(out[:, widths[3] : widths[4]], ys)
        out[:, widths[4] :] = _token_rows(after, suffix[1][start:stop])
        # The markers come row by row, x before y.
        order = np.argsort(np.concatenate([2 * x_slow, 2 * y_slow + 1]), kind="stable")
        both = x_texts + y_texts
        texts = [both[i] for i in order.tolist()]
        pieces.append(splice_slow(_without_nul(out), texts))
    pieces.append(tail)
    return "".join(pieces)
