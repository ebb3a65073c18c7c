"""Look-up-table values at grid points (README "lut-export", bench-operator.md section 2).

A table is a function of the index per direction: the samples of the duty cycle that move the
rod toward +u give force_pos (the force itself resists), those toward -u give force_neg (minus
the force); samples at rest belong to neither. The grid runs over the range both directions
cover; a grid point's value is the linear interpolation of its direction's two neighbouring
samples (the duty cycle is sampled finely: 25 um at 1 kHz and 180 deg/s). Where that value is
negative the model asks the passive generator to assist: the table says 0 and flags it. The
set-point is force / A_load, clamped and flagged above the bench's limit (model.md section 7).
"""
import bisect
from dataclasses import dataclass

from catalogs import PA_PER_BAR


@dataclass
class Branch:
    """One direction's samples, sorted by the index x: x_j and a function giving F_j."""
    x: list
    value: object   # value(j) -> (resisting force, its error scale)


def branches(xs, u_dots, value):
    """Splits samples by the direction of the rod; value(i, sign) gives sample i's resisting
    force (sign = +1 toward +u, -1 toward -u) and its error scale."""
    out = {}
    for sign in (1, -1):
        idx = [i for i, v in enumerate(u_dots) if v * sign > 0]
        idx.sort(key=lambda i: xs[i])
        out[sign] = Branch(x=[xs[i] for i in idx],
                           value=(lambda idx, sign: lambda j: value(idx[j], sign))(idx, sign))
    return out


def grid_range(br):
    return max(br[1].x[0], br[-1].x[0]), min(br[1].x[-1], br[-1].x[-1])


def interpolate(branch, x):
    """(value, error scale, slope) of the branch at x, linear between its neighbouring samples."""
    j = bisect.bisect_right(branch.x, x) - 1
    j = min(max(j, 0), len(branch.x) - 2)
    x0, x1 = branch.x[j], branch.x[j + 1]
    f0, s0 = branch.value(j)
    f1, s1 = branch.value(j + 1)
    w = (x - x0) / (x1 - x0)
    return f0 + w * (f1 - f0), max(s0, s1), (f1 - f0) / (x1 - x0)


def table_row(br, x, bench):
    """The table's columns at x: dict name -> (value, error scale, slope per index unit)."""
    out = {}
    for sign, force_col, p_col, passive_col, limited_col in (
            (1, "force_pos_N", "p_A_bar", "passive_pos", "limited_A"),
            (-1, "force_neg_N", "p_B_bar", "passive_neg", "limited_B")):
        f, scale, slope = interpolate(br[sign], x)
        force = max(0.0, f)
        bar = force / bench.load_area / PA_PER_BAR
        limit = bench.pressure_limit / PA_PER_BAR
        out[force_col] = (force, scale, slope)
        out[p_col] = (min(bar, limit), scale / bench.load_area / PA_PER_BAR,
                      slope / bench.load_area / PA_PER_BAR)
        out[passive_col] = (1 if f < 0 else 0, None, None)
        out[limited_col] = (1 if bar > limit else 0, None, None)
    return out
