"""Optional dependencies: import them where they are needed, with a helpful error.

The core of the package (:func:`marching_squares.marching_squares`, bands,
the ring hierarchy, GeoJSON and SVG text) needs only NumPy and SciPy.  Drawing
needs matplotlib, shapely output needs shapely and reading image files needs
Pillow; each comes with an extra of the ``marching-squares`` distribution.
:func:`import_optional` imports such a module at the point of use and, when
it is missing, raises an :class:`ImportError` that says what needed it and
which command installs it.
"""

from __future__ import annotations

import importlib
from types import ModuleType

__all__ = ["import_optional", "install_hint"]

#: The distribution name that ``pip install`` takes.
DISTRIBUTION = "marching-squares"

#: Import names whose distribution (what pip installs) is called otherwise.
DISTRIBUTION_OF = {"PIL": "Pillow", "skimage": "scikit-image", "yaml": "PyYAML"}


def install_hint(extra: str) -> str:
    """The command that installs the extra ``extra`` of marching-squares.

    Parameters
    ----------
    extra : str
        The name of an extra in ``pyproject.toml`` (``"plot"``, ``"geo"``, ...).

    Returns
    -------
    str

    Examples
    --------
    >>> install_hint("geo")
    'pip install "marching-squares[geo]"'
    """
    return f'pip install "{DISTRIBUTION}[{extra}]"'


def import_optional(module: str, *, extra: str, purpose: str) -> ModuleType:
    """Import an optional dependency, or explain how to install it.

    Parameters
    ----------
    module : str
        The module to import, e.g. ``"matplotlib.pyplot"`` or ``"PIL.Image"``.
    extra : str
        The extra of marching-squares that provides it, e.g. ``"plot"``.
    purpose : str
        What needs the module, as the start of a sentence, e.g.
        ``"Contours.plot()"``; it opens the error message.

    Returns
    -------
    module
        The imported module (for a dotted name, the submodule itself).

    Raises
    ------
    ImportError
        If the module (or a package it needs) cannot be imported.  The message
        reads ``"<purpose> needs <package>; install it with
        pip install "marching-squares[<extra>]""`` followed by the original
        error, where ``<package>`` is the distribution that provides the
        top-level module (``Pillow`` for ``PIL``); the original error is
        chained as ``__cause__`` and the top-level module is the error's
        ``name``.

    Examples
    --------
    >>> import_optional("math", extra="plot", purpose="this example").sqrt(4.0)
    2.0
    >>> import_optional("no_such_module_xyz", extra="plot", purpose="Contours.plot()")
    Traceback (most recent call last):
        ...
    ImportError: Contours.plot() needs no_such_module_xyz; install it with pip install "marching-squares[plot]" (No module named 'no_such_module_xyz')
    """  # noqa: E501
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        top_level = module.partition(".")[0]
        package = DISTRIBUTION_OF.get(top_level, top_level)
        message = f"{purpose} needs {package}; install it with {install_hint(extra)} ({exc})"
        raise ImportError(message, name=top_level) from exc
