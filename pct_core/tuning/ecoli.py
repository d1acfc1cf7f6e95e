"""Powers' e-coli reorganisation: a random walk that keeps its heading while things improve.

The bacterium E. coli cannot steer; it swims straight and, when its situation
gets worse, tumbles into a random new direction. Powers (Behavior: The Control
of Perception, 1973, ch. 14; Living Control Systems II) took this as the model
of reorganisation, PCT's learning: parameters drift in a straight line through
parameter space while intrinsic error falls, and take a random new direction
when it does not.

Here the walk moves in the normalised search space (every parameter in [0, 1],
logarithmic where its range says ``log``; see :mod:`pct_core.tuning.params`):

- the first trial is the starting point itself (the spec's own values);
- every later trial is ``best + step * direction``, clipped into the unit cube;
- a trial that scores better than the best so far becomes the new position,
  and the direction is kept (the bacterium swims on);
- a trial that scores worse is a tumble: the walk stays where it was and draws
  a new direction, uniformly on the unit sphere;
- a tie (the same mean score: in practice a plateau, such as a hierarchy too
  weak to return a single ball, where every nearby trial scores 0) is not worse:
  the walk moves there and swims on in the same direction, so it crosses a
  plateau in straight lines instead of tumbling on the spot.

Keeping the best point (rather than moving on regardless, as a bacterium does)
is the optimiser's version of the same rule: with fixed episode seeds a trial's
score is exactly repeatable, so the walk never has to move to a worse point to
find out. ``step`` is the length of one move in normalised units (0.2: five
moves cross a range along an axis); it is fixed, as the bacterium's speed is. A direction that would only push against a bound
(the clipped move stays put) is a tumble without a trial. Everything random is
drawn from one generator seeded by ``seed``, so a walk given the same scores
proposes the same points: that is how a study resumes (the walk is replayed
from the scores in its storage).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

DEFAULT_STEP = 0.2
_MAX_WALL_TUMBLES = 1000


class EColiWalk:
    """Ask-and-tell e-coli walk in the unit cube ``[0, 1]^d``."""

    def __init__(self, start: Sequence[float], *, step: float = DEFAULT_STEP, seed: int = 0) -> None:
        if not start:
            raise ValueError("the walk needs at least one dimension")
        if not 0.0 < step <= 1.0:
            raise ValueError(f"step must be in (0, 1], got {step!r}")
        self.step = float(step)
        self.rng = np.random.default_rng(seed)
        self.position = np.clip(np.asarray(start, dtype=float), 0.0, 1.0)
        self.score: float | None = None
        """The score at :attr:`position` (None until the first trial is told)."""
        self.direction = self._random_direction()
        self.tumbles = 0
        self._proposed: np.ndarray | None = None

    def _random_direction(self) -> np.ndarray:
        while True:
            vector = self.rng.standard_normal(self.position.size)
            norm = float(np.linalg.norm(vector))
            if norm > 1e-12:
                return vector / norm

    def _tumble(self) -> None:
        self.direction = self._random_direction()
        self.tumbles += 1

    def ask(self) -> np.ndarray:
        """The next point to try (the same one again until :meth:`tell` is called)."""
        if self._proposed is not None:
            return self._proposed.copy()
        if self.score is None:
            point = self.position.copy()
        else:
            for _ in range(_MAX_WALL_TUMBLES):
                point = np.clip(self.position + self.step * self.direction, 0.0, 1.0)
                if not np.allclose(point, self.position):
                    break
                self._tumble()
        self._proposed = point
        return point.copy()

    def tell(self, score: float) -> bool:
        """Report the proposed point's score (``-inf`` for a failed trial); True if it moved.

        Better or equal: move there and keep the direction; worse: stay and tumble.
        """
        if self._proposed is None:
            raise RuntimeError("tell() without ask()")
        point, self._proposed = self._proposed, None
        if self.score is None:
            self.score = float(score)
            return False
        if score >= self.score and score > -np.inf:
            self.position, self.score = point, float(score)
            return True
        self._tumble()
        return False
