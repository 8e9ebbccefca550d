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
:mod:`.hierarchy`         which ring encloses which (parents, depth, shapes)
:mod:`.bands`             filled bands ``lo < value <= hi``
:mod:`.export`            shapely, GeoJSON, SVG and matplotlib output
:mod:`.metaballs`         the particle system of the metaballs animation
:mod:`.plotting`          the drawing functions of notebooks and figures
:mod:`.figures`           the blog's figures (``python -m marching_squares.figures``)
:mod:`.trace`             ``marching-squares trace``: image file to SVG/GeoJSON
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
from .bands import Band, bands
from .case_table import CASE_EDGES, case_edges
from .contours import Contours
from .dual_grid import cell_cases
from .gluing import glue_rings
from .interpolation import interpolate_vertices
from .metaballs import Metaballs, metaball_field
from .pipeline import marching_squares
from .threshold import threshold

__version__ = "0.1.0"

__all__ = [
    "marching_squares",
    "bands",
    "Contours",
    "Band",
    "SaddleRule",
    "threshold",
    "cell_cases",
    "CASE_EDGES",
    "case_edges",
    "interpolate_vertices",
    "glue_rings",
    "Metaballs",
    "metaball_field",
    "__version__",
]
