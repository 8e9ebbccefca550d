"""Notebook 03, exercise: case 15 - k is case k with every edge reversed."""

from marching_squares.case_table import SADDLE_CASES, SIDE_NAMES, case_edges


def reversed_edges(edges):
    return {(end, start) for start, end in edges}


for case in range(16):
    for joined in (False, True):
        # Flipping inside and outside turns joined saddles into separate ones:
        # the band that joined the inside corners now separates the outside ones.
        other_joined = (not joined) if case in SADDLE_CASES else joined
        complement = set(case_edges(15 - case, other_joined))
        assert reversed_edges(case_edges(case, joined)) == complement, (case, joined)

for joined in (False, True):
    words = [f"{SIDE_NAMES[a]} -> {SIDE_NAMES[b]}" for a, b in case_edges(5, joined)]
    label, other = ("joined", "separate") if joined else ("separate", "joined")
    print(f"case 5 {label}: {words}; reversed, that is case 10 {other}")
print("for all 16 cases, reversing the edges of case k gives case 15 - k")
