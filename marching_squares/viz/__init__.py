"""The drawing layer: every figure, notebook and experiment draws through it.

Every function draws onto a Matplotlib :class:`~matplotlib.axes.Axes` that
you pass in, takes the package's own data (an image, an inside mask, an
array of case numbers, a :class:`~marching_squares.Contours`) and returns
the artists it made, so that you can restyle or remove them (see
:func:`remove_artists`).  Nothing here picks a backend or opens a window.

The drawings never recompute the method: compound paths come from
:func:`marching_squares.export.to_path`, shapes from
:mod:`marching_squares.hierarchy`, case numbers, saddle decisions and vertex
fractions from the library's own step functions.

Coordinates are the package's: (x, y) = (column, row), pixel centres at
integer coordinates, row 0 on top.  :func:`image_axes` sets up an axes in
that frame; use it first, then layer the other functions::

    fig, ax = plt.subplots()
    image_axes(ax, image.shape)
    plot_field(ax, image, values=True)
    plot_dual_grid(ax, image.shape)
    plot_contours(ax, marching_squares(image, iso), arrows=True)

=====================  ===========================================================
module                 draws
=====================  ===========================================================
:mod:`.images`         the pixel frame and grids, fields, masks, pixel and edge ids
:mod:`.cells`          case numbers, one cell's glyph, the case table
:mod:`.contours`       rings, shapes and holes, bands, the ring tree, vertex tables
:mod:`.charts`         timings, convergence, power laws, one edge's profile
=====================  ===========================================================

matplotlib is an optional dependency (the ``plot`` extra); importing this
package without it raises an ImportError that says what to install.
"""

from .._optional import import_optional

import_optional("matplotlib", extra="plot", purpose="marching_squares.viz (drawing)")

from ._style import (  # noqa: E402
    DEPTH_COLORS,
    GRID_COLOR,
    HIGHLIGHT_COLOR,
    INSIDE_COLOR,
    PAPER_COLOR,
    PIXEL_GRID_COLOR,
    SHAPE_COLORS,
    UNCROSSED_COLOR,
    flatten_artists,
    remove_artists,
)
from .cells import (  # noqa: E402
    case_colors,
    cell_axes,
    draw_side_edges,
    glyph_geometry,
    plot_case_glyph,
    plot_case_table,
    plot_cell_cases,
    plot_cell_order,
    side_midpoints,
)
from .charts import (  # noqa: E402
    plot_convergence,
    plot_edge_profile,
    plot_power_laws,
    plot_scaling,
    plot_step_times,
)
from .contours import (  # noqa: E402
    contour_segments,
    fill_bands,
    fill_shapes,
    label_rings,
    paint_rings,
    plot_contours,
    plot_ring_tree,
    plot_rule_comparison,
    plot_vertex_edges,
    plot_vertex_table,
)
from .images import (  # noqa: E402
    draw_image_outline,
    draw_pixel_grid,
    image_axes,
    plot_dual_grid,
    plot_edge_ids,
    plot_field,
    plot_mask,
    plot_pixel_indices,
    write_pixel_values,
)

__all__ = [
    "DEPTH_COLORS",
    "GRID_COLOR",
    "HIGHLIGHT_COLOR",
    "INSIDE_COLOR",
    "PAPER_COLOR",
    "PIXEL_GRID_COLOR",
    "SHAPE_COLORS",
    "UNCROSSED_COLOR",
    "flatten_artists",
    "remove_artists",
    "image_axes",
    "draw_image_outline",
    "draw_pixel_grid",
    "plot_dual_grid",
    "plot_field",
    "plot_mask",
    "plot_pixel_indices",
    "write_pixel_values",
    "plot_edge_ids",
    "plot_cell_cases",
    "case_colors",
    "glyph_geometry",
    "plot_case_glyph",
    "plot_cell_order",
    "cell_axes",
    "side_midpoints",
    "draw_side_edges",
    "plot_case_table",
    "contour_segments",
    "plot_contours",
    "plot_vertex_edges",
    "plot_vertex_table",
    "paint_rings",
    "fill_shapes",
    "fill_bands",
    "label_rings",
    "plot_ring_tree",
    "plot_rule_comparison",
    "plot_edge_profile",
    "plot_power_laws",
    "plot_scaling",
    "plot_step_times",
    "plot_convergence",
]
