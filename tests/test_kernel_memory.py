"""The kernel's and the hierarchy's memory savings change no result.

The kernel keeps its edge codes split (int32 cells and uint8 entries), links
the edges straight into the traversal's buffer, and the ring hierarchy sorts
its scan-line crossings chunk by chunk.  Each is checked against the plain
form it replaces: int64 codes, a separate successor array, one chunk.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from kernel_steps import kernel_edges

import marching_squares._kernel as kernel
import marching_squares._kernel.blocks as kernel_blocks
import marching_squares.hierarchy as hierarchy
from marching_squares import bands, marching_squares
from marching_squares._kernel import gluing, linking
from marching_squares._kernel.edge_codes import ENTRY_BITS, SplitCodes, cells_and_entries

ROOT = Path(__file__).resolve().parents[1]
SADDLE_RULES = ("separate", "join", "mean", "asymptotic")


def near_tie_image(seed, shape=(9, 11)):
    """Values at iso 0.5, a few ulps from it, far from it, and missing."""
    rng = np.random.default_rng(seed)
    choices = np.array([0.5, np.nextafter(0.5, 1), np.nextafter(0.5, 0), 0.0, 1.0, np.nan])
    return choices[rng.integers(0, choices.size, shape)]


@pytest.mark.parametrize("seed", range(4))
def test_split_codes_give_the_int64_codes(seed):
    rng = np.random.default_rng(seed)
    code = (rng.integers(0, 2**31 - 1, 1000) << ENTRY_BITS) | rng.integers(0, 64, 1000)
    split = SplitCodes.of(code)
    picks = rng.integers(0, code.size, 300)
    assert np.array_equal(split.take(picks), code[picks])
    for where in (slice(10, 500), picks):
        for got, want in zip(
            cells_and_entries(split, where), cells_and_entries(code, where), strict=True
        ):
            assert np.array_equal(got, want)


def test_split_codes_refuse_other_dtypes():
    with pytest.raises(ValueError, match="int32 cells and uint8 entries"):
        SplitCodes(np.zeros(3, dtype=np.int64), np.zeros(3, dtype=np.uint8))


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(SADDLE_RULES), st.booleans())
def test_kernel_with_int64_codes_gives_the_same_rings(seed, saddle, pad):
    image = near_tie_image(seed)
    split = marching_squares(image, 0.5, saddle=saddle, pad=pad)
    limit = kernel._SPLIT_CODES_PIXELS
    kernel._SPLIT_CODES_PIXELS = 0  # every image takes the int64 path
    try:
        plain = marching_squares(image, 0.5, saddle=saddle, pad=pad)
    finally:
        kernel._SPLIT_CODES_PIXELS = limit
    for name in ("vertices", "offsets", "closed", "vertex_pixels"):
        assert np.array_equal(getattr(split, name), getattr(plain, name)), name


@pytest.mark.parametrize("seed", range(3))
def test_linking_into_the_traversal_buffer_equals_the_plain_call(seed):
    image = np.random.default_rng(seed).random((40, 50))
    edges = kernel_edges(image, 0.5)
    code, successor, seeds = edges.code, edges.successor, edges.seeds
    split = edges.split_codes()
    assert np.array_equal(split.take(np.arange(code.size)), code)
    assert np.array_equal(seeds, gluing.ring_seeds(edges.cases, split, edges.saddle_at))
    buffer = gluing.cycle_buffer(code.size, seeds.size)
    linking.link_edges(split, edges.cells, 52, out=buffer[: code.size])
    assert np.array_equal(buffer[: code.size], successor)
    for got, want in zip(
        gluing.glue_linked(buffer, code.size, seeds),
        gluing.glue_cycles(successor, seeds),
        strict=True,
    ):
        assert np.array_equal(got, want)


def test_link_edges_checks_its_out_buffer():
    cells = np.array([0, 1, 3, 4])
    code = cells << ENTRY_BITS | (np.array([13, 14, 11, 7]) * 4)
    with pytest.raises(ValueError, match="out must be int32 of shape"):
        linking.link_edges(code, cells, 3, out=np.empty(4, dtype=np.int64))


def _hierarchy_in_chunks(result, chunk):
    """ring_hierarchy with crossings and vertex blocks of `chunk` elements."""
    saved = hierarchy.BLOCK_SIZE, kernel_blocks.BLOCK_SIZE
    hierarchy.BLOCK_SIZE = kernel_blocks.BLOCK_SIZE = chunk
    try:
        return hierarchy.ring_hierarchy(result)
    finally:
        hierarchy.BLOCK_SIZE, kernel_blocks.BLOCK_SIZE = saved


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(SADDLE_RULES), st.integers(1, 9))
def test_hierarchy_in_small_chunks_equals_one_chunk(seed, saddle, chunk):
    image = near_tie_image(seed, shape=(12, 13))
    for result in (
        marching_squares(image, 0.5, saddle=saddle),
        bands(image, 0.2, 0.7, saddle=saddle),
    ):
        if len(result) == 0:
            continue
        whole = _hierarchy_in_chunks(result, 1 << 20)
        for got, want in zip(_hierarchy_in_chunks(result, chunk), whole, strict=True):
            assert np.array_equal(got, want)


def _memory_benchmark():
    """benchmarks/memory.py, imported as a module."""
    path = ROOT / "benchmarks" / "memory.py"
    spec = importlib.util.spec_from_file_location("memory_benchmark", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_memory_benchmark_measures_a_step_against_its_bound():
    result = _memory_benchmark().measure("contour", 64)
    input_bytes = 64 * 64 * 4
    assert result["peak"] >= 0 and result["output"] > 0
    assert result["bound"] == 2 * (input_bytes + result["output"])
    assert result["ratio"] == pytest.approx(result["peak"] / result["bound"])


def test_memory_benchmark_table_is_read_from_its_json(tmp_path, capsys):
    record = {"size": 8000}
    for step, (peak, bound) in {
        "contour": (3 << 20, 4 << 20),
        "hierarchy": (1 << 20, 2 << 20),
    }.items():
        record[step] = {"peak": peak, "output": 1, "bound": bound, "ratio": peak / bound}
    path = tmp_path / "memory.json"
    path.write_text(json.dumps(record))
    assert _memory_benchmark().main(["--table", str(path)]) == 0
    rows = capsys.readouterr().out.splitlines()
    assert rows[2] == "| `marching_squares(image, 0.5)` | 3 | 4 | 0.75 |"
    assert rows[3] == "| `parents` and `depth` | 1 | 2 | 0.50 |"
