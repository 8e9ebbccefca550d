"""Export the rings as shapes: shapely, GeoJSON, SVG and matplotlib.

Every exporter groups the rings into *shapes* with
:func:`marching_squares.hierarchy.ring_hierarchy`: each outer boundary
(positive area, even depth) with its holes (its children).  All of them need
closed rings (``pad=True``, the default).

Validity
--------
Marching squares rings never cross, but where the inside region is only one
point or zero width wide they *touch*: at a pixel exactly at iso, next to a
missing pixel, or where a saddle is resolved through a corner that is at
iso.  The touching points are always pixel centres that are vertices of both
rings (or twice of one ring), and a shared stretch of two rings is a grid
edge or a cell diagonal between two such vertices.  OGC validity, which
shapely checks, forbids a ring that touches itself, two shells sharing an
edge, and so on.

:func:`to_shapely` therefore splits the shapes in two, vectorized:

* a shape none of whose vertices is repeated anywhere (the usual case: every
  shape of generic data) cannot touch anything; it becomes a
  ``shapely.Polygon`` as it is, built for all such shapes at once with
  ``shapely.linearrings`` / ``shapely.polygons`` and index arrays;
* the other shapes are built the same way; those that shapely finds
  invalid are repaired as "the outer ring minus the union of the holes",
  each ring made valid alone with ``shapely.make_valid(...,
  method="structure")`` (a ring that touches itself becomes the region it
  winds around once); then all of them are merged with one
  ``shapely.coverage_union_all``, which fuses shapes that share an edge
  (they never overlap, so no general overlay is needed).

The result is valid and its area equals the sum of the signed ring areas,
because the repaired parts only lose sets of zero area.

Text
----
:func:`to_geojson_string`, :func:`geo_interface_string` and :func:`to_svg`
write all coordinates in one vectorized pass (``marching_squares._decimal_text``:
the digits are computed in NumPy and laid out in rows of bytes, no Python
object per vertex), several times faster than ``json.dumps`` of the
:func:`to_geojson` dict.  At full precision every coordinate is the shortest
decimal that parses back to the same float (at most 17 significant digits);
with ``precision=p`` it is the value rounded to ``p`` decimals.

shapely (2.1 or later) is an optional dependency, needed by
:func:`to_shapely` and, when some shape needs the repair, by
:func:`to_geojson`; install it with ``pip install "marching-squares[geo]"``.
"""

from __future__ import annotations

import gc
import json
from xml.sax.saxutils import quoteattr

import numpy as np

from ._decimal_text import pair_text, round_decimals
from ._optional import import_optional, install_hint
from ._options import PixelAnchor, as_option
from ._rings import (
    lattice_keys,
    ranges,
    require_closed,
    reversed_order,
    ring_of_vertex,
    rings_kept,
    rings_taken,
    signed_areas,
    zero_area_rings,
)
from .hierarchy import hierarchy_of, shape_index

__all__ = [
    "to_shapely",
    "to_geojson",
    "to_geojson_string",
    "geo_interface",
    "geo_interface_string",
    "dumps_geojson",
    "to_svg",
    "to_path",
    "plot",
    "parse_transform",
]

#: The oldest shapely with ``make_valid(method="structure")``.
_SHAPELY_MINIMUM = (2, 1)


def _import_shapely():
    """Import shapely 2.1+, or raise an ImportError that names the ``geo`` extra."""
    shapely = import_optional(
        "shapely", extra="geo", purpose="shapely output (to_shapely, or repairing touching shapes)"
    )
    major, minor = (int(part) for part in shapely.__version__.split(".")[:2])
    if (major, minor) < _SHAPELY_MINIMUM:
        raise ImportError(
            f"shapely output needs shapely >= 2.1 (for make_valid(method='structure')), "
            f"found shapely {shapely.__version__}; install it with {install_hint('geo')}"
        )
    return shapely


def _pixel_positions(contours) -> np.ndarray:
    """The vertices in pixel coordinates, in the order of ``contours.vertices``.

    For a result in world coordinates these are its ``pixel_vertices``: the
    touch detection and the SVG picture work on the pixel grid.
    """
    return np.asarray(getattr(contours, "pixel_vertices", contours.vertices))


def _shape_layout(contours):
    """Rings grouped by shape, each shape's outer ring first; empty shapes left out.

    A ring of zero area (a strip of zero width along missing pixels, or of
    pixels exactly at iso) bounds no region: it is left out, and so is a
    shape whose outer ring has zero area, with its holes.  The areas are
    taken in pixel coordinates, where such strips are exactly degenerate.

    Returns
    -------
    ring_order : ndarray of int64, shape (K,)
        The indices of the rings kept, shape after shape.
    ring_shape : ndarray of int64, shape (K,)
        The shape of each ring of `ring_order`, numbered 0, 1, ... in order.
    n_shapes : int
    """
    parents, depth = hierarchy_of(contours)
    outers, shape = shape_index(parents, depth)
    count = len(parents)
    offsets = np.asarray(contours.offsets)
    nonzero = ~zero_area_rings(_pixel_positions(contours), offsets)
    shape_alive = nonzero[outers]
    kept = np.flatnonzero(nonzero & shape_alive[shape]) if count else np.zeros(0, np.int64)
    renumber = np.cumsum(shape_alive) - 1
    is_hole = depth % 2 == 1
    ring_order = kept[np.lexsort((kept, is_hole[kept], shape[kept]))]
    return ring_order, renumber[shape[ring_order]], int(shape_alive.sum())


def _in_ring_order(vertices, offsets, ring_order) -> np.ndarray:
    """The vertices of the rings `ring_order`, one ring after another
    (:func:`~marching_squares._rings.rings_taken`; no copy if that is every
    ring in its own order)."""
    offsets = np.asarray(offsets)
    if ring_order.size == len(offsets) - 1 and not (ring_order[1:] < ring_order[:-1]).any():
        return np.asarray(vertices)
    return rings_taken(np.asarray(vertices), offsets, ring_order)[0]


