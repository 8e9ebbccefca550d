# Solution: the fraction t along a grid edge, with NaN, iso and infinities decided.
import itertools
import warnings

import numpy as np

from marching_squares.reference.interpolation import edge_fraction


def my_edge_fraction(value_out, value_in, iso):
    """Fraction t from the outside end (at or below iso, or NaN) to the inside end."""
    value_out = np.asarray(value_out, dtype=float)
    value_in = np.asarray(value_in, dtype=float)
    plain = np.isfinite(value_out) & np.isfinite(value_in) & (value_out != iso)
    t = np.empty(np.broadcast(value_out, value_in).shape)
    # The plain formula, only where it is finite (so no warning is raised).
    t[plain] = (iso - value_out[plain]) / (value_in[plain] - value_out[plain])
    special = ~plain
    out, inn = value_out[special], value_in[special]
    fixed = np.full(out.shape, 0.5)  # -inf against +inf
    fixed[(out == -np.inf) & (inn != np.inf)] = 1.0  # the line reaches iso at the end
    fixed[(out > -np.inf) & (inn == np.inf)] = 0.0  # ... or at once
    fixed[np.isnan(out)] = 1.0  # missing: stay on the valid pixel
    fixed[out == iso] = 0.0  # exactly at iso: on that pixel
    t[special] = fixed
    return t


iso = 1.5
outside_values = [-np.inf, -1.0, iso, np.nan]
inside_values = [2.0, np.inf]
pairs = np.array(list(itertools.product(outside_values, inside_values)))
rng = np.random.default_rng(0)
random_out = rng.uniform(-5, iso, 5000)
random_in = rng.uniform(iso, 5, 5000) + 1e-9
value_out = np.concatenate([pairs[:, 0], random_out])
value_in = np.concatenate([pairs[:, 1], random_in])

with warnings.catch_warnings():
    warnings.simplefilter("error")  # any RuntimeWarning fails
    mine = my_edge_fraction(value_out, value_in, iso)

for (v_out, v_in), t in zip(pairs, mine[: len(pairs)], strict=True):
    print(f"outside {v_out:>5}, inside {v_in:>4}: t = {t:g}")
assert np.all(np.isfinite(mine)) and np.all((mine >= 0) & (mine <= 1))
assert np.allclose(mine, edge_fraction(value_out, value_in, iso), rtol=0, atol=1e-12)
