"""Interactive experiments for the tutorial notebooks.

Every experiment is built the same way (see :class:`Experiment`): ipywidgets
*controls* feed a pure *computation* (a library function, testable without a
notebook), whose result is *drawn* by updating matplotlib artists in place.
The notebooks only call the constructors in the submodules, one per notebook
topic.

ipywidgets is an optional dependency (the ``notebooks`` extra); importing
this package without it raises an ImportError that says what to install.
"""

from ._base import Experiment

__all__ = ["Experiment"]
