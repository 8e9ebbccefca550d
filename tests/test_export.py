"""Export: to_shapely, to_geojson, to_svg, to_path and plot.

Oracles: shapely's validity check and areas, the shoelace areas of the
rings, matplotlib's point-in-path test against the pixel mask, an XML parse
of the SVG, and GeoJSON orientation checked by the shoelace formula.
"""

from __future__ import annotations

import json
import re
import sys
import xml.etree.ElementTree as ET

import matplotlib
import numpy as np
import pytest
import shapely
from geometry import distance_to_segments, make_smooth_field, ring_segments, shoelace
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import marching_squares
from marching_squares._decimal_text import numbers_text, pair_text, round_decimals
from marching_squares.export import (
    _rounded_polygons,
    dumps_geojson,
    geo_interface,
    geo_interface_string,
    parse_transform,
    to_geojson,
    to_geojson_string,
    to_path,
    to_shapely,
)

matplotlib.use("Agg")

SADDLE_RULES = ("separate", "join", "mean", "asymptotic")


def quantized(seed, shape=(18, 22), levels=4, nan_fraction=0.0):
    rng = np.random.default_rng(seed)
    image = rng.integers(0, levels, shape).astype(float)
    if nan_fraction:
        image[rng.random(shape) < nan_fraction] = np.nan
    return image


# ----------------------------------------------------------------------------
# shapely
# ----------------------------------------------------------------------------


@pytest.mark.parametrize("rule", SADDLE_RULES)
@pytest.mark.parametrize("seed", range(5))
def test_to_shapely_valid_on_smooth_fields(seed, rule):
    contours = marching_squares(make_smooth_field((40, 50), seed, sigma=1.2), 0.1, saddle=rule)
    geometry = contours.to_shapely()
    assert shapely.is_valid(geometry), shapely.is_valid_reason(geometry)
    assert geometry.area == pytest.approx(contours.signed_areas().sum(), rel=1e-12)
    # One polygon per shape, holes included, when nothing touches.
    parts = shapely.get_parts(geometry)
    assert len(parts) == len(contours.shapes())
    assert sum(len(p.interiors) for p in parts) == int((contours.depth % 2).sum())


@pytest.mark.parametrize("rule", SADDLE_RULES)
@pytest.mark.parametrize("seed", range(12))
def test_to_shapely_valid_with_values_exactly_at_iso(seed, rule):
    """Integer images: many pixels exactly at iso, rings touch everywhere."""
    image = quantized(seed, nan_fraction=0.1 if seed % 3 == 0 else 0.0)
    for iso in (0.0, 1.0, 2.0):
        for interpolate in (True, False):
            contours = marching_squares(image, iso, saddle=rule, interpolate=interpolate)
            geometry = to_shapely(contours)
            assert shapely.is_valid(geometry), shapely.is_valid_reason(geometry)
            assert geometry.area == pytest.approx(contours.signed_areas().sum(), abs=1e-9)


def test_to_shapely_structure():
    image = np.zeros((9, 9))
    image[1:8, 1:8] = 1
    image[3:6, 3:6] = 0
    geometry = marching_squares(image, 0.5).to_shapely()
    assert geometry.geom_type == "Polygon" and len(geometry.interiors) == 1
    image[4, 4] = 1  # an island in the hole
    geometry = marching_squares(image, 0.5).to_shapely()
    assert geometry.geom_type == "MultiPolygon" and len(geometry.geoms) == 2
    assert marching_squares(np.zeros((3, 3)), 0.5).to_shapely().is_empty


def test_touching_shapes_are_merged():
    # Two squares that share a column of pixels exactly at iso.
    image = np.zeros((5, 7))
    image[1:4, 1:3] = 2.0
    image[1:4, 4:6] = 2.0
    image[1:4, 3] = 1.0  # exactly at iso
    contours = marching_squares(image, 1.0)
    assert len(contours) == 2
    geometry = contours.to_shapely()
    assert geometry.is_valid and geometry.geom_type == "Polygon"
    assert geometry.area == pytest.approx(contours.signed_areas().sum())


def test_missing_shapely_gives_a_clear_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "shapely", None)
    image = np.zeros((6, 6))
    image[1:5, 1:5] = 1
    contours = marching_squares(image, 0.5)
    with pytest.raises(ImportError, match=r"marching-squares\[geo\]"):
        contours.to_shapely()
    # GeoJSON needs no shapely when nothing must be repaired ...
    assert len(to_geojson(contours)["coordinates"]) == 1
    # ... but does when shapes touch.
    image[2, 1:5] = 0.5
    with pytest.raises(ImportError, match="shapely"):
        to_geojson(marching_squares(image, 0.5))


