"""Shared fixtures for the core library tests.

Generic, library-independent helpers (geometry, test data) live in
``tests/geometry.py``, importable as ``geometry`` because pytest puts this
folder on ``sys.path``.  Test modules import helpers from there, never from
this file: with ``tests/browser/conftest.py`` also present, the module name
``conftest`` does not reliably mean this file.
"""

from __future__ import annotations

import pytest
from geometry import make_smooth_field


@pytest.fixture
def smooth_field():
    """Factory ``smooth_field(shape, seed, sigma=1.5)`` of smooth random images."""
    return make_smooth_field
