"""String options in one place.

Every string-valued option of the library is an :class:`enum.Enum` here, and
:func:`as_option` turns a user's string (or member) into a member, listing the
valid choices in its error message.
"""

from __future__ import annotations

import enum

__all__ = ["SaddleRule", "as_option"]


class SaddleRule(str, enum.Enum):
    """How a saddle cell (case 5 or 10) is resolved.

    ``SEPARATE``
        Keep the two inside corners apart (scikit-image ``fully_connected="low"``).
    ``JOIN``
        Connect the two inside corners through the cell
        (scikit-image ``fully_connected="high"``).
    ``MEAN``
        Join them when the mean of the four corner values is above iso (the
        blog's proposal; the rule contourpy uses).
    ``ASYMPTOTIC``
        Join them when the saddle value of the bilinear interpolant is above
        iso (the asymptotic decider of Nielson and Hamann, 1991).
    """

    SEPARATE = "separate"
    JOIN = "join"
    MEAN = "mean"
    ASYMPTOTIC = "asymptotic"


def as_option(value, enum_type: type[enum.Enum], name: str):
    """Return the member of `enum_type` that `value` names.

    Parameters
    ----------
    value : str or enum_type
        A member, or its value as a string (case-insensitive).
    enum_type : Enum subclass
        The option's type.
    name : str
        The parameter's name, for the error message.

    Raises
    ------
    ValueError
        If `value` names no member; the message lists the valid choices.

    Examples
    --------
    >>> as_option("Mean", SaddleRule, "saddle")
    <SaddleRule.MEAN: 'mean'>
    """
    if isinstance(value, enum_type):
        return value
    if isinstance(value, str):
        key = value.strip().lower()
        for member in enum_type:
            if member.value == key:
                return member
    valid = ", ".join(repr(member.value) for member in enum_type)
    raise ValueError(f"{name} must be one of {valid}; got {value!r}")
