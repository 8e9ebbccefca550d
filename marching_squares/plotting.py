"""Drawing helpers for the tutorial figures and notebooks.

Every function draws onto a Matplotlib :class:`~matplotlib.axes.Axes` that
you pass in, takes the package's own data (an image, an inside mask, an
array of case numbers, a :class:`~marching_squares.Contours`) and returns
the artists it made, so that you can restyle or remove them.  Nothing here
picks a backend or opens a window: the module works the same in a notebook
(inline backend) and in a script.

Coordinates are the package's: (x, y) = (column, row), pixel centres at
integer coordinates, row 0 on top.  :func:`image_axes` sets up an axes in
that frame (y pointing down, like :func:`~matplotlib.pyplot.imshow` with
``origin="upper"``); use it first, then layer the other functions::

    fig, ax = plt.subplots()
    image_axes(ax, image.shape)
    plot_field(ax, image, values=True)
    plot_dual_grid(ax, image.shape)
    plot_contours(ax, marching_squares(image, iso), arrows=True)

=============================  ===================================================
function                       draws
=============================  ===================================================
:func:`image_axes`             the pixel-centre frame, y down
:func:`draw_image_outline`     the image extent as a rectangle
:func:`draw_pixel_grid`        the pixel boundaries (half-integer lines)
:func:`plot_field`             the image as colours, optionally with its values
:func:`plot_mask`              the thresholded mask, as dots or as an image
:func:`plot_pixel_indices`     the flat index ``row * W + column`` of every pixel
:func:`plot_dual_grid`         the cells, with corners at pixel centres
:func:`plot_cell_cases`        the case number in every cell
:func:`plot_case_glyph`        one cell: corners, inside shading, oriented edges
:func:`plot_cell_order`        the corner names, weights and side numbers of a cell
:func:`plot_contours`          rings: filled shapes with holes, lines, arrows
:func:`plot_vertex_edges`      the grid edge (pixel pair) of every vertex
:func:`plot_vertex_table`      a table of vertex ids and their pixel pairs
:func:`shape_groups`           rings grouped into shapes (outer ring + holes)
=============================  ===================================================
"""

from __future__ import annotations

import numpy as np
from matplotlib import colors as mcolors
from matplotlib.collections import LineCollection
from matplotlib.patches import FancyArrowPatch, PathPatch, Rectangle
from matplotlib.path import Path

from .case_table import SADDLE_CASES, case_edges

__all__ = [
    "INSIDE_COLOR",
    "SHAPE_COLORS",
    "image_axes",
    "draw_image_outline",
    "draw_pixel_grid",
    "plot_field",
    "plot_mask",
    "plot_pixel_indices",
    "plot_dual_grid",
    "plot_cell_cases",
    "plot_case_glyph",
    "plot_cell_order",
    "plot_contours",
    "plot_vertex_edges",
    "plot_vertex_table",
    "shape_groups",
]

#: Fill colour of the inside (the blog's blue).
INSIDE_COLOR = "#5b9bd5"
#: Colours cycled through when every shape gets its own colour.
SHAPE_COLORS = (
    "#4e79a7",
    "#f28e2b",
    "#59a14f",
    "#e15759",
    "#edc948",
    "#b07aa1",
    "#76b7b2",
    "#ff9da7",
    "#9c755f",
    "#bab0ac",
)
#: Colour of the dual grid lines.
GRID_COLOR = "0.45"
#: Colour of the pixel boundary lines.
PIXEL_GRID_COLOR = "0.82"
#: Colour that marks open chain ends and highlighted items.
HIGHLIGHT_COLOR = "#d62728"

# Corner offsets (dx, dy) of A, B, C, D in a unit cell with D at the origin,
# y pointing down: A lower left, B lower right, C upper right, D upper left.
_CORNER_OFFSETS = np.array([[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]])
_CORNER_NAMES = ("A", "B", "C", "D")
_CORNER_WEIGHTS = (1, 2, 4, 8)


# -- frame -------------------------------------------------------------------


def _check_shape(shape) -> tuple[int, int]:
    try:
        height, width = (int(n) for n in shape)
    except (TypeError, ValueError):
        raise TypeError(f"shape must be a pair of integers (H, W), got {shape!r}") from None
    if height < 1 or width < 1:
        raise ValueError(f"shape must be positive, got {shape!r}")
    return height, width


def image_axes(ax, shape, *, margin=0.5, ticks=False, frame=False):
    """Set up `ax` in the pixel-centre frame of an image, y pointing down.

    Pixel ``(r, c)`` is centred at ``(x, y) = (c, r)``; the limits show the
    pixels in full (``margin=0.5``) with row 0 on top and equal scales on
    both axes.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : (int, int)
        Image shape ``(H, W)``.
    margin : float or (float, float), optional
        Space around the pixel centres, in pixels; a pair gives (x, y)
        margins.  Default 0.5, the image extent.
    ticks : bool, optional
        Keep the axis ticks (at integer pixel positions).  Default False.
    frame : bool, optional
        Keep the axes frame (spines).  Default False.

    Returns
    -------
    matplotlib.axes.Axes
        `ax`, for chaining.

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> [float(y) for y in image_axes(ax, (3, 4)).get_ylim()]   # row 0 on top
    [2.5, -0.5]
    """
    height, width = _check_shape(shape)
    mx, my = (margin, margin) if np.isscalar(margin) else margin
    ax.set_xlim(-mx, width - 1 + mx)
    ax.set_ylim(height - 1 + my, -my)
    ax.set_aspect("equal")
    if not ticks:
        ax.set_xticks([])
        ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(frame)
    return ax