# ----------------------------------------------------------------------------
# GeoJSON
# ----------------------------------------------------------------------------


def geojson_areas(geometry):
    """Shoelace area of every ring of a GeoJSON MultiPolygon, per polygon."""
    return [
        [shoelace(np.asarray(ring)[:-1]) for ring in polygon] for polygon in geometry["coordinates"]
    ]


@pytest.mark.parametrize("case", ["smooth", "quantized"])
def test_geojson_round_trip(case):
    if case == "smooth":
        contours = marching_squares(make_smooth_field((30, 40), 7), 0.2)
    else:
        contours = marching_squares(quantized(3), 1.0, saddle="join")
    geometry = contours.to_geojson()
    assert geometry["type"] == "MultiPolygon"
    text = json.dumps(geometry)
    back = shapely.geometry.shape(json.loads(text))
    assert back.is_valid
    assert back.area == pytest.approx(contours.signed_areas().sum(), abs=1e-9)
    for polygon in geometry["coordinates"]:
        for ring in polygon:
            assert ring[0] == ring[-1]  # closed
    for areas in geojson_areas(geometry):
        assert areas[0] > 0  # exterior counter-clockwise (RFC 7946)
        assert all(a < 0 for a in areas[1:])  # holes clockwise


def test_geojson_transform():
    image = np.zeros((10, 12))
    image[2:8, 2:10] = 1
    image[4:6, 4:8] = 0
    contours = marching_squares(image, 0.5)
    # A north-up raster: 2 m pixels, y flipped, origin at (500, 1000).
    transform = (2.0, 0.0, 500.0, 0.0, -2.0, 1000.0)
    geometry = contours.to_geojson(transform=transform)
    areas = geojson_areas(geometry)
    assert areas[0][0] > 0 and areas[0][1] < 0  # still RFC 7946 orientation
    total = sum(sum(a) for a in areas)
    assert total == pytest.approx(4.0 * contours.signed_areas().sum())
    first = np.asarray(geometry["coordinates"][0][0])
    pixel = contours.vertices
    assert first[:, 0].min() == pytest.approx(500.0 + 2.0 * pixel[:, 0].min())
    assert first[:, 1].max() == pytest.approx(1000.0 - 2.0 * pixel[:, 1].min())
    np.testing.assert_array_equal(
        parse_transform(np.array(transform).reshape(2, 3)),
        parse_transform(list(transform) + [0, 0, 1]),
    )


@pytest.mark.parametrize(
    "bad, message",
    [
        ((1, 2, 3), "6 numbers"),
        ((1, 0, 0, 0, 0, 0), "invertible"),
        ((1, 0, np.nan, 0, 1, 0), "finite"),
        ("abc", "6 numbers"),
    ],
)
def test_geojson_bad_transform(bad, message):
    contours = marching_squares(np.eye(4), 0.5)
    with pytest.raises(ValueError, match=message):
        contours.to_geojson(transform=bad)


# ----------------------------------------------------------------------------
# SVG, matplotlib
# ----------------------------------------------------------------------------


def svg_rings(path_data):
    """Rings of an SVG path made of 'M x y x y ... Z' subpaths."""
    rings = []
    for part in path_data.split("M")[1:]:
        numbers = np.array(part.replace("Z", " ").split(), dtype=float)
        rings.append(numbers.reshape(-1, 2))
    return rings


def test_svg_document():
    contours = marching_squares(make_smooth_field((30, 40), 2), 0.3)
    svg = contours.to_svg(fill="#123456", fill_rule="nonzero", precision=4)
    root = ET.fromstring(svg)
    assert root.tag.endswith("svg")
    assert root.get("viewBox") == "-0.5 -0.5 40 30"
    assert (root.get("width"), root.get("height")) == ("40", "30")
    group = root.find("{http://www.w3.org/2000/svg}g")
    assert group.get("fill") == "#123456" and group.get("fill-rule") == "nonzero"
    paths = group.findall("{http://www.w3.org/2000/svg}path")
    assert len(paths) == len(contours.shapes())
    # The path data are the rings, outer ring first, to 4 decimals.
    by_shape = {outer: holes for outer, holes in contours.shapes()}
    for path, (outer, holes) in zip(paths, by_shape.items(), strict=True):
        rings = svg_rings(path.get("d"))
        assert len(rings) == 1 + len(holes)
        np.testing.assert_allclose(rings[0], contours[outer], atol=5e-5)
        total = sum(shoelace(r) for r in rings)
        expected = contours.signed_areas()[[outer, *holes]].sum()
        assert total == pytest.approx(expected, abs=1e-3)