def _dirty_shapes(contours, ring_order, ring_shape, n_shapes) -> np.ndarray:
    """Shapes with a vertex whose position is repeated anywhere.

    Only such shapes can touch themselves or another shape (module
    docstring).  In the rings of one level, repeated positions are pixel
    centres, or for a band without interpolation the midpoints of grid
    edges: so only vertices on the half-integer lattice are compared, as
    integer keys.  A band's two levels can also put their vertices on one
    grid edge at the same rounded position (levels a few ulps apart): for a
    band every position is compared.
    """
    dirty = np.zeros(n_shapes, dtype=bool)
    shape_of_ring = np.full(len(contours), -1, dtype=np.int64)
    shape_of_ring[ring_order] = ring_shape
    positions = _pixel_positions(contours)
    if getattr(contours, "upper", None) is not None:
        candidates, keys = np.arange(len(positions)), _as_complex(positions)
    else:
        # Both coordinates multiples of 1/2: a cheap test first, lattice_keys on the few.
        doubled = 2.0 * positions
        halves = doubled == np.floor(doubled)
        candidates = np.flatnonzero(halves[:, 0] & halves[:, 1])
        on_lattice, keys = lattice_keys(positions[candidates], contours.shape[1])
        candidates = candidates[on_lattice]
    if candidates.size < 2:
        return dirty
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    same = sorted_keys[1:] == sorted_keys[:-1]
    repeated = np.zeros(candidates.size, dtype=bool)
    repeated[1:] |= same
    repeated[:-1] |= same
    ring = ring_of_vertex(contours.offsets)
    bad_shapes = shape_of_ring[ring[candidates[order[repeated]]]]
    dirty[bad_shapes[bad_shapes >= 0]] = True
    return dirty


def _touching_parts(shapely, contours, ring_order, ring_shape) -> np.ndarray:
    """Valid polygons of the shapes that may touch (:func:`_dirty_shapes`).

    `ring_order` are their rings, shape after shape, each outer ring first,
    and `ring_shape` the shape of each.  Each shape becomes one Polygon, the
    invalid ones are repaired (:func:`_repair`) and all are merged where
    they touch (:func:`_merge_touching`); returns the polygonal parts.
    """
    ring_shape = np.unique(ring_shape, return_inverse=True)[1]  # 0, 1, ... in order
    vertices, offsets = rings_taken(
        np.asarray(contours.vertices), np.asarray(contours.offsets), ring_order
    )
    rings = shapely.linearrings(vertices, indices=ring_of_vertex(offsets))
    polygons = shapely.polygons(rings, indices=ring_shape)
    invalid = ~shapely.is_valid(polygons)
    if invalid.any():
        polygons[invalid] = _repair(shapely, polygons, np.flatnonzero(invalid), rings, ring_shape)
    return _polygon_parts(shapely, _merge_touching(shapely, polygons))


