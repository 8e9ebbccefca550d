#!/usr/bin/env python
"""Benchmark chunked contouring of dask arrays: speed on two threads, peak memory.

Run from a checkout (the repository root is put on ``sys.path``)::

    python benchmarks/chunked.py                  # both parts, a few minutes
    python benchmarks/chunked.py --quick          # tiny sizes, a smoke test
    python benchmarks/chunked.py --part speed --repeats 7
    python benchmarks/chunked.py --part split --chunks 256 512 1024

*Speed*: the 4096 x 4096 smoothed-noise field of ``benchmarks/fields.py``
(iso 0, about 3.7 million vertices) contoured in memory
(``marching_squares(image, iso)``), through dask's threaded scheduler with 1
and 2 workers for several chunk sizes (``da.from_array(image, chunks=c)``,
the array already in memory, so only contouring is timed; the engine splits
chunks over ``MAX_CHUNK_SIDE`` = 2048 a side), and by
contourpy's ``threaded`` algorithm with 2 threads (the peer).  The tools are
interleaved, the order rotated every repeat; the median is reported.

*CPU split* (``--part split``, or ``all``): the same field and chunk sizes,
the chunked call run serially in this thread without dask (tile after
tile, then the stitch), timed with ``time.thread_time``: the CPU seconds in
the tile tasks, of which in SciPy's depth-first ring traversal (which holds
the GIL, so two threads cannot overlap it), and in the stitch after the
tasks (serial by nature).  It needs no idle second core, so it tells where
the time goes even on a busy machine.

*Memory*: in a fresh child process, a 16000 x 16000 float32 raster (1 GiB)
made by ``map_blocks`` in 2000 x 2000 chunks from a smooth field, contoured
chunk by chunk with 2 threads; the child reports its peak resident memory
(``VmHWM`` of ``/proc/self/status`` on Linux: ``ru_maxrss`` would count the
memory of the parent it was forked from), next to a child that only imports
the same modules.  ``--in-memory`` adds a child that computes the raster
into one array first, as a plain call would.  The memory part runs first.

Results go to ``<out>/chunked-<machine>.md`` (printed too) and ``.json``.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
for _path in (str(HERE), str(REPO)):
    if _path not in sys.path:
        sys.path.insert(0, _path)

import fields as test_fields  # noqa: E402
import numpy as np  # noqa: E402
from run import environment, machine_name  # noqa: E402

from marching_squares import SaddleRule, marching_squares  # noqa: E402
from marching_squares._chunked import contour_chunked  # noqa: E402

#: The child process of the memory part: make the raster, contour it, report.
MEMORY_CHILD = """
import json, resource, sys, time
import numpy as np
import dask
import dask.array as da
from marching_squares import SaddleRule, marching_squares
from marching_squares._chunked import contour_chunked

size, chunk, mode = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]

def smooth_block(block_info=None):
    (r0, r1), (c0, c1) = block_info[None]["array-location"]
    y = np.arange(r0, r1, dtype=np.float32)[:, None] * np.float32(2 * np.pi / 7000)
    x = np.arange(c0, c1, dtype=np.float32)[None, :] * np.float32(2 * np.pi / 9000)
    return np.sin(x) * np.cos(y) + np.float32(0.3) * np.sin(np.float32(1.7) * (x + y))

raster = da.map_blocks(smooth_block, dtype=np.float32, chunks=((chunk,) * (size // chunk),) * 2)
start = time.perf_counter()
rings = vertices = 0
if mode == "chunked":
    with dask.config.set(scheduler="threads", num_workers=2):
        result = contour_chunked(raster, 0.2, interpolate=True, pad=True, saddle=SaddleRule.MEAN)
    rings, vertices = len(result), len(result.vertices)
elif mode == "in-memory":
    with dask.config.set(scheduler="threads", num_workers=2):
        image = raster.compute()
    result = marching_squares(image, 0.2)
    rings, vertices = len(result), len(result.vertices)
seconds = time.perf_counter() - start
try:  # Linux: the high-water mark of this process image (reset by exec)
    with open("/proc/self/status") as status:
        line = next(line for line in status if line.startswith("VmHWM:"))
    peak = int(line.split()[1]) * 1024
except (OSError, StopIteration):  # elsewhere ru_maxrss, which may count the parent
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"mode": mode, "peak_bytes": peak, "seconds": seconds,
                  "rings": rings, "vertices": vertices}))
