"""The result types: :class:`Contours` and its filled-band form :class:`Band`.

Both are immutable containers of flat ring arrays.  The nesting of the rings
is computed by :mod:`marching_squares.hierarchy` and the exports by
:mod:`marching_squares.export`; those modules work on the arrays of any
object with these attributes and never import this one, so the dependency
runs one way: ``contours`` -> ``hierarchy``, ``export`` -> ``_rings``.

Results pickle (every protocol) and copy: the lazily built ``cases`` and
``vertex_pixels`` are materialized on the way, so a result can come back
from a process pool.
"""

from __future__ import annotations

import math
from typing import Any, TypeVar

import numpy as np

from . import export, hierarchy
from ._coordinates import Grid, grid_of
from ._rings import reversed_order, ring_of_vertex, signed_areas
from ._validation import as_index
from .simplify import kept_vertices

__all__ = ["Contours", "Band"]

#: A result type: Contours or a subclass, which the methods that rebuild one keep.
_Result = TypeVar("_Result", bound="Contours")


def _rebuild(cls, args, keywords, nesting=None):
    """Call ``cls(*args, **keywords)``: how pickle and copy rebuild a result.

    `nesting`, the ``(parents, depth)`` the original had worked out, goes
    with it: a simplified result's nesting cannot be recomputed from its
    rings (the scan-line hierarchy needs edges within one cell row).
    """
    result = cls(*args, **keywords)
    if nesting is not None:
        result._cache["hierarchy"] = nesting
    return result


def _frozen(array, dtype, copy=True) -> np.ndarray:
    """A read-only C-contiguous array of `dtype`; a copy unless `copy` is False."""
    out = np.array(array, dtype=dtype, order="C", copy=True if copy else None)
    out.flags.writeable = False
    return out