def draw_image_outline(ax, shape, *, color="black", linewidth=1.5, **kwargs):
    """Draw the image extent ``[-0.5, W - 0.5] x [-0.5, H - 0.5]`` as a rectangle.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : (int, int)
        Image shape ``(H, W)``.
    color : color, optional
    linewidth : float, optional
    **kwargs
        Passed to :class:`~matplotlib.patches.Rectangle`.

    Returns
    -------
    matplotlib.patches.Rectangle
    """
    height, width = _check_shape(shape)
    kwargs.setdefault("zorder", 4)
    rect = Rectangle(
        (-0.5, -0.5), width, height, fill=False, edgecolor=color, linewidth=linewidth, **kwargs
    )
    ax.add_patch(rect)
    return rect


def draw_pixel_grid(ax, shape, *, color=PIXEL_GRID_COLOR, linewidth=0.8, **kwargs):
    """Draw the pixel boundaries, the lines at half-integer coordinates.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : (int, int)
        Image shape ``(H, W)``.
    color : color, optional
    linewidth : float, optional
    **kwargs
        Passed to :class:`~matplotlib.collections.LineCollection`.

    Returns
    -------
    matplotlib.collections.LineCollection
    """
    height, width = _check_shape(shape)
    xs = np.arange(width + 1) - 0.5
    ys = np.arange(height + 1) - 0.5
    segments = [((x, -0.5), (x, height - 0.5)) for x in xs]
    segments += [((-0.5, y), (width - 0.5, y)) for y in ys]
    kwargs.setdefault("zorder", 1)
    lines = LineCollection(segments, colors=color, linewidths=linewidth, **kwargs)
    ax.add_collection(lines, autolim=False)
    return lines


def plot_dual_grid(ax, shape, *, color=GRID_COLOR, linewidth=1.0, linestyle="-", **kwargs):
    """Draw the dual grid: cells whose corners are the pixel centres.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : (int, int)
        Image shape ``(H, W)``; the grid has ``(H - 1) x (W - 1)`` cells.
    color : color, optional
    linewidth : float, optional
    linestyle : str, optional
    **kwargs
        Passed to :class:`~matplotlib.collections.LineCollection`.

    Returns
    -------
    matplotlib.collections.LineCollection
    """
    height, width = _check_shape(shape)
    segments = [((x, 0.0), (x, height - 1.0)) for x in range(width)]
    segments += [((0.0, y), (width - 1.0, y)) for y in range(height)]
    kwargs.setdefault("zorder", 1.5)
    lines = LineCollection(
        segments, colors=color, linewidths=linewidth, linestyles=linestyle, **kwargs
    )
    ax.add_collection(lines, autolim=False)
    return lines


# -- images ------------------------------------------------------------------


def _text_colors(rgba) -> list[str]:
    """Black or white, whichever reads better on each background colour."""
    rgb = np.asarray(rgba, dtype=float)[..., :3]
    luminance = rgb @ np.array([0.299, 0.587, 0.114])
    return ["black" if lum > 0.55 else "white" for lum in np.ravel(luminance)]


def plot_field(
    ax,
    image,
    *,
    values=False,
    cmap="viridis",
    vmin=None,
    vmax=None,
    alpha=1.0,
    fmt="{:.1f}",
    fontsize=None,
    text_color="auto",
    show_image=True,
    **kwargs,
):
    """Show a scalar field as colours, pixel ``(r, c)`` centred at ``(c, r)``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    image : array_like, shape (H, W)
    values : bool, optional
        Write every pixel's value at its centre.  Default False.
    cmap, vmin, vmax, alpha
        As for :meth:`~matplotlib.axes.Axes.imshow`.
    fmt : str, optional
        Format of the written values.  Default ``"{:.1f}"``.
    fontsize : float, optional
        Size of the written values.
    text_color : color or "auto", optional
        Colour of the written values; ``"auto"`` picks black or white
        against each pixel's colour.
    show_image : bool, optional
        Draw the colours; False writes the values only.  Default True.
    **kwargs
        Passed to :meth:`~matplotlib.axes.Axes.imshow`.

    Returns
    -------
    matplotlib.image.AxesImage or None
        The image, or None when ``show_image`` is False.

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> im = plot_field(ax, [[0.0, 1.0], [2.0, 3.0]], values=True)
    >>> [t.get_text() for t in ax.texts]
    ['0.0', '1.0', '2.0', '3.0']
    """
    data = np.asarray(image, dtype=float)
    if data.ndim != 2:
        raise ValueError(f"image must be 2-D, got shape {data.shape}")
    height, width = data.shape
    im = None
    if show_image:
        kwargs.setdefault("interpolation", "nearest")
        kwargs.setdefault("zorder", 0)
        im = ax.imshow(
            data,
            cmap=cmap,
            vmin=vmin,
            vmax=vmax,
            alpha=alpha,
            origin="upper",
            extent=(-0.5, width - 0.5, height - 0.5, -0.5),
            **kwargs,
        )
    if values:
        if text_color == "auto":
            if im is not None:
                rgba = im.cmap(im.norm(data))
                if alpha is not None and alpha < 1:
                    rgba = alpha * rgba + (1 - alpha) * np.ones_like(rgba)
                colours = _text_colors(rgba)
            else:
                colours = ["black"] * data.size
        else:
            colours = [text_color] * data.size
        for k, value in enumerate(data.ravel()):
            r, c = divmod(k, width)
            ax.text(
                c,
                r,
                fmt.format(value),
                ha="center",
                va="center",
                color=colours[k],
                fontsize=fontsize,
                zorder=5,
            )
    return im


