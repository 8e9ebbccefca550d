"""``marching-squares trace`` chunk by chunk: ``--chunks`` and ``--progress``.

The oracle is the same command run in memory on the same file: its output
must hold the same polygons with the same coordinates, bit for bit (only
the order of the polygons and the first vertex of each ring may differ).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from marching_squares.trace import _aligned_chunks, main, read_raster

rasterio = pytest.importorskip("rasterio")
da = pytest.importorskip("dask.array")

#: Rasterio's (a, b, c, d, e, f) of a north-up grid with 30 m pixels (pixel corners).
CORNER = (30.0, 0.0, 500000.0, 0.0, -30.0, 4100000.0)
NODATA = -9999.0


def elevation(height=45, width=70, seed=3):
    """Smooth hills with noise, a few no-data pixels, values at a level on a grid line."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[:height, :width]
    hills = 800 + 600 * np.sin(xx / 7.0) * np.cos(yy / 5.0) + rng.normal(0, 20, (height, width))
    hills[10:13, 20:24] = NODATA
    hills[:, 32] = 1000.0  # exactly at a level, along a chunk border of 16 or 32
    return hills.astype(np.float32)


def write_geotiff(path, values, **layout):
    """A one-band float32 GeoTIFF with no-data, written by rasterio."""
    profile = {
        "driver": "GTiff",
        "height": values.shape[0],
        "width": values.shape[1],
        "count": values.shape[2] if values.ndim == 3 else 1,
        "dtype": values.dtype.name,
        "crs": "EPSG:32633",
        "transform": rasterio.Affine(*CORNER),
        **layout,
    }
    if values.ndim == 2:
        profile["nodata"] = NODATA
    with rasterio.open(path, "w", **profile) as dataset:
        if values.ndim == 2:
            dataset.write(values, 1)
        else:
            dataset.write(np.moveaxis(values, -1, 0))
    return path


@pytest.fixture
def tiled_geotiff(tmp_path):
    return write_geotiff(
        tmp_path / "dem.tif", elevation(), tiled=True, blockxsize=16, blockysize=16
    )


def canonical_polygons(geometry):
    """A GeoJSON MultiPolygon's polygons, each ring rotated to its smallest point, sorted."""

    def ring(points):
        points = [tuple(p) for p in points[:-1]]
        start = points.index(min(points))
        return tuple(points[start:] + points[:start])

    return sorted(
        (ring(polygon[0]), sorted(ring(hole) for hole in polygon[1:]))
        for polygon in geometry["coordinates"]
    )


def canonical_features(path):
    """The GeoJSON file's features: (properties, canonical polygons)."""
    features = json.loads(path.read_text())["features"]
    return [
        (json.dumps(f["properties"], sort_keys=True), canonical_polygons(f["geometry"]))
        for f in features
    ]


def trace(argv, capsys):
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize(
    "what",
    [["--iso", "1000"], ["--levels", "700,1000,1300"], ["--bands", "--levels", "700,1000,1300"]],
)
@pytest.mark.parametrize("chunks", ["16", "40"])
def test_chunked_trace_equals_the_in_memory_trace(tiled_geotiff, tmp_path, capsys, what, chunks):
    whole, pieces = tmp_path / "whole.geojson", tmp_path / "pieces.geojson"
    assert trace([tiled_geotiff, "--raw", *what, "-o", whole], capsys)[0] == 0
    code, out, err = trace(
        [tiled_geotiff, "--raw", *what, "--chunks", chunks, "-o", pieces], capsys
    )
    assert code == 0 and err == ""  # stderr is no terminal: no progress bar by default
    features = canonical_features(pieces)
    assert features == canonical_features(whole)
    assert sum(len(polygons) for _, polygons in features) > 3  # something was traced


def test_colour_geotiff_by_windows_equals_in_memory(tmp_path, capsys):
    rng = np.random.default_rng(5)
    rgb = rng.integers(0, 256, (40, 50, 3)).astype(np.uint8)
    path = write_geotiff(tmp_path / "rgb.tif", rgb, tiled=True, blockxsize=16, blockysize=16)
    whole = read_raster(path)
    pieces = read_raster(path, chunks=16)
    assert isinstance(pieces.values, da.Array) and pieces.scale == whole.scale == 255.0
    assert np.array_equal(pieces.values.compute(), whole.values)
    outputs = [tmp_path / "a.geojson", tmp_path / "b.geojson"]
    assert trace([path, "--iso", "0.5", "-o", outputs[0]], capsys)[0] == 0
    assert trace([path, "--iso", "0.5", "--chunks", "16", "-o", outputs[1]], capsys)[0] == 0
    assert canonical_features(outputs[0]) == canonical_features(outputs[1])


