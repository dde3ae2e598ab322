"""Richardson extrapolation of a metric over three mesh levels (Celik et al. 2008).

Procedure for estimation and reporting of uncertainty due to discretization in CFD
applications, J. Fluids Eng. 130 (2008) 078001: with h1 < h2 < h3 the cell sizes
(here the mesh level factors) and f1, f2, f3 the metric on them, r21 = h2/h1,
r32 = h3/h2, e21 = f2 - f1, e32 = f3 - f2 and s = sign(e32 / e21), the observed order
p solves

    p = (ln|e32 / e21| + q(p)) / ln r21,   q(p) = ln((r21^p - s) / (r32^p - s)),

(q = 0 for a constant ratio; Celik et al. iterate it as a fixed point with |...| about
the numerator, which hides a negative order and does not converge for uneven ratios:
here it is solved by bisection for p in (0, 20], none meaning diverging), the
extrapolated value is
f_ext = (r21^p f1 - f2) / (r21^p - 1), and the fine-grid convergence index
GCI = 1.25 |(f1 - f2) / f1| / (r21^p - 1). The extrapolation is made only for monotone
convergence (e32 / e21 > 0 and p > 0: same sign, differences shrinking as the mesh is
refined); oscillatory (e32 / e21 < 0) and diverging (p <= 0) series are reported without
one.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

MAX_ITERATIONS = 200
TOLERANCE = 1e-13
MAX_ORDER = 20.0  # orders above it are not a mesh convergence: refused


@dataclass(frozen=True)
class Extrapolation:
    """The result for one metric.

    Attributes
    ----------
    convergence : str
        ``monotone``, ``oscillatory``, ``diverging``, ``converged`` (f1 = f2 = f3) or
        ``insufficient`` (a value missing).
    order : float or None
        Observed order p.
    extrapolated : float or None
        f_ext.
    gci : float or None
        Fine-grid convergence index (relative).
    """

    convergence: str
    order: float | None
    extrapolated: float | None
    gci: float | None


def extrapolate(h: Sequence[float], f: Sequence[float | None]) -> Extrapolation:
    """Observed order and extrapolated value from three levels (any order of ``h``).

    Parameters
    ----------
    h : three floats
        Cell-size measures (> 0, distinct).
    f : three floats or None
        The metric on each.

    Returns
    -------
    Extrapolation
    """
    if len(h) != 3 or len(f) != 3:
        raise ValueError(f"Richardson needs three levels, got {len(h)}")
    if any(v is None or not math.isfinite(v) for v in f):
        return Extrapolation("insufficient", None, None, None)
    (h1, f1), (h2, f2), (h3, f3) = sorted(zip(h, f, strict=True))
    if not (0 < h1 < h2 < h3):
        raise ValueError(f"cell sizes must be positive and distinct: {h}")
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 and e32 == 0:
        return Extrapolation("converged", None, f1, 0.0)
    if e21 == 0 or e32 == 0:
        return Extrapolation("oscillatory" if e21 == 0 else "diverging", None, None, None)
    ratio = e32 / e21
    if ratio < 0:
        return Extrapolation("oscillatory", None, None, None)
    p = _observed_order(ratio, h2 / h1, h3 / h2)
    if p is None or p <= 0:  # differences not shrinking as the mesh is refined
        return Extrapolation("diverging", p, None, None)
    r21 = h2 / h1
    factor = r21**p
    extrapolated = (factor * f1 - f2) / (factor - 1.0)
    gci = 1.25 * abs((f1 - f2) / f1) / (factor - 1.0) if f1 != 0 else None
    return Extrapolation("monotone", p, extrapolated, gci)


def _observed_order(ratio: float, r21: float, r32: float) -> float | None:
    """p > 0 with F(p) = r21^p (r32^p - 1) / (r21^p - 1) = e32 / e21; None if there is none.

    F is the fixed point's equation solved for the ratio (F grows with p from
    ln r32 / ln r21 at p -> 0), found by bisection: the fixed-point iteration itself does
    not converge for uneven ratios such as (0.7, 1, 4).
    """

    def excess(p: float) -> float:
        return p * math.log(r21) + math.log((r32**p - 1.0) / (r21**p - 1.0)) - math.log(ratio)

    low, high = 1e-9, MAX_ORDER
    if excess(low) >= 0 or excess(high) <= 0:
        return None
    for _ in range(MAX_ITERATIONS):
        mid = 0.5 * (low + high)
        if excess(mid) > 0:
            high = mid
        else:
            low = mid
        if high - low < TOLERANCE * high:
            break
    return 0.5 * (low + high)
