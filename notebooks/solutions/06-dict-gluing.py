# Solution: glue the edges with a dictionary look-up instead of a scan.
import numpy as np

from marching_squares import marching_squares
from marching_squares.reference import oriented_grid_edges, vertex_edge_ids
from marching_squares.samples import BUNNY_ISO, bunny


def glue_with_dict(tails, heads):
    """Rings (lists of vertex ids) and the number of dictionary look-ups."""
    leaving = {tail: head for tail, head in zip(tails.tolist(), heads.tolist(), strict=True)}
    assert len(leaving) == len(tails), "a vertex has two edges leaving it"
    rings, lookups, used = [], 0, set()
    for start in leaving:
        if start in used:
            continue
        ring, vertex = [], start
        while vertex not in used:
            used.add(vertex)
            ring.append(vertex)
            vertex = leaving[vertex]  # one look-up per edge, no scan
            lookups += 1
        assert vertex == start, "the walk must come back to where it started"
        rings.append(ring)
    return rings, lookups


def canonical(ring):
    ring = [int(v) for v in ring]
    k = ring.index(min(ring))
    return tuple(ring[k:] + ring[:k])


tile = bunny((24, 24))
for k in (2, 4):
    image = np.tile(tile, (k, k))
    tails, heads = oriented_grid_edges(image, BUNNY_ISO)
    rings, lookups = glue_with_dict(tails, heads)
    contours = marching_squares(image, BUNNY_ISO)
    ids = vertex_edge_ids(contours)
    library = sorted(canonical(r) for r in np.split(ids, contours.offsets[1:-1]))
    print(f"{k} x {k} bunnies: {len(rings)} rings, {len(tails)} edges, {lookups} look-ups")
    assert sorted(canonical(r) for r in rings) == library
    assert lookups == len(tails)
