"""The benchmarks' seeded test fields, under the names ``run.py`` uses.

The fields themselves live in :mod:`marching_squares.samples` (the one module
of sample images); this file only names them for the benchmark runner.
"""

from __future__ import annotations

from marching_squares.samples import BENCHMARK_FIELDS as FIELDS
from marching_squares.samples import BENCHMARK_ISO as ISO
from marching_squares.samples import benchmark_field as make_field
from marching_squares.samples import benchmark_metaballs as metaballs
from marching_squares.samples import smoothed_noise

__all__ = ["FIELDS", "ISO", "make_field", "metaballs", "smoothed_noise"]