def plot_mask(
    ax,
    inside,
    *,
    style="dots",
    size=60.0,
    inside_color="black",
    outside_color="white",
    edgecolor="black",
    linewidth=1.0,
    labels=None,
    zorder=3,
):
    """Show a thresholded mask, as dots at the pixel centres or as an image.

    The blog's convention: inside pixels (value above iso) are black dots,
    outside pixels white ones.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    inside : array_like of bool, shape (H, W)
        True for inside pixels, as returned by
        :func:`marching_squares.threshold`.
    style : {"dots", "image"}, optional
        ``"dots"`` (default) draws a circle at every pixel centre;
        ``"image"`` fills every pixel with its colour.
    size : float, optional
        Dot area in points squared (``"dots"`` only).  Default 60.
    inside_color, outside_color : color, optional
    edgecolor : color, optional
        Outline of the dots.
    linewidth : float, optional
        Outline width of the dots.
    labels : (str, str), optional
        Legend labels for the inside and the outside dots.
    zorder : float, optional

    Returns
    -------
    list of artists
        Two scatter collections (inside, outside) or one image.

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> dots = plot_mask(ax, [[True, False], [False, False]])
    >>> [len(d.get_offsets()) for d in dots]
    [1, 3]
    """
    mask = np.asarray(inside, dtype=bool)
    if mask.ndim != 2:
        raise ValueError(f"inside must be a 2-D mask, got shape {mask.shape}")
    height, width = mask.shape
    if style == "image":
        cmap = mcolors.ListedColormap([outside_color, inside_color])
        im = ax.imshow(
            mask.astype(np.uint8),
            cmap=cmap,
            vmin=0,
            vmax=1,
            interpolation="nearest",
            origin="upper",
            extent=(-0.5, width - 0.5, height - 0.5, -0.5),
            zorder=0,
        )
        return [im]
    if style != "dots":
        raise ValueError(f"style must be 'dots' or 'image', got {style!r}")
    rows, cols = np.nonzero(mask)
    out_rows, out_cols = np.nonzero(~mask)
    inside_label, outside_label = labels if labels is not None else (None, None)
    common = dict(s=size, edgecolors=edgecolor, linewidths=linewidth, zorder=zorder)
    dots_in = ax.scatter(cols, rows, c=inside_color, label=inside_label, **common)
    dots_out = ax.scatter(out_cols, out_rows, c=outside_color, label=outside_label, **common)
    return [dots_in, dots_out]


def plot_pixel_indices(ax, shape, *, fontsize=None, color="0.35", offset=(0.0, 0.0), **kwargs):
    """Write the flat index ``row * W + column`` of every pixel.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    shape : (int, int)
        Image shape ``(H, W)``.
    fontsize : float, optional
    color : color, optional
    offset : (float, float), optional
        Shift of the text from the pixel centre, in pixels (x, y).
    **kwargs
        Passed to :meth:`~matplotlib.axes.Axes.text`.

    Returns
    -------
    list of matplotlib.text.Text
    """
    height, width = _check_shape(shape)
    kwargs.setdefault("zorder", 5)
    kwargs.setdefault("ha", "center")
    kwargs.setdefault("va", "center")
    texts = []
    for r in range(height):
        for c in range(width):
            texts.append(
                ax.text(
                    c + offset[0],
                    r + offset[1],
                    str(r * width + c),
                    fontsize=fontsize,
                    color=color,
                    **kwargs,
                )
            )
    return texts


def plot_cell_cases(
    ax,
    cases,
    *,
    fontsize=None,
    color="black",
    saddle_color=HIGHLIGHT_COLOR,
    hide=(),
    **kwargs,
):
    """Write the case number of every cell at the cell centre.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    cases : array_like of int, shape (H - 1, W - 1)
        Case numbers, as from :func:`marching_squares.cell_cases` or
        :attr:`Contours.cases <marching_squares.Contours.cases>`; cell
        ``(r, c)`` is centred at ``(c + 0.5, r + 0.5)``.
    fontsize : float, optional
    color : color, optional
    saddle_color : color, optional
        Colour of the saddle cases 5 and 10.
    hide : collection of int, optional
        Case numbers not to write (for example ``(0, 15)``).
    **kwargs
        Passed to :meth:`~matplotlib.axes.Axes.text`.

    Returns
    -------
    list of matplotlib.text.Text

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> [t.get_text() for t in plot_cell_cases(ax, [[0, 5, 15]], hide=(15,))]
    ['0', '5']
    """
    grid = np.asarray(cases)
    if grid.ndim != 2:
        raise ValueError(f"cases must be 2-D, got shape {grid.shape}")
    kwargs.setdefault("zorder", 5)
    kwargs.setdefault("ha", "center")
    kwargs.setdefault("va", "center")
    hidden = {int(h) for h in hide}
    texts = []
    for (r, c), case in np.ndenumerate(grid):
        case = int(case)
        if case in hidden:
            continue
        tint = saddle_color if case in SADDLE_CASES else color
        texts.append(ax.text(c + 0.5, r + 0.5, str(case), fontsize=fontsize, color=tint, **kwargs))
    return texts


# -- one cell ----------------------------------------------------------------


