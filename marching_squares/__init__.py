"""marching-squares: the marching squares method, taught step by step and fast.

The public face of the package.  The work lives in one module per step of
the method:

========================  =================================================
:mod:`.threshold`         step 1, the binary mask
:mod:`.dual_grid`         step 2, cells and their case numbers
:mod:`.case_table`        the 16 cases as oriented edges (data)
:mod:`.indexing`          vertex ids from the grid edge they lie on
:mod:`.interpolation`     step 4, vertex positions on their grid edges
:mod:`.gluing`            step 5, edges into rings (cycles of a successor array)
:mod:`.border`            padding and the image border
:mod:`.saddles`           the ambiguous cases 5 and 10
:mod:`.pipeline`          :func:`marching_squares`, composing the steps
:mod:`.contours`          the :class:`Contours` result
========================  =================================================

Examples
--------
>>> import numpy as np
>>> from marching_squares import marching_squares
>>> yy, xx = np.mgrid[:32, :32]
>>> c = marching_squares(np.hypot(xx - 15.5, yy - 15.5), 10.0)   # a hole
>>> len(c), bool(c.signed_areas()[0] < 0)
(2, False)
"""

from ._options import SaddleRule
from .case_table import CASE_EDGES, case_edges
from .contours import Contours
from .dual_grid import cell_cases
from .gluing import glue_rings
from .interpolation import interpolate_vertices
from .pipeline import marching_squares
from .threshold import threshold

__version__ = "0.1.0"

__all__ = [
    "marching_squares",
    "Contours",
    "SaddleRule",
    "threshold",
    "cell_cases",
    "CASE_EDGES",
    "case_edges",
    "interpolate_vertices",
    "glue_rings",
    "__version__",
]