class Contours:
    """Polygons extracted from an image by marching squares.

    Instances are immutable: every array is read-only.  Build them with
    :func:`marching_squares.marching_squares`.

    Attributes
    ----------
    vertices : ndarray of float64, shape (N, 2)
        Vertex positions as (x, y) = (column, row); pixel centres are at
        integer coordinates.  The vertices are stored ring after ring.  In
        world units for a result made with world coordinates (see
        `coordinates`).
    pixel_vertices : ndarray of float64, shape (N, 2)
        The same vertices in pixel coordinates (the same array as
        `vertices` without world coordinates).
    coordinates : (ndarray, ndarray) or None
        The world coordinates ``(x, y)`` of the image's columns and rows,
        or None for pixel coordinates.
    offsets : ndarray of int64, shape (R + 1,)
        Ring ``k`` is ``vertices[offsets[k]:offsets[k + 1]]``.
    polygons : list of ndarray of int64
        The vertex indices of each ring, in order; a ring does not repeat
        its first vertex.
    closed : ndarray of bool, shape (R,)
        Whether each ring is closed (all True with ``pad=True``); open chains
        start and end on the image border.
    vertex_pixels : ndarray of int64, shape (N, 2)
        The two flat pixel indices (``row * W + column``) of the input image
        that each vertex lies between, the smaller first.  A vertex that
        closes a ring along the image border lies on a border pixel's centre
        and has no second pixel: both entries are that pixel.  A vertex next
        to a NaN or masked pixel lies on the valid pixel's centre; its entries
        are the valid and the missing pixel, the grid edge it lies on.
    cases : ndarray of uint8, shape (H - 1, W - 1)
        The case number of every cell of the dual grid (saddles are 5 and
        10 whatever the rule).
    iso : float
        The iso value.
    shape : (int, int)
        Shape (H, W) of the input image.
    saddle : str
        The saddle rule used.

    Notes
    -----
    The polygon contract: rings do not repeat their first vertex and have no
    two consecutive coincident vertices; closed rings have at least three
    distinct vertices.  The inside (values > iso) lies on the left of every
    edge in the (x, y) frame, so outer boundaries have positive signed area
    and holes negative (counter-clockwise and clockwise with the y axis
    pointing up; drawn with row 0 at the top, as images usually are, they
    appear the other way round).

    How the rings nest (``parents``, ``depth``, ``holes_of``, ``shapes``;
    see :mod:`marching_squares.hierarchy`) is computed on first use and
    cached; the exports (``to_shapely``, ``to_geojson``, ``to_svg``,
    ``to_path``, ``plot``) live in :mod:`marching_squares.export`.  All need
    closed rings (``pad=True``), except ``plot(filled=False)`` and
    ``to_path(allow_open=True)``.

    A result with `coordinates` keeps its rings in the pixel frame, as the
    kernel made them, and maps them to the world frame when they are read
    (linear between samples; every ring backwards where exactly one axis
    decreases, so that outer boundaries stay positive in the world frame).
    The nesting and the exports' touch detection work on the pixel frame;
    areas, GeoJSON, shapely, paths and plots on the world one; the SVG is
    a picture of the image, in its pixel frame.

    Results pickle with every protocol and copy with :mod:`copy`; the copies
    are read-only too.  :class:`Band` is a Contours with the same
    constructor and an ``upper`` level.

    Examples
    --------
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
    >>> c = marching_squares(image, 0.5)
    >>> c
    <Contours: 2 rings, 24 vertices; iso=0.5, image shape (6, 6), saddle='mean'>
    >>> c.offsets.tolist(), c.depth.tolist(), c.closed.tolist()
    ([0, 16, 24], [0, 1], [True, True])
    """

    # The slots, typed for the checkers (set once, through object.__setattr__).
    _vertices: np.ndarray
    _offsets: np.ndarray
    _closed: np.ndarray
    _vertex_pixels: Any
    _cases: Any
    _iso: float
    _shape: tuple[int, int]
    _saddle: str
    _grid: Grid | None
    _cache: dict

    __slots__ = (
        "_vertices",
        "_offsets",
        "_closed",
        "_vertex_pixels",
        "_cases",
        "_iso",
        "_shape",
        "_saddle",
        "_grid",
        "_cache",
    )

    def __init__(
        self,
        vertices,
        offsets,
        closed,
        vertex_pixels,
        cases,
        iso,
        shape,
        saddle,
        *,
        coordinates=None,
        _copy=True,
    ):
        vertices = _frozen(vertices, np.float64, _copy).reshape(-1, 2)
        offsets = _frozen(offsets, np.int64, _copy)
        closed = _frozen(closed, bool, _copy)
        # vertex_pixels and cases may be given as callables that build them
        # on first access (the kernel does not need them itself).
        if not callable(vertex_pixels):
            vertex_pixels = _frozen(vertex_pixels, np.int64, _copy).reshape(-1, 2)
        if not callable(cases):
            cases = _frozen(cases, np.uint8, _copy)
        if offsets.ndim != 1 or offsets.size < 1 or offsets[0] != 0:
            raise ValueError("offsets must be a 1-D array starting at 0")
        if offsets[-1] != len(vertices) or np.any(np.diff(offsets) < 0):
            raise ValueError(
                f"offsets must be non-decreasing and end at the vertex count "
                f"({len(vertices)}), got last offset {offsets[-1]}"
            )
        if closed.shape != (offsets.size - 1,):
            raise ValueError(
                f"closed must have one entry per ring ({offsets.size - 1}), got {closed.shape}"
            )
        if not callable(vertex_pixels) and vertex_pixels.shape != vertices.shape:
            raise ValueError(
                f"vertex_pixels must have shape {vertices.shape}, got {vertex_pixels.shape}"
            )
        setter = object.__setattr__
        setter(self, "_vertices", vertices)
        setter(self, "_offsets", offsets)
        setter(self, "_closed", closed)
        setter(self, "_vertex_pixels", vertex_pixels)
        setter(self, "_cases", cases)
        setter(self, "_iso", float(iso))
        setter(self, "_shape", (int(shape[0]), int(shape[1])))
        setter(self, "_saddle", str(saddle))
        setter(self, "_grid", grid_of(coordinates, self._shape))
        setter(self, "_cache", {})

    def __setattr__(self, name, value):
        raise AttributeError(f"Contours is immutable; cannot set {name!r}")

    @classmethod
    def _from_kernel(cls, *args) -> Contours:
        """Wrap arrays the kernel made and owns, without copying them."""
        return cls(*args, _copy=False)

    @classmethod
    def empty(cls: type[_Result], shape, iso, saddle="mean", cases=None, **keywords) -> _Result:
        """Contours with no ring, for an image of the given shape.

        Parameters
        ----------
        shape : (int, int)
            Shape (H, W) of the image.
        iso : float
            The iso value.
        saddle : str, optional
            The saddle rule's name.
        cases : ndarray of uint8, shape (H - 1, W - 1), optional
            Default: every cell wholly outside (case 15).
        **keywords
            Further keyword arguments of the constructor (``upper`` for a
            :class:`Band`).

        Returns
        -------
        Contours

        Examples
        --------
        >>> empty = Contours.empty((3, 4), 0.5)
        >>> len(empty), empty.cases.shape
        (0, (2, 3))
        """
        height, width = shape
        if cases is None:
            cases = np.full((max(height - 1, 0), max(width - 1, 0)), 15, dtype=np.uint8)
        return cls(
            np.zeros((0, 2)),
            np.zeros(1, np.int64),
            np.zeros(0, bool),
            np.zeros((0, 2), np.int64),
            cases,
            iso,
            shape,
            saddle,
            **keywords,
        )

    # -- pickle and copy --------------------------------------------------
    def _constructor_arguments(self) -> tuple[tuple, dict]:
        """The positional and keyword arguments that rebuild this result.

        Reading ``vertex_pixels`` and ``cases`` through their properties
        builds them if they were passed lazily.
        """
        arguments = (
            self._vertices,
            self._offsets,
            self._closed,
            self._pixel_pairs(),
            self.cases,
            self._iso,
            self._shape,
            self._saddle,
        )
        return arguments, ({} if self._grid is None else {"coordinates": self._grid})

    def __reduce__(self):
        """Pickle by the constructor's arguments (every field, materialized)."""
        arguments, keywords = self._constructor_arguments()
        return _rebuild, (type(self), arguments, keywords, self._cache.get("hierarchy"))

    def __copy__(self):
        """A new result sharing the read-only arrays (they cannot change)."""
        arguments, keywords = self._constructor_arguments()
        return _rebuild(type(self), arguments, {**keywords, "_copy": False}, self._nesting())

    def __deepcopy__(self, memo):
        """A new result with its own read-only copies of every array."""
        arguments, keywords = self._constructor_arguments()
        nesting = self._nesting()
        if nesting is not None:
            nesting = tuple(_frozen(array, np.int64) for array in nesting)
        return _rebuild(type(self), arguments, keywords, nesting)

    def _nesting(self):
        """The cached ``(parents, depth)``, or None if not worked out yet."""
        return self._cache.get("hierarchy")

    # -- world coordinates -----------------------------------------------
    def _located(self: _Result, grid) -> _Result:
        """This result in the world coordinates of `grid` (None: unchanged)."""
        if grid is None:
            return self
        arguments, keywords = self._constructor_arguments()
        return type(self)(*arguments, **{**keywords, "coordinates": grid, "_copy": False})

    def _world_order(self):
        """The pixel-frame index of each public vertex, or None for the same order.

        A grid that mirrors the plane reads every ring backwards.
        """
        if self._grid is None or not self._grid.mirrors:
            return None
        if "world order" not in self._cache:
            self._cache["world order"] = reversed_order(self._offsets)
        return self._cache["world order"]

    def _in_world_order(self, array) -> np.ndarray:
        order = self._world_order()
        if order is None:
            return array
        return _frozen(array[order], array.dtype, copy=False)

    def _pixel_frame(self: _Result) -> _Result:
        """The same rings in the pixel frame, as the kernel made them."""
        if self._grid is None:
            return self
        arguments, keywords = self._constructor_arguments()
        keywords.pop("coordinates")
        return type(self)(*arguments, **keywords, _copy=False)

    @property
    def coordinates(self) -> tuple[np.ndarray, np.ndarray] | None:
        """The world coordinates ``(x, y)`` of the columns and rows, or None.

        None for a result in pixel coordinates; see the ``x`` and ``y``
        arguments of :func:`marching_squares.marching_squares`.
        """
        return None if self._grid is None else (self._grid.x, self._grid.y)

    # -- arrays ----------------------------------------------------------
    offsets = property(lambda self: self._offsets, doc="Ring boundaries (R + 1,).")
    closed = property(lambda self: self._closed, doc="Whether each ring is closed (R,).")

    @property
    def vertices(self) -> np.ndarray:
        """Vertex positions (N, 2) as (x, y): world coordinates if the result has them."""
        if self._grid is None:
            return self._vertices
        if "world" not in self._cache:
            world = self._grid.to_world(self._in_world_order(self._vertices))
            self._cache["world"] = _frozen(world, np.float64, copy=False)
        return self._cache["world"]

    @property
    def pixel_vertices(self) -> np.ndarray:
        """Vertex positions (N, 2) in pixel coordinates (column, row), in the order of vertices.

        The same array as :attr:`vertices` for a result without world
        coordinates.
        """
        return self._in_world_order(self._vertices)

    def _pixel_pairs(self) -> np.ndarray:
        """``vertex_pixels`` in the pixel frame's vertex order (built if lazy)."""
        if callable(self._vertex_pixels):
            pixels = _frozen(self._vertex_pixels(), np.int64, copy=False)
            object.__setattr__(self, "_vertex_pixels", pixels)
        return self._vertex_pixels

    @property
    def vertex_pixels(self) -> np.ndarray:
        """The two flat pixel indices that each vertex lies between, (N, 2)."""
        return self._in_world_order(self._pixel_pairs())

    @property
    def cases(self) -> np.ndarray:
        """The case number of every cell, (H - 1, W - 1) uint8."""
        if callable(self._cases):
            object.__setattr__(self, "_cases", _frozen(self._cases(), np.uint8, copy=False))
        return self._cases

    iso = property(lambda self: self._iso, doc="The iso value.")
    shape = property(lambda self: self._shape, doc="Shape (H, W) of the input image.")
    saddle = property(lambda self: self._saddle, doc="The saddle rule used.")

    @property
    def polygons(self) -> list[np.ndarray]:
        """Vertex indices of each ring, in order (a list of int64 arrays)."""
        if "polygons" not in self._cache:
            indices = np.arange(len(self._vertices), dtype=np.int64)
            indices.flags.writeable = False
            self._cache["polygons"] = np.split(indices, self._offsets[1:-1]) if len(self) else []
        return list(self._cache["polygons"])

    def rings(self) -> list[np.ndarray]:
        """Coordinates of each ring.

        Returns
        -------
        list of ndarray of float64, shape (K, 2)
            The (x, y) of each ring's vertices, in the result's coordinates
            (read-only views of :attr:`vertices`).

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> [ring.shape for ring in marching_squares(image, 0.5).rings()]  # outer, hole
        [(16, 2), (8, 2)]
        """
        return np.split(self.vertices, self._offsets[1:-1]) if len(self) else []

    def ring_lengths(self) -> np.ndarray:
        """Number of vertices of each ring.

        Returns
        -------
        ndarray of int64, shape (R,)

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> marching_squares(image, 0.5).ring_lengths().tolist()
        [16, 8]
        """
        return np.diff(self._offsets)

    def ring_index(self) -> np.ndarray:
        """The ring of each vertex.

        Returns
        -------
        ndarray of int64, shape (N,)

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((5, 7)); image[1:4, 1] = 1; image[1:4, 5] = 1
        >>> marching_squares(image, 0.5).ring_index().tolist()
        [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1]
        """
        return ring_of_vertex(self._offsets)

    def signed_areas(self) -> np.ndarray:
        """Signed area of each ring by the shoelace formula.

        Positive for outer boundaries, negative for holes.  An open chain is
        measured as if closed by the segment from its last vertex back to its
        first.

        Returns
        -------
        ndarray of float64, shape (R,)

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> marching_squares(image, 0.5).signed_areas().tolist()
        [15.5, -3.5]
        """
        return signed_areas(self.vertices, self._offsets)

    # -- hierarchy (see marching_squares.hierarchy) ------------------------
    def _hierarchy(self):
        if "hierarchy" not in self._cache:
            parents, depth = hierarchy.ring_hierarchy(self._pixel_frame())
            parents.flags.writeable = False
            depth.flags.writeable = False
            self._cache["hierarchy"] = (parents, depth)
        return self._cache["hierarchy"]

    @property
    def parents(self) -> np.ndarray:
        """Index of the nearest enclosing ring of each ring, -1 for none (R,).

        Computed once, in O(N log N), by one sort of scan-line crossings
        (:mod:`marching_squares.hierarchy`).  Needs closed rings: raises
        ValueError for a result with open chains (``pad=False``).
        """
        return self._hierarchy()[0]

    @property
    def depth(self) -> np.ndarray:
        """Number of rings enclosing each ring (R,): even for outer
        boundaries (positive area), odd for holes (negative area)."""
        return self._hierarchy()[1]

    def holes_of(self, ring) -> np.ndarray:
        """The holes of outer ring `ring` (its children), as ring indices.

        Parameters
        ----------
        ring : int
            The index of an outer ring (even depth); negative counts from
            the end.

        Returns
        -------
        ndarray of int64
            The rings whose parent is `ring`, in ring order.

        Raises
        ------
        TypeError
            If `ring` is not an integer.
        IndexError
            If `ring` is out of range.
        ValueError
            If `ring` is itself a hole (the message names its parent).

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> marching_squares(image, 0.5).holes_of(0).tolist()
        [1]
        """
        return hierarchy.holes_of(self.parents, self.depth, ring)

    def shapes(self) -> list[tuple[int, np.ndarray]]:
        """Every outer ring with its holes.

        Returns
        -------
        list of (int, ndarray of int64)
            ``(outer, holes)`` per shape: an outer ring's index and the
            indices of its holes; the shapes come in the order of their
            outer rings.

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> [(outer, holes.tolist()) for outer, holes in marching_squares(image, 0.5).shapes()]
        [(0, [1])]
        """
        return hierarchy.shapes(self.parents, self.depth)

    # -- simplification (see marching_squares.simplify) -------------------
    def simplify(self: _Result, tolerance=0.0) -> _Result:
        """A new result with fewer vertices: the same rings, the same nesting.

        Parameters
        ----------
        tolerance : float, optional
            0 (the default) drops only the vertices that lie exactly on the
            segment between their neighbours: lossless, no area changes.  A
            positive value lets Douglas-Peucker drop vertices up to that
            distance (in pixels) from the new segment, then restores
            vertices until no ring crosses or touches itself or another ring
            anew, and every ring keeps its orientation and its nesting.

        Returns
        -------
        Contours
            Of the same type (a :class:`Band` stays a Band), with a subset
            of the vertices in their order, their ``vertex_pixels``, and the
            same ``closed``, ``cases``, iso, shape, saddle rule, ``parents``
            and ``depth``; no ring is dropped.  See
            :mod:`marching_squares.simplify` for every guarantee.

        Raises
        ------
        TypeError, ValueError
            If `tolerance` is not a finite, non-negative real number.

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 8)); image[1:5, 1:7] = 1
        >>> contours = marching_squares(image, 0.5)
        >>> lossless = contours.simplify()
        >>> len(contours.vertices), len(lossless.vertices)
        (20, 8)
        >>> bool(lossless.signed_areas().sum() == contours.signed_areas().sum())
        True
        """
        keep = kept_vertices(self.vertices, self._offsets, self._closed, tolerance)
        result = self._subset(keep)
        if self._closed.all():
            # The scan-line hierarchy needs edges within one cell row; the
            # nesting is unchanged by construction, so it is carried over.
            result._cache["hierarchy"] = self._hierarchy()
        return result

    def _subset(self: _Result, keep) -> _Result:
        """A new result with the vertices where `keep` (in public order) is True."""
        order = self._world_order()
        keep = np.asarray(keep, dtype=bool)
        if order is not None:
            keep = keep[order]  # a ring reversal is its own inverse
        counts = np.bincount(ring_of_vertex(self._offsets)[keep], minlength=len(self))
        arguments, keywords = self._constructor_arguments()
        arguments = (
            self._vertices[keep],
            np.concatenate([[0], np.cumsum(counts)]),
            self._closed,
            self._pixel_pairs()[keep],
            *arguments[4:],
        )
        return type(self)(*arguments, **keywords)

    # -- export (see marching_squares.export) -----------------------------
    def to_shapely(self):
        """The inside region as a valid shapely Polygon or MultiPolygon.

        Needs shapely >= 2.1 (the ``geo`` extra) and closed rings; see
        :func:`marching_squares.export.to_shapely`.

        Returns
        -------
        shapely.Polygon or shapely.MultiPolygon
            Valid, in the result's coordinates, with area
            ``signed_areas().sum()``.

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> region = marching_squares(image, 0.5).to_shapely()
        >>> region.geom_type, len(region.interiors), region.area
        ('Polygon', 1, 12.0)
        """
        return export.to_shapely(self)

    def to_geojson(self, transform=None, *, precision=None, pixel_anchor="center") -> dict:
        """The inside region as an RFC 7946 GeoJSON MultiPolygon dict.

        See :func:`marching_squares.export.to_geojson` for every detail.

        Parameters
        ----------
        transform : affine transform, optional
            ``(a, b, c, d, e, f)`` mapping the pixel coordinates of a pixel
            result to world coordinates (a result in world coordinates
            takes none).
        precision : int, optional
            Decimals to round the coordinates to (0 to 15); default none.
        pixel_anchor : {"center", "corner"}, optional
            What `transform` maps: pixel centres (default) or, as rasterio
            and GDAL transforms do, pixel corners.

        Returns
        -------
        dict
            ``{"type": "MultiPolygon", "coordinates": [...]}``, exteriors
            counter-clockwise, holes clockwise, rings closed.

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> polygons = marching_squares(image, 0.5).to_geojson()["coordinates"]
        >>> len(polygons), [len(ring) for ring in polygons[0]]  # one polygon: outer, hole
        (1, [17, 9])
        """
        return export.to_geojson(self, transform, precision=precision, pixel_anchor=pixel_anchor)

    def to_geojson_string(self, transform=None, *, precision=None, pixel_anchor="center") -> str:
        """The MultiPolygon of :meth:`to_geojson` as compact JSON text, written fast.

        Much faster than ``json.dumps(self.to_geojson())`` for large results;
        see :func:`marching_squares.export.to_geojson_string`.

        Parameters
        ----------
        transform, precision, pixel_anchor : optional
            As for :meth:`to_geojson`.

        Returns
        -------
        str
            Compact JSON; each coordinate the shortest decimal that parses
            back to the same float (or rounded to `precision` decimals).

        Examples
        --------
        >>> import json, numpy as np
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1
        >>> contours = marching_squares(image, 0.3)
        >>> json.loads(contours.to_geojson_string(precision=2)) == contours.to_geojson(precision=2)
        True
        """
        return export.to_geojson_string(
            self, transform, precision=precision, pixel_anchor=pixel_anchor
        )

    @property
    def __geo_interface__(self) -> dict:
        """The geometry as GeoJSON, so shapely and geopandas read a result directly.

        A MultiPolygon of the inside region for closed rings, a
        MultiLineString when some chain is open (``pad=False``); see
        :func:`marching_squares.export.geo_interface`.

        Examples
        --------
        >>> import numpy as np, shapely.geometry
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1
        >>> shapely.geometry.shape(marching_squares(image, 0.5)).area  # 4 pixels less 4 corners
        3.5
        """
        return export.geo_interface(self)

    def to_svg(self, **options) -> str:
        """An SVG document of the shapes, sized to the image.

        Always a picture of the image in its pixel frame (row 0 on top),
        also for a result in world coordinates.

        Parameters
        ----------
        **options
            ``fill``, ``stroke``, ``stroke_width``, ``fill_rule``,
            ``background``, ``precision``, ``scale``: see
            :func:`marching_squares.export.to_svg`.

        Returns
        -------
        str
            A standalone SVG document, one ``<path>`` per shape.

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> svg = marching_squares(image, 0.5).to_svg(fill="teal")
        >>> svg.count("<path"), 'viewBox="-0.5 -0.5 6 6"' in svg
        (1, True)
        """
        return export.to_svg(self, **options)

    def to_path(self, rings=None, *, allow_open=False):
        """Rings as one compound matplotlib Path; see :func:`marching_squares.export.to_path`.

        Parameters
        ----------
        rings : sequence of int, optional
            The ring indices to include; default every ring.
        allow_open : bool, optional
            Draw open chains (``pad=False``) as open subpaths instead of
            raising ValueError.

        Returns
        -------
        matplotlib.path.Path

        Examples
        --------
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1
        >>> len(marching_squares(image, 0.5).to_path().vertices)
        9
        """
        return export.to_path(self, rings, allow_open=allow_open)

    def plot(self, ax=None, *, filled=True, **kwargs):
        """Draw on a matplotlib Axes, in the result's coordinates (pixel or world).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Default: the current Axes.
        filled : bool, optional
            Fill the shapes (holes as holes; needs closed rings), or draw the
            rings and chains as lines.
        **kwargs
            Passed to the PathPatch or LineCollection; see
            :func:`marching_squares.export.plot`.

        Returns
        -------
        matplotlib.artist.Artist

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> from matplotlib.figure import Figure
        >>> from marching_squares import marching_squares
        >>> image = np.zeros((6, 6)); image[1:5, 1:5] = 1; image[2:4, 2:4] = 0
        >>> ax = Figure().add_subplot()
        >>> type(marching_squares(image, 0.5).plot(ax, facecolor="teal")).__name__
        'PathPatch'
        """
        return export.plot(self, ax, filled=filled, **kwargs)

    # -- container protocol ---------------------------------------------
    def __len__(self) -> int:
        return self._offsets.size - 1

    def __iter__(self):
        return iter(self.rings())

    def __getitem__(self, index) -> np.ndarray:
        """Coordinates (K, 2) of ring `index`."""
        k = as_index(index, len(self), "ring")
        return self.vertices[self._offsets[k] : self._offsets[k + 1]]

    def __repr__(self) -> str:
        n_open = int((~self._closed).sum())
        parts = [
            f"{len(self)} rings",
            f"{len(self._vertices)} vertices",
        ]
        if n_open:
            parts.append(f"{n_open} open")
        if self._grid is not None:
            parts.append("world coordinates")
        return (
            f"<Contours: {', '.join(parts)}; iso={self._iso:g}, "
            f"image shape {self._shape}, saddle={self._saddle!r}>"
        )