def _closed_rings(vertices, offsets, ring_order) -> tuple[np.ndarray, np.ndarray]:
    """The rings `ring_order`, each with its first vertex repeated at its end.

    Returns the vertices, gathered once from `vertices`, and the ring offsets.
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    starts = offsets[:-1][ring_order]
    closed_lengths = np.diff(offsets)[ring_order] + 1
    closed_offsets = np.zeros(ring_order.size + 1, dtype=np.int64)
    np.cumsum(closed_lengths, out=closed_offsets[1:])
    index = ranges(starts, closed_lengths)
    index[closed_offsets[1:] - 1] = starts
    return np.asarray(vertices).take(index, axis=0), closed_offsets


def _repair(shapely, polygons, bad, rings, ring_shape):
    """Valid versions of the invalid polygons ``polygons[bad]``.

    A shape is its outer ring minus its holes.  Each ring alone is made valid
    (``make_valid(method="structure")``: a ring that touches itself becomes
    the region it winds around once), the holes of a shape are merged with a
    coverage union (they never overlap, at most share edges), and they are
    cut out of the outer ring with one difference per shape.  That is what
    ``make_valid(polygon, method="structure")`` computes, but without a
    general overlay to merge the holes, which matters for a shape with
    thousands of holes (4x faster on quantized data).  The coverage unions
    are one call per invalid shape, the only Python loop, over the few
    shapes that touch themselves.  Should anything come out invalid, that
    shape is repaired by ``make_valid`` itself.
    """
    keep = {"method": "structure", "keep_collapsed": False}
    first = np.ones(ring_shape.size, dtype=bool)
    first[1:] = ring_shape[1:] != ring_shape[:-1]
    position = np.full(polygons.size, -1, dtype=np.int64)  # among the bad shapes
    position[bad] = np.arange(bad.size)
    in_bad = position[ring_shape] >= 0
    repaired = shapely.make_valid(shapely.polygons(rings[first & in_bad]), **keep)
    hole_rings = np.flatnonzero(~first & in_bad)
    if hole_rings.size:
        holes = shapely.make_valid(shapely.polygons(rings[hole_rings]), **keep)
        parts, owner = shapely.get_parts(holes, return_index=True)
        polygonal = shapely.get_type_id(parts) == shapely.GeometryType.POLYGON
        parts, owner = parts[polygonal], owner[polygonal]
        hole_shape = position[ring_shape[hole_rings[owner]]]
        by_shape = np.argsort(hole_shape, kind="stable")
        with_holes, starts = np.unique(hole_shape[by_shape], return_index=True)
        # One coverage union per invalid shape (there are few of them).
        groups = np.split(parts[by_shape], starts[1:])
        merged = np.array([shapely.coverage_union_all(g) for g in groups], dtype=object)
        failed = ~shapely.is_valid(merged)
        if failed.any():
            merged[failed] = [
                shapely.make_valid(shapely.multipolygons(g), **keep)
                for g, bad_merge in zip(groups, failed, strict=True)
                if bad_merge
            ]
        repaired[with_holes] = shapely.difference(repaired[with_holes], merged)
    failed = ~shapely.is_valid(repaired)
    if failed.any():
        repaired[failed] = shapely.make_valid(polygons[bad][failed], **keep)
    return repaired


def to_shapely(contours):
    """The region inside the contours as a valid shapely geometry.

    Parameters
    ----------
    contours : Contours
        With closed rings (``pad=True``).

    Returns
    -------
    shapely.Polygon or shapely.MultiPolygon
        A Polygon when the region is one piece, else a MultiPolygon (empty
        when there is no ring).  It is valid (``shapely.is_valid``) for every
        saddle rule, also with values exactly at iso and missing pixels, and
        its area equals ``contours.signed_areas().sum()``.

    Raises
    ------
    ImportError
        If shapely 2.1 or later is not installed.
    ValueError
        If some ring is open (``pad=False``).

    Notes
    -----
    Shapes that touch nothing become polygons unchanged, built in one call
    from the flat arrays of their vertices; the others are repaired and
    merged (module docstring).
    Coordinates are those of ``contours.vertices``: pixel coordinates (x, y)
    = (column, row), or the world coordinates the result was made with.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
    >>> geometry = to_shapely(marching_squares(image, 0.5))
    >>> geometry.geom_type, len(geometry.interiors), geometry.is_valid
    ('Polygon', 1, True)
    """
    shapely = _import_shapely()
    require_closed(contours.closed, "to_shapely")
    if len(contours) == 0:
        return shapely.MultiPolygon()
    ring_order, ring_shape, n_shapes = _shape_layout(contours)
    dirty = _dirty_shapes(contours, ring_order, ring_shape, n_shapes)[ring_shape]
    coords, ring_offsets = _closed_rings(contours.vertices, contours.offsets, ring_order[~dirty])
    shape_sizes = np.bincount(ring_shape[~dirty], minlength=n_shapes)
    polygon_offsets = np.concatenate([[0], np.cumsum(shape_sizes[shape_sizes > 0])])
    if dirty.any():
        touching = _touching_parts(shapely, contours, ring_order[dirty], ring_shape[dirty])
        if touching.size:
            _, more, (more_rings, more_polygons) = shapely.to_ragged_array(touching)
            coords = np.concatenate([coords, more])
            ring_offsets = np.concatenate([ring_offsets, more_rings[1:] + ring_offsets[-1]])
            polygon_offsets = np.concatenate(
                [polygon_offsets, more_polygons[1:] + polygon_offsets[-1]]
            )
    # Straight from the flat arrays: no rings or polygons made on the way
    # and copied again into the multipolygon.
    n_parts = polygon_offsets.size - 1
    if n_parts == 1:
        return shapely.from_ragged_array(
            shapely.GeometryType.POLYGON, coords, (ring_offsets, polygon_offsets)
        )[0]
    return shapely.from_ragged_array(
        shapely.GeometryType.MULTIPOLYGON,
        coords,
        (ring_offsets, polygon_offsets, np.array([0, n_parts])),
    )[0]


def _polygon_parts(shapely, geometries):
    """The non-empty polygons among the parts of `geometries` (repairs can
    return multipolygons and collections with lines)."""
    parts = shapely.get_parts(geometries)
    polygonal = shapely.get_type_id(parts) == shapely.GeometryType.POLYGON
    return parts[polygonal & ~shapely.is_empty(parts)]


def _merge_touching(shapely, touching):
    """The union of valid shapes that never overlap but may share edges or points.

    A coverage union dissolves the shared edges without a general overlay,
    but it needs the shared edges noded exactly alike.  Rings that touch at
    a pixel centre can run within rounding error of each other next to it
    (a crossing 1e-17 from a pixel centre rounds onto it on one ring and
    not on the other): then GEOS refuses the coverage ("incorrectly noded
    inputs").  If the shapes share no edge, they are a valid MultiPolygon
    as they are; else the general overlay of ``union_all`` is tried, then
    the same on coordinates snapped to a grid 2**-36 of the extent fine.  A
    result whose area is not the sum of the shapes' areas (to rounding) is
    not accepted: GEOS's snapping overlay can drop a sliver's neighbour.
    """
    total = float(shapely.area(touching).sum())
    tolerance = 1e-9 * max(total, 1.0)
    xmin, ymin, xmax, ymax = shapely.total_bounds(touching)
    grid = 2.0**-36 * max(xmax - xmin, ymax - ymin, 1.0)
    attempts = (
        lambda: shapely.coverage_union_all(touching),
        lambda: shapely.multipolygons(_polygon_parts(shapely, touching)),
        lambda: shapely.union_all(touching),
        lambda: shapely.union_all(shapely.make_valid(touching), grid_size=grid),
    )
    for attempt in attempts:
        try:
            with np.errstate(all="ignore"):
                merged = attempt()
        except shapely.errors.GEOSException:
            continue
        if shapely.is_valid(merged) and abs(shapely.area(merged) - total) <= tolerance:
            return merged
    # pragma: no cover - never seen in the fuzzers: valid, if not area-exact
    return shapely.make_valid(shapely.multipolygons(_polygon_parts(shapely, touching)))


# ----------------------------------------------------------------------------
# GeoJSON
# ----------------------------------------------------------------------------


def parse_transform(transform) -> np.ndarray:
    """Return an affine transform as a 2 x 3 matrix ``[[a, b, c], [d, e, f]]``.

    Parameters
    ----------
    transform : sequence of 6 or 9 numbers, or array of shape (2, 3) or (3, 3)
        ``(a, b, c, d, e, f)`` maps pixel coordinates to world coordinates as
        ``X = a x + b y + c`` and ``Y = d x + e y + f``: the order of the
        ``affine`` package and of rasterio (an ``affine.Affine`` works as
        is).  GDAL's geotransform ``(c, a, b, f, d, e)`` must be reordered.

    Raises
    ------
    ValueError
        If it has the wrong size, is not finite, or is singular.

    Examples
    --------
    >>> parse_transform((2, 0, 10, 0, -2, 50)).tolist()
    [[2.0, 0.0, 10.0], [0.0, -2.0, 50.0]]
    """
    try:
        matrix = np.asarray(
            tuple(transform) if not hasattr(transform, "shape") else transform, dtype=np.float64
        )
    except (TypeError, ValueError):
        raise ValueError(
            f"transform must be 6 numbers (a, b, c, d, e, f) or a 2x3 / 3x3 matrix, "
            f"got {transform!r}"
        ) from None
    if matrix.shape in ((6,), (9,)):
        matrix = matrix[:6].reshape(2, 3)
    elif matrix.shape in ((2, 3), (3, 3)):
        matrix = matrix[:2]
    else:
        raise ValueError(
            f"transform must be 6 numbers (a, b, c, d, e, f) or a 2x3 / 3x3 matrix, "
            f"got shape {matrix.shape}"
        )
    if not np.isfinite(matrix).all():
        raise ValueError(f"transform must be finite, got {matrix.tolist()}")
    if matrix[0, 0] * matrix[1, 1] - matrix[0, 1] * matrix[1, 0] == 0:
        raise ValueError(f"transform must be invertible, got {matrix.tolist()}")
    return matrix


def _valid_rings(contours):
    """Valid polygons as flat arrays: coordinates, ring offsets, polygon offsets.

    Uses the rings as they are when no shape needs repair (no shapely
    needed), else the parts of :func:`to_shapely`.  Rings do not repeat their
    first point; orientation is not normalized here.  A fourth value says
    whether the rings are the contours' own, which are oriented already
    (outer boundaries positive, holes negative).
    """
    if len(contours) == 0:
        return np.zeros((0, 2)), np.zeros(1, np.int64), np.zeros(1, np.int64), True
    ring_order, ring_shape, n_shapes = _shape_layout(contours)
    if not _dirty_shapes(contours, ring_order, ring_shape, n_shapes).any():
        lengths = np.diff(np.asarray(contours.offsets))[ring_order]
        ring_offsets = np.concatenate([[0], np.cumsum(lengths)])
        polygon_offsets = np.concatenate([[0], np.cumsum(np.bincount(ring_shape))])
        coords = _in_ring_order(contours.vertices, contours.offsets, ring_order)
        return coords, ring_offsets, polygon_offsets, True
    shapely = _import_shapely()
    parts = shapely.get_parts(to_shapely(contours))
    if parts.size == 0:
        return np.zeros((0, 2)), np.zeros(1, np.int64), np.zeros(1, np.int64), True
    _, coords, (ring_offsets, polygon_offsets) = shapely.to_ragged_array(parts)
    # shapely repeats the first point of every ring: drop it.
    ring_offsets = np.asarray(ring_offsets, dtype=np.int64)
    keep = np.ones(len(coords), dtype=bool)
    keep[ring_offsets[1:] - 1] = False
    coords = np.asarray(coords)[keep]
    ring_offsets = ring_offsets - np.arange(ring_offsets.size)
    return coords, ring_offsets, np.asarray(polygon_offsets, dtype=np.int64), False


def _check_precision(precision):
    """`precision` as an int in [0, 15], or None."""
    if precision is None:
        return None
    if isinstance(precision, bool) or not isinstance(precision, (int, np.integer)):
        raise TypeError(
            f"precision must be an integer number of decimals or None, got {precision!r}"
        )
    if not 0 <= precision <= 15:
        raise ValueError(f"precision must be an integer in [0, 15] or None, got {precision!r}")
    return int(precision)


def _transform_matrix(contours, transform, pixel_anchor) -> np.ndarray | None:
    """The 2 x 3 matrix that maps the vertices of `contours` to the output, or None.

    With ``pixel_anchor="corner"`` the transform maps pixel corners, so the
    pixel centre (col, row) goes where the transform sends (col + 0.5,
    row + 0.5).  A result already in world coordinates takes no transform.
    """
    anchor = as_option(pixel_anchor, PixelAnchor, "pixel_anchor")
    if transform is None:
        return None
    if getattr(contours, "coordinates", None) is not None:
        raise ValueError(
            "this result is in world coordinates already (made with x= and y=, or from a "
            "DataArray's coordinates): export it without transform="
        )
    matrix = parse_transform(transform)
    if anchor is PixelAnchor.CORNER:
        matrix = matrix.copy()
        matrix[:, 2] += 0.5 * (matrix[:, 0] + matrix[:, 1])
    return matrix


def _world(coords, matrix):
    """Coordinates under the affine `matrix` (unchanged for None)."""
    if matrix is None:
        return coords
    return coords @ matrix[:, :2].T + matrix[:, 2]


def _as_complex(coords) -> np.ndarray:
    """(N, 2) float coordinates as N complex numbers (a view where possible).

    Whole points are then gathered, selected and compared in one pass each.
    """
    return np.ascontiguousarray(coords, dtype=np.float64).reshape(-1, 2).view(np.complex128)[:, 0]


def _as_pairs(points) -> np.ndarray:
    """Complex points back to (N, 2) float coordinates (a view)."""
    return points.view(np.float64).reshape(-1, 2)


def _without_repeats(coords, offsets, cyclic):
    """Drop every position equal to the one before it in its ring.

    `cyclic` (one bool per ring) also compares a ring's first position with its
    last.  Returns the positions kept and the new offsets.
    """
    previous = np.arange(len(coords)) - 1
    starts, stops = offsets[:-1], offsets[1:]
    nonempty = stops > starts
    previous[starts[nonempty & cyclic]] = stops[nonempty & cyclic] - 1
    previous[starts[nonempty & ~cyclic]] = -1
    points = _as_complex(coords)
    differs = (previous < 0) | (points != points[previous])
    counts = np.bincount(ring_of_vertex(offsets)[differs], minlength=offsets.size - 1)
    return _as_pairs(points[differs]), np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)


def _select_rings(coords, offsets, keep):
    """The rings `keep` (a boolean mask) of flat rings."""
    on_kept, kept_offsets = rings_kept(offsets, keep)
    return _as_pairs(_as_complex(coords)[on_kept]), kept_offsets


def _rounded_polygons(coords, ring_offsets, polygon_offsets, precision):
    """Polygons rounded to `precision` decimals, without the rings that collapse.

    Consecutive positions that became equal are merged; a ring left with fewer than
    three distinct positions or with zero area is dropped, an exterior with its holes.
    Returns the coordinates, ring and polygon offsets and the signed area of each ring.
    """
    coords = round_decimals(coords, precision)
    coords, ring_offsets = _without_repeats(
        coords, ring_offsets, np.ones(ring_offsets.size - 1, dtype=bool)
    )
    polygon_of_ring = ring_of_vertex(polygon_offsets)
    areas = signed_areas(coords, ring_offsets)
    keep = (np.diff(ring_offsets) >= 3) & (areas != 0)
    keep &= keep[polygon_offsets[:-1]][polygon_of_ring]
    coords, ring_offsets = _select_rings(coords, ring_offsets, keep)
    rings_per_polygon = np.bincount(polygon_of_ring[keep], minlength=polygon_offsets.size - 1)
    rings_per_polygon = rings_per_polygon[rings_per_polygon > 0]
    return coords, ring_offsets, np.concatenate([[0], np.cumsum(rings_per_polygon)]), areas[keep]


def _polygon_arrays(contours, transform, precision, pixel_anchor):
    """The GeoJSON polygons as flat arrays, oriented, rounded, rings not yet closed.

    Returns ``(coords, ring_offsets, polygon_offsets)``.
    """
    require_closed(contours.closed, "to_geojson")
    precision = _check_precision(precision)
    matrix = _transform_matrix(contours, transform, pixel_anchor)
    coords, ring_offsets, polygon_offsets, oriented = _valid_rings(contours)
    coords = _world(coords, matrix)
    mirrors = matrix is not None and np.linalg.det(matrix[:, :2]) < 0
    if precision is None and oriented:
        # The contours' own rings: only a mirroring transform turns them around.
        if mirrors:
            coords = _as_pairs(_as_complex(coords)[reversed_order(ring_offsets)])
        return coords, ring_offsets, polygon_offsets
    if precision is not None:
        coords, ring_offsets, polygon_offsets, areas = _rounded_polygons(
            coords, ring_offsets, polygon_offsets, precision
        )
    else:
        areas = signed_areas(coords, ring_offsets)
    # Orient: exteriors (first ring of each polygon) positive, holes negative.
    is_exterior = np.zeros(ring_offsets.size - 1, dtype=bool)
    is_exterior[polygon_offsets[:-1]] = True
    flip = np.where(is_exterior, areas < 0, areas > 0)
    if flip.any():
        ring = ring_of_vertex(ring_offsets)
        mirrored = reversed_order(ring_offsets)
        coords = coords[np.where(flip[ring], mirrored, np.arange(len(coords)))]
    return coords, ring_offsets, polygon_offsets


def _closed_positions(coords, offsets, closed=None):
    """Positions with each closed ring's first position repeated at its end.

    Returns the positions and their offsets (rings closed by default).
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    lengths = np.diff(offsets)
    closed = np.ones(lengths.size, dtype=bool) if closed is None else closed
    closed = closed & (lengths > 0)
    # Each position moves down by the closing positions of the rings before it.
    added = np.zeros(offsets.size, dtype=np.int64)
    np.cumsum(closed, out=added[1:])
    new_offsets = offsets + added
    index = np.arange(int(new_offsets[-1]), dtype=np.int64)
    index -= np.repeat(added[:-1], lengths + closed)
    index[new_offsets[1:][closed] - 1] = offsets[:-1][closed]
    return _as_pairs(_as_complex(coords)[index]), new_offsets


class _GcPaused:
    """Pause the cyclic garbage collector while building many small lists.

    Every new list is a container the collector tracks; a million of them trigger
    collections that scan them all again and again (3x the time of ``tolist``).
    """

    def __enter__(self):
        self.enabled = gc.isenabled()
        gc.disable()

    def __exit__(self, *exc):
        if self.enabled:
            gc.enable()


def _nested_lists(positions, offsets, groups=None) -> list:
    """Positions as lists of rings (``groups``: ring offsets of each polygon, or None)."""
    with _GcPaused():
        points = positions.tolist()
        bounds = offsets.tolist()
        rings = [points[start:stop] for start, stop in zip(bounds[:-1], bounds[1:], strict=True)]
        if groups is None:
            return rings
        bounds = groups.tolist()
        return [rings[start:stop] for start, stop in zip(bounds[:-1], bounds[1:], strict=True)]


def to_geojson(contours, transform=None, *, precision=None, pixel_anchor="center") -> dict:
    """The region inside the contours as a GeoJSON MultiPolygon (RFC 7946).

    Parameters
    ----------
    contours : Contours
        With closed rings (``pad=True``).
    transform : affine transform, optional
        Maps pixel coordinates to world coordinates; see
        :func:`parse_transform`.  Default: the result's own coordinates
        (pixel coordinates, or the world coordinates it was made with: such
        a result takes no transform).
    pixel_anchor : {"center", "corner"}, optional
        What `transform` maps: ``"center"`` (default) the pixel centres
        (x, y) = (column, row) at integers, the library's frame;
        ``"corner"`` the pixel corners, as a rasterio or GDAL transform does
        (pass ``dataset.transform`` with ``pixel_anchor="corner"``).
    precision : int, optional
        Round the (world) coordinates to this many decimals, 0 to 15.  Default:
        no rounding, every coordinate exactly as computed.  After rounding,
        consecutive positions that became equal are merged into one, and a ring
        left with fewer than four positions (three distinct points plus the
        closing one) or with zero area is dropped; an exterior that is dropped
        takes its holes with it.  Rounding moves a position by at most half a
        unit of the last decimal: rings closer to each other than that may come
        to touch or cross, as with any coordinate rounding, so choose a
        precision well below the detail that matters (3 decimals of a pixel,
        or 7 of a degree, about a centimetre) and check with
        ``shapely.is_valid`` where validity matters.

    Returns
    -------
    dict
        ``{"type": "MultiPolygon", "coordinates": [...]}``, ready for
        :func:`json.dumps`.  Exteriors are counter-clockwise and holes
        clockwise in the output coordinates (RFC 7946 section 3.1.6), also
        under a transform that flips the axes; rings repeat their first
        position.

    Raises
    ------
    ValueError
        For open rings, a bad transform or a precision out of range.
    ImportError
        If some shape touches itself or another shape (values exactly at
        iso, missing pixels) and shapely is not installed to repair it.

    See Also
    --------
    to_geojson_string : the same geometry as JSON text, written in one
        vectorized pass (many times faster than ``json.dumps`` of this dict).

    Notes
    -----
    The polygons are those of :func:`to_shapely`: without repair needed they
    are built from the rings directly, in NumPy, without shapely.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1
    >>> geo = to_geojson(marching_squares(image, 0.5))
    >>> geo["type"], len(geo["coordinates"]), geo["coordinates"][0][0][:2]
    ('MultiPolygon', 1, [[0.5, 1.0], [1.0, 0.5]])
    >>> to_geojson(marching_squares(image, 0.4), precision=1)["coordinates"][0][0][:2]
    [[0.4, 1.0], [1.0, 0.4]]
    """
    coords, ring_offsets, polygon_offsets = _polygon_arrays(
        contours, transform, precision, pixel_anchor
    )
    positions, offsets = _closed_positions(coords, ring_offsets)
    return {
        "type": "MultiPolygon",
        "coordinates": _nested_lists(positions, offsets, polygon_offsets),
    }


#: Text before each position of a MultiPolygon: inside a ring, first of a ring,
#: first of a polygon, first of all.
_POLYGON_PREFIXES = [",[", "],[[", "]],[[[", "[[[["]
#: The same for a MultiLineString: inside a line, first of a line, first of all.
_LINE_PREFIXES = [",[", "],[[", "[[["]


def _position_text(positions, precision, codes, head, tail) -> str:
    """`head`, ``prefix + "x,y]"`` of every position (a coordinates array), `tail`."""
    tokens = _POLYGON_PREFIXES if codes.max(initial=0) > 2 else _LINE_PREFIXES
    suffix = (["]"], np.zeros(len(positions), np.intp))
    return pair_text(positions, precision, (tokens, codes), ",", suffix, head=head, tail=tail)


def _polygons_text(coords, ring_offsets, polygon_offsets, precision) -> str:
    """The GeoJSON text of a MultiPolygon of flat, oriented rings (not yet closed)."""
    if len(coords) == 0:
        return '{"type":"MultiPolygon","coordinates":[]}'
    positions, offsets = _closed_positions(coords, ring_offsets)
    codes = np.zeros(len(positions), dtype=np.intp)
    codes[offsets[:-1]] = 1
    codes[offsets[polygon_offsets[:-1]]] = 2
    codes[0] = 3
    return _position_text(
        positions, precision, codes, '{"type":"MultiPolygon","coordinates":', "]]]}"
    )


def to_geojson_string(contours, transform=None, *, precision=None, pixel_anchor="center") -> str:
    """The GeoJSON MultiPolygon of :func:`to_geojson` as compact JSON text.

    ``json.loads(to_geojson_string(c, t, precision=p)) == to_geojson(c, t, precision=p)``:
    the same polygons, rings and positions, each coordinate parsing back to
    exactly the same float.  The text is written in one vectorized pass over
    all coordinates (no Python object per vertex), about 4x faster than
    ``json.dumps(to_geojson(...))`` and faster than ``shapely.to_geojson``
    of the same geometry.

    Parameters
    ----------
    contours : Contours
        With closed rings (``pad=True``).
    transform, pixel_anchor : optional
        As for :func:`to_geojson`.
    precision : int, optional
        As for :func:`to_geojson`.  Default: each coordinate as the shortest
        decimal (at most 17 significant digits) that parses back to exactly the
        same float.

    Returns
    -------
    str
        Without spaces; integral coordinates without a decimal point
        (``3``, not ``3.0``); no exponents (except for magnitudes below 1e-5 or
        from 1e15 on).

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((3, 3)); image[1, 1] = 1
    >>> to_geojson_string(marching_squares(image, 0.5))
    '{"type":"MultiPolygon","coordinates":[[[[0.5,1],[1,0.5],[1.5,1],[1,1.5],[0.5,1]]]]}'
    >>> world = (2, 0, 100, 0, -2, 50)                     # 2 units a pixel, y up
    >>> to_geojson_string(marching_squares(image, 0.7), world, precision=1)[37:]
    '[[[[102,47.4],[102.6,48],[102,48.6],[101.4,48],[102,47.4]]]]}'
    """
    coords, ring_offsets, polygon_offsets = _polygon_arrays(
        contours, transform, precision, pixel_anchor
    )
    return _polygons_text(coords, ring_offsets, polygon_offsets, _check_precision(precision))


def _line_arrays(contours, transform, precision, pixel_anchor):
    """Every ring and chain as flat positions (closed rings repeat their first)."""
    precision = _check_precision(precision)
    matrix = _transform_matrix(contours, transform, pixel_anchor)
    closed = np.asarray(contours.closed, dtype=bool)
    coords = _world(np.asarray(contours.vertices, dtype=np.float64).reshape(-1, 2), matrix)
    offsets = np.asarray(contours.offsets, dtype=np.int64)
    if precision is not None:
        coords = round_decimals(coords, precision)
        coords, offsets = _without_repeats(coords, offsets, closed)
        keep = np.diff(offsets) >= np.where(closed, 3, 2)
        coords, offsets = _select_rings(coords, offsets, keep)
        closed = closed[keep]
    return _closed_positions(coords, offsets, closed)


def geo_interface(contours, transform=None, *, precision=None, pixel_anchor="center") -> dict:
    """The geometry of `contours` as a ``__geo_interface__`` mapping.

    Closed rings (``pad=True``) describe a region: the MultiPolygon of
    :func:`to_geojson`.  With open chains (``pad=False`` and a shape on the
    border) there is no region, only lines: a MultiLineString with one line
    per ring or chain, closed rings repeating their first position.

    Parameters
    ----------
    contours : Contours
    transform, pixel_anchor : optional
        As for :func:`to_geojson`; default: the result's own coordinates.
    precision : int, optional
        Decimals, as for :func:`to_geojson`.  For lines, consecutive positions
        that became equal are merged, and a line left with fewer than two
        distinct positions (a closed ring: three) is dropped.

    Returns
    -------
    dict
        ``{"type": ..., "coordinates": [...]}``, which shapely's
        :func:`shapely.geometry.shape`, geopandas and other GeoJSON readers
        take as it is.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((3, 4)); image[1:, 2:] = 1
    >>> geo_interface(marching_squares(image, 0.5))["type"]
    'MultiPolygon'
    >>> lines = geo_interface(marching_squares(image, 0.5, pad=False))
    >>> lines["type"], lines["coordinates"]
    ('MultiLineString', [[[1.5, 2.0], [1.5, 1.0], [2.0, 0.5], [3.0, 0.5]]])
    """
    if np.asarray(contours.closed, dtype=bool).all():
        return to_geojson(contours, transform, precision=precision, pixel_anchor=pixel_anchor)
    positions, offsets = _line_arrays(contours, transform, precision, pixel_anchor)
    return {"type": "MultiLineString", "coordinates": _nested_lists(positions, offsets)}


def geo_interface_string(contours, transform=None, *, precision=None, pixel_anchor="center") -> str:
    """The geometry of :func:`geo_interface` as compact JSON text.

    Written as :func:`to_geojson_string` writes a MultiPolygon.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((3, 4)); image[1:, 2:] = 1
    >>> geo_interface_string(marching_squares(image, 0.5, pad=False))
    '{"type":"MultiLineString","coordinates":[[[1.5,2],[1.5,1],[2,0.5],[3,0.5]]]}'
    """
    if np.asarray(contours.closed, dtype=bool).all():
        return to_geojson_string(
            contours, transform, precision=precision, pixel_anchor=pixel_anchor
        )
    positions, offsets = _line_arrays(contours, transform, precision, pixel_anchor)
    if len(positions) == 0:
        return '{"type":"MultiLineString","coordinates":[]}'
    codes = np.zeros(len(positions), dtype=np.intp)
    codes[offsets[:-1]] = 1
    codes[0] = 2
    return _position_text(
        positions,
        _check_precision(precision),
        codes,
        '{"type":"MultiLineString","coordinates":',
        "]]}",
    )


# ----------------------------------------------------------------------------
# SVG
# ----------------------------------------------------------------------------

_FILL_RULES = ("evenodd", "nonzero")


def _format_numbers(values, precision: int) -> np.ndarray:
    """Fixed-point strings without trailing zeros, vectorized."""
    text = np.char.mod(f"%.{precision}f", np.round(values, precision) + 0.0)
    if precision > 0:
        text = np.char.rstrip(np.char.rstrip(text, "0"), ".")
    return np.where(text == "-0", "0", text)


def to_svg(
    contours,
    *,
    fill="black",
    stroke="none",
    stroke_width=1.0,
    fill_rule="evenodd",
    background=None,
    precision=3,
    scale=1.0,
) -> str:
    """An SVG document of the shapes, sized to the image.

    Parameters
    ----------
    contours : Contours
        With closed rings (``pad=True``).
    fill, stroke : str, optional
        SVG paint of the shapes and of their outlines.
    stroke_width : float, optional
        In pixels of the image.
    fill_rule : {"evenodd", "nonzero"}, optional
        Both draw the holes as holes: holes run the opposite way to their
        outer boundary.
    background : str, optional
        Paint of a rectangle behind the shapes (none by default).
    precision : int, optional
        Decimals of the coordinates.
    scale : float, optional
        Size of one pixel in the output, in SVG user units (px).

    Returns
    -------
    str
        A standalone SVG document: ``viewBox`` is the image extent
        ``-0.5 -0.5 W H`` (pixel centres at integers, row 0 at the top, as
        the image is displayed), one ``<path>`` per shape (an outer boundary
        and its holes).

    Raises
    ------
    ValueError
        For open rings or a bad option.

    Notes
    -----
    The path data are written in one vectorized pass over all vertices (see
    the module docstring, "Text"); each coordinate is the vertex rounded to
    `precision` decimals, without trailing zeros.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1
    >>> svg = to_svg(marching_squares(image, 0.5))
    >>> svg.count("<path"), 'viewBox="-0.5 -0.5 4 4"' in svg
    (1, True)
    """
    require_closed(contours.closed, "to_svg")
    options = _svg_options(fill_rule, precision, scale, stroke_width)
    group = _svg_group(fill, stroke, options) + svg_path_data(contours, options["precision"])
    return svg_document(
        contours.shape, [group + "</g>\n"], scale=options["scale"], background=background
    )


def _svg_options(fill_rule, precision, scale, stroke_width) -> dict:
    """The checked numeric options of the SVG writers."""
    if fill_rule not in _FILL_RULES:
        raise ValueError(f"fill_rule must be one of {_FILL_RULES}, got {fill_rule!r}")
    precision = int(precision)
    if not 0 <= precision <= 15:
        raise ValueError(f"precision must be an integer in [0, 15], got {precision!r}")
    scale = float(scale)
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a positive number, got {scale!r}")
    stroke_width = float(stroke_width)
    if not (np.isfinite(stroke_width) and stroke_width >= 0):
        raise ValueError(f"stroke_width must be a non-negative number, got {stroke_width!r}")
    return {
        "fill_rule": fill_rule,
        "precision": precision,
        "scale": scale,
        "stroke_width": stroke_width,
    }


def _svg_group(fill, stroke, options, attributes="") -> str:
    """The opening tag of a group of paths with one paint."""
    return (
        f"<g{attributes} fill={quoteattr(str(fill))} stroke={quoteattr(str(stroke))} "
        f'stroke-width="{_num(options["stroke_width"])}" fill-rule="{options["fill_rule"]}">\n'
    )


def svg_document(shape, groups, *, scale=1.0, background=None) -> str:
    """A standalone SVG document over the image extent, holding `groups`.

    Parameters
    ----------
    shape : (int, int)
        Image shape ``(H, W)``: the ``viewBox`` is ``-0.5 -0.5 W H``.
    groups : list of str
        SVG elements, written in order.
    scale : float, optional
        Size of one pixel in SVG user units.
    background : str, optional
        Paint of a rectangle behind everything.

    Returns
    -------
    str

    Examples
    --------
    >>> svg_document((2, 3), [])[:40]
    '<svg xmlns="http://www.w3.org/2000/svg" '
    """
    height, width = shape
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{_num(width * scale)}" '
        f'height="{_num(height * scale)}" viewBox="-0.5 -0.5 {width} {height}">\n'
    ]
    if background is not None:
        parts.append(
            f'<rect x="-0.5" y="-0.5" width="{width}" height="{height}" '
            f"fill={quoteattr(str(background))}/>\n"
        )
    parts.extend(groups)
    parts.append("</svg>\n")
    return "".join(parts)