"""


def run_memory_child(size: int, chunk: int, mode: str) -> dict:
    """One child process of the memory part; its JSON report."""
    out = subprocess.run(
        [sys.executable, "-c", MEMORY_CHILD, str(size), str(chunk), mode],
        check=True,
        capture_output=True,
        text=True,
        cwd=REPO,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def memory_part(size: int, chunk: int, in_memory: bool) -> list[dict]:
    modes = ["imports-only", "chunked"] + (["in-memory"] if in_memory else [])
    records = []
    for mode in modes:
        record = run_memory_child(size, chunk, mode)
        record.update(size=size, chunk=chunk)
        records.append(record)
        print(f"memory {mode:12s}: peak {record['peak_bytes'] / 2**20:7.0f} MiB", flush=True)
    return records


def speed_tools(image, iso, chunk_sizes, threads):
    """name -> zero-argument callable, for the speed part."""
    import dask
    import dask.array as da

    tools = {"in-memory": lambda: marching_squares(image, iso)}
    for chunk in chunk_sizes:
        lazy = da.from_array(image, chunks=chunk)
        for workers in (1, threads):

            def run(lazy=lazy, workers=workers):
                with dask.config.set(scheduler="threads", num_workers=workers):
                    return contour_chunked(
                        lazy, iso, interpolate=True, pad=True, saddle=SaddleRule.MEAN
                    )

            tools[f"dask-{chunk}-{workers}w"] = run
    try:
        import contourpy
    except ImportError:  # pragma: no cover - contourpy is in the test extra
        return tools
    for name, count in (("serial", 1), ("threaded", threads)):
        options = {"thread_count": count, "total_chunk_count": 4} if name == "threaded" else {}
        generator = contourpy.contour_generator(z=image, name=name, **options)
        tools[f"contourpy-{name}-{count}t"] = lambda g=generator: g.lines(iso)
    return tools


def two_sorts(arrays, threads: int) -> None:
    """Sort each array, on `threads` threads: NumPy's sort releases the GIL."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(threads) as pool:
        list(pool.map(np.sort, arrays))


def parallel_floor(threads: int, repeats: int) -> float:
    """How much faster `threads` threads sort `threads` arrays than one thread does.

    Work with no GIL and no shared state: what this machine gives two
    threads at the time of the run (other processes included), the ceiling
    of any threaded speed-up measured next to it.
    """
    arrays = [np.random.default_rng(k).random(4_000_000) for k in range(threads)]
    one = statistics.median(_timed(lambda: two_sorts(arrays, 1)) for _ in range(repeats))
    many = statistics.median(_timed(lambda: two_sorts(arrays, threads)) for _ in range(repeats))
    return one / many


def _timed(function) -> float:
    start = time.perf_counter()
    function()
    return time.perf_counter() - start


def speed_part(size: int, chunk_sizes, repeats: int, threads: int) -> list[dict]:
    image, iso = test_fields.make_field("noise", size)
    tools = speed_tools(image, iso, chunk_sizes, threads)
    names = list(tools)
    times = {name: [] for name in names}
    for name in names:  # warm up
        tools[name]()
    for repeat in range(repeats):
        rotated = names[repeat % len(names) :] + names[: repeat % len(names)]
        for name in rotated:
            start = time.perf_counter()
            tools[name]()
            times[name].append(time.perf_counter() - start)
    in_memory = statistics.median(times["in-memory"])
    medians = {name: statistics.median(times[name]) for name in names}
    records = []
    for name in names:
        median = statistics.median(times[name])
        records.append(
            {
                "tool": name,
                "size": size,
                "median_seconds": median,
                "times": times[name],
                "speedup_over_in_memory": in_memory / median,
                "speedup_over_one_thread": _one_thread_time(name, medians) / median,
            }
        )
        print(f"speed {name:24s}: {median:7.3f} s  x{in_memory / median:5.2f}", flush=True)
    return records


