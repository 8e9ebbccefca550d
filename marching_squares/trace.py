"""The ``marching-squares trace`` command: an image's shapes as SVG or GeoJSON.

Usage::

    marching-squares trace INPUT.png --iso 0.5 [--invert] [--saddle mean]
                           [--no-interpolate] -o OUTPUT.svg|OUTPUT.geojson

The image is read with Pillow, as matplotlib reads images (PNG, JPEG, TIFF,
BMP, GIF, WebP, ...), turned into one value per pixel in 0..1 and
traced at `--iso`: the shapes are the pixels brighter than iso (darker with
``--invert``).  The output format follows the extension of ``-o``:

``.svg``
    an SVG document the size of the image, one filled path per shape (holes
    as holes), see :func:`marching_squares.export.to_svg`;
``.geojson`` or ``.json``
    a GeoJSON FeatureCollection with one MultiPolygon feature, in pixel
    coordinates (x = column, y = row, so y points down), see
    :func:`marching_squares.export.to_geojson`.

Pixel values: grey images are used as they are; RGB(A) images become their
luma ``0.2126 R + 0.7152 G + 0.0722 B`` (ITU-R BT.709 weights on the stored
values); transparency is composited over white, as image viewers show it.
Integer images are divided by their type's maximum (255, 65535).

Every error (missing or unreadable file, unknown extension, bad option) is
reported in one line on stderr with a non-zero exit status: 2 for a bad
command line, 1 for a failure while reading, tracing or writing.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

from ._optional import import_optional

__all__ = ["main", "build_parser", "read_luminance", "OUTPUT_FORMATS"]

#: Output extensions and the format they select.
OUTPUT_FORMATS = {".svg": "svg", ".geojson": "geojson", ".json": "geojson"}

_PROG = "marching-squares trace"
_LUMA = np.array([0.2126, 0.7152, 0.0722])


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
        description=(
            "Trace the shapes of an image with marching squares and write them "
            "as SVG or GeoJSON (chosen by the output's extension)."
        ),
    )
    parser.add_argument("input", metavar="INPUT", help="image file (PNG, JPEG, ...)")
    parser.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="OUTPUT",
        help="output file: .svg, .geojson or .json",
    )
    parser.add_argument(
        "--iso",
        type=float,
        default=0.5,
        help="iso value in 0..1: pixels brighter than this are inside (default 0.5)",
    )
    parser.add_argument(
        "--invert", action="store_true", help="trace the dark pixels instead (value -> 1 - value)"
    )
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
    return parser


def read_luminance(path) -> np.ndarray:
    """Read an image file as one float64 value per pixel in 0..1.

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

    Notes
    -----
    The file is decoded with Pillow, the library matplotlib reads images
    with, so every format matplotlib reads is accepted; decoding directly
    keeps the integer pixel values, which are then scaled exactly in float64
    (an 8-bit value k becomes k / 255).  Palette images are expanded, other
    colour spaces converted to RGB, and only the first frame of an animation
    is used.
    """
    Image = import_optional("PIL.Image", extra="cli", purpose="Reading an image file")
    UnidentifiedImageError = Image.UnidentifiedImageError

    name = os.fspath(path)
    try:
        with Image.open(name) as image:
            image.load()
            mode = image.mode
            if mode == "P" or mode == "PA" or mode == "RGBa":
                image, mode = image.convert("RGBA"), "RGBA"
            elif mode == "La":
                image, mode = image.convert("LA"), "LA"
            elif mode not in ("1", "L", "LA", "I", "F", "RGB", "RGBA") and not mode.startswith(
                "I;16"
            ):
                image, mode = image.convert("RGB"), "RGB"
            data = np.asarray(image)
    except FileNotFoundError:
        raise OSError(f"cannot read image {name!r}: No such file or directory") from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
        raise OSError(f"cannot read image {name!r}: {reason}") from None
    if data.dtype == bool:
        data = data.astype(np.float64)
    elif data.dtype.kind in "ui":
        top = np.iinfo(data.dtype).max
        if mode == "I" and data.size and 0 <= data.min() and data.max() <= 65535:
            top = 65535  # 16-bit data that Pillow holds as 32-bit integers
        data = data.astype(np.float64) / top
    else:
        data = data.astype(np.float64)
    if data.ndim == 2:
        return data
    channels = data.shape[2]
    value = data[..., 0] if channels <= 2 else data[..., :3] @ _LUMA
    if channels in (2, 4):  # composite over white
        alpha = data[..., -1]
        value = alpha * value + (1.0 - alpha)
    return value


def _output_format(path: str) -> str:
    extension = os.path.splitext(path)[1].lower()
    if extension not in OUTPUT_FORMATS:
        known = ", ".join(OUTPUT_FORMATS)
        shown = extension or "no extension"
        raise _UsageError(f"cannot tell the output format from {shown!r} in {path!r}: use {known}")
    return OUTPUT_FORMATS[extension]


def _trace(args) -> str:
    """Run the command on parsed arguments; returns the summary line."""
    from . import marching_squares  # the public function, wherever the kernel lives
    from .export import dumps_geojson, to_geojson, to_svg

    kind = _output_format(args.output)
    if not np.isfinite(args.iso):
        raise _UsageError(f"--iso must be a finite number, got {args.iso!r}")
    image = read_luminance(args.input)
    if args.invert:
        image = 1.0 - image
    contours = marching_squares(image, args.iso, interpolate=args.interpolate, saddle=args.saddle)
    if kind == "svg":
        text = to_svg(contours)
    else:
        properties = {
            "source": os.path.basename(args.input),
            "iso": args.iso,
            "invert": args.invert,
            "saddle": args.saddle,
            "interpolate": args.interpolate,
            "width": image.shape[1],
            "height": image.shape[0],
        }
        text = dumps_geojson(to_geojson(contours), properties)
    with open(args.output, "w", encoding="utf-8") as handle:
        handle.write(text)
    n_shapes = len(contours.shapes()) if len(contours) else 0
    return f"{args.output}: {n_shapes} shapes, {len(contours)} rings"


def main(argv=None, *, prog=None) -> int:
    """Run ``marching-squares trace``; returns the exit status.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after ``trace`` (default: ``sys.argv[1:]``).
    prog : str, optional
        The command's name in messages (default ``"marching-squares trace"``).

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
        summary = _trace(args)
    except SystemExit as exc:  # --help
        return int(exc.code or 0)
    except _UsageError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except (OSError, ValueError, TypeError, ImportError, MemoryError) as exc:
        print(f"{prog}: error: {_one_line(exc)}", file=sys.stderr)
        return 1
    except Exception as exc:  # noqa: BLE001 - never a traceback
        print(f"{prog}: error: unexpected {type(exc).__name__}: {_one_line(exc)}", file=sys.stderr)
        return 1
    print(summary)
    return 0


def _one_line(exc) -> str:
    if isinstance(exc, OSError) and exc.filename is not None and exc.strerror:
        return f"{exc.strerror}: {exc.filename!r}"
    return " ".join(str(exc).split()) or type(exc).__name__


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