def svg_path_data(contours, precision=3) -> str:
    r"""One ``<path d="...">`` element per shape: an outer boundary and its holes.

    Closed rings become ``M x y ... Z`` subpaths; open chains (``pad=False``)
    are written without ``Z``, so they draw as lines.  The coordinates keep
    `precision` decimals without trailing zeros.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((3, 3)); image[1, 1] = 1
    >>> svg_path_data(marching_squares(image, 0.5))
    '<path d="M 0.5 1 1 0.5 1.5 1 1 1.5Z"/>\n'
    """
    if not len(contours):
        return ""
    ring_order, ring_shape, _ = _shape_layout(contours)
    if not ring_order.size:
        return ""
    vertices = _in_ring_order(_pixel_positions(contours), contours.offsets, ring_order)
    lengths = np.diff(np.asarray(contours.offsets))[ring_order]
    closes = np.asarray(contours.closed)[ring_order]
    # Every vertex is written " x y"; the first of a shape after '<path d="M', the
    # first of another ring after "M"; a closed ring ends with "Z", a shape with '"/>'.
    ring_starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    first_ring = np.ones(lengths.size, dtype=bool)
    first_ring[1:] = ring_shape[1:] != ring_shape[:-1]
    last_ring = np.ones(lengths.size, dtype=bool)
    last_ring[:-1] = first_ring[1:]
    before = np.zeros(len(vertices), dtype=np.intp)
    before[ring_starts] = np.where(first_ring, 1, 2)
    after = np.zeros(len(vertices), dtype=np.intp)
    after[ring_starts + lengths - 1] = closes + 2 * last_ring
    return pair_text(
        vertices,
        int(precision),
        ([" ", '<path d="M ', "M "], before),
        " ",
        (["", "Z", '"/>\n', 'Z"/>\n'], after),
    )