class Band(Contours):
    """The rings of a filled band ``lower < value <= upper``.

    A :class:`Contours` with the same constructor and the same attributes,
    plus the upper level: ``iso`` is the lower level (also ``lower``), and
    ``upper`` the upper one.  Every ring is closed; ``cases`` are those of
    the band's mask.  Build bands with :func:`marching_squares.bands`.

    Parameters
    ----------
    vertices, offsets, closed, vertex_pixels, cases, iso, shape, saddle
        As for :class:`Contours`; `iso` is the lower level and every entry
        of `closed` must be True.
    upper : float, optional
        The upper level, above `iso`.  The default, infinity, makes the
        band the whole region above `iso`.
    coordinates : (x, y), optional
        As for :class:`Contours`.
    centres_above_upper : array_like of int, optional
        The flat indices ``row * W + column`` of the pixels above `upper`
        through whose centre a ring runs (their vertex at the upper level
        rounded onto the centre).  The nesting needs them to tell a strip of
        zero width in the band from a gap; :func:`marching_squares.bands`
        fills them in.  Default: none.

    Attributes
    ----------
    lower, upper : float
        The levels of the band.
    centres_above_upper : ndarray of int64
        As passed, sorted and unique.

    Examples
    --------
    >>> band = Band.empty((3, 3), 0.0, upper=1.0)
    >>> band.lower, band.upper, len(band)
    (0.0, 1.0, 0)
    """

    _upper: float
    _centres_above_upper: np.ndarray

    __slots__ = ("_upper", "_centres_above_upper")

    def __init__(
        self,
        vertices,
        offsets,
        closed,
        vertex_pixels,
        cases,
        iso,
        shape,
        saddle,
        *,
        upper=math.inf,
        coordinates=None,
        centres_above_upper=None,
        _copy=True,
    ):
        super().__init__(
            vertices,
            offsets,
            closed,
            vertex_pixels,
            cases,
            iso,
            shape,
            saddle,
            coordinates=coordinates,
            _copy=_copy,
        )
        if not self._closed.all():
            raise ValueError("a Band's rings must all be closed; got open chains in closed")
        upper = float(upper)
        if not upper > self._iso:
            raise ValueError(f"upper must be above the lower level {self._iso!r}, got {upper!r}")
        object.__setattr__(self, "_upper", upper)
        object.__setattr__(
            self, "_centres_above_upper", _pixel_indices(centres_above_upper, self._shape)
        )

    lower = property(lambda self: self._iso, doc="The lower level (excluded), the same as iso.")
    upper = property(lambda self: self._upper, doc="The upper level (included).")
    centres_above_upper = property(
        lambda self: self._centres_above_upper,
        doc="Flat indices of the pixels above upper that a ring runs through the centre of.",
    )

    def _constructor_arguments(self) -> tuple[tuple, dict]:
        arguments, keywords = super()._constructor_arguments()
        return arguments, {
            **keywords,
            "upper": self._upper,
            "centres_above_upper": self._centres_above_upper,
        }

    def __repr__(self) -> str:
        return (
            f"<Band {self._iso:g} < value <= {self._upper:g}: {len(self)} rings, "
            f"{len(self.vertices)} vertices; image shape {self.shape}, saddle={self.saddle!r}>"
        )


def _pixel_indices(indices, shape) -> np.ndarray:
    """Flat pixel indices as a sorted, unique, read-only int64 array, checked."""
    if indices is None:
        return _frozen(np.zeros(0, np.int64), np.int64, copy=False)
    indices = np.asarray(indices)
    if indices.ndim != 1 or not (indices.size == 0 or np.issubdtype(indices.dtype, np.integer)):
        raise TypeError(
            f"centres_above_upper must be a 1-D array of integers, got {indices.dtype} "
            f"of shape {indices.shape}"
        )
    unique = np.unique(indices.astype(np.int64))
    if unique.size and not (0 <= unique[0] and unique[-1] < shape[0] * shape[1]):
        raise ValueError(
            f"centres_above_upper must be flat pixel indices below {shape[0] * shape[1]} "
            f"(H * W for shape {shape}), got values from {unique[0]} to {unique[-1]}"
        )
    return _frozen(unique, np.int64, copy=False)
