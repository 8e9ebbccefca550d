#!/usr/bin/env python
"""Peak memory of marching squares at the extremes: uniform noise, every cell crossed.

Run from a checkout::

    python benchmarks/memory.py                 # 2000 x 2000
    python benchmarks/memory.py --size 8000 --steps contour hierarchy shapely  # the README's
    python benchmarks/memory.py --size 500 --steps contour hierarchy shapely
    python benchmarks/memory.py --table benchmarks/results/memory-<machine>.json

Every step runs in a fresh subprocess, which reports its peak resident set
size above the size it had just before the step (with the image made, and
for the later steps the contours too): on Linux the kernel's high-water mark
``VmHWM`` is reset just before the step (``/proc/self/clear_refs``), so each
figure is the step's own peak, NumPy temporaries included, and nothing is
traced or slowed down; elsewhere ``ru_maxrss`` is used, which is only right
for the first step.  The image is float32 uniform noise (the worst case:
most cells crossed, tiny rings everywhere), contoured at 0.5 with the
default options.  The figures are given in bytes and against the bounds
the issue states: the kernel's peak at most 2x (input + output bytes), and
parents/depth at most 1x the output.  Output bytes are those of the result's
arrays (vertices, offsets, closed).

Before each step, glibc's ``malloc_trim(0)`` returns the heap memory freed
so far, so that a step's figure is its own.  Below about 4000 x 4000 some
arrays are small enough for glibc to serve from its heap, where freed
blocks stay resident during the step, so the small sizes read a little
high; at 8000 x 8000 every large array is mapped and unmapped on its own.

Results go to ``<out>/memory-<machine>.json`` and ``.md`` (also printed);
``--table`` prints the README's table from such a JSON file.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))

from run import environment, machine_name  # noqa: E402

STEPS = ("contour", "hierarchy", "shapely")

#: Run in the subprocess: make the image, then measure one step.
_CHILD = r"""
import ctypes, json, resource, sys
sys.path.insert(0, {repo!r})
import numpy as np
from marching_squares import marching_squares


def status(field):
    with open("/proc/self/status") as lines:
        for line in lines:
            if line.startswith(field + ":"):
                return int(line.split()[1]) * 1024
    raise KeyError(field)


def start_measuring():
    # The resident size now, and the high-water mark reset to it.  First the
    # heap memory freed so far goes back to the system (glibc keeps freed
    # blocks below 32 MB resident), so that a step cannot reuse what the
    # step before it freed and look smaller than it is.
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass
    try:
        with open("/proc/self/clear_refs", "w") as clear:
            clear.write("5")
        return status("VmRSS"), "VmHWM"
    except OSError:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024, "ru_maxrss"


def peak(source):
    if source == "VmHWM":
        return status("VmHWM")
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


image = np.random.default_rng(0).random(({size}, {size}), dtype=np.float32)
step = {step!r}
if step == "contour":
    before, source = start_measuring()
    result = marching_squares(image, 0.5)
else:
    result = marching_squares(image, 0.5)
    del image
    before, source = start_measuring()
    if step == "hierarchy":
        result.depth
    else:
        result.to_shapely()
extra = peak(source) - before
output = result.vertices.nbytes + result.offsets.nbytes + result.closed.nbytes
print(json.dumps({{"peak": extra, "output": output, "rings": len(result),
                  "vertices": len(result.vertices), "source": source}}))
"""

#: The bound of each step, from the input and output bytes (None: no bound).
BOUNDS = {
    "contour": lambda input_bytes, output: 2 * (input_bytes + output),
    "hierarchy": lambda input_bytes, output: output,
    "shapely": lambda input_bytes, output: None,
}

NAMES = {
    "contour": "`marching_squares(image, 0.5)`",
    "hierarchy": "`parents` and `depth`",
    "shapely": "`to_shapely()`",
}


def measure(step: str, size: int) -> dict:
    """One step's peak extra memory, in a fresh interpreter."""
    code = _CHILD.format(repo=str(REPO), size=size, step=step)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    result = json.loads(done.stdout.strip().splitlines()[-1])
    bound = BOUNDS[step](size * size * 4, result["output"])
    return {**result, "bound": bound, "ratio": None if bound is None else result["peak"] / bound}


def report(size: int, results: dict) -> str:
    """The results as a Markdown table, with the bounds of the issue."""
    input_bytes = size * size * 4
    lines = [
        f"Uniform float32 noise, {size} x {size} ({input_bytes / 2**20:.0f} MiB), iso 0.5",
        "",
        "| step | peak extra (MiB) | output (MiB) | bound (MiB) | peak / bound |",
        "|---|---:|---:|---:|---:|",
    ]
    for step, result in results.items():
        bound, ratio = result["bound"], result["ratio"]
        lines.append(
            f"| {step} | {result['peak'] / 2**20:.0f} | {result['output'] / 2**20:.0f} | "
            + ("- | - |" if bound is None else f"{bound / 2**20:.0f} | {ratio:.2f} |")
        )
    first = next(iter(results.values()))
    lines += ["", f"{first['rings']} rings, {first['vertices']} vertices."]
    return "\n".join(lines)


def readme_table(path: Path) -> str:
    """The README's table, from a JSON file this script wrote."""
    data = json.loads(Path(path).read_text())
    size = data["size"]
    lines = [
        f"| {size} x {size} float32 noise | peak extra (MiB) | bound (MiB) | peak / bound |",
        "| --- | ---: | ---: | ---: |",
    ]
    for step in STEPS:
        result = data.get(step)
        if result is None:
            continue
        if result["bound"] is None:  # no bound stated (to_shapely: GEOS owns the output)
            lines.append(f"| {NAMES[step]} | {result['peak'] / 2**20:,.0f} | - | - |")
            continue
        lines.append(
            f"| {NAMES[step]} | {result['peak'] / 2**20:,.0f} | {result['bound'] / 2**20:,.0f} "
            f"| {result['ratio']:.2f} |"
        )
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=2000, help="image side (default 2000)")
    parser.add_argument("--steps", nargs="+", choices=STEPS, default=["contour", "hierarchy"])
    parser.add_argument("--out", type=Path, default=HERE / "results")
    parser.add_argument("--table", type=Path, help="print the README table of this JSON file")
    args = parser.parse_args(argv)
    if args.table is not None:
        print(readme_table(args.table))
        return 0
    results = {step: measure(step, args.size) for step in args.steps}
    text = report(args.size, results)
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    name = f"memory-{machine_name()}"
    if args.size != 8000:
        name += f"-{args.size}"
    (args.out / f"{name}.md").write_text(text + "\n")
    record = {"size": args.size, **results, "environment": environment()}
    (args.out / f"{name}.json").write_text(json.dumps(record, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