def _cell_inside_polygons(case, joined, crossings, corners):
    """Polygons covering the inside part of one cell.

    ``crossings[s]`` is the point where the contour crosses side ``s`` and
    ``corners[k]`` the position of corner ``k`` (A, B, C, D).  Each piece
    starts with an edge of the case table and then follows the cell
    boundary (corner ``s``, side ``s - 1``, ...) until it meets the start of
    the next edge, which keeps the inside on the left of every edge.
    """
    if case == 0:
        return [corners.copy()]
    edges = dict(case_edges(case, joined))
    polygons = []
    unused = set(edges)
    while unused:
        start = min(unused)
        points = []
        side = start
        while True:
            unused.discard(side)
            end = edges[side]
            points.append(crossings[side])
            points.append(crossings[end])
            side = end
            while True:
                points.append(corners[side])
                side = (side - 1) % 4
                if side in edges:
                    break
            if side == start:
                break
        polygons.append(np.array(points))
    return polygons


def plot_case_glyph(
    ax,
    case=None,
    joined=None,
    *,
    values=None,
    iso=None,
    origin=(0.0, 0.0),
    size=1.0,
    inside_color=INSIDE_COLOR,
    edge_color="black",
    arrows=True,
    corner_labels=False,
    show_values=None,
    centre=False,
    fmt="{:g}",
    dot_size=40.0,
    linewidth=2.0,
    fontsize=None,
    label=None,
    zorder=2,
):
    """Draw one cell of the dual grid: corners, inside shading, oriented edges.

    The cell is drawn as displayed in an image, y pointing down (use it on
    axes set up by :func:`image_axes` or with an inverted y axis): corner D
    is at `origin` (upper left), C upper right, B lower right, A lower left.
    Inside corners are black dots, outside corners white ones, the inside
    part of the cell is shaded and the edges of the case table are drawn
    as arrows with the inside on their left in the (x, y) frame.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    case : int, optional
        Case number 0 to 15.  May be omitted when `values` and `iso` are
        given.
    joined : bool, optional
        For the saddle cases 5 and 10: whether the inside corners are
        connected through the cell.  Default: from the mean of `values`
        (mean above iso joins, the blog's virtual centre pixel) when given,
        else False.
    values : sequence of 4 floats, optional
        Corner values in the order A, B, C, D.  With `iso` they place the
        crossings by linear interpolation (otherwise at side midpoints).
    iso : float, optional
        The iso value; needed with `values`.
    origin : (float, float), optional
        Position of corner D (the upper left one).  Default ``(0, 0)``.
    size : float, optional
        Side length of the cell.  Default 1.
    inside_color, edge_color : color, optional
    arrows : bool, optional
        Draw the edges as arrows (default) rather than plain lines.
    corner_labels : bool, optional
        Write the corner names A, B, C, D next to the corners.
    show_values : bool, optional
        Write the corner values next to the corners (default: when `values`
        is given).
    centre : bool, optional
        Draw the virtual centre pixel, with the mean of `values`.
    fmt : str, optional
        Format of the written corner values and mean.  Default ``"{:g}"``.
    dot_size : float, optional
        Corner dot area in points squared.
    linewidth : float, optional
        Width of the contour edges.
    fontsize : float, optional
    label : str, optional
        Text written above the cell.
    zorder : float, optional

    Returns
    -------
    dict
        The artists, under ``"cell"``, ``"inside"``, ``"edges"``,
        ``"corners"`` and ``"texts"``.

    Raises
    ------
    ValueError
        If `case` is not 0 to 15, or neither `case` nor `values` and `iso`
        are given, or `values` does not have four entries or gives another
        case than `case`.

    Examples
    --------
    >>> import matplotlib.figure
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> artists = plot_case_glyph(ax, 14)        # only A inside
    >>> len(artists["edges"]), len(artists["inside"])
    (1, 1)
    >>> artists = plot_case_glyph(ax, values=(2, 1, 2, 1), iso=1.5)  # saddle
    >>> len(artists["edges"])
    2
    """
    x0, y0 = origin
    corners = np.array([x0, y0]) + size * _CORNER_OFFSETS
    corner_values = None
    if values is not None:
        corner_values = np.asarray(values, dtype=float).ravel()
        if corner_values.shape != (4,):
            raise ValueError(f"values must hold 4 corner values (A, B, C, D), got {values!r}")
        if iso is None:
            raise ValueError("iso is needed with values")
    if corner_values is not None:
        from_values = int(np.dot(corner_values <= iso, _CORNER_WEIGHTS))
        if case is None:
            case = from_values
        elif case != from_values:
            raise ValueError(
                f"case {case!r} does not match the corner values {values!r} at iso={iso!r}, "
                f"which give case {from_values}"
            )
    elif case is None:
        raise ValueError("give a case number, or values and iso")
    case_edges(case)  # validates the case number
    case = int(case)
    inside = [not (case >> k) & 1 for k in range(4)]
    if joined is None:
        joined = bool(corner_values is not None and corner_values.mean() > iso)

    # Where the contour crosses each side: interpolated or at the midpoint.
    crossings = np.empty((4, 2))
    for side in range(4):
        p0, p1 = corners[side], corners[(side + 1) % 4]
        t = 0.5
        if corner_values is not None:
            v0, v1 = corner_values[side], corner_values[(side + 1) % 4]
            if v0 != v1:
                t = float(np.clip((iso - v0) / (v1 - v0), 0.0, 1.0))
        crossings[side] = p0 + t * (p1 - p0)

    artists = {"texts": []}
    artists["cell"] = ax.add_patch(
        Rectangle(
            (x0, y0), size, size, fill=False, edgecolor="0.55", linewidth=1.0, zorder=zorder
        )
    )
    artists["inside"] = []
    if case != 15:
        for polygon in _cell_inside_polygons(case, joined, crossings, corners):
            patch = PathPatch(
                Path(polygon, closed=False),
                facecolor=inside_color,
                edgecolor="none",
                zorder=zorder - 0.5,
            )
            ax.add_patch(patch)
            artists["inside"].append(patch)

    artists["edges"] = []
    for start, end in case_edges(case, joined):
        if arrows:
            edge = FancyArrowPatch(
                crossings[start],
                crossings[end],
                arrowstyle="-|>,head_length=0.5,head_width=0.25",
                mutation_scale=12 * linewidth / 2.0,
                color=edge_color,
                linewidth=linewidth,
                shrinkA=0,
                shrinkB=0,
                zorder=zorder + 1,
            )
            ax.add_patch(edge)
        else:
            (edge,) = ax.plot(
                *np.transpose([crossings[start], crossings[end]]),
                color=edge_color,
                linewidth=linewidth,
                zorder=zorder + 1,
                solid_capstyle="round",
            )
        artists["edges"].append(edge)

    artists["corners"] = ax.scatter(
        corners[:, 0],
        corners[:, 1],
        s=dot_size,
        c=["black" if k else "white" for k in inside],
        edgecolors="black",
        linewidths=1.0,
        zorder=zorder + 2,
    )

    # Text positions just outside the corners.
    away = 0.13 * size
    shifts = np.array([[-1, 1], [1, 1], [1, -1], [-1, -1]]) * away
    if corner_labels:
        for k, name in enumerate(_CORNER_NAMES):
            x, y = corners[k] + shifts[k]
            artists["texts"].append(
                ax.text(x, y, name, ha="center", va="center", fontsize=fontsize, zorder=zorder + 3)
            )
    if show_values is None:
        show_values = corner_values is not None
    if show_values and corner_values is not None:
        for k in range(4):
            x, y = corners[k] + shifts[k] * np.array([1.0, 1.0])
            artists["texts"].append(
                ax.text(
                    x,
                    y,
                    fmt.format(corner_values[k]),
                    ha="center",
                    va="center",
                    fontsize=fontsize,
                    zorder=zorder + 3,
                )
            )
    if centre:
        if corner_values is None:
            raise ValueError("centre=True needs values and iso")
        mean = float(corner_values.mean())
        centre_xy = np.array([x0, y0]) + 0.5 * size
        artists["centre"] = ax.scatter(
            [centre_xy[0]],
            [centre_xy[1]],
            s=dot_size,
            c=["black" if mean > iso else "white"],
            edgecolors=HIGHLIGHT_COLOR,
            linewidths=1.5,
            marker="D",
            zorder=zorder + 2,
        )
        artists["texts"].append(
            ax.text(
                centre_xy[0],
                centre_xy[1] + 0.16 * size,
                fmt.format(mean),
                ha="center",
                va="top",
                color=HIGHLIGHT_COLOR,
                fontsize=fontsize,
                zorder=zorder + 3,
            )
        )
    if label is not None:
        artists["texts"].append(
            ax.text(
                x0 + 0.5 * size,
                y0 - 0.2 * size,
                label,
                ha="center",
                va="bottom",
                fontsize=fontsize,
                zorder=zorder + 3,
            )
        )
    return artists