def _num(value: float) -> str:
    return str(_format_numbers(np.array([float(value)]), 6)[0])


# ----------------------------------------------------------------------------
# matplotlib
# ----------------------------------------------------------------------------


def _ring_selection(contours, rings) -> np.ndarray:
    """The ring indices `rings` as an int64 array (default: every ring)."""
    count = len(np.asarray(contours.offsets)) - 1
    if rings is None:
        return np.arange(count, dtype=np.int64)
    selection = np.asarray(rings)
    if selection.size == 0:
        return np.zeros(0, dtype=np.int64)
    if selection.ndim != 1 or selection.dtype.kind not in "iu":
        raise TypeError(
            f"rings must be a sequence of ring indices (integers), got {rings!r}; "
            "pass None for every ring"
        )
    bad = (selection < -count) | (selection >= count)
    if bad.any():
        raise IndexError(f"ring index {selection[bad][0]} out of range for {count} rings")
    return selection.astype(np.int64) % max(count, 1)


def to_path(contours, rings=None, *, allow_open=False):
    """Rings as one compound matplotlib Path.

    Every closed ring is a closed subpath (MOVETO, LINETO..., CLOSEPOLY).
    Holes run opposite to their outer boundaries, so the path fills
    correctly with matplotlib's nonzero rule.  Coordinates are (x, y) =
    (column, row): draw it over ``imshow(image)`` or invert the y axis.
    This is the package's one builder of compound paths; the figures and
    widgets draw with it.

    Parameters
    ----------
    contours : Contours
        Or anything with ``vertices``, ``offsets`` and ``closed``.
    rings : sequence of int, optional
        The ring indices to include, in this order (negative indices count
        from the end).  Default: every ring.
    allow_open : bool, optional
        Include open chains (``pad=False``) as open subpaths (MOVETO,
        LINETO..., no CLOSEPOLY), for drawing lines.  By default an open
        chain among the selected rings is an error, since it cannot be
        filled.

    Returns
    -------
    matplotlib.path.Path

    Raises
    ------
    ValueError
        If a selected ring is open and `allow_open` is False.
    IndexError, TypeError
        For a ring index out of range or not an integer.
    ImportError
        If matplotlib (the ``plot`` extra) is not installed.

    Examples
    --------
    >>> import numpy as np
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1
    >>> path = to_path(marching_squares(image, 0.5))
    >>> len(path.vertices), path.codes[[0, 1, -1]].tolist()
    (9, [1, 2, 79])
    >>> half = np.zeros((4, 4)); half[:, :2] = 1          # cut open by the border
    >>> chain = to_path(marching_squares(half, 0.5, pad=False), allow_open=True)
    >>> chain.codes.tolist()
    [1, 2, 2, 2]
    """
    Path = import_optional("matplotlib.path", extra="plot", purpose="to_path()").Path
    selection = _ring_selection(contours, rings)
    closed = np.asarray(contours.closed, dtype=bool)[selection]
    if not allow_open:
        require_closed(closed, "to_path")
    vertices = np.asarray(contours.vertices, dtype=np.float64).reshape(-1, 2)
    offsets = np.asarray(contours.offsets, dtype=np.int64)
    starts, lengths = offsets[:-1][selection], np.diff(offsets)[selection]
    # A closed ring gets one closing vertex, a copy of its first.
    path_lengths = lengths + closed
    path_starts = np.concatenate([[0], np.cumsum(path_lengths)[:-1]]).astype(np.int64)
    piece = ring_of_vertex(np.concatenate([[0], np.cumsum(path_lengths)]))
    local = np.arange(piece.size) - path_starts[piece]
    local[local == lengths[piece]] = 0
    codes = np.full(piece.size, Path.LINETO, dtype=Path.code_type)
    codes[path_starts[path_lengths > 0]] = Path.MOVETO
    codes[(path_starts + lengths)[closed]] = Path.CLOSEPOLY
    return Path(vertices[starts[piece] + local], codes)


