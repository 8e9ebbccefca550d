"""The ``marching-squares trace`` command, end to end.

Images are written with Pillow and read back with Pillow in the tests, so
the expected luminance does not depend on the command's own reader.
"""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import shapely
from geometry import shoelace
from PIL import Image

from marching_squares import marching_squares
from marching_squares.trace import main

LUMA = np.array([0.2126, 0.7152, 0.0722])


def run(*args):
    """Run the command in a fresh interpreter; returns (code, stdout, stderr)."""
    done = subprocess.run(
        [sys.executable, "-m", "marching_squares.trace", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    return done.returncode, done.stdout, done.stderr


def drawing(height=36, width=50):
    """An RGBA drawing: a bright ring, a half-transparent disc, a dark bar."""
    yy, xx = np.mgrid[:height, :width]
    rgba = np.zeros((height, width, 4), dtype=np.uint8)
    rgba[..., 3] = 255
    radius = np.hypot(xx - 16.3, yy - 17.8)
    rgba[(radius < 12) & (radius > 5), :3] = (250, 240, 90)
    disc = np.hypot(xx - 38.2, yy - 12.4) < 7
    rgba[disc] = (30, 60, 200, 120)
    rgba[28:33, 30:46, :3] = 200
    return rgba


def expected_luminance(path):
    rgba = np.asarray(Image.open(path).convert("RGBA"), dtype=np.float64) / 255.0
    value = rgba[..., :3] @ LUMA
    return rgba[..., 3] * value + (1.0 - rgba[..., 3])  # over white


def svg_rings(text):
    """The root element and the rings of every path, path by path."""
    root = ET.fromstring(text)
    paths = []
    for path in root.iter("{http://www.w3.org/2000/svg}path"):
        rings = []
        for part in path.get("d").split("M")[1:]:
            numbers = np.array(part.replace("Z", " ").split(), dtype=float)
            rings.append(numbers.reshape(-1, 2))
        paths.append(rings)
    return root, paths


def test_svg_end_to_end(tmp_path):
    source = tmp_path / "drawing.png"
    Image.fromarray(drawing()).save(source)
    target = tmp_path / "out.svg"
    code, out, err = run(source, "--iso", "0.6", "-o", target)
    assert (code, err) == (0, "")
    assert "out.svg" in out
    root, paths = svg_rings(target.read_text())
    assert root.get("viewBox") == "-0.5 -0.5 50 36"
    contours = marching_squares(expected_luminance(source), 0.6)
    shapes = contours.shapes()
    assert len(paths) == len(shapes) >= 3
    for rings, (outer, holes) in zip(paths, shapes, strict=True):
        assert len(rings) == 1 + len(holes)
        for ring, k in zip(rings, [outer, *holes], strict=True):
            np.testing.assert_allclose(ring, contours[k], atol=5e-4)  # 3 decimals
            assert shoelace(ring) == pytest.approx(contours.signed_areas()[k], abs=0.05)


def test_geojson_end_to_end_inverted(tmp_path):
    source = tmp_path / "drawing.png"
    Image.fromarray(drawing()).save(source)
    target = tmp_path / "out.GeoJSON"  # extensions are case-insensitive
    code, _, err = run(source, "--iso", "0.5", "--invert", "--saddle", "join", "-o", target)
    assert (code, err) == (0, "")
    collection = json.loads(target.read_text())
    assert collection["type"] == "FeatureCollection"
    feature = collection["features"][0]
    assert feature["properties"]["invert"] is True
    geometry = shapely.geometry.shape(feature["geometry"])
    assert geometry.is_valid
    contours = marching_squares(1.0 - expected_luminance(source), 0.5, saddle="join")
    assert geometry.area == pytest.approx(contours.signed_areas().sum(), rel=1e-12)


@pytest.mark.parametrize("mode", ["L", "RGB", "LA"])
def test_image_modes_and_options(tmp_path, mode):
    rgba = drawing()
    image = Image.fromarray(rgba).convert(mode)
    source = tmp_path / f"drawing_{mode}.png"
    image.save(source)
    target = tmp_path / "out.json"
    assert (
        main(
            [
                str(source),
                "-o",
                str(target),
                "--iso",
                "0.4",
                "--no-interpolate",
                "--saddle",
                "separate",
            ]
        )
        == 0
    )
    geometry = shapely.geometry.shape(json.loads(target.read_text())["features"][0]["geometry"])
    pixels = np.asarray(Image.open(source), dtype=np.float64) / 255.0
    if mode == "L":
        value = pixels
    elif mode == "RGB":
        value = pixels @ LUMA
    else:  # grey and alpha, over white
        value = pixels[..., 1] * pixels[..., 0] + (1.0 - pixels[..., 1])
    contours = marching_squares(value, 0.4, interpolate=False, saddle="separate")
    assert geometry.area == pytest.approx(contours.signed_areas().sum(), rel=1e-12)


def test_errors_end_to_end(tmp_path):
    """One line on stderr, a non-zero exit status, never a traceback."""
    source = tmp_path / "drawing.png"
    Image.fromarray(drawing()).save(source)
    for args in [
        (tmp_path / "missing.png", "-o", tmp_path / "out.svg"),
        (source, "-o", tmp_path / "out.pdf"),
    ]:
        code, out, err = run(*args)
        assert code != 0
        assert len(err.strip().splitlines()) == 1 and "error" in err
        assert "Traceback" not in err + out


@pytest.mark.parametrize(
    "args, code, message",
    [
        (["{missing}", "-o", "{out}.svg"], 1, "No such file"),
        (["{garbage}", "-o", "{out}.svg"], 1, "cannot read image"),
        (["{png}", "-o", "{out}.pdf"], 2, "use .svg, .geojson"),
        (["{png}", "-o", "{out}"], 2, "no extension"),
        (["{png}", "-o", "{out}.svg", "--iso", "half"], 2, "--iso"),
        (["{png}", "-o", "{out}.svg", "--iso", "nan"], 2, "finite"),
        (["{png}", "-o", "{out}.svg", "--saddle", "maybe"], 2, "--saddle"),
        (["{png}"], 2, "-o/--output"),
        (["{png}", "-o", "{nodir}/x.svg"], 1, "No such file"),
        (["{png}", "-o", "{out}.svg", "--bogus"], 2, "unrecognized"),
    ],
)
def test_errors(tmp_path, capsys, args, code, message):
    png = tmp_path / "drawing.png"
    Image.fromarray(drawing()).save(png)
    garbage = tmp_path / "garbage.png"
    garbage.write_bytes(b"this is not a picture")
    names = {
        "missing": tmp_path / "missing.png",
        "garbage": garbage,
        "png": png,
        "out": tmp_path / "out",
        "nodir": tmp_path / "no" / "dir",
    }
    argv = [a.format(**names) for a in args]
    assert main(argv) == code
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("marching-squares trace: error:")
    assert message in lines[0]


def test_help(capsys):
    assert main(["--help"]) == 0
    assert "--invert" in capsys.readouterr().out


def test_wired_into_the_main_command(tmp_path):
    """Once cli.py forwards the subcommand, ``marching-squares trace`` works."""
    from marching_squares import cli

    if "trace" not in cli.build_parser().format_help():
        pytest.skip("the trace subcommand is not wired into marching_squares.cli yet")
    source = tmp_path / "drawing.png"
    Image.fromarray(drawing()).save(source)
    target = tmp_path / "out.svg"
    done = subprocess.run(
        [sys.executable, "-m", "marching_squares", "trace", str(source), "-o", str(target)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    ET.fromstring(target.read_text())