def test_svg_options_and_errors():
    contours = marching_squares(np.eye(5), 0.5)
    svg = contours.to_svg(background="white", scale=3, stroke="red", stroke_width=0.5)
    root = ET.fromstring(svg)
    assert (root.get("width"), root.get("height")) == ("15", "15")
    assert root.find("{http://www.w3.org/2000/svg}rect").get("fill") == "white"
    assert (
        ET.fromstring(contours.to_svg(fill='a"b<'))
        .find(  # attribute escaped
            "{http://www.w3.org/2000/svg}g"
        )
        .get("fill")
        == 'a"b<'
    )
    ET.fromstring(marching_squares(np.zeros((3, 3)), 0.5).to_svg())  # empty but valid
    with pytest.raises(ValueError, match="fill_rule"):
        contours.to_svg(fill_rule="winding")
    with pytest.raises(ValueError, match="scale"):
        contours.to_svg(scale=0)
    with pytest.raises(ValueError, match="precision"):
        contours.to_svg(precision=-1)


def test_path_fills_the_inside():
    """Rendered with matplotlib, the path covers exactly the inside pixels."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import PathPatch

    field = make_smooth_field((30, 36), 11)
    contours = marching_squares(field, 0.0)
    assert int((contours.depth % 2).sum()) >= 1  # there is a hole to get right
    path = contours.to_path()
    assert path.codes[0] == path.MOVETO and path.codes[-1] == path.CLOSEPOLY
    assert int((path.codes == path.CLOSEPOLY).sum()) == len(contours)
    scale = 9  # output pixels per image pixel: odd, so one lands on each centre
    fig = plt.figure(figsize=(36 * scale / 100, 30 * scale / 100), dpi=100)
    try:
        ax = fig.add_axes((0, 0, 1, 1))
        ax.set_axis_off()
        ax.set_xlim(-0.5, 35.5)
        ax.set_ylim(29.5, -0.5)
        ax.add_patch(PathPatch(path, facecolor="black", edgecolor="none", antialiased=False))
        fig.canvas.draw()
        raster = np.asarray(fig.canvas.buffer_rgba())[..., 0]
    finally:
        plt.close(fig)
    centre = scale // 2
    sampled = raster[centre::scale, centre::scale][:30, :36] < 128
    # Compare at the pixel centres at least a quarter pixel from every ring
    # (border centres lie on the rings).
    rows, cols = np.mgrid[:30, :36]
    centres = np.column_stack([cols.ravel(), rows.ravel()]).astype(float)
    distance = distance_to_segments(centres, ring_segments(contours.rings()))
    clear = (distance > 0.25).reshape(30, 36)
    assert clear.sum() > 800
    np.testing.assert_array_equal(sampled[clear], (field > 0)[clear])


def test_plot():
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.patches import PathPatch

    image = np.zeros((8, 8))
    image[:4, :4] = 1
    fig, ax = plt.subplots()
    try:
        patch = marching_squares(image, 0.5).plot(ax, facecolor="tab:orange")
        assert isinstance(patch, PathPatch) and patch in ax.patches
        lines = marching_squares(image, 0.5, pad=False).plot(ax, filled=False, color="k")
        assert isinstance(lines, LineCollection)
        with pytest.raises(ValueError, match="open chains"):
            marching_squares(image, 0.5, pad=False).plot(ax)
    finally:
        plt.close(fig)


@pytest.mark.parametrize("method", ["to_shapely", "to_geojson", "to_svg", "to_path"])
def test_open_chains_are_refused(method):
    image = np.zeros((6, 6))
    image[:3, :3] = 1
    with pytest.raises(ValueError, match="pad=True"):
        getattr(marching_squares(image, 0.5, pad=False), method)()


def test_path_of_selected_rings_in_the_given_order():
    field = make_smooth_field((24, 28), 5)
    contours = marching_squares(field, 0.3)
    assert len(contours) >= 3
    chosen = [2, 0, -1]
    path = to_path(contours, chosen)
    starts = np.flatnonzero(path.codes == path.MOVETO)
    pieces = np.split(path.vertices, starts[1:])
    assert len(pieces) == len(chosen)
    for piece, k in zip(pieces, chosen, strict=True):
        ring = contours[k]
        np.testing.assert_array_equal(piece[:-1], ring)
        np.testing.assert_array_equal(piece[-1], ring[0])
    assert len(to_path(contours, []).vertices) == 0
    with pytest.raises(IndexError, match="out of range"):
        to_path(contours, [len(contours)])
    with pytest.raises(TypeError, match="ring indices"):
        to_path(contours, [0.5])


def test_open_chains_become_open_subpaths():
    image = np.zeros((7, 9))
    image[:4, :3] = 1  # reaches the border: an open chain with pad=False
    image[3:5, 5:7] = 1  # inside: a closed ring
    contours = marching_squares(image, 0.5, pad=False)
    assert sorted(contours.closed.tolist()) == [False, True]
    path = to_path(contours, allow_open=True)
    starts = np.flatnonzero(path.codes == path.MOVETO)
    pieces = np.split(np.arange(len(path.codes)), starts[1:])
    for piece, ring, is_closed in zip(pieces, contours.rings(), contours.closed, strict=True):
        codes = path.codes[piece]
        assert (codes[-1] == path.CLOSEPOLY) == is_closed
        assert len(piece) == len(ring) + int(is_closed)
        np.testing.assert_array_equal(path.vertices[piece][: len(ring)], ring)
    with pytest.raises(ValueError, match="open chains"):
        to_path(contours)
    # Selecting only the closed ring needs no allow_open.
    closed_ring = int(np.flatnonzero(contours.closed)[0])
    assert int((to_path(contours, [closed_ring]).codes == 79).sum()) == 1


def test_missing_matplotlib_names_the_plot_extra(monkeypatch):
    image = np.zeros((5, 5))
    image[1:4, 1:4] = 1
    contours = marching_squares(image, 0.5)
    monkeypatch.setitem(sys.modules, "matplotlib.path", None)
    with pytest.raises(ImportError, match=r"marching-squares\[plot\]"):
        to_path(contours)


# ----------------------------------------------------------------------------
# GeoJSON text and precision
# ----------------------------------------------------------------------------

EXPORT_CASES = {
    "smooth": lambda: marching_squares(make_smooth_field((30, 40), 7), 0.2),
    "touching": lambda: marching_squares(quantized(3), 1.0, saddle="join"),
    "with-nan": lambda: marching_squares(quantized(0, nan_fraction=0.1), 1.0),
    "empty": lambda: marching_squares(np.zeros((4, 5)), 0.5),
}
TRANSFORMS = [None, (2.0, 0.0, 500.0, 0.0, -2.0, 1000.0), (0.1, 0.02, -84.3, 0.01, -0.1, 36.2)]


@pytest.mark.parametrize("case", sorted(EXPORT_CASES))
@pytest.mark.parametrize("transform", TRANSFORMS)
@pytest.mark.parametrize("precision", [None, 0, 3, 7])
def test_geojson_string_is_the_dict_as_json(case, transform, precision):
    contours = EXPORT_CASES[case]()
    text = to_geojson_string(contours, transform, precision=precision)
    geometry = to_geojson(contours, transform, precision=precision)
    assert json.loads(text) == geometry  # every float parses back to the same float
    assert " " not in text
    for areas in geojson_areas(geometry):  # RFC 7946 orientation, also when mirrored
        assert areas[0] > 0 and all(a < 0 for a in areas[1:])
    back = shapely.from_geojson(text)
    assert back.equals(shapely.geometry.shape(geometry)) or back.is_empty
    # Whole coordinates are written without a decimal point.
    assert not re.search(r"[\[,]-?\d+\.0*[\],]", text)


@pytest.mark.parametrize("transform", TRANSFORMS)
def test_geojson_string_matches_shapely_geometry(transform):
    contours = EXPORT_CASES["touching"]()
    geometry = shapely.from_geojson(to_geojson_string(contours, transform))
    expected = contours.to_shapely()
    if transform is not None:
        matrix = parse_transform(transform)
        expected = shapely.transform(expected, lambda xy: xy @ matrix[:, :2].T + matrix[:, 2])
    assert geometry.is_valid
    assert geometry.normalize().equals_exact(expected.normalize(), 1e-9)


def rings_of(geometry):
    return [np.asarray(ring) for polygon in geometry["coordinates"] for ring in polygon]


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("precision", [0, 1, 2])
def test_rounding_keeps_rings_well_formed(seed, precision):
    """Coarse rounding of a fine field: rings collapse, repeat positions, must stay rings."""
    contours = marching_squares(make_smooth_field((40, 50), seed, sigma=1.0), 0.3)
    geometry = to_geojson(contours, precision=precision)
    scale = 10.0**precision
    for ring in rings_of(geometry):
        assert len(ring) >= 4 and (ring[0] == ring[-1]).all()
        np.testing.assert_array_equal(np.round(ring, precision), ring)  # on the grid
        assert (np.diff(ring, axis=0) != 0).any(axis=1).all()  # no repeated position
        assert shoelace(ring[:-1]) != 0
    for areas in geojson_areas(geometry):
        assert areas[0] > 0 and all(a < 0 for a in areas[1:])
    # Nothing is lost that is larger than the rounding.
    kept = sum(sum(a) for a in geojson_areas(geometry))
    perimeter = sum(np.hypot(*np.diff(r, axis=0).T).sum() for r in contours.rings())
    assert kept == pytest.approx(contours.signed_areas().sum(), abs=perimeter / scale)


def test_rounding_drops_a_ring_that_collapses_with_its_holes():
    small = np.zeros((6, 6))
    small[2, 2] = 0.52  # a tiny diamond just above iso 0.5
    tiny = marching_squares(small, 0.5)
    assert len(tiny) == 1 and tiny.signed_areas()[0] < 0.01
    assert to_geojson(tiny, precision=0)["coordinates"] == []
    assert to_geojson_string(tiny, precision=0) == '{"type":"MultiPolygon","coordinates":[]}'
    assert len(to_geojson(tiny, precision=2)["coordinates"]) == 1
    # An exterior that rounds onto a line (zero area), a "hole" that would survive alone.
    exterior = [[0, 0], [10, 0.004], [10, 0.3], [0, 0.2]]
    hole = [[2, 0.1], [3, 0.9], [4, 0.1]]
    second = [[20, 0], [21, 0], [21, 1]]
    coords = np.array(exterior + hole + second, dtype=float)
    rounded, rings, polygons, areas = _rounded_polygons(
        coords, np.array([0, 4, 7, 10]), np.array([0, 2, 3]), 0
    )
    np.testing.assert_array_equal(rounded, second)
    assert rings.tolist() == [0, 3] and polygons.tolist() == [0, 1]
    assert areas.tolist() == pytest.approx(
        [shoelace(rounded[a:b]) for a, b in zip(rings[:-1], rings[1:], strict=True)]
    )
    rounded, rings, polygons, areas = _rounded_polygons(
        coords, np.array([0, 4, 7, 10]), np.array([0, 2, 3]), 1
    )
    assert rings.tolist() == [0, 4, 7, 10] and polygons.tolist() == [0, 2, 3]
    assert areas.tolist() == pytest.approx(
        [shoelace(rounded[a:b]) for a, b in zip(rings[:-1], rings[1:], strict=True)]
    )


@pytest.mark.parametrize("seed", range(3))
def test_rounded_output_is_valid_for_shapely(seed):
    contours = marching_squares(make_smooth_field((60, 60), seed, sigma=2.0), 0.0)
    for precision in (3, 6):
        geometry = shapely.from_geojson(to_geojson_string(contours, precision=precision))
        assert geometry.is_valid, shapely.is_valid_reason(geometry)
        perimeter = shapely.from_geojson(to_geojson_string(contours)).length
        bound = perimeter * 10.0**-precision  # each position moves at most 0.7 units
        assert geometry.area == pytest.approx(contours.signed_areas().sum(), abs=bound)


@pytest.mark.parametrize("bad, error", [(-1, ValueError), (16, ValueError), (2.5, TypeError)])
def test_bad_precision(bad, error):
    contours = marching_squares(np.eye(4), 0.5)
    with pytest.raises(error, match="precision"):
        to_geojson(contours, precision=bad)
    with pytest.raises(error, match="precision"):
        to_geojson_string(contours, precision=bad)


@pytest.mark.parametrize("precision", [None, 1])
def test_open_chains_as_text(precision):
    image = np.zeros((6, 7))
    image[:3, :3] = 1
    image[3:5, 4:6] = 1
    contours = marching_squares(image, 0.5, pad=False)
    geometry = geo_interface(contours, precision=precision)
    assert geometry["type"] == "MultiLineString"
    assert json.loads(geo_interface_string(contours, precision=precision)) == geometry
    lines = [np.asarray(line) for line in geometry["coordinates"]]
    assert sorted(len(line) for line in lines) == sorted(
        len(ring) + closed for ring, closed in zip(contours.rings(), contours.closed, strict=True)
    )


def test_dumps_geojson_takes_text_or_mapping():
    contours = EXPORT_CASES["smooth"]()
    properties = {"iso": 0.2, "source": 'a "quoted" name'}
    from_text = dumps_geojson(to_geojson_string(contours), properties)
    from_dict = dumps_geojson(to_geojson(contours), properties)
    assert json.loads(from_text) == json.loads(from_dict)
    assert json.loads(from_text)["features"][0]["properties"] == properties


# The text of single numbers, against Python's float parser.


def significant_digits(text):
    mantissa = text.lstrip("-").partition("e")[0].replace(".", "").lstrip("0")
    return len(mantissa.rstrip("0")) if "." not in text.partition("e")[0] else len(mantissa)


finite = st.floats(allow_nan=False, allow_infinity=False)


@settings(max_examples=300, deadline=None)
@given(st.lists(finite, min_size=1, max_size=40))
def test_shortest_number_text_parses_back_exactly(values):
    values = np.array(values)
    texts = numbers_text(values).split()
    assert [float(text) for text in texts] == (values + 0.0).tolist()
    for text, value in zip(texts, values.tolist(), strict=True):
        # At most one significant digit more than repr, no trailing zero decimals.
        assert significant_digits(text) <= significant_digits(repr(value)) + 1
        if "e" not in text and "." in text:
            assert not text.endswith("0")


@settings(max_examples=300, deadline=None)
@given(st.lists(st.floats(-1e9, 1e9), min_size=1, max_size=40), st.integers(0, 6))
def test_fixed_number_text_is_the_rounded_value(values, precision):
    values = np.array(values)
    texts = numbers_text(values, precision).split()
    assert [float(text) for text in texts] == round_decimals(values, precision).tolist()
    for text in texts:
        decimals = text.partition(".")[2]
        assert len(decimals) <= precision and not decimals.endswith("0")


def test_number_text_next_to_powers_of_ten():
    # The decimal exponent is found from the binary one: one off at these, then corrected.
    powers = 10.0 ** np.arange(-6, 17)
    values = np.concatenate([powers, np.nextafter(powers, 0), np.nextafter(powers, np.inf)])
    texts = numbers_text(np.concatenate([values, -values])).split()
    assert [float(text) for text in texts] == np.concatenate([values, -values]).tolist()
    for text, value in zip(texts, values.tolist(), strict=False):
        assert significant_digits(text) <= significant_digits(repr(value)) + 1


point_values = st.one_of(finite, st.sampled_from([0.5, 1e-7, -3e-300, 1e20, 2.0**60, 0.00175]))


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(point_values, point_values), min_size=1, max_size=30))
def test_point_text_keeps_every_number_in_place(points):
    # Numbers outside the fast path (repr) are spliced in at their markers, x before y.
    points = np.array(points, dtype=float).reshape(-1, 2)
    first = np.ones(len(points), dtype=np.intp)
    first[0] = 0
    after = (["]"], np.zeros(len(points), dtype=np.intp))
    text = pair_text(points, None, (["[", ",["], first), ",", after, head="[", tail="]")
    assert json.loads(text) == (points + 0.0).tolist()


def test_number_text_of_grid_values_and_pixel_coordinates():
    values = np.array([0.0, -0.0, 3.0, -2.5, 0.1, 1 / 3, 2047.9999999999998, 1e-7, 2.0**60])
    assert numbers_text(values).split() == [
        repr(v).removesuffix(".0") for v in (values + 0.0).tolist()
    ]


def test_svg_numbers_are_the_rounded_vertices():
    contours = marching_squares(make_smooth_field((30, 40), 4), 0.1)
    for precision in (0, 2, 5):
        svg = contours.to_svg(precision=precision)
        data = " ".join(re.findall(r' d="([^"]*)"', svg))
        numbers = np.array(re.sub("[MZ]", " ", data).split(), dtype=float)
        assert numbers.size == contours.vertices.size
        expected = round_decimals(contours.vertices, precision)
        assert sorted(numbers.tolist()) == sorted(expected.ravel().tolist())
        assert not re.search(r"\.\d*0(?=[ ZM\"])|-0(?![.\d])", svg)