def plot(contours, ax=None, *, filled=True, **kwargs):
    """Draw the contours on a matplotlib Axes.

    Parameters
    ----------
    contours : Contours
    ax : matplotlib.axes.Axes, optional
        Default: the current Axes.
    filled : bool, optional
        Fill the shapes (holes as holes) with one PathPatch (needs closed
        rings), or draw the rings and open chains as lines with one
        LineCollection.
    **kwargs
        Passed to :class:`~matplotlib.patches.PathPatch` or
        :class:`~matplotlib.collections.LineCollection`.

    Returns
    -------
    matplotlib.artist.Artist
        The patch or the collection.

    Notes
    -----
    Coordinates are (x, y) = (column, row); over ``ax.imshow(image)`` (row 0
    at the top) the contours line up with the pixels.  On a fresh Axes the y
    axis points up, so call ``ax.invert_yaxis()`` to see the image's
    orientation.  A result in world coordinates is drawn in them, over
    ``ax.contourf(x, y, image)`` or ``ax.imshow(image, extent=...)``.

    Examples
    --------
    >>> import numpy as np, matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1
    >>> fig, ax = plt.subplots()
    >>> artist = plot(marching_squares(image, 0.5), ax, facecolor="tab:blue")
    >>> type(artist).__name__
    'PathPatch'
    >>> plt.close(fig)
    """
    if ax is None:
        ax = import_optional("matplotlib.pyplot", extra="plot", purpose="plot()").gca()
    if filled:
        patches = import_optional("matplotlib.patches", extra="plot", purpose="plot()")
        artist = patches.PathPatch(to_path(contours), **kwargs)
        ax.add_patch(artist)
    else:
        collections = import_optional("matplotlib.collections", extra="plot", purpose="plot()")
        LineCollection = collections.LineCollection
        segments = []
        for ring, is_closed in zip(contours.rings(), np.asarray(contours.closed), strict=True):
            segments.append(np.vstack([ring, ring[:1]]) if is_closed else ring)
        artist = LineCollection(segments, **kwargs)
        ax.add_collection(artist)
    if len(contours):
        ax.update_datalim(np.asarray(contours.vertices))
        ax.autoscale_view()
    return artist


def dumps_geojson(geometry, properties=None) -> str:
    """A GeoJSON FeatureCollection text with one feature for `geometry`.

    Parameters
    ----------
    geometry : dict or str
        A GeoJSON geometry: a mapping (written by :func:`json.dumps`) or its JSON
        text, for example from :func:`to_geojson_string` (inserted as it is,
        which is much faster for large geometries).
    properties : mapping, optional
        The feature's properties.

    Examples
    --------
    >>> dumps_geojson('{"type":"Point","coordinates":[1,2]}', {"level": 0.5})[:60]
    '{"type": "FeatureCollection", "features": [{"type": "Feature'
    >>> import json
    >>> collection = json.loads(dumps_geojson({"type": "Point", "coordinates": [1, 2]}))
    >>> collection["features"][0]["geometry"]
    {'type': 'Point', 'coordinates': [1, 2]}
    """
    text = geometry if isinstance(geometry, str) else json.dumps(geometry)
    feature = json.dumps({"type": "Feature", "properties": dict(properties or {}), "geometry": 0})
    feature = feature[: feature.rindex("0")] + text + "}"
    return '{"type": "FeatureCollection", "features": [' + feature + "]}"