def test_windows_follow_the_files_tiles_and_strips(tmp_path):
    values = elevation()
    tiled = write_geotiff(tmp_path / "t.tif", values, tiled=True, blockxsize=16, blockysize=16)
    striped = write_geotiff(tmp_path / "s.tif", values, blockysize=8)
    for path, chunks in ((tiled, 40), (striped, 20)):
        with rasterio.open(path) as dataset:
            block_rows, block_cols = dataset.block_shapes[0]
        lazy = read_raster(path, raw=True, chunks=chunks).values
        rows, cols = lazy.chunks
        assert all(size % block_rows == 0 for size in rows[:-1])  # whole blocks down
        assert block_cols == values.shape[1] or all(size % block_cols == 0 for size in cols[:-1])
        whole = read_raster(path, raw=True).values
        assert np.array_equal(lazy.compute(), whole, equal_nan=True)
    assert _aligned_chunks(30, (16, 16), (100, 100)) == (16, 16)
    assert _aligned_chunks(5, (16, 16), (100, 100)) == (16, 16)  # never under one block


def test_auto_chunks_only_large_rasters(tiled_geotiff, monkeypatch):
    from marching_squares import trace as trace_module

    assert isinstance(read_raster(tiled_geotiff, chunks="auto").values, np.ndarray)
    monkeypatch.setattr(trace_module, "CHUNKED_PIXELS", 1000)
    monkeypatch.setattr(trace_module, "AUTO_CHUNK_SIDE", 32)
    lazy = read_raster(tiled_geotiff, chunks="auto").values
    assert isinstance(lazy, da.Array) and lazy.chunks[0][0] == 32


def test_progress_bar_on_stderr(tiled_geotiff, tmp_path, capsys):
    argv = [tiled_geotiff, "--raw", "--iso", "1000", "--chunks", "16", "-o", tmp_path / "o.svg"]
    code, out, err = trace([*argv, "--progress"], capsys)
    assert code == 0 and "100%" in err and "rings" in out
    assert trace([*argv, "--no-progress"], capsys)[2] == ""
    # An in-memory run has nothing to show, even when asked.
    code, _, err = trace([*argv[:-4], "-o", tmp_path / "o.svg", "--progress"], capsys)
    assert code == 0 and err == ""


def test_png_with_chunks_equals_in_memory(tmp_path, capsys):
    from PIL import Image

    picture = (elevation() / 10).clip(0, 255).astype(np.uint8)
    path = tmp_path / "picture.png"
    Image.fromarray(picture).save(path)
    outputs = [tmp_path / "a.geojson", tmp_path / "b.geojson"]
    assert trace([path, "--iso", "0.4", "-o", outputs[0]], capsys)[0] == 0
    assert trace([path, "--iso", "0.4", "--chunks", "7", "-o", outputs[1]], capsys)[0] == 0
    assert canonical_features(outputs[0]) == canonical_features(outputs[1])


def test_chunked_warnings_match_in_memory_warnings(tiled_geotiff, tmp_path, capsys):
    argv = [tiled_geotiff, "--raw", "--levels=-5000,1000,9000", "-o", tmp_path / "o.geojson"]
    _, _, whole = trace(argv, capsys)
    _, _, pieces = trace([*argv, "--chunks", "16"], capsys)
    assert pieces == whole and whole.count("\n") == 2  # one line per side of the range


@pytest.mark.parametrize("value", ["1", "0", "-4", "big", "2.5"])
def test_bad_chunks_are_one_line(tiled_geotiff, tmp_path, capsys, value):
    code, out, err = trace([tiled_geotiff, "--chunks", value, "-o", tmp_path / "o.svg"], capsys)
    assert code == 2 and out == "" and err.count("\n") == 1 and "--chunks" in err


def test_zarr_store_without_zarr_is_one_line(tmp_path, capsys, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "zarr", None)
    store = tmp_path / "dem.zarr"
    store.mkdir()
    code, out, err = trace([store, "--iso", "1", "-o", tmp_path / "o.svg"], capsys)
    assert code == 1 and out == "" and err.count("\n") == 1 and "zarr" in err


def test_zarr_store_equals_its_values_in_memory(tmp_path, capsys):
    zarr = pytest.importorskip("zarr")
    from marching_squares import marching_squares
    from marching_squares.export import to_geojson

    values = elevation().astype(np.float64)
    values[values == NODATA] = np.nan
    store = tmp_path / "dem.zarr"
    array = zarr.open(str(store), mode="w", shape=values.shape, chunks=(16, 16), dtype="f8")
    array[:] = values
    lazy = read_raster(store).values
    assert isinstance(lazy, da.Array) and np.array_equal(lazy.compute(), values, equal_nan=True)
    output = tmp_path / "o.geojson"
    assert trace([store, "--iso", "1000", "--chunks", "20", "-o", output], capsys)[0] == 0
    ((_, polygons),) = canonical_features(output)
    assert polygons == canonical_polygons(to_geojson(marching_squares(values, 1000.0)))


def test_chunks_without_dask_is_one_line_naming_the_extra(tiled_geotiff, tmp_path, capsys):
    import sys

    with pytest.MonkeyPatch.context() as patch:
        for name in [name for name in sys.modules if name.split(".")[0] == "dask"]:
            patch.delitem(sys.modules, name)
        patch.setitem(sys.modules, "dask", None)  # import dask raises ImportError
        code, out, err = trace(
            [tiled_geotiff, "--raw", "--chunks", "16", "-o", tmp_path / "o.svg"], capsys
        )
    assert code == 1 and out == "" and err.count("\n") == 1
    assert 'pip install "marching-squares[dask]"' in err