def plot_cell_order(ax, *, origin=(0.0, 0.0), size=1.0, fontsize=None, pixels=True, zorder=2):
    """Draw one cell with its corner names, weights, order and side numbers.

    Corners A (lower left), B, C, D follow each other counter-clockwise as
    displayed (y pointing down) and carry the weights 1, 2, 4 and 8; side
    ``k`` runs from corner ``k`` to corner ``k + 1`` (0 bottom, 1 right,
    2 top, 3 left).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes with the y axis pointing down (see :func:`image_axes`).
    origin : (float, float), optional
        Position of corner D (the upper left one).
    size : float, optional
        Side length of the cell.
    fontsize : float, optional
    pixels : bool, optional
        Also write the pixel of every corner, ``(r + 1, c)`` for A and so on.
    zorder : float, optional

    Returns
    -------
    list of artists
    """
    x0, y0 = origin
    corners = np.array([x0, y0]) + size * _CORNER_OFFSETS
    artists = [
        ax.add_patch(
            Rectangle(
                (x0, y0), size, size, fill=False, edgecolor="0.55", linewidth=1.0, zorder=zorder
            )
        )
    ]
    # Arrows along the sides, in the order A -> B -> C -> D -> A.
    inset = 0.12 * size
    for k in range(4):
        p0, p1 = corners[k], corners[(k + 1) % 4]
        direction = (p1 - p0) / size
        arrow = FancyArrowPatch(
            p0 + inset * direction,
            p1 - inset * direction,
            arrowstyle="-|>,head_length=0.6,head_width=0.3",
            mutation_scale=14,
            color=INSIDE_COLOR,
            linewidth=2.0,
            zorder=zorder + 1,
        )
        ax.add_patch(arrow)
        artists.append(arrow)
        middle = 0.5 * (p0 + p1)
        inward = np.array([x0, y0]) + 0.5 * size - middle
        inward /= np.hypot(*inward)
        side_xy = middle + 0.12 * size * inward
        artists.append(
            ax.text(
                *side_xy,
                f"{k}",
                ha="center",
                va="center",
                color="0.3",
                fontsize=fontsize * 0.8 if fontsize else None,
                zorder=zorder + 3,
            )
        )
    artists.append(
        ax.scatter(
            corners[:, 0],
            corners[:, 1],
            s=90,
            c="white",
            edgecolors="black",
            linewidths=1.2,
            zorder=zorder + 2,
        )
    )
    offsets = ("(r+1, c)", "(r+1, c+1)", "(r, c+1)", "(r, c)")
    shifts = np.array([[-1, 1], [1, 1], [1, -1], [-1, -1]]) * 0.11 * size
    for k, name in enumerate(_CORNER_NAMES):
        x, y = corners[k] + shifts[k]
        ha = "right" if shifts[k, 0] < 0 else "left"
        va = "top" if shifts[k, 1] > 0 else "bottom"
        text = f"{name} = {_CORNER_WEIGHTS[k]}"
        artists.append(
            ax.text(
                x,
                y,
                text,
                ha=ha,
                va=va,
                fontsize=fontsize,
                fontweight="bold",
                zorder=zorder + 3,
            )
        )
        if pixels:
            dy = 0.16 * size if va == "top" else -0.16 * size
            artists.append(
                ax.text(
                    x,
                    y + dy,
                    offsets[k],
                    ha=ha,
                    va=va,
                    color="0.35",
                    fontsize=fontsize * 0.8 if fontsize else None,
                    zorder=zorder + 3,
                )
            )
    return artists