def _one_thread_time(name: str, medians: dict) -> float:
    """The median of the one-thread version of tool `name` (itself if it has none)."""
    if name.startswith("dask-"):
        return medians[name.rsplit("-", 1)[0] + "-1w"]
    if name.startswith("contourpy-threaded"):
        return medians["contourpy-serial-1t"]
    return medians[name]


@contextlib.contextmanager
def timed_traversals(seconds: list):
    """Add the CPU time of every ring traversal (SciPy's depth-first search,
    which holds the GIL) to ``seconds`` while the block runs."""
    from marching_squares._kernel import gluing

    search = gluing.depth_first_order

    def timed(*args, **kwargs):
        start = time.thread_time()
        try:
            return search(*args, **kwargs)
        finally:
            seconds.append(time.thread_time() - start)

    gluing.depth_first_order = timed
    try:
        yield seconds
    finally:
        gluing.depth_first_order = search


def cpu_split(image, iso, chunk: int) -> dict:
    """One thread's CPU seconds of a chunked call: in the tile tasks (and the
    GIL-holding traversal inside them), in the stitch after them."""
    import dask.array as da

    from marching_squares import _chunked

    lazy = da.from_array(image, chunks=chunk)
    traversals: list = []
    with timed_traversals(traversals):
        start = time.thread_time()
        pieces = []
        for _, _, tile in _chunked._tiles(lazy.chunks):
            rows = slice(tile.row0, tile.row0 + tile.height)
            cols = slice(tile.col0, tile.col0 + tile.width)
            values, invalid = _chunked.as_image(image[rows, cols])
            levels = [iso]
            pieces.append(
                _chunked._tile_levels(values, invalid, tile, levels, SaddleRule.MEAN, True, True)[0]
            )
        tasks = time.thread_time() - start
        in_tasks = sum(traversals)
        start = time.thread_time()
        cases = _chunked.ChunkedCases(lazy, iso)
        _chunked._stitch(pieces, iso, image.shape, SaddleRule.MEAN, cases, True)
        stitch = time.thread_time() - start
    start = time.thread_time()
    marching_squares(image, iso)
    in_memory = time.thread_time() - start
    return {
        "chunk": chunk,
        "tiles": len(pieces),
        "tasks_cpu": tasks,
        "traversal_cpu": in_tasks,
        "stitch_cpu": stitch,
        "in_memory_cpu": in_memory,
        "fragment_vertices": sum(len(p.fragment_vertices) for p in pieces),
        **pool_ceiling(image, iso, lazy.chunks),
    }


#: The tile task of :func:`pool_ceiling`, for the processes it forks.
_CEILING_TASK: dict = {}


def _ceiling_task(k: int) -> None:
    _CEILING_TASK["task"](k)  # the pieces stay in the child: only compute is timed


def pool_ceiling(image, iso, chunks) -> dict:
    """Wall seconds of the tile tasks alone (no dask, no copies, no stitch):
    one after another, on a plain pool of two threads, and on two forked
    processes, which share no GIL.  The threads' speed-up is what two
    threads can gain on the tasks, whatever the scheduler; the processes'
    is what this machine gives two workers with no GIL at all."""
    import multiprocessing
    from concurrent.futures import ThreadPoolExecutor

    from marching_squares import _chunked

    tiles = [tile for _, _, tile in _chunked._tiles(chunks)]
    blocks = [
        _chunked.as_image(
            np.ascontiguousarray(image[t.row0 : t.row0 + t.height, t.col0 : t.col0 + t.width])
        )
        for t in tiles
    ]

    def task(k):
        values, invalid = blocks[k]
        return _chunked._tile_levels(values, invalid, tiles[k], [iso], SaddleRule.MEAN, True, True)

    _CEILING_TASK["task"] = task
    indices = range(len(tiles))
    with (
        ThreadPoolExecutor(2) as pool,
        multiprocessing.get_context("fork").Pool(2) as processes,
    ):
        processes.map(_ceiling_task, indices, chunksize=1)  # warm up the children ...
        list(pool.map(task, indices))  # ... and the threads (their malloc arenas)
        start = time.perf_counter()
        for k in indices:
            task(k)
        serial = time.perf_counter() - start
        start = time.perf_counter()
        list(pool.map(task, indices))
        threaded = time.perf_counter() - start
        start = time.perf_counter()
        processes.map(_ceiling_task, indices, chunksize=1)
        forked = time.perf_counter() - start
    return {"tasks_wall_1t": serial, "tasks_wall_2t": threaded, "tasks_wall_2p": forked}


