"""Mode figures measured from a sampled time response, to set beside the linearised modes
(`b747sim linearize` prints ω_n, ζ and τ; docs/aircraft-model.md, "Open-loop responses").

    peak_period_s(t, y, t_from, t_to)            period from the spacing of the extrema
    identified_poles(t, y, t_from, t_to, order)  continuous-time poles fitted to the response
    pairs_and_roots(poles)                       those poles as (ω_n, ζ) pairs and real time constants
    damped_period_s(wn, zeta)                    2π/ω_d of a linearised pair

Numpy only; works on any 1-D signal (the log's /plant datasets).
"""
import math

import numpy as np


def damped_period_s(wn_radps, zeta):
    """2π/ω_d of the pair ω_n, ζ (ω_d = ω_n √(1 − ζ²))."""
    return 2.0 * math.pi / (wn_radps * math.sqrt(1.0 - zeta * zeta))


def extrema(t, y):
    """Interior extrema of y (sign changes of the first difference), each refined by the
    parabola through the sample and its two neighbours: (times, values)."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    dy = np.diff(y)
    turns = np.nonzero(np.sign(dy[:-1]) * np.sign(dy[1:]) < 0)[0] + 1
    y0, y1, y2 = y[turns - 1], y[turns], y[turns + 1]
    curvature = y0 - 2.0 * y1 + y2
    shift = np.divide(0.5 * (y0 - y2), curvature, out=np.zeros_like(y1), where=curvature != 0)
    return t[turns] + shift * (t[turns + 1] - t[turns]), y1 - 0.25 * (y0 - y2) * shift


def peak_period_s(t, y, t_from, t_to):
    """The period of the oscillation of y within [t_from, t_to]: the mean time from each
    extremum to the next one of the same kind (peak to peak, trough to trough). Same-kind
    spacing is not shifted by a slow trend under the oscillation, which moves peaks one way
    and troughs the other."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    window = (t >= t_from) & (t <= t_to)
    times, _ = extrema(t[window], y[window])
    if len(times) < 3:
        raise ValueError(f"fewer than three extrema between {t_from} s and {t_to} s: no period to measure")
    return float(np.mean(times[2:] - times[:-2]))


def identified_poles(t, y, t_from, t_to, order, step_s=0.1):
    """Continuous-time poles of the response of y within [t_from, t_to], by Prony's method:
    resampled every step_s, y_k = a_1 y_(k−1) + … + a_n y_(k−n) + c is fitted by linear least
    squares (c absorbs a held input), and each root z of z^n − a_1 z^(n−1) − … − a_n is the
    pole ln(z)/step_s. Exact for a linear system of order n after its input has stopped
    changing; the response must start after the input's last change."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    stride = max(1, int(round(step_s / (t[1] - t[0]))))
    samples = y[(t >= t_from) & (t <= t_to)][::stride]
    rows = len(samples) - order
    if rows < 2 * order + 1:
        raise ValueError(f"too few samples between {t_from} s and {t_to} s for {order} poles")
    lagged = [samples[order - i:order - i + rows] for i in range(1, order + 1)]
    fit, *_ = np.linalg.lstsq(np.column_stack(lagged + [np.ones(rows)]), samples[order:], rcond=None)
    roots = np.roots(np.concatenate([[1.0], -fit[:order]])).astype(complex)
    return np.log(roots) / (stride * (t[1] - t[0]))


def pairs_and_roots(poles):
    """Oscillatory pairs as (ω_n, ζ) sorted by ω_n, and real poles as time constants −1/λ
    sorted fastest first (negative: divergent)."""
    pairs = sorted((abs(p), -p.real / abs(p)) for p in poles if p.imag > 1e-9)
    roots = sorted((-1.0 / p.real for p in poles if abs(p.imag) <= 1e-9 and p.real != 0), key=abs)
    return pairs, roots
