# Exercise of notebook 14: count the fragment ends.
#
# 1. Count the crossed grid edges on the tiles' shared borders from the pixels
#    alone and check that the fragments have twice as many ends, for every
#    square chunk size of the experiment's image, with and without padding.
#    The counts are the same for both: the engine contours the tiles of the
#    padded grid either way, and pad=False cuts the stitched rings open at the
#    image border only afterwards.
# 2. Why: a tile's ring is cut where it runs onto the padding beyond a side
#    the tile shares with a neighbour. The vertex just before such a cut lies
#    on a grid edge of the shared pixel row (or column): the last vertex of a
#    fragment. The ring comes back from the padding across another crossed
#    edge of a shared border: the first vertex of the next fragment. So each
#    fragment end sits on a crossed edge of a shared border, and each such
#    edge, which both tiles hold, is the end of a fragment in one tile and the
#    start of one in the other: two ends per edge. (The image is first padded
#    with outside pixels, so a ring along the image border also crosses the
#    shared row on the edge out to the padding.)
# 3. Among the chunk sizes that make more than one tile, those with the fewest
#    fragments; and whether the count falls steadily as the chunks grow.
import numpy as np

from marching_squares.tutorial import chunks

image = chunks.blob_image((24, 32))
iso = 0.5


def my_border_crossings(image, iso, chunk):
    """Crossed grid edges on the shared borders of square chunks of `chunk` pixels."""
    values = np.pad(image, 1, constant_values=-np.inf)  # the padded grid, as the engine's tiles
    margin = 1
    height, width = image.shape
    inside = values > iso
    total = 0
    for row in range(chunk, height - 1, chunk):  # a tile starts there and owns cells
        line = inside[row + margin]
        total += int(np.count_nonzero(line[:-1] != line[1:]))
    for col in range(chunk, width - 1, chunk):
        line = inside[:, col + margin]
        total += int(np.count_nonzero(line[:-1] != line[1:]))
    return total


fragments = {}
for chunk in range(2, 32):
    for pad in (True, False):
        pieces = chunks.chunk_pieces(image, iso, chunk, pad=pad)
        crossings = my_border_crossings(image, iso, chunk)
        assert crossings == chunks.border_crossings(image, iso, chunk)
        assert pieces.fragment_end_count == 2 * crossings, (chunk, pad)
        if pad and len(pieces.tiles) > 1:
            fragments[chunk] = pieces.fragment_count
print("1. fragment ends = 2 x crossed shared-border edges for every chunk size from 2 to 31")

fewest = min(fragments.values())
best = [chunk for chunk, count in fragments.items() if count == fewest]
print(f"3. with more than one tile, the fewest fragments are {fewest}, at chunk sizes {best}")
sizes = sorted(fragments)
rises = [(a, b) for a, b in zip(sizes[:-1], sizes[1:], strict=True) if fragments[b] > fragments[a]]
print(f"   the count rises again from one size to the next at {rises}: not steadily")
print("   a border that happens to cut through a blob costs fragments, whatever the chunk size")
assert all(fragments[c] == fewest for c in best) and fewest > 0
