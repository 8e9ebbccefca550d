"""Tests of the figure script, the drawing helpers and the test images.

The figures are generated once per session into a temporary folder (with a
short animation) and each file is checked for validity.  The drawing
helpers are checked against independent oracles: areas of the case glyphs
from the corner count, filled pixels against the thresholded mask, shapes
and holes against connected-component labelling.
"""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.image as mpimg  # noqa: E402
import matplotlib.path  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from scipy import ndimage  # noqa: E402

from marching_squares import figures, marching_squares, samples, viz  # noqa: E402
from marching_squares.case_table import SADDLE_CASES  # noqa: E402
from marching_squares.hierarchy import shape_groups  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
NAMES = figures.figure_names()
SVGS = [n for n in NAMES if n.endswith(".svg")]
PNGS = [n for n in NAMES if n.endswith(".png")]
TEST_FRAMES = 12


@pytest.fixture(scope="session")
def generated(tmp_path_factory):
    """Every figure, written once, with a short animation."""
    out = tmp_path_factory.mktemp("figures")
    assert figures.main(["--out", str(out), "--frames", str(TEST_FRAMES)]) == 0
    return out


# -- the script ----------------------------------------------------------------


def test_seventeen_figures_with_the_blog_names():
    expected = {
        "bunny-conc.png",
        "cases.svg",
        "cell-vertex-order.svg",
        "step-ind.svg",
        "non-padded.png",
        "padded.png",
        "ambiguity.svg",
        "example.png",
        "metaballs-animation.mp4",
    } | {f"step{k}.svg" for k in range(1, 9)}
    assert set(NAMES) == expected
    assert len(NAMES) == 17


def test_every_figure_is_written(generated):
    assert sorted(p.name for p in generated.iterdir()) == sorted(NAMES)


@pytest.mark.parametrize("name", PNGS)
def test_png_decodes_and_is_not_blank(generated, name):
    pixels = mpimg.imread(generated / name)
    assert pixels.ndim == 3 and pixels.shape[0] > 100 and pixels.shape[1] > 100
    assert pixels[..., :3].std() > 0.02


@pytest.mark.parametrize("name", SVGS)
def test_svg_parses_and_has_no_date(generated, name):
    data = (generated / name).read_bytes()
    root = ET.fromstring(data)
    assert root.tag.endswith("svg")
    # Something is drawn: paths (text is rendered as paths too).
    assert len(root.findall(".//{http://www.w3.org/2000/svg}path")) >= 3
    assert b"<dc:date>" not in data


def test_animation_is_an_mp4_with_every_frame(generated):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    path = generated / "metaballs-animation.mp4"
    data = path.read_bytes()
    assert len(data) > 2000
    assert data[4:8] == b"ftyp"
    n_frames, _seconds = imageio_ffmpeg.count_frames_and_secs(str(path))
    assert n_frames == TEST_FRAMES


def test_animation_frames_differ(generated):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    reader = imageio_ffmpeg.read_frames(str(generated / "metaballs-animation.mp4"))
    meta = next(reader)
    frames = [np.frombuffer(f, np.uint8) for f in reader]
    reader.close()
    width, height = meta["size"]
    assert frames[0].size == width * height * 3
    assert np.abs(frames[0].astype(int) - frames[-1].astype(int)).mean() > 0.5