# -- contours ----------------------------------------------------------------


def _ring_arrays(contours):
    """Vertices, offsets and closed flags of a Contours as plain arrays."""
    vertices = np.asarray(contours.vertices, dtype=float).reshape(-1, 2)
    offsets = np.asarray(contours.offsets, dtype=np.int64)
    closed = np.asarray(contours.closed, dtype=bool)
    return vertices, offsets, closed


def shape_groups(contours):
    """Group the closed rings into shapes: an outer ring with its holes.

    A hole (negative signed area) belongs to the smallest outer ring
    (positive signed area) that contains it; a shape inside a hole is a
    shape of its own.  Open chains are left out.  When every ring is closed
    this is :meth:`Contours.shapes`, the library's hierarchy; with open
    chains (``pad=False``) the closed rings are tested for containment.

    Parameters
    ----------
    contours : Contours

    Returns
    -------
    list of list of int
        One list per shape: the outer ring index first, then its holes, in
        ring order.  Shapes are sorted by their outer ring index; a hole
        with no enclosing ring (only possible with open chains around it)
        makes a group of its own.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> ring = np.zeros((9, 9)); ring[1:8, 1:8] = 1; ring[3:6, 3:6] = 0
    >>> ring[4, 4] = 1                      # a dot inside the hole
    >>> shape_groups(marching_squares(ring, 0.5))
    [[0, 1], [2]]
    """
    closed = np.asarray(contours.closed, dtype=bool)
    if closed.all() and hasattr(contours, "shapes"):
        # All rings closed: the library's hierarchy knows the nesting exactly.
        return [[int(outer), *(int(h) for h in holes)] for outer, holes in contours.shapes()]
    # With open chains there is no hierarchy: test containment directly.
    vertices, offsets, closed = _ring_arrays(contours)
    areas = np.asarray(contours.signed_areas())
    ring_ids = np.flatnonzero(closed)
    outers = [k for k in ring_ids if areas[k] > 0]
    holes = [k for k in ring_ids if areas[k] < 0]
    parent = {}
    if holes and outers:
        probes = vertices[offsets[holes]]
        best_area = np.full(len(holes), np.inf)
        best = np.full(len(holes), -1)
        for k in outers:
            path = Path(vertices[offsets[k] : offsets[k + 1]])
            inside = path.contains_points(probes)
            better = inside & (areas[k] < best_area)
            best_area[better] = areas[k]
            best[better] = k
        parent = {h: int(b) for h, b in zip(holes, best, strict=True) if b >= 0}
    groups = {int(k): [int(k)] for k in outers}
    for h in holes:
        if h in parent:
            groups[parent[h]].append(int(h))
        else:
            groups[int(h)] = [int(h)]
    return [groups[k] for k in sorted(groups)]


def _compound_path(vertices, offsets, ring_ids):
    """One Path holding the given rings, each closed."""
    pieces, codes = [], []
    for k in ring_ids:
        ring = vertices[offsets[k] : offsets[k + 1]]
        if len(ring) < 3:
            continue
        pieces.append(np.vstack([ring, ring[:1]]))
        code = np.full(len(ring) + 1, Path.LINETO, dtype=Path.code_type)
        code[0] = Path.MOVETO
        code[-1] = Path.CLOSEPOLY
        codes.append(code)
    if not pieces:
        return None
    return Path(np.vstack(pieces), np.concatenate(codes))


def _shape_color_list(colors, count):
    """`count` colours from "auto", a colormap name or a list, cycling."""
    if isinstance(colors, str):
        if colors == "auto":
            palette = list(SHAPE_COLORS)
        else:
            import matplotlib

            try:
                cmap = matplotlib.colormaps[colors]
            except KeyError:
                raise ValueError(
                    f"colors must be 'auto', a colormap name or a list of colours, "
                    f"got {colors!r}"
                ) from None
            if isinstance(cmap, mcolors.ListedColormap) and cmap.N <= 20:
                palette = [cmap(i) for i in range(cmap.N)]
            else:
                palette = [cmap(v) for v in np.linspace(0.1, 0.9, max(count, 1))]
    else:
        palette = list(colors)
    if not palette:
        raise ValueError("colors must not be empty")
    return [palette[i % len(palette)] for i in range(count)]


