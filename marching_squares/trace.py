"""The ``marching-squares trace`` command: an image's shapes, or a DEM's contours, as files.

Usage::

    marching-squares trace INPUT --iso 0.5 [--invert] [--saddle mean]
                           [--no-interpolate] -o OUTPUT.svg|.geojson|.gpkg|.fgb
    marching-squares trace dem.png --raw --levels 100,200,300 [--bands] -o OUTPUT
    marching-squares trace big.tif --raw --iso 1200 [--chunks N] [--progress] -o OUTPUT

The image is read with Pillow, as matplotlib reads images (PNG, JPEG, TIFF,
BMP, GIF, WebP, ...), turned into one value per pixel and traced at
``--iso`` (the shapes are the pixels above it), or at every level of
``--levels`` (one feature or SVG group per level), or, with ``--bands``, into
the filled bands between consecutive levels (one feature or group per band).
The output format follows the extension of ``-o``:

``.svg``
    an SVG document the size of the image, in pixel coordinates: for one
    iso one filled path per shape (holes as holes), see
    :func:`marching_squares.export.to_svg`; for ``--levels`` one group of
    lines per level, ``data-level`` on each; for ``--bands`` one filled group
    per band, ``data-lower`` and ``data-upper`` on each;
``.geojson`` or ``.json``
    a GeoJSON FeatureCollection of MultiPolygons (the region above each
    level, or each band), in pixel coordinates (x = column, y = row, so y
    points down) or, for a GeoTIFF, in its world coordinates;
``.gpkg`` or ``.fgb``
    the same features as a GeoPackage or FlatGeobuf layer, with the
    GeoTIFF's CRS, written with pyogrio.

Pixel values
------------
By default an image is a picture and ``--iso`` a brightness in 0..1: grey
images are used as they are; RGB(A) images become their luma ``0.2126 R +
0.7152 G + 0.0722 B`` (ITU-R BT.709 weights on the stored values);
transparency is composited over white, as image viewers show it; integer
images are divided by their type's maximum (255, 65535).  Floating-point
images (TIFF mode ``F``) are used as stored.  ``--raw`` traces the values
as stored instead, without scaling: a 16-bit DEM in metres at ``--iso
1200``, a label image at ``--iso 2.5``; it needs a one-channel image (a
palette image gives its palette indices).  The default keeps the command's
earlier behaviour, so 8-bit pictures trace as before; a level outside the
traced values' range is reported on stderr with the range and, where it
would help, the hint to use ``--raw``.  The output is written all the same
and the exit status is 0: an empty result is a valid answer (a DEM tile
below every level has no contours).

Georeferenced rasters
---------------------
A TIFF with GeoTIFF georeferencing is read with rasterio (the ``raster``
extra), whose affine transform maps the *corner* of pixel (0, 0); composed
with a half-pixel shift it maps our pixel centres, so GeoJSON, GeoPackage
and FlatGeobuf are written in world coordinates, the latter two with the
CRS, and no-data pixels are outside every shape.  Without rasterio such a
file is an error, unless ``--pixel-coordinates`` asks to trace it in pixel
coordinates, so the output never depends silently on what is installed.

Large rasters
-------------
A raster with more than :data:`CHUNKED_PIXELS` pixels (``--chunks auto``,
the default), or any raster with ``--chunks N``, is traced chunk by chunk
with dask (the ``dask`` extra): the values become a dask array in chunks
of about N x N pixels (:data:`AUTO_CHUNK_SIDE` for ``auto``), each chunk is
contoured as its own task on dask's threaded scheduler, and the pieces are
stitched exactly, so the output holds the same polygons with the same
coordinates as the in-memory trace (their order, and the first vertex of a
ring, may differ).  A file that rasterio reads (a GeoTIFF) is then read
window by window, each chunk a whole number of the file's internal tiles
or strips, and never held whole; a zarr store (a ``.zarr`` directory,
needs ``zarr``) is read with ``dask.array.from_zarr``, values as stored,
always chunk by chunk (by its own chunks unless ``--chunks N``); other
images are decoded whole, then cut into chunks.  The range check of the
levels is one more pass over the chunks.  ``--progress`` shows dask's
progress bar on stderr (by default when stderr is a terminal, and only
for a chunked run); ``--no-progress`` hides it.

Every error (missing or unreadable file, unknown extension, bad option,
missing optional package) is reported in one line on stderr with a non-zero
exit status: 2 for a bad command line, 1 for a failure while reading,
tracing or writing.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import os
import struct
import sys
import warnings

import numpy as np

from ._optional import import_optional, install_hint

__all__ = [
    "main",
    "build_parser",
    "read_luminance",
    "read_raster",
    "Raster",
    "OUTPUT_FORMATS",
    "CHUNKED_PIXELS",
    "AUTO_CHUNK_SIDE",
]

#: Output extensions and the format they select.
OUTPUT_FORMATS = {
    ".svg": "svg",
    ".geojson": "geojson",
    ".json": "geojson",
    ".gpkg": "GPKG",
    ".fgb": "FlatGeobuf",
}

#: ``--chunks auto`` traces a raster with more pixels than this chunk by chunk.
CHUNKED_PIXELS = 40_000_000

#: The chunk side of ``--chunks auto``, before it is aligned to a file's tiles or strips.
AUTO_CHUNK_SIDE = 1024

_PROG = "marching-squares trace"
_LUMA = np.array([0.2126, 0.7152, 0.0722])
#: TIFF tags that make a TIFF a GeoTIFF: ModelPixelScale, ModelTiepoint, ModelTransformation.
_GEOTIFF_TAGS = (33550, 33922, 34264)

_DESCRIPTION = """\
Trace the shapes of an image, or the contours of a DEM, with marching squares
and write them as SVG, GeoJSON, GeoPackage or FlatGeobuf (chosen by the
output's extension)."""

_EPILOG = f"""\
pixel values: integer images are scaled to 0..1 (k/255 for 8-bit, k/65535 for
16-bit), colour images become their luma, so --iso is a brightness; float
images are used as stored. --raw traces the stored values instead (16-bit PNG
or TIFF DEMs, label images): give --iso/--levels in the file's units. A level
outside the traced values' range is reported on stderr (with the range); the
output is still written and the exit status is 0.

coordinates: SVG is in pixels. GeoJSON, .gpkg and .fgb are in pixel
coordinates (x = column, y = row, pixel centres at integers), or in world
coordinates for a GeoTIFF, read with rasterio (pip install
"marching-squares[raster]"), which also gives .gpkg/.fgb their CRS.

large rasters: over {CHUNKED_PIXELS // 1_000_000} million pixels (or with --chunks N) the raster is
traced chunk by chunk with dask (pip install "marching-squares[dask]"), with
the same result; a GeoTIFF is then read window by window (aligned to its
tiles or strips), a .zarr store (needs zarr) by its chunks. --progress shows
dask's progress bar on stderr (default: when stderr is a terminal).

exit status: 0 on success (also for an empty result), 1 when reading,
tracing or writing fails, 2 for a bad command line.

examples:
  marching-squares trace logo.png --iso 0.5 --invert -o logo.svg
  marching-squares trace dem.png --raw --iso 1200 -o coast.geojson
  marching-squares trace dem.tif --raw --levels 100,200,300 -o contours.gpkg
  marching-squares trace dem.tif --raw --levels=-50,0,50,100 --bands -o bands.fgb
  marching-squares trace big.tif --raw --levels 0,500,1000 --chunks 2048 -o big.gpkg"""


class _UsageError(Exception):
    """A bad command line (exit status 2)."""


class _OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line, raised, not printed."""

    def error(self, message):
        raise _UsageError(message)


def build_parser(prog=None) -> argparse.ArgumentParser:
    """The argument parser of ``marching-squares trace``."""
    parser = _OneLineParser(
        prog=prog or _PROG,
        description=_DESCRIPTION,
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "input", metavar="INPUT", help="image file (PNG, JPEG, TIFF, ...) or .zarr store"
    )
    parser.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="OUTPUT",
        help="output file: .svg, .geojson, .json, .gpkg or .fgb",
    )
    _add_level_options(parser)
    _add_value_options(parser)
    _add_tracing_options(parser)
    _add_chunk_options(parser)
    return parser


def _add_level_options(parser) -> None:
    """--iso, --levels and --bands: what to trace."""
    which = parser.add_mutually_exclusive_group()
    which.add_argument(
        "--iso",
        type=float,
        default=None,
        help="the one level: pixels above it are inside (default 0.5)",
    )
    which.add_argument(
        "--levels",
        metavar="L1,L2,...",
        help="several levels, comma-separated: per level one feature (the region above "
        "it) or SVG group (its contour lines); write --levels=-10,0,10 when the first is "
        "negative",
    )
    parser.add_argument(
        "--bands",
        action="store_true",
        help="with --levels (increasing): one feature (SVG group) per band "
        "L1 < value <= L2, L2 < value <= L3, ...",
    )


def _add_value_options(parser) -> None:
    """--raw, --invert and --pixel-coordinates: how the file's pixels become values."""
    parser.add_argument(
        "--raw",
        action="store_true",
        help="trace the values as stored (16-bit DEMs, label images) instead of "
        "scaling integer images to 0..1; needs a one-channel image",
    )
    parser.add_argument(
        "--invert",
        action="store_true",
        help="trace the dark pixels instead (value -> 1 - value); not with --raw",
    )
    parser.add_argument(
        "--pixel-coordinates",
        dest="georeferenced",
        action="store_false",
        help="ignore a GeoTIFF's georeferencing: write pixel coordinates, without rasterio",
    )


def _add_tracing_options(parser) -> None:
    """--saddle and --no-interpolate: options of marching squares itself."""
    parser.add_argument(
        "--saddle",
        default="mean",
        choices=("mean", "separate", "join", "asymptotic"),
        help="how ambiguous saddle cells are resolved (default mean)",
    )
    parser.add_argument(
        "--no-interpolate",
        dest="interpolate",
        action="store_false",
        help="put vertices at grid-edge midpoints instead of interpolating",
    )


def _add_chunk_options(parser) -> None:
    """--chunks and --progress: tracing a large raster chunk by chunk."""
    parser.add_argument(
        "--chunks",
        type=_chunk_side,
        default="auto",
        metavar="N",
        help="trace chunk by chunk with dask, in chunks of about N x N pixels (a GeoTIFF "
        "is read window by window, aligned to its internal tiles or strips; a .zarr store "
        "is always read by chunks); the result is the same; default auto: chunked when "
        f"the raster has more than {CHUNKED_PIXELS:,} pixels, in chunks of "
        f"{AUTO_CHUNK_SIDE}; needs dask (the dask extra)",
    )
    parser.add_argument(
        "--progress",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="show dask's progress bar on stderr while tracing chunk by chunk "
        "(default: when stderr is a terminal)",
    )


def _chunk_side(text: str):
    """The value of ``--chunks``: ``"auto"`` or a whole number of pixels, at least 2."""
    if text == "auto":
        return text
    try:
        side = int(text)
    except ValueError:
        side = 0
    if side < 2:
        raise argparse.ArgumentTypeError(
            f"must be auto or a whole number of pixels, at least 2; got {text!r}"
        )
    return side


# ----------------------------------------------------------------------------
# Reading
# ----------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Raster:
    """An image read for tracing: its values and, for a GeoTIFF, where it lies.

    Attributes
    ----------
    values : ndarray or dask array of float64, shape (H, W)
        One value per pixel; NaN where the file has no data.  A dask array
        when the raster is read chunk by chunk (``chunks`` of
        :func:`read_raster`): its chunks read the file where computed.
    scale : float
        What the stored values were divided by (255, 65535, ...); 1.0 when
        they are used as stored.
    stored : str
        The stored pixel type, e.g. ``"16-bit integers"`` or ``"32-bit floats"``.
    transform : tuple of 6 float or None
        ``(a, b, c, d, e, f)`` mapping pixel centres (x, y) = (column, row)
        to world coordinates, ``X = a x + b y + c``, ``Y = d x + e y + f``;
        None without georeferencing.
    crs : str or None
        The coordinate reference system, ``"EPSG:<code>"`` or WKT.
    """

    values: np.ndarray
    scale: float = 1.0
    stored: str = ""
    transform: tuple | None = None
    crs: str | None = None


def read_luminance(path) -> np.ndarray:
    """Read an image file as one float64 value per pixel in 0..1.

    The values of :func:`read_raster` with its defaults (integer images
    scaled to 0..1, no georeferencing needed).

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    ndarray of float64, shape (H, W)

    Raises
    ------
    OSError
        If the file is missing or cannot be decoded as an image.
    ImportError
        If Pillow is not installed (it comes with the ``cli`` extra).

    Examples
    --------
    >>> import tempfile, pathlib, numpy as np
    >>> from PIL import Image
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "grey.png"
    >>> Image.fromarray(np.array([[0, 51], [255, 102]], dtype=np.uint8)).save(path)
    >>> read_luminance(path).tolist()
    [[0.0, 0.2], [1.0, 0.4]]
    """
    return read_raster(path, georeferenced=False).values


def read_raster(path, *, raw=False, georeferenced=True, chunks=None) -> Raster:
    """Read an image file, a GeoTIFF with its georeferencing, or a zarr store, for tracing.

    Parameters
    ----------
    path : str or os.PathLike
    raw : bool, optional
        Keep the stored values (one channel only) instead of scaling integer
        pixels to 0..1 and colour to luma.
    georeferenced : bool, optional
        Read a GeoTIFF's transform, CRS and no-data value with rasterio
        (default).  If False, the result has no transform and no CRS, and a
        GeoTIFF is read with Pillow like any TIFF.
    chunks : int or "auto", optional
        Read the raster as a dask array in chunks of about ``chunks`` x
        ``chunks`` pixels (with ``"auto"``: :data:`AUTO_CHUNK_SIDE`, and only
        for more than :data:`CHUNKED_PIXELS` pixels), so that it can be
        traced chunk by chunk.  A file rasterio reads is then read window
        by window, each chunk a whole number of the file's internal tiles
        or strips; other images are decoded whole and then cut up.  A zarr
        store (a ``.zarr`` directory) is always read lazily with
        ``dask.array.from_zarr``, by its own chunks unless ``chunks`` is a
        number.  Default None: one NumPy array (except for zarr).

    Returns
    -------
    Raster

    Raises
    ------
    OSError
        If the file is missing or cannot be decoded, or `raw` is asked of a
        colour image.
    ImportError
        If Pillow is missing (the ``cli`` extra), rasterio is missing
        (the ``raster`` extra) for a georeferenced file, dask is missing
        (the ``dask`` extra) for chunks, or zarr for a zarr store.

    Notes
    -----
    Pillow decodes the file directly, which keeps the integer pixel values,
    scaled exactly in float64 (an 8-bit value k becomes k / 255).  Palette
    images are expanded (with `raw`, their indices are kept), other colour
    spaces converted to RGB, and only the first frame of an animation is
    used.  A TIFF that Pillow cannot decode (float64, some compressions) is
    read with rasterio where it is installed.  A zarr store holds one 2-D
    array of values, used as stored (as with `raw`), without georeferencing.

    Examples
    --------
    >>> import tempfile, pathlib, numpy as np
    >>> from PIL import Image
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "dem.png"
    >>> Image.fromarray(np.array([[800, 1300]], dtype=np.uint16)).save(path)
    >>> raster = read_raster(path, raw=True)
    >>> raster.values.tolist(), raster.stored, raster.transform
    ([[800.0, 1300.0]], '16-bit integers', None)
    """
    name = os.fspath(path)
    if _is_zarr_store(name):
        return _read_zarr(name, chunks)
    Image = import_optional("PIL.Image", extra="cli", purpose="Reading an image file")
    try:
        with Image.open(name) as image:
            geotiff = georeferenced and _is_geotiff(image)
            data, mode = (None, None) if geotiff else _pillow_pixels(image, raw)
    except FileNotFoundError:
        raise OSError(f"cannot read image {name!r}: No such file or directory") from None
    except (Image.UnidentifiedImageError, OSError, ValueError, SyntaxError) as exc:
        undecoded_tiff = _is_tiff_name(name) and not getattr(exc, "errno", None)
        if not (undecoded_tiff and _rasterio_installed()):
            reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
            hint = (
                f" (rasterio reads more TIFFs: {install_hint('raster')})" if undecoded_tiff else ""
            )
            raise OSError(f"cannot read image {name!r}: {reason}{hint}") from None
        raster = _read_with_rasterio(name, raw, chunks, _why="Pillow cannot decode it")
        return raster if georeferenced else dataclasses.replace(raster, transform=None, crs=None)
    if geotiff:
        return _read_with_rasterio(name, raw, chunks, _why="it is a GeoTIFF")
    raster = _raster_of(data, mode, raw, name)
    side = _wanted_side(chunks, raster.values.shape)
    if side is None:
        return raster
    lazy = _dask_array("Tracing an image chunk by chunk").from_array(raster.values, chunks=side)
    return dataclasses.replace(raster, values=lazy)


def _wanted_side(chunks, shape) -> int | None:
    """The chunk side asked for a raster of `shape`: None to read it into memory."""
    if chunks is None or (chunks == "auto" and shape[0] * shape[1] <= CHUNKED_PIXELS):
        return None
    return AUTO_CHUNK_SIDE if chunks == "auto" else int(chunks)


def _aligned_chunks(side: int, block_shape, shape) -> tuple[int, int]:
    """Chunks of about `side` a side made of whole blocks of the file.

    Along an axis that a block spans whole (the width of a strip), the
    chunk is `side` long; along the others a multiple of the block.

    >>> _aligned_chunks(1000, (256, 256), (5000, 5000)), _aligned_chunks(100, (8, 640), (90, 640))
    ((768, 768), (96, 100))
    """
    return tuple(
        min(side, total) if block >= total else max(block, side // block * block)
        for block, total in zip(block_shape, shape, strict=True)
    )


def _dask_array(purpose: str):
    return import_optional("dask.array", extra="dask", purpose=purpose)


def _is_zarr_store(name: str) -> bool:
    """A directory named ``*.zarr``, or holding zarr metadata."""
    if not os.path.isdir(name):
        return False
    markers = (".zarray", "zarr.json", ".zgroup")
    return name.rstrip("/\\").endswith(".zarr") or any(
        os.path.exists(os.path.join(name, marker)) for marker in markers
    )


def _read_zarr(name: str, chunks) -> Raster:
    """A zarr store's one 2-D array, lazily, values as stored."""
    try:
        import zarr  # noqa: F401 - dask.array.from_zarr needs it
    except ImportError:
        raise ImportError(
            f"Reading the zarr store {name!r} needs zarr; install it with pip install zarr",
            name="zarr",
        ) from None
    da = _dask_array(f"Reading the zarr store {name!r}")
    try:
        values = da.from_zarr(name)
    except Exception as exc:  # noqa: BLE001 - zarr raises its own error types
        raise OSError(f"cannot read zarr store {name!r}: {' '.join(str(exc).split())}") from None
    if values.ndim != 2:
        raise OSError(f"{name!r} holds a {values.ndim}-D array: trace a 2-D one")
    if isinstance(chunks, int):
        values = values.rechunk(chunks)
    stored = _describe_type(values.dtype)
    return Raster(values.astype(np.float64), 1.0, stored)


def _is_geotiff(image) -> bool:
    tags = getattr(image, "tag_v2", None)
    return image.format == "TIFF" and tags is not None and any(t in tags for t in _GEOTIFF_TAGS)


def _is_tiff_name(name: str) -> bool:
    return os.path.splitext(name)[1].lower() in (".tif", ".tiff")


def _rasterio_installed() -> bool:
    try:
        import_optional("rasterio", extra="raster", purpose="Reading a TIFF")
    except ImportError:
        return False
    return True


def _pillow_pixels(image, raw: bool):
    """Decode an open Pillow image: (pixels as an array, mode); `raw` keeps palette indices."""
    image.load()
    mode = image.mode
    if raw and mode == "P":
        return np.asarray(image), mode
    if mode in ("P", "PA", "RGBa"):
        image, mode = image.convert("RGBA"), "RGBA"
    elif mode == "La":
        image, mode = image.convert("LA"), "LA"
    elif mode not in ("1", "L", "LA", "I", "F", "RGB", "RGBA") and not mode.startswith("I;16"):
        image, mode = image.convert("RGB"), "RGB"
    return np.asarray(image), mode


def _raster_of(data: np.ndarray, mode: str, raw: bool, name: str, **where) -> Raster:
    """The values to trace from decoded pixels, shape (H, W) or (H, W, C)."""
    stored = _describe_type(data.dtype)
    if raw:
        if data.ndim == 3 and data.shape[2] > 1:
            raise OSError(
                f"--raw traces one stored value per pixel, but {name!r} has "
                f"{data.shape[2]} channels ({mode}): drop --raw to trace its brightness"
            )
        return Raster(data.reshape(data.shape[:2]).astype(np.float64), 1.0, stored, **where)
    top = 1.0
    if data.dtype.kind in "ui":
        top = float(np.iinfo(data.dtype).max)
        if mode == "I" and data.size and 0 <= data.min() and data.max() <= 65535:
            top = 65535.0  # 16-bit data that Pillow holds as 32-bit integers
    values = data.astype(np.float64) / top if top != 1.0 else data.astype(np.float64)
    if values.ndim == 3:
        channels = values.shape[2]
        value = values[..., 0] if channels <= 2 else values[..., :3] @ _LUMA
        if channels in (2, 4):  # composite over white
            alpha = values[..., -1]
            value = alpha * value + (1.0 - alpha)
        values = value
    return Raster(values, top, stored, **where)


def _describe_type(dtype) -> str:
    dtype = np.dtype(dtype)
    if dtype.kind == "b":
        return "1-bit pixels"
    kind = "floats" if dtype.kind == "f" else "integers"
    return f"{8 * dtype.itemsize}-bit {kind}"


def _read_with_rasterio(name: str, raw: bool, chunks=None, *, _why: str) -> Raster:
    """Read a raster with rasterio: values, pixel-centre transform, CRS, no data as NaN.

    With `chunks` (see :func:`read_raster`) the values are a dask array
    whose chunks read windows of the file (:class:`_WindowReader`).
    """
    try:
        rasterio = import_optional("rasterio", extra="raster", purpose=f"Reading {name!r} ({_why})")
    except ImportError as exc:
        hint = "; or pass --pixel-coordinates to trace it in pixels with Pillow"
        raise ImportError(str(exc).rsplit(" (", 1)[0] + hint, name="rasterio") from exc
    with _rasterio_errors(rasterio, name):
        with rasterio.open(name) as dataset:
            corner, crs = tuple(dataset.transform)[:6], dataset.crs
            shape = (getattr(dataset, "height", 0), getattr(dataset, "width", 0))
            side = _wanted_side(chunks, shape)
            if side is None:
                bands = dataset.read(masked=True)
            else:  # one pixel, for the type and scale of the values
                block_shape = dataset.block_shapes[0]
                bands = dataset.read(masked=True, window=((0, 1), (0, 1)))
    raster = dataclasses.replace(
        _raster_of_bands(bands, raw, name), transform=_centre_transform(corner), crs=_crs_text(crs)
    )
    if side is None:
        return raster
    lazy = _dask_array("Tracing a raster chunk by chunk").from_array(
        _WindowReader(name, raw, shape),
        chunks=_aligned_chunks(side, block_shape, shape),
        asarray=False,
        lock=False,
        meta=np.empty((0, 0)),
    )
    return dataclasses.replace(raster, values=lazy)


@contextlib.contextmanager
def _rasterio_errors(rasterio, name: str):
    """rasterio's errors while reading `name` as one-line OSErrors."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rasterio.errors.NotGeoreferencedWarning)
            yield
    except Exception as exc:  # noqa: BLE001 - rasterio raises its own error types
        raise OSError(f"cannot read raster {name!r}: {' '.join(str(exc).split())}") from None


def _raster_of_bands(bands, raw: bool, name: str) -> Raster:
    """The values of rasterio's masked bands (all of a file, or a window), no data as NaN."""
    if bands.shape[0] > 4:
        raise OSError(f"{name!r} has {bands.shape[0]} bands: trace a file with 1 to 4")
    pixels = np.moveaxis(np.ma.getdata(bands), 0, -1)
    missing = np.ma.getmaskarray(bands).any(axis=0)
    mode = {1: "L", 2: "LA", 3: "RGB", 4: "RGBA"}[bands.shape[0]]
    raster = _raster_of(pixels, mode, raw, name)
    raster.values[missing] = np.nan
    return raster


class _WindowReader:
    """A raster file read window by window: ``reader[rows, cols]`` are the values there.

    What ``dask.array.from_array`` needs of an array (``shape``, ``dtype``,
    ``ndim`` and indexing by slices).  Each window opens the file anew, so
    that threads and processes read at once, and the reader pickles.  The
    values are those :func:`read_raster` gives for the whole file.
    """

    def __init__(self, name: str, raw: bool, shape):
        self.name, self.raw = name, raw
        self.shape, self.ndim, self.dtype = tuple(shape), 2, np.dtype(np.float64)

    def __getitem__(self, index) -> np.ndarray:
        rasterio = import_optional("rasterio", extra="raster", purpose=f"Reading {self.name!r}")
        window = tuple(
            part.indices(total)[:2] for part, total in zip(index, self.shape, strict=True)
        )
        with _rasterio_errors(rasterio, self.name):
            with rasterio.open(self.name) as dataset:
                bands = dataset.read(masked=True, window=window)
        return _raster_of_bands(bands, self.raw, self.name).values

    def __dask_tokenize__(self):
        return (type(self).__name__, self.name, self.raw, os.stat(self.name).st_mtime_ns)


def _centre_transform(corner) -> tuple | None:
    """A pixel-corner affine transform (rasterio's) as one for pixel centres.

    Our pixel (column x, row y) has its centre at x, y; rasterio's transform
    maps the corner of the pixel, so the centre x is at x + 0.5 in its
    terms: compose with a half-pixel translation.  The identity (no
    georeferencing) gives None.
    """
    a, b, c, d, e, f = (float(v) for v in corner)
    if (a, b, c, d, e, f) == (1.0, 0.0, 0.0, 0.0, 1.0, 0.0):
        return None
    return (a, b, c + 0.5 * (a + b), d, e, f + 0.5 * (d + e))


def _crs_text(crs) -> str | None:
    if crs is None or not str(crs):
        return None
    epsg = crs.to_epsg()
    return f"EPSG:{epsg}" if epsg else crs.to_wkt()


# ----------------------------------------------------------------------------
# Levels
# ----------------------------------------------------------------------------


def _parse_levels(text: str) -> list[float]:
    """The numbers of ``--levels 100,200,300``."""
    levels = []
    for item in text.split(","):
        try:
            level = float(item)
        except ValueError:
            raise _UsageError(
                f"--levels must be numbers separated by commas, like 100,200,300; "
                f"got {item.strip()!r} in {text!r}"
            ) from None
        if np.isnan(level):
            raise _UsageError(f"--levels must not contain NaN, got {text!r}")
        if not np.isfinite(level):  # as for --iso: 1e400 reads as inf
            raise _UsageError(
                f"--levels must be finite numbers, got {item.strip()!r} (read as {level!r}) "
                f"in {text!r}"
            )
        levels.append(level)
    return levels


def _requested_levels(args) -> list[float]:
    """The levels to trace, checked against the options that use them."""
    if args.levels is None:
        if args.bands:
            raise _UsageError("--bands needs --levels with at least two increasing levels")
        iso = 0.5 if args.iso is None else args.iso
        if not np.isfinite(iso):
            raise _UsageError(f"--iso must be a finite number, got {iso!r}")
        return [iso]
    levels = _parse_levels(args.levels)
    if args.bands:
        if len(levels) < 2:
            raise _UsageError(f"--bands needs at least two levels, got --levels {args.levels}")
        for low, high in zip(levels[:-1], levels[1:], strict=False):
            if not low < high:
                raise _UsageError(
                    f"--bands needs increasing levels, got {low:g} before {high:g} "
                    f"in --levels {args.levels}"
                )
    return levels


def _value_range(values) -> tuple[float, float] | None:
    """The smallest and largest finite value (None if there is none), of an
    ndarray or, in one pass over its chunks, of a dask array."""
    if isinstance(values, np.ndarray):
        finite = values[np.isfinite(values)]
        return (float(finite.min()), float(finite.max())) if finite.size else None
    da = _dask_array("Tracing a raster chunk by chunk")
    finite = da.where(da.isfinite(values), values, np.nan)
    with warnings.catch_warnings():  # a chunk with no finite value warns
        warnings.simplefilter("ignore", RuntimeWarning)
        low, high = da.compute(da.nanmin(finite), da.nanmax(finite))
    return None if np.isnan(low) else (float(low), float(high))


def _range_warnings(raster: Raster, levels, args) -> list[str]:
    """A line for the levels outside the traced values' range (nothing then inside them)."""
    extent = _value_range(raster.values)
    if extent is None:
        return ["the image has no finite value: nothing to trace"]
    low, high = extent
    if args.bands:
        empty = [
            (a, b) for a, b in zip(levels[:-1], levels[1:], strict=True) if a >= high or b < low
        ]
        if not empty:
            return []
        names = ", ".join(f"{a:g}..{b:g}" for a, b in empty)
        hint = _hint(raster, extent, args.invert, [level for band in empty for level in band])
        return [
            f"the bands {names} of --levels are empty: the values lie in {low:g}..{high:g}{hint}"
        ]
    option = "--iso" if args.levels is None else "--levels"
    sides = [
        ([v for v in levels if v >= high], f"at or above the image's maximum {high:g}, so no"),
        ([v for v in levels if v < low], f"below the image's minimum {low:g}, so every"),
    ]
    lines = []
    for outside, words in sides:
        if outside:
            verb, them = ("is", "it") if len(outside) == 1 else ("are", "them")
            listed = ", ".join(f"{v:g}" for v in outside)
            hint = _hint(raster, extent, args.invert, outside)
            lines.append(f"{option} {listed} {verb} {words} pixel is above {them}{hint}")
    return lines


def _hint(raster: Raster, extent, inverted: bool, outside) -> str:
    """Which values were traced; and --raw, for a level beyond 0..1 among the stored values.

    `extent` is the traced values' (min, max); the stored ones follow from
    it (``value * scale``, or ``(1 - value) * scale`` inverted: monotonic,
    so the extremes of the stored values, rounding included).
    """
    if raster.scale == 1.0:
        return f" (values as stored, {raster.stored})"
    if inverted:
        low, high = (1.0 - extent[1]) * raster.scale, (1.0 - extent[0]) * raster.scale
    else:
        low, high = extent[0] * raster.scale, extent[1] * raster.scale
    text = f" (values were scaled to 0..1 from {raster.stored}, stored {low:g}..{high:g}"
    if any(low <= level < high and not 0 <= level <= 1 for level in outside):
        text += "; use --raw to trace the stored values"
    return text + ")"


# ----------------------------------------------------------------------------
# Tracing and writing
# ----------------------------------------------------------------------------


def _output_format(path: str) -> str:
    extension = os.path.splitext(path)[1].lower()
    if extension not in OUTPUT_FORMATS:
        known = ", ".join(OUTPUT_FORMATS)
        shown = extension or "no extension"
        raise _UsageError(f"cannot tell the output format from {shown!r} in {path!r}: use {known}")
    return OUTPUT_FORMATS[extension]


def _contour(image, levels, args):
    """The result: Contours for --iso, a ContourSet for --levels, a list of Band for --bands."""
    from . import bands, isolines, marching_squares

    options = {"interpolate": args.interpolate, "saddle": args.saddle}
    if args.bands:
        return bands(image, levels=levels, **options)
    if args.levels is not None:
        return isolines(image, levels, **options)
    return marching_squares(image, levels[0], **options)


def _features(result, args, raster: Raster) -> list[dict]:
    """GeoJSON Features of the result, in world coordinates where the raster has them."""
    from .export import to_geojson

    transform = raster.transform
    if args.bands:
        return [
            _feature({"lower": band.lower, "upper": band.upper}, to_geojson(band, transform))
            for band in result
        ]
    if args.levels is not None:
        return result.to_geojson(transform=transform)["features"]
    properties = {
        "source": os.path.basename(args.input),
        "iso": float(result.iso),
        "invert": args.invert,
        "raw": args.raw,
        "saddle": args.saddle,
        "interpolate": args.interpolate,
        "width": raster.values.shape[1],
        "height": raster.values.shape[0],
    }
    return [_feature(properties, to_geojson(result, transform))]


def _feature(properties: dict, geometry: dict) -> dict:
    return {"type": "Feature", "properties": properties, "geometry": geometry}


def _geojson_text(features: list[dict], crs: str | None) -> str:
    """A FeatureCollection; a CRS other than WGS 84 is named as GDAL names it."""
    collection = {"type": "FeatureCollection"}
    if crs is not None and crs.startswith("EPSG:") and crs != "EPSG:4326":
        code = crs.partition(":")[2]
        urn = f"urn:ogc:def:crs:EPSG::{code}"
        collection["crs"] = {"type": "name", "properties": {"name": urn}}
    collection["features"] = features
    return json.dumps(collection)


def _svg_text(result, args) -> str:
    """SVG in pixel coordinates: one filled path per shape, or one group per level or band."""
    from . import export

    if args.bands:
        groups = []
        shades = np.linspace(0.85, 0.15, len(result)) if len(result) > 1 else [0.5]
        for band, shade in zip(result, shades, strict=True):
            grey = "#" + f"{round(255 * shade):02x}" * 3
            groups.append(
                f'<g data-lower="{band.lower!r}" data-upper="{band.upper!r}" fill="{grey}" '
                f'stroke="none" fill-rule="evenodd">\n{export.svg_path_data(band)}</g>\n'
            )
        return export.svg_document(result[0].shape, groups)
    if args.levels is not None:
        return result.to_svg()
    return export.to_svg(result)


def _write_ogr(path: str, driver: str, features: list[dict], crs: str | None) -> None:
    """Write the features as a GeoPackage or FlatGeobuf layer with pyogrio."""
    pyogrio = import_optional(
        "pyogrio", extra="raster", purpose=f"Writing {os.path.splitext(path)[1]} files"
    )
    names = list(features[0]["properties"]) if features else ["level"]
    columns = [np.array([_ogr_value(f["properties"][key]) for f in features]) for key in names]
    geometry = np.array([_wkb_multipolygon(f["geometry"]) for f in features], dtype=object)
    if os.path.exists(path):
        os.remove(path)  # as the other formats do, replace the file
    layer = os.path.splitext(os.path.basename(path))[0]
    options = {}
    if driver == "FlatGeobuf" and any(not f["geometry"]["coordinates"] for f in features):
        options["SPATIAL_INDEX"] = "NO"  # its spatial index takes no empty geometry
    try:
        with warnings.catch_warnings():  # pixel coordinates have no CRS, and need none
            warnings.filterwarnings("ignore", message="'crs' was not provided")
            pyogrio.raw.write(
                path,
                geometry,
                columns,
                names,
                layer=layer,
                driver=driver,
                geometry_type="MultiPolygon",
                crs=crs,
                layer_options=options or None,
            )
    except Exception as exc:  # noqa: BLE001 - pyogrio and GDAL raise their own types
        if os.path.exists(path):
            os.remove(path)  # no half-written layer
        raise OSError(f"cannot write {path!r}: {' '.join(str(exc).split())}") from None


def _ogr_value(value):
    return int(value) if isinstance(value, bool) else value


def _wkb_multipolygon(geometry: dict) -> bytes:
    """Little-endian WKB of a GeoJSON MultiPolygon (rings repeat their first point)."""
    polygons = geometry["coordinates"]
    parts = [struct.pack("<BII", 1, 6, len(polygons))]
    for polygon in polygons:
        parts.append(struct.pack("<BII", 1, 3, len(polygon)))
        for ring in polygon:
            parts.append(struct.pack("<I", len(ring)))
            parts.append(np.asarray(ring, dtype="<f8").tobytes())
    return b"".join(parts)


def _summary(path: str, result, args) -> str:
    def rings_and_shapes(contours):
        return (len(contours.shapes()) if len(contours) else 0), len(contours)

    members = list(result) if args.bands or args.levels is not None else [result]
    shapes, rings = (sum(n) for n in zip(*map(rings_and_shapes, members), strict=True))
    if args.bands:
        return f"{path}: {len(members)} bands, {shapes} shapes, {rings} rings"
    if args.levels is not None:
        return f"{path}: {len(members)} levels, {shapes} shapes, {rings} rings"
    return f"{path}: {shapes} shapes, {rings} rings"


def _trace(args) -> tuple[str, list[str]]:
    """Run the command on parsed arguments; returns the summary line and the warnings."""
    kind = _output_format(args.output)
    levels = _requested_levels(args)
    if args.raw and args.invert:
        raise _UsageError(
            "--invert flips scaled values (1 - value) and has no meaning with --raw: "
            "trace the stored values at your level, or drop --raw"
        )
    raster = read_raster(
        args.input, raw=args.raw, georeferenced=args.georeferenced, chunks=args.chunks
    )
    if args.invert:
        raster = dataclasses.replace(raster, values=1.0 - raster.values)
    with _progress_bar(args.progress, chunked=not isinstance(raster.values, np.ndarray)):
        notes = _range_warnings(raster, levels, args)
        result = _contour(raster.values, levels, args)
        _write(args.output, kind, result, args, raster)
    return _summary(args.output, result, args), notes


def _progress_bar(wanted, *, chunked: bool):
    """dask's progress bar on stderr for a chunked run, if `wanted` (None: if
    stderr is a terminal); else a context that does nothing."""
    if not chunked or not (sys.stderr.isatty() if wanted is None else wanted):
        return contextlib.nullcontext()
    diagnostics = import_optional(
        "dask.diagnostics", extra="dask", purpose="Showing the progress of a chunked run"
    )
    return diagnostics.ProgressBar(out=sys.stderr)


def _write(path: str, kind: str, result, args, raster: Raster) -> None:
    """Write the result in the format `kind` of :data:`OUTPUT_FORMATS`."""
    if kind not in ("svg", "geojson"):
        _write_ogr(path, kind, _features(result, args, raster), raster.crs)
        return
    if kind == "svg":
        text = _svg_text(result, args)
    else:
        text = _geojson_text(_features(result, args, raster), raster.crs)
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)


def main(argv=None, *, prog=None) -> int:
    """Run ``marching-squares trace``; returns the exit status.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after ``trace`` (default: ``sys.argv[1:]``).
    prog : str, optional
        The command's name in messages (default ``"marching-squares trace"``).

    Returns
    -------
    int
        0 on success, also when the result is empty (a level outside the
        image's values is then reported on stderr); 1 when reading,
        tracing or writing fails; 2 for a bad command line.

    Examples
    --------
    >>> main(["--help"]) == 0  # doctest: +ELLIPSIS
    usage: marching-squares trace ...
    True
    """
    prog = prog or _PROG
    parser = build_parser(prog)
    try:
        args = parser.parse_args(argv)
        summary, notes = _trace(args)
    except SystemExit as exc:  # --help
        return int(exc.code or 0)
    except _UsageError as exc:
        print(f"{prog}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except (OSError, ValueError, TypeError, ImportError, MemoryError) as exc:
        print(f"{prog}: error: {_one_line(exc)}", file=sys.stderr)
        return 1
    except Exception as exc:  # noqa: BLE001 - never a traceback
        print(f"{prog}: error: unexpected {type(exc).__name__}: {_one_line(exc)}", file=sys.stderr)
        return 1
    for note in notes:
        print(f"{prog}: warning: {note}", file=sys.stderr)
    print(summary)
    return 0


def _one_line(exc) -> str:
    if isinstance(exc, OSError) and exc.filename is not None and exc.strerror:
        return f"{exc.strerror}: {exc.filename!r}"
    return " ".join(str(exc).split()) or type(exc).__name__


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
