"""The experiment and drawings of notebook 10: holes, nesting, bands, export.

The experiment is built without a front end (ipywidgets works headless), its
controls are set like a reader would, and then

* the hierarchy it reports is checked against independent oracles: shapely
  containment of the rings (parents and depths), ``scipy.ndimage.label`` of
  the inside and outside pixels (shapes and holes), contourpy's filled band
  areas,
* the figure's patches are checked to show that result (one patch per shape,
  holes included, coloured as asked), and
* ``updates`` counts one update per change.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from geometry import make_smooth_field, shoelace  # noqa: E402
from matplotlib import colors as mcolors  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from scipy.ndimage import gaussian_filter, label  # noqa: E402

pytest.importorskip("ipywidgets")
shapely = pytest.importorskip("shapely")
contourpy = pytest.importorskip("contourpy")

from marching_squares import bands, marching_squares  # noqa: E402
from marching_squares.samples import gallery_drawing  # noqa: E402
from marching_squares.tutorial import nesting_summary, shape_levels, tree_layout  # noqa: E402
from marching_squares.viz import (  # noqa: E402
    DEPTH_COLORS,
    SHAPE_COLORS,
    fill_bands,
    fill_shapes,
    label_rings,
    paint_rings,
    plot_ring_tree,
)
from marching_squares.widgets import Experiment  # noqa: E402
from marching_squares.widgets.holes import nesting_explorer  # noqa: E402

FOUR = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]])
EIGHT = np.ones((3, 3), dtype=int)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def experiment():
    return nesting_explorer()


def axes():
    return Figure().add_subplot()


# -- independent oracles -----------------------------------------------------------


def containment_hierarchy(contours):
    """Parents and depths from shapely containment tests between ring polygons."""
    polygons = [shapely.Polygon(ring) for ring in contours]
    areas = np.array([abs(shoelace(ring)) for ring in contours])
    count = len(polygons)
    parents = np.full(count, -1)
    depth = np.zeros(count, dtype=int)
    for k in range(count):
        enclosing = [j for j in range(count) if j != k and polygons[j].contains(polygons[k])]
        depth[k] = len(enclosing)
        if enclosing:
            parents[k] = min(enclosing, key=lambda j: areas[j])
    return parents, depth


def ripples(shape=(40, 50), seed=3):
    """Damped concentric waves plus a little noise: rings nested several deep."""
    rows, cols = np.mgrid[: shape[0], : shape[1]]
    radius = np.hypot(cols - 22, rows - 20)
    return np.cos(radius / 1.5) * np.exp(-radius / 25) + 0.1 * make_smooth_field(shape, seed)


def labelled_counts(field, iso):
    """Shapes (4-connected inside groups) and holes (8-connected outside groups
    that do not reach the padding), as marching squares with saddle="separate"
    must find them."""
    inside = field > iso
    shapes = label(inside, structure=FOUR)[1]
    outside = np.pad(~inside, 1, constant_values=True)
    holes = label(outside, structure=EIGHT)[1] - 1  # minus the one around the image
    return shapes, holes


# -- the pure part -------------------------------------------------------------------


@pytest.mark.parametrize("blur", [0.0, 1.0, 2.5])
@pytest.mark.parametrize("iso", [0.3, 0.5, 0.7])
def test_nesting_summary_counts_labelled_pixel_groups(blur, iso):
    drawing = gallery_drawing((60, 90))
    field = gaussian_filter(drawing, blur) if blur else drawing
    contours = marching_squares(field, iso, saddle="separate")
    summary = nesting_summary(contours)
    assert (summary.shapes, summary.holes) == labelled_counts(field, iso)
    assert summary.rings == len(contours) == summary.shapes + summary.holes


def test_summary_of_nothing():
    summary = nesting_summary(marching_squares(np.zeros((4, 4)), 0.5))
    assert (summary.rings, summary.shapes, summary.holes, summary.max_depth) == (0, 0, 0, -1)
    assert summary.text() == "no rings"


def test_shape_levels_follow_shapely_containment():
    contours = marching_squares(ripples(), 0.1)
    parents, depth = containment_hierarchy(contours)
    assert depth.max() >= 4, "the test field should nest shapes in holes"
    outers = [k for k in range(len(contours)) if depth[k] % 2 == 0]
    assert shape_levels(contours).tolist() == [int(depth[k]) // 2 for k in outers]


def test_tree_layout_puts_parents_above_the_middle_of_their_children():
    parents = np.array([-1, 0, 0, 1, 1, 1, -1, 6, 7])
    x, y = tree_layout(parents)
    # y is the level: roots 0, each child one below its parent.
    for k, parent in enumerate(parents):
        if parent >= 0:
            assert y[k] == y[parent] + 1
        else:
            assert y[k] == 0
    leaves = [k for k in range(parents.size) if k not in parents]
    assert sorted(x[leaves].tolist()) == list(range(len(leaves)))  # one column each
    for k in range(parents.size):
        kids = np.flatnonzero(parents == k)
        if kids.size:
            assert x[kids].min() <= x[k] <= x[kids].max()
    # A subset: ring 3's parent 1 is left out, so 3 becomes a root.
    x, y = tree_layout(parents, [0, 3, 2])
    assert y.tolist() == [0.0, 0.0, 1.0]
    with pytest.raises(ValueError, match="out of range|indices"):
        tree_layout(parents, [0, 9])
    with pytest.raises(ValueError, match="repeat"):
        tree_layout(parents, [0, 0])


# -- drawings ------------------------------------------------------------------------


def test_paint_rings_fills_in_the_given_order_by_area_sign():
    image = np.zeros((9, 9))
    image[1:8, 1:8] = 1
    image[2:7, 2:7] = 0
    image[4, 4] = 1
    contours = marching_squares(image, 0.5)
    ax = axes()
    order = [2, 0, 1]
    patches = paint_rings(ax, contours, order, ink="black", paper="white")
    assert ax.patches[-3:] == patches
    for k, patch in zip(order, patches, strict=True):
        np.testing.assert_allclose(patch.get_xy()[:-1], contours[k])
        expected = "black" if shoelace(contours[k]) > 0 else "white"
        assert mcolors.same_color(patch.get_facecolor(), expected)
    zorders = [patch.get_zorder() for patch in patches]
    assert zorders == sorted(zorders)


@pytest.mark.parametrize("by", ["shape", "depth"])
def test_fill_shapes_makes_one_patch_per_shape_with_its_holes(by):
    contours = marching_squares(gallery_drawing((80, 120)), 0.5)
    shapes = contours.shapes()
    patches = fill_shapes(axes(), contours, by=by)
    assert len(patches) == len(shapes)
    parents, depth = containment_hierarchy(contours)
    for index, (patch, (outer, holes)) in enumerate(zip(patches, shapes, strict=True)):
        # The patch holds the outer ring and exactly its holes (by containment).
        own_holes = [k for k in range(len(contours)) if parents[k] == outer]
        assert holes.tolist() == own_holes
        polygons = patch.get_path().to_polygons()
        assert len(polygons) == 1 + len(own_holes)
        expected = shapely.Polygon(contours[outer], [contours[h] for h in own_holes])
        assert expected.is_valid
        assert sum(shoelace(p[:-1]) for p in polygons) == pytest.approx(expected.area)
        palette = SHAPE_COLORS if by == "shape" else DEPTH_COLORS
        key = index if by == "shape" else depth[outer] // 2
        assert mcolors.same_color(patch.get_facecolor(), palette[key % len(palette)])


def test_fill_shapes_rejects_bad_options():
    contours = marching_squares(gallery_drawing((40, 60)), 0.5)
    with pytest.raises(ValueError, match="'area'"):
        fill_shapes(axes(), contours, by="area")
    with pytest.raises(ValueError, match="empty"):
        fill_shapes(axes(), contours, colors=[])


def test_fill_bands_areas_match_contourpy():
    field = make_smooth_field((30, 40), seed=5)
    levels = [-4.0, -1.0, 0.0, 0.5, 4.0]
    layers = bands(field, levels=levels)
    patches = fill_bands(axes(), layers)
    assert len(patches) == len(layers)
    generator = contourpy.contour_generator(z=field, fill_type="OuterOffset")
    for patch, low, high in zip(patches, levels[:-1], levels[1:], strict=True):
        drawn = sum(shoelace(p[:-1]) for p in patch.get_path().to_polygons())
        points, offsets = generator.filled(low, high)
        oracle = sum(
            shoelace(p[a : b - 1])
            for p, o in zip(points, offsets, strict=True)
            for a, b in zip(o[:-1], o[1:], strict=True)
        )
        assert drawn == pytest.approx(oracle, abs=1e-8)
    colours = [tuple(p.get_facecolor()) for p in patches]
    assert len(set(colours)) == len(colours)


def test_label_rings_and_ring_tree_draw_every_ring_asked_for():
    contours = marching_squares(gallery_drawing(), 0.5)
    parents, depth = containment_hierarchy(contours)
    nested = [k for k in range(len(contours)) if parents[k] >= 0 or k in parents]
    ax = axes()
    texts = label_rings(ax, contours, nested)
    assert [t.get_text() for t in texts] == [str(k) for k in nested]
    for text, k in zip(texts, nested, strict=True):
        assert text.get_position()[1] < contours[k][:, 1].min()  # above the ring
    tree = plot_ring_tree(axes(), contours, nested)
    assert [t.get_text() for t in tree["nodes"]] == [str(k) for k in nested]
    assert tree["y"].tolist() == depth[nested].tolist()
    # One line per ring whose parent is drawn too.
    assert len(tree["edges"].get_segments()) == sum(parents[k] in nested for k in nested)


# -- the experiment --------------------------------------------------------------------


def test_experiment_reports_the_hierarchy_of_what_it_contours(experiment):
    assert isinstance(experiment, Experiment)
    assert list(experiment.controls) == ["iso", "by", "blur"]
    for iso, blur in [(0.5, 1.5), (0.3, 0.0), (0.7, 3.0)]:
        result = experiment.compute(iso=iso, by="shape", blur=blur)
        field = gallery_drawing()
        if blur:
            field = gaussian_filter(field, blur, mode="nearest")
        np.testing.assert_allclose(result.field, field, atol=1e-12)
        parents, depth = containment_hierarchy(result.contours)
        np.testing.assert_array_equal(result.contours.parents, parents)
        assert result.summary.max_depth == depth.max()
        assert result.summary.holes == np.count_nonzero(depth % 2)
        assert result.levels.tolist() == [d // 2 for d in depth if d % 2 == 0]


def test_moving_the_iso_slider_redraws_the_shapes(experiment):
    experiment.controls["blur"].value = 1.5
    experiment.controls["by"].value = "shape"
    experiment.controls["iso"].value = 0.5
    before = experiment.updates
    title = experiment.title.get_text()
    experiment.controls["iso"].value = 0.3
    assert experiment.updates == before + 1
    result = experiment.result
    assert result.iso == 0.3
    assert experiment.title.get_text() != title
    assert f"{result.summary.rings} rings" in experiment.title.get_text()
    shown = [p for p in experiment.ax.patches if p in experiment.patches]
    assert len(shown) == len(experiment.patches) == len(result.contours.shapes())


def test_colour_by_depth_uses_one_colour_per_level_and_a_legend(experiment):
    experiment.controls["iso"].value = 0.5
    experiment.controls["by"].value = "depth"
    result = experiment.result
    assert result.by == "depth"
    for patch, level in zip(experiment.patches, result.levels, strict=True):
        assert mcolors.same_color(patch.get_facecolor()[:3], DEPTH_COLORS[level])
    labels = [t.get_text() for t in experiment.legend.get_texts()]
    assert len(labels) == result.levels.max() + 1
    experiment.controls["by"].value = "shape"
    assert experiment.legend is None


def test_blur_changes_the_background_image(experiment):
    experiment.controls["blur"].value = 0.0
    sharp = np.asarray(experiment.background.get_array()).copy()
    assert set(np.unique(sharp).tolist()) == {0.0, 1.0}
    experiment.controls["blur"].value = 2.0
    blurred = np.asarray(experiment.background.get_array())
    expected = gaussian_filter(gallery_drawing(), 2.0, mode="nearest")
    np.testing.assert_allclose(blurred, expected, atol=1e-12)
    with pytest.raises(ValueError, match="non-negative"):
        experiment.field(-1.0)