def plot_contours(
    ax,
    contours,
    *,
    fill=True,
    color=INSIDE_COLOR,
    colors=None,
    alpha=1.0,
    edgecolor="black",
    linewidth=1.5,
    linestyle="-",
    arrows=False,
    number_edges=False,
    vertices=False,
    vertex_marker="s",
    vertex_size=20.0,
    vertex_color=None,
    mark_ends=True,
    fontsize=None,
    zorder=2,
):
    """Draw the rings of a :class:`~marching_squares.Contours`.

    Closed rings are filled as shapes with their holes left empty: all the
    rings go into one compound path (or one path per shape with `colors`),
    and because holes run the other way round from outer rings, the
    non-zero fill rule leaves them open.  Open chains (``pad=False``) are
    drawn as lines, with their dangling ends marked.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    contours : Contours
    fill : bool, optional
        Fill the closed rings.  Default True.
    color : color, optional
        Fill colour when `colors` is not given.
    colors : "auto", colormap name or sequence of colors, optional
        Give every shape (outer ring + holes, see :func:`shape_groups`) and
        every open chain its own colour, cycling through the list.
    alpha : float, optional
        Fill opacity.
    edgecolor : color or None, optional
        Colour of the ring outlines; None draws no outline (and no arrows).
    linewidth : float, optional
    linestyle : str, optional
    arrows : bool, optional
        Draw every edge as an arrow from one vertex to the next, showing
        the orientation.  Default False.
    number_edges : bool, optional
        Write every edge's number (its position in the vertex array, so
        numbering runs along each ring) next to it, on its outer side.
    vertices : bool, optional
        Mark the vertices.
    vertex_marker : str, optional
        Marker of the vertices.  Default ``"s"`` (square).
    vertex_size : float, optional
        Vertex marker area in points squared.
    vertex_color : color, optional
        Vertex colour; default `edgecolor`.
    mark_ends : bool, optional
        Mark the two ends of open chains in red.  Default True.
    fontsize : float, optional
        Size of the edge numbers.
    zorder : float, optional

    Returns
    -------
    dict
        The artists: ``"fills"`` (list of PathPatch), ``"lines"``,
        ``"arrows"``, ``"vertices"``, ``"ends"``, ``"numbers"``.

    Examples
    --------
    >>> import numpy as np, matplotlib.figure
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((7, 7)); image[1:6, 1:6] = 1; image[3, 3] = 0
    >>> ax = matplotlib.figure.Figure().add_subplot()
    >>> artists = plot_contours(ax, marching_squares(image, 0.5))
    >>> len(artists["fills"])                  # one compound path, hole included
    1
    """
    verts, offsets, closed = _ring_arrays(contours)
    n_rings = len(offsets) - 1
    artists = {"fills": [], "lines": [], "arrows": [], "vertices": None, "ends": None}
    artists["numbers"] = []

    closed_ids = [k for k in range(n_rings) if closed[k]]
    open_ids = [k for k in range(n_rings) if not closed[k]]
    line_colors = {k: edgecolor for k in range(n_rings)}
    if fill and closed_ids:
        if colors is None:
            path = _compound_path(verts, offsets, closed_ids)
            if path is not None:
                patch = PathPatch(
                    path, facecolor=color, edgecolor="none", alpha=alpha, zorder=zorder
                )
                ax.add_patch(patch)
                artists["fills"].append(patch)
        else:
            groups = shape_groups(contours)
            palette = _shape_color_list(colors, len(groups) + len(open_ids))
            for group, tint in zip(groups, palette, strict=False):
                path = _compound_path(verts, offsets, group)
                if path is None:
                    continue
                patch = PathPatch(
                    path, facecolor=tint, edgecolor="none", alpha=alpha, zorder=zorder
                )
                ax.add_patch(patch)
                artists["fills"].append(patch)
            for k, tint in zip(open_ids, palette[len(groups) :], strict=True):
                line_colors[k] = tint
    elif colors is not None and open_ids:
        palette = _shape_color_list(colors, len(open_ids))
        for k, tint in zip(open_ids, palette, strict=True):
            line_colors[k] = tint

    if edgecolor is not None or (colors is not None and open_ids):
        segments, seg_colors = [], []
        for k in range(n_rings):
            ring = verts[offsets[k] : offsets[k + 1]]
            if len(ring) < 2:
                continue
            if closed[k]:
                ring = np.vstack([ring, ring[:1]])
            if line_colors[k] is None:
                continue
            segments.append(ring)
            seg_colors.append(line_colors[k])
        if segments and not arrows:
            lines = LineCollection(
                segments,
                colors=seg_colors,
                linewidths=linewidth,
                linestyles=linestyle,
                zorder=zorder + 0.5,
                capstyle="round",
                joinstyle="round",
            )
            ax.add_collection(lines, autolim=False)
            artists["lines"].append(lines)
        if arrows:
            for ring, tint in zip(segments, seg_colors, strict=True):
                for p0, p1 in zip(ring[:-1], ring[1:], strict=True):
                    arrow = FancyArrowPatch(
                        p0,
                        p1,
                        arrowstyle="-|>,head_length=0.45,head_width=0.22",
                        mutation_scale=10 + 2 * linewidth,
                        color=tint,
                        linewidth=linewidth,
                        shrinkA=1.5,
                        shrinkB=1.5,
                        zorder=zorder + 0.5,
                    )
                    ax.add_patch(arrow)
                    artists["arrows"].append(arrow)

    if vertices and len(verts):
        artists["vertices"] = ax.scatter(
            verts[:, 0],
            verts[:, 1],
            s=vertex_size,
            marker=vertex_marker,
            c=vertex_color if vertex_color is not None else (edgecolor or "black"),
            zorder=zorder + 1,
        )
    if mark_ends and open_ids:
        ends = np.array(
            [verts[offsets[k]] for k in open_ids] + [verts[offsets[k + 1] - 1] for k in open_ids]
        )
        artists["ends"] = ax.scatter(
            ends[:, 0],
            ends[:, 1],
            s=36,
            marker="o",
            facecolors="white",
            edgecolors=HIGHLIGHT_COLOR,
            linewidths=1.8,
            zorder=zorder + 1.5,
        )
    if number_edges:
        for k in range(n_rings):
            start, stop = offsets[k], offsets[k + 1]
            count = stop - start if closed[k] else stop - start - 1
            for j in range(count):
                i0 = start + j
                i1 = start + (j + 1) % (stop - start)
                p0, p1 = verts[i0], verts[i1]
                middle = 0.5 * (p0 + p1)
                dx, dy = p1 - p0
                length = np.hypot(dx, dy)
                if length == 0:
                    continue
                # The outside is on the right of the edge in the (x, y) frame.
                outward = np.array([dy, -dx]) / length
                x, y = middle + 0.28 * outward
                artists["numbers"].append(
                    ax.text(
                        x,
                        y,
                        str(i0),
                        ha="center",
                        va="center",
                        fontsize=fontsize,
                        color="0.15",
                        zorder=zorder + 2,
                    )
                )
    return artists


