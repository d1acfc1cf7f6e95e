"""The compiled hit probability of :mod:`pct_perception.paddle_contact` (imported only when
numba is installed; ``kernel: numba`` of the ``paddle_response`` forward model).

:func:`hit_probability` is :meth:`pct_perception.paddle_response.PaddleResponse.hit_probability`
on arrays: the same operations on the same float64 values in the same order (no fast-math,
so no reassociation or fused multiply-adds), hence the same result bit for bit.
:func:`hit_probabilities` does it for many plans in one call (the look-ahead's every plan of a
step). Module-level functions, so numba caches their machine code on disk beside this file.
"""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def hit_probability(weights: np.ndarray, drawn: np.ndarray, setpoints: np.ndarray,
                    seen: float, frames: np.ndarray, chances: np.ndarray, targets: np.ndarray,
                    reach: float, low: float, high: float, step: float, follow: float,
                    floor: float) -> float:  # pragma: no cover (compiled; tested against Python)
    """The summed probability of the paths that come within ``reach`` of a target.

    ``weights``/``drawn``/``setpoints``: the history's states; ``frames[c]`` the per-frame
    inputs of sticky outcome ``c`` (probability ``chances[c]``); ``targets[k]`` the ball's x
    after frame ``k``, NaN where it cannot be met.
    """
    total = 0.0
    for i in range(weights.shape[0]):
        weight, d0, s0 = weights[i], drawn[i], setpoints[i]
        base = seen - d0
        for c in range(frames.shape[0]):
            p = weight * chances[c]
            if p < floor:
                continue
            d, s = d0, s0
            for k in range(frames.shape[1]):
                d, s = d + (s - d) * follow, s + step * frames[c, k]
                target = targets[k]
                if not np.isnan(target):
                    x = base + d
                    if low > x:
                        x = low
                    if high < x:
                        x = high
                    if abs(target - x) <= reach:
                        total += p
                        break
    return total


@numba.njit(cache=True)
def hit_probabilities(weights: np.ndarray, drawn: np.ndarray, setpoints: np.ndarray,
                      seen: float, frames: np.ndarray, chances: np.ndarray,
                      offsets: np.ndarray, targets: np.ndarray, reach: float, low: float,
                      high: float, step: float, follow: float,
                      floor: float) -> np.ndarray:  # pragma: no cover (compiled; tested)
    """:func:`hit_probability` of each plan: plan ``j``'s sticky outcomes are the rows
    ``offsets[j]`` to ``offsets[j + 1]`` of ``frames`` and ``chances``."""
    out = np.empty(offsets.shape[0] - 1)
    for j in range(offsets.shape[0] - 1):
        out[j] = hit_probability(weights, drawn, setpoints, seen, frames[offsets[j]:offsets[j + 1]],
                                 chances[offsets[j]:offsets[j + 1]], targets, reach, low, high,
                                 step, follow, floor)
    return out