def split_part(size: int, chunk_sizes, repeats: int) -> list[dict]:
    """:func:`cpu_split` for each chunk size, the medians of `repeats` runs."""
    image, iso = test_fields.make_field("noise", size)
    records = []
    for chunk in chunk_sizes:
        runs = [cpu_split(image, iso, chunk) for _ in range(repeats + 1)][1:]  # one warm-up
        record = {key: statistics.median(run[key] for run in runs) for key in runs[0]}
        record.update(size=size, chunk=chunk, tiles=runs[0]["tiles"])
        records.append(record)
        print(
            f"split {chunk}: tasks {record['tasks_cpu']:.3f} s (traversal "
            f"{record['traversal_cpu']:.3f} s), stitch {record['stitch_cpu']:.3f} s, "
            f"in memory {record['in_memory_cpu']:.3f} s; tasks alone: "
            f"{record['tasks_wall_1t']:.3f} s on 1 thread, {record['tasks_wall_2t']:.3f} s "
            f"on 2, {record['tasks_wall_2p']:.3f} s on 2 processes",
            flush=True,
        )
    return records


def markdown(env, arguments, speed, memory, split=()) -> str:
    lines = [
        f"# Chunked contouring: `{env['machine']}`",
        "",
        f"- Date: {env['date']}; commit {env['commit']}; Python {env['python']}",
        f"- Load average (1, 5, 15 min) at start {env['load_average_start']}, "
        f"at end {env['load_average_end']}",
        f"- Command: `python benchmarks/chunked.py {' '.join(arguments)}`",
        "",
    ]
    if speed:
        lines += [
            f"## Speed: smoothed noise {speed[0]['size']}^2, iso 0 (median of "
            f"{len(speed[0]['times'])})",
            "",
            "`dask-C-Nw`: chunks of C x C, threaded scheduler with N workers. "
            "Speed-up: the in-memory median over the tool's; over one thread: the "
            "tool's one-thread version (`dask-C-1w`, contourpy `serial`) over the tool.",
            "",
            "| tool | median s | speed-up over in-memory | over one thread |",
            "| --- | ---: | ---: | ---: |",
        ]
        lines += [
            f"| {r['tool']} | {r['median_seconds']:.3f} | {r['speedup_over_in_memory']:.2f} "
            f"| {r['speedup_over_one_thread']:.2f} |"
            for r in speed
        ]
        floor = env.get("parallel_floor")
        if floor is not None:
            lines += [
                "",
                f"What two threads give on this machine during the run (GIL-free NumPy "
                f"sorts of two arrays, two threads against one): {floor:.2f} times faster.",
            ]
        lines.append("")
    if split:
        lines += [
            f"## CPU split: smoothed noise {split[0]['size']}^2, one thread (median)",
            "",
            "Thread CPU seconds of the chunked call run serially without dask: in the "
            "tile tasks, of which in SciPy's depth-first ring traversal (it holds the GIL, "
            "so two threads cannot overlap it), and in the stitch after the tasks (serial).",
            "",
            "| chunk | tiles | tasks s | traversal s | traversal share | stitch s "
            "| stitch share | in-memory s | fragment vertices |",
            "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        ]
        for r in split:
            total = r["tasks_cpu"] + r["stitch_cpu"]
            lines.append(
                f"| {r['chunk']} | {r['tiles']} | {r['tasks_cpu']:.3f} | "
                f"{r['traversal_cpu']:.3f} | {r['traversal_cpu'] / total:.0%} | "
                f"{r['stitch_cpu']:.3f} | {r['stitch_cpu'] / total:.0%} | "
                f"{r['in_memory_cpu']:.3f} | {r['fragment_vertices']} |"
            )
        lines += [
            "",
            "The ceilings: wall seconds of the same tile tasks alone (no dask, no copies, "
            "no stitch), one after another, on a plain `ThreadPoolExecutor` of two threads "
            "and on two forked processes (no GIL at all); the speed-ups are over one "
            "thread.  The last column is the best any two-worker run could reach against "
            "the in-memory call: its CPU time over the processes' time plus the stitch.",
            "",
            "| chunk | tasks 1 thread s | 2 threads s | threads speed-up | 2 processes s "
            "| processes speed-up | in-memory over (processes + stitch) |",
            "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        ]
        lines += [
            f"| {r['chunk']} | {r['tasks_wall_1t']:.3f} | {r['tasks_wall_2t']:.3f} | "
            f"{r['tasks_wall_1t'] / r['tasks_wall_2t']:.2f} | {r['tasks_wall_2p']:.3f} | "
            f"{r['tasks_wall_1t'] / r['tasks_wall_2p']:.2f} | "
            f"{r['in_memory_cpu'] / (r['tasks_wall_2p'] + r['stitch_cpu']):.2f} |"
            for r in split
        ]
        lines.append("")
    if memory:
        size, chunk = memory[0]["size"], memory[0]["chunk"]
        lines += [
            f"## Peak memory: {size}^2 float32 raster from map_blocks, {chunk}^2 chunks",
            "",
            "Peak resident memory of the whole child process (VmHWM).",
            "",
            "| child | peak MiB | seconds | rings | vertices |",
            "| --- | ---: | ---: | ---: | ---: |",
        ]
        lines += [
            f"| {r['mode']} | {r['peak_bytes'] / 2**20:.0f} | {r['seconds']:.1f} | "
            f"{r['rings']} | {r['vertices']} |"
            for r in memory
        ]
        lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--part",
        choices=["speed", "memory", "split", "both", "all"],
        default="both",
        help="both: speed and memory; split: the one-thread CPU split; all: the three",
    )
    parser.add_argument("--size", type=int, default=4096, help="side of the speed field")
    parser.add_argument("--chunks", type=int, nargs="+", default=[512, 1024])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--raster", type=int, default=16000, help="side of the memory raster")
    parser.add_argument("--raster-chunk", type=int, default=2000)
    parser.add_argument("--in-memory", action="store_true", help="also measure np.asarray")
    parser.add_argument("--quick", action="store_true", help="tiny sizes, one repeat")
    parser.add_argument("--out", type=Path, default=HERE / "results")
    args = parser.parse_args(argv)
    if args.quick:
        args.size, args.chunks, args.repeats = 256, [64, 128], 1
        args.raster, args.raster_chunk = 400, 100
    env = environment()
    speed = memory = split = []
    if args.part in ("memory", "both", "all"):
        memory = memory_part(args.raster, args.raster_chunk, args.in_memory)
    if args.part in ("split", "all"):
        split = split_part(args.size, args.chunks, args.repeats)
    if args.part in ("speed", "both", "all"):
        env["parallel_floor"] = parallel_floor(args.threads, args.repeats)
        speed = speed_part(args.size, args.chunks, args.repeats, args.threads)
    env["load_average_end"] = environment()["load_average_start"]
    arguments = sys.argv[1:] if argv is None else list(argv)
    report = markdown(env, arguments, speed, memory, split)
    print(report)
    if not args.quick:
        args.out.mkdir(parents=True, exist_ok=True)
        stem = args.out / f"chunked-{machine_name()}"
        stem.with_suffix(".md").write_text(report + "\n")
        record = {
            "environment": env,
            "arguments": arguments,
            "speed": speed,
            "memory": memory,
            "split": split,
        }
        stem.with_suffix(".json").write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