def _vertex_pixel_centres(contours):
    """The two pixel centres (x, y) of every vertex, shape (N, 2, 2)."""
    width = int(contours.shape[1])
    pixels = np.asarray(contours.vertex_pixels, dtype=np.int64).reshape(-1, 2)
    rows, cols = np.divmod(pixels, width)
    return np.stack([cols, rows], axis=-1).astype(float)


def plot_vertex_edges(ax, contours, *, which=None, color="0.5", linewidth=2.5, **kwargs):
    """Draw the grid edge, between two pixel centres, that each vertex lies on.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    contours : Contours
        Uses :attr:`~marching_squares.Contours.vertex_pixels`.
    which : sequence of int, optional
        Vertex indices to draw; default all.
    color : color, optional
    linewidth : float, optional
    **kwargs
        Passed to :class:`~matplotlib.collections.LineCollection`.

    Returns
    -------
    matplotlib.collections.LineCollection
    """
    ends = _vertex_pixel_centres(contours)
    if which is not None:
        ends = ends[np.asarray(which, dtype=np.int64)]
    kwargs.setdefault("zorder", 1.8)
    kwargs.setdefault("capstyle", "round")
    lines = LineCollection(list(ends), colors=color, linewidths=linewidth, **kwargs)
    ax.add_collection(lines, autolim=False)
    return lines


def plot_vertex_table(
    ax,
    contours,
    *,
    which=None,
    highlight=(),
    positions=True,
    fontsize=9.0,
    highlight_color="#fde0dd",
    title=None,
    loc="upper center",
):
    """Draw a table of vertices: id, the pixel pair it lies between, position.

    This is the bookkeeping of step 3: a vertex is known by the two flat
    pixel indices of its grid edge (smaller first) before it has a
    position.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes given over to the table (its frame and ticks are hidden).
    contours : Contours
        Uses :attr:`~marching_squares.Contours.vertex_pixels` and
        :attr:`~marching_squares.Contours.vertices`.
    which : sequence of int, optional
        Vertex indices to list; default all.
    highlight : collection of int, optional
        Vertex indices whose rows are shaded.
    positions : bool, optional
        Add the (x, y) position column.  Default True.
    fontsize : float, optional
    highlight_color : color, optional
    title : str, optional
        Written above the table.
    loc : str, optional
        Where the table sits in `ax` (see :meth:`~matplotlib.axes.Axes.table`).

    Returns
    -------
    matplotlib.table.Table
    """
    pixels = np.asarray(contours.vertex_pixels, dtype=np.int64).reshape(-1, 2)
    coords = np.asarray(contours.vertices, dtype=float).reshape(-1, 2)
    rows = range(len(pixels)) if which is None else [int(k) for k in which]
    header = ["vertex", "pixel pair"] + (["(x, y)"] if positions else [])
    text = []
    for k in rows:
        row = [str(k), f"{pixels[k, 0]}, {pixels[k, 1]}"]
        if positions:
            row.append(f"{coords[k, 0]:.2f}, {coords[k, 1]:.2f}")
        text.append(row)
    ax.set_axis_off()
    table = ax.table(cellText=text, colLabels=header, loc=loc, cellLoc="center")
    table.auto_set_font_size(False)
    table.set_fontsize(fontsize)
    marked = {int(h) for h in highlight}
    for (r, _c), cell in table.get_celld().items():
        cell.set_edgecolor("0.7")
        if r == 0:
            cell.set_facecolor("0.9")
            cell.get_text().set_fontweight("bold")
        elif rows[r - 1] in marked:
            cell.set_facecolor(highlight_color)
    if title is not None:
        ax.set_title(title, fontsize=fontsize * 1.1)
    return table