def test_gif_fallback_without_imageio_ffmpeg(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # import now fails
    written = figures.fig_metaballs(tmp_path / "metaballs-animation.mp4", frames=3)
    assert written == tmp_path / "metaballs-animation.gif"
    assert not (tmp_path / "metaballs-animation.mp4").exists()
    assert "GIF" in capsys.readouterr().out
    from PIL import Image

    with Image.open(written) as gif:
        assert gif.n_frames == 3


def test_two_runs_give_identical_files(generated, tmp_path):
    assert figures.main(["--out", str(tmp_path), "--only", *SVGS, *PNGS]) == 0
    for name in SVGS + PNGS:
        assert (tmp_path / name).read_bytes() == (generated / name).read_bytes(), name


def test_repository_folder_holds_every_figure():
    folder = REPO / "figures"
    missing = [name for name in NAMES if not (folder / name).is_file()]
    assert not missing, f"run `python -m marching_squares.figures`; missing {missing}"


def test_list(capsys):
    assert figures.main(["--list"]) == 0
    assert capsys.readouterr().out.split() == NAMES


def test_only_with_and_without_extension(tmp_path, capsys):
    assert figures.main(["--out", str(tmp_path), "--only", "step1", "cases.svg", "step1"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cases.svg", "step1.svg"]
    out = capsys.readouterr().out
    assert "step1.svg" in out and "cases.svg" in out  # progress lines


@pytest.mark.parametrize("bad", ["nope", "step1.png", "step9"])
def test_unknown_name_is_an_error_listing_valid_names(tmp_path, capsys, bad):
    assert figures.main(["--out", str(tmp_path / "x"), "--only", "step2", bad]) == 2
    err = capsys.readouterr().err
    assert bad in err
    assert all(name in err for name in NAMES)
    assert not (tmp_path / "x").exists()


def test_bad_frame_count(tmp_path):
    assert figures.main(["--out", str(tmp_path), "--frames", "0"]) == 2


def test_runs_as_a_module():
    result = subprocess.run(
        [sys.executable, "-m", "marching_squares.figures", "--list"],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == NAMES


# -- the drawing helpers ------------------------------------------------------------


def _area(polygon):
    x, y = np.asarray(polygon, dtype=float).T
    return 0.5 * abs(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


@pytest.mark.parametrize("joined", [False, True])
@pytest.mark.parametrize("case", range(16))
def test_glyph_shading_area_matches_corner_count(case, joined):
    """Shaded area of a unit cell with crossings at side midpoints."""
    ax = Figure().add_subplot()
    artists = viz.plot_case_glyph(ax, case, joined=joined)
    area = sum(_area(p.get_path().vertices) for p in artists["inside"])
    n_inside = 4 - bin(case).count("1")
    # Oracle: each inside corner owns a corner triangle of 1/8; two adjacent
    # inside corners own half the cell; three own all but one triangle.
    if case in SADDLE_CASES:
        expected = 0.75 if joined else 0.25
    else:
        expected = {0: 0.0, 1: 0.125, 2: 0.5, 3: 0.875, 4: 1.0}[n_inside]
    assert area == pytest.approx(expected)
    assert len(artists["edges"]) == (2 if case in SADDLE_CASES else int(0 < case < 15))


def test_glyph_mean_rule_matches_the_library():
    """The glyph's default saddle decision agrees with marching_squares."""
    iso = 1.5
    for values in [
        (1.0, 1.9, 1.1, 1.6),
        (1.0, 2.6, 1.2, 2.4),
        (1.8, 1.0, 1.7, 1.1),
        (2.4, 1.2, 2.8, 1.2),
    ]:
        a, b, c, d = values
        image = np.array([[d, c], [a, b]])  # D upper left, A lower left
        rings = len(marching_squares(image, iso, saddle="mean"))
        ax = Figure().add_subplot()
        artists = viz.plot_case_glyph(ax, values=values, iso=iso)
        joined = len(artists["inside"]) == 1
        assert rings == (1 if joined else 2)


def _raster(draw, shape, scale=8):
    """Render `draw(ax)` on axes covering exactly the image, `scale` px per pixel."""
    height, width = shape
    fig = Figure(figsize=(width * scale / 100, height * scale / 100), dpi=100)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0, 0, 1, 1))
    viz.image_axes(ax, shape)
    draw(ax)
    fig.canvas.draw()
    rgba = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(int)
    centres = rgba[scale // 2 :: scale, scale // 2 :: scale]
    assert centres.shape[:2] == shape
    return centres


def _nested_rings(size=40):
    yy, xx = np.mgrid[:size, :size]
    radius = np.hypot(xx - size / 2, yy - size / 2)
    image = np.zeros((size, size))
    for level, r in enumerate((17, 13, 9, 5, 2)):
        image[radius <= r] = 1.0 - level % 2
    return image


@pytest.mark.parametrize("colors", [None, "auto"])
def test_filled_contours_leave_holes_empty(colors):
    """Pixel centres are filled exactly where the mask is inside."""
    image = _nested_rings()
    contours = marching_squares(image, 0.5)
    centres = _raster(
        lambda ax: viz.plot_contours(ax, contours, colors=colors, edgecolor=None),
        image.shape,
    )
    painted = np.any(centres < 250, axis=-1)
    np.testing.assert_array_equal(painted, image > 0.5)


def test_shape_groups_match_connected_components():
    """Shapes = 4-connected ink components, holes = enclosed paper components."""
    drawing = samples.gallery_drawing()
    contours = marching_squares(drawing, samples.GALLERY_ISO, saddle="separate")
    groups = shape_groups(contours)
    areas = contours.signed_areas()
    ink = drawing > 0.5
    _, n_shapes = ndimage.label(ink)  # 4-connectivity: saddles separate
    paper, n_paper = ndimage.label(~ink, structure=np.ones((3, 3)))
    border = np.unique(np.concatenate([paper[0], paper[-1], paper[:, 0], paper[:, -1]]))
    n_holes = n_paper - np.count_nonzero(border)
    assert len(groups) == n_shapes
    assert sum(len(g) - 1 for g in groups) == n_holes
    assert sorted(k for g in groups for k in g) == list(range(len(contours)))
    for group in groups:
        assert areas[group[0]] > 0
        assert all(areas[k] < 0 for k in group[1:])
        # Every hole lies inside its shape's outer ring.
        outer = matplotlib.path.Path(contours[group[0]])
        assert all(outer.contains_point(contours[k][0]) for k in group[1:])


def test_vertex_edges_pass_through_their_vertices():
    image = samples.worked_example()
    contours = marching_squares(image, samples.WORKED_EXAMPLE_ISO)
    ax = Figure().add_subplot()
    lines = viz.plot_vertex_edges(ax, contours)
    segments = np.array(lines.get_segments())
    assert segments.shape == (len(contours.vertices), 2, 2)
    p0, p1 = segments[:, 0], segments[:, 1]
    assert np.all(np.abs(p1 - p0).sum(axis=1) == 1)  # neighbouring pixel centres
    v = contours.vertices
    cross = (p1 - p0)[:, 0] * (v - p0)[:, 1] - (p1 - p0)[:, 1] * (v - p0)[:, 0]
    dot = np.sum((v - p0) * (p1 - p0), axis=1)
    assert np.allclose(cross, 0) and np.all((dot >= 0) & (dot <= 1))


def test_mask_cases_and_indices_text():
    image = samples.worked_example()
    inside = image > samples.WORKED_EXAMPLE_ISO
    ax = Figure().add_subplot()
    dots_in, dots_out = viz.plot_mask(ax, inside)
    assert len(dots_in.get_offsets()) == inside.sum()
    assert len(dots_out.get_offsets()) == (~inside).sum()
    # Dots sit at (x, y) = (column, row).
    assert {tuple(p) for p in np.asarray(dots_in.get_offsets()).astype(int)} == {
        (c, r) for r, c in zip(*np.nonzero(inside), strict=True)
    }
    cases = np.arange(16, dtype=np.uint8).reshape(4, 4)
    texts = viz.plot_cell_cases(ax, cases)
    assert [(t.get_position(), t.get_text()) for t in texts[:2]] == [
        ((0.5, 0.5), "0"),
        ((1.5, 0.5), "1"),
    ]
    labels = viz.plot_pixel_indices(ax, (2, 3))
    assert [t.get_text() for t in labels] == ["0", "1", "2", "3", "4", "5"]
    assert labels[4].get_position() == (1, 1)


def test_open_chains_are_lines_with_marked_ends():
    field = samples.border_shapes()
    contours = marching_squares(field, samples.BORDER_SHAPES_ISO, pad=False)
    n_open = int((~contours.closed).sum())
    assert n_open >= 6
    ax = Figure().add_subplot()
    artists = viz.plot_contours(ax, contours, colors="auto")
    assert len(artists["ends"].get_offsets()) == 2 * n_open
    assert len(artists["fills"]) == int(contours.closed.sum())


def test_arrows_and_edge_numbers():
    image = samples.worked_example()
    contours = marching_squares(image, samples.WORKED_EXAMPLE_ISO)
    ax = Figure().add_subplot()
    artists = viz.plot_contours(ax, contours, arrows=True, number_edges=True)
    n = len(contours.vertices)
    assert len(artists["arrows"]) == n
    assert sorted(int(t.get_text()) for t in artists["numbers"]) == list(range(n))


def test_vertex_table_lists_pixel_pairs():
    image = samples.worked_example()
    contours = marching_squares(image, samples.WORKED_EXAMPLE_ISO)
    ax = Figure().add_subplot()
    table = viz.plot_vertex_table(ax, contours, which=[0, 1])
    cells = table.get_celld()
    p0, p1 = contours.vertex_pixels[1]
    assert cells[2, 1].get_text().get_text() == f"{p0}, {p1}"


def test_image_axes_frame():
    ax = Figure().add_subplot()
    viz.image_axes(ax, (6, 7))
    assert ax.get_xlim() == (-0.5, 6.5)
    assert ax.get_ylim() == (5.5, -0.5)  # y points down


def test_viz_does_not_choose_a_backend():
    code = (
        "import sys, marching_squares.viz, marching_squares.figures;"
        "print('matplotlib.pyplot' in sys.modules)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    assert result.stdout.strip() == "False"


# -- the test images ---------------------------------------------------------


@pytest.mark.parametrize(
    "make, shape",
    [
        (samples.bunny, (40, 56)),
        (samples.border_shapes, (30, 45)),
        (samples.gallery_drawing, (80, 120)),
    ],
)
def test_images_are_deterministic_float64(make, shape):
    first, second = make(shape), make(shape)
    assert first.dtype == np.float64 and first.shape == shape
    np.testing.assert_array_equal(first, second)


def test_bunny_is_one_shape_inside_the_image():
    field = samples.bunny((64, 64))
    inside = field > samples.BUNNY_ISO
    assert not inside[[0, -1]].any() and not inside[:, [0, -1]].any()
    assert ndimage.label(inside)[1] == 1
    assert 0.15 < inside.mean() < 0.5


def test_border_shapes_touch_the_border():
    inside = samples.border_shapes() > samples.BORDER_SHAPES_ISO
    assert inside[0, 0]  # a shape covers the top-left corner
    labels, count = ndimage.label(inside)
    touching = [
        {
            side
            for side, edge in zip(
                "TBLR", (labels[0], labels[-1], labels[:, 0], labels[:, -1]), strict=True
            )
            if k in edge
        }
        for k in range(1, count + 1)
    ]
    assert sum(len(t) >= 2 for t in touching) >= 3  # crossing the image
    assert any(not t for t in touching)  # and one that touches nothing


def test_worked_example_is_one_blob_without_saddles():
    image = samples.worked_example()
    assert image.shape == (6, 7) and image.min() >= 1 and image.max() <= 3
    inside = image > samples.WORKED_EXAMPLE_ISO
    assert ndimage.label(inside)[1] == 1
    assert not np.isin(marching_squares(image, 1.5).cases, SADDLE_CASES).any()
    assert len(np.unique(marching_squares(image, 1.5).cases)) >= 8


def test_gallery_has_nested_holes():
    drawing = samples.gallery_drawing()
    contours = marching_squares(drawing, samples.GALLERY_ISO)
    groups = shape_groups(contours)
    # A shape inside a hole inside a shape: some outer ring lies inside a hole.
    holes = [k for g in groups for k in g[1:]]
    outers = [g[0] for g in groups]
    nested = [
        o
        for o in outers
        for h in holes
        if matplotlib.path.Path(contours[h]).contains_point(contours[o][0])
    ]
    assert len(nested) >= 2
    assert any(len(g) >= 4 for g in groups)  # the slab with three windows


@pytest.mark.parametrize("bad", [(1, 5), (5,), "ab", (2.5, 9)])
def test_bad_shapes_are_rejected(bad):
    with pytest.raises((TypeError, ValueError)):
        samples.bunny(bad)


def test_glyph_rejects_values_of_another_case():
    ax = Figure().add_subplot()
    with pytest.raises(ValueError, match="give case 5"):
        viz.plot_case_glyph(ax, 10, values=(1.0, 2.0, 1.0, 2.0), iso=1.5)
    with pytest.raises(ValueError, match="0 to 15"):
        viz.plot_case_glyph(ax, 16)
