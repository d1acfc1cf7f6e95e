"""Where a lagging, button-driven paddle will be over the next frames, for each choice of press.

Many paddle games (Breakout among them) move the paddle in two stages: each frame a held
button moves a hidden *set-point* a fixed distance, and the drawn paddle closes a fixed share
of its gap to the set-point of the frame before. With sticky actions (the emulator repeats the
previous frame's input with probability ``sticky`` each frame) a change of button takes effect
0, 1, 2, ... frames late. :class:`PaddleResponse` predicts, from the presses made (one per
control step of ``frameskip`` frames) and the paddle positions seen after them, the
distribution of the drawn paddle's path over the next steps for a given plan of presses:

* the sticky delays of the last two changes already made are weighed by how well they
  explain the positions seen (a Gaussian likelihood of each step's motion);
* every change in the plan takes each delay with its probability (combinations below
  ``min_probability`` are dropped);
* the drawn position is held between ``low`` and ``high`` (the walls).

It predicts only: which plan to carry out is the business of whoever asks (in pctagent, the
hierarchy, through signals a perceiver derives from these predictions).
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

Path = tuple[list[float], float]
"""The drawn position after each frame of a plan, and that path's probability."""


@dataclass(frozen=True)
class History:
    """The paddle now, from :meth:`PaddleResponse.states`: ``states`` are (weight, drawn,
    set-point), both relative to the model's start at 0; ``seen`` is the position seen now
    and ``last`` the last press made (None before any)."""

    states: list[tuple[float, float, float]]
    seen: float
    last: int | None


@dataclass(frozen=True)
class PaddleResponse:
    """The two-stage paddle model: ``step_px`` per frame of set-point, ``follow`` of the gap."""

    step_px: float
    """Set-point motion per frame of a held button (px; + for a press of +1)."""
    follow: float = 0.5
    """Share of its gap to the previous frame's set-point that the drawn paddle closes a frame."""
    frameskip: int = 4
    sticky: float = 0.25
    """Probability that a frame repeats the previous frame's input."""
    max_delay: int = 4
    """Longest sticky delay of a change considered (frames)."""
    motion_sigma: float = 1.5
    """px: spread of a step's seen motion around the model's, for weighing past delays."""
    min_probability: float = 1e-4

    def __post_init__(self) -> None:
        if not 0.0 < self.follow <= 1.0:
            raise ValueError(f"follow must be in (0, 1], got {self.follow}")
        if self.frameskip < 1:
            raise ValueError(f"frameskip must be at least 1, got {self.frameskip}")
        if not 0.0 <= self.sticky < 1.0:
            raise ValueError(f"sticky must be in [0, 1), got {self.sticky}")
        if self.max_delay < 0 or self.motion_sigma <= 0:
            raise ValueError("need max_delay >= 0 and motion_sigma > 0")

    def delays(self) -> list[tuple[int, float]]:
        """(frames a change takes effect late, its probability), summing to 1."""
        p = self.sticky
        out = [(k, (1.0 - p) * p ** k) for k in range(self.max_delay)]
        out.append((self.max_delay, p ** self.max_delay))
        return [(k, q) for k, q in out if q > 0.0]

    def inputs(self, presses: Sequence[int], delays: Sequence[int],
               before: int = 0) -> list[int]:
        """Per-frame inputs of step presses (-1, 0, +1), each change ``delays[i]`` frames late;
        ``before`` is the press of the step before the first one."""
        fs = self.frameskip
        frames: list[int] = []
        previous, change = before, 0
        for press in presses:
            if press != previous:
                late = min(delays[change] if change < len(delays) else 0, fs)
                change += 1
                frames += [previous] * late + [press] * (fs - late)
            else:
                frames += [press] * fs
            previous = press
        return frames

    def drawn(self, frames: Sequence[int]) -> list[float]:
        """Drawn positions after each frame, from a paddle at rest at 0."""
        return self._run(frames)[0]

    def _run(self, frames: Sequence[int]) -> tuple[list[float], float]:
        """Drawn positions after each frame from rest at 0, and the set-point at the end."""
        d = s = 0.0
        out = []
        step, follow = self.step_px, self.follow
        for u in frames:
            d, s = d + (s - d) * follow, s + step * u
            out.append(d)
        return out, s

    def paths(self, done: Sequence[int], seen: Sequence[float], plan: Sequence[int],
              low: float = -math.inf, high: float = math.inf) -> list[Path]:
        """The drawn paddle's paths over ``plan``'s frames, with their probabilities.

        ``done``: the presses made, oldest first (-1, 0, +1 each step); ``seen``: the drawn
        position before the first of them and after each (``len(done) + 1`` values; the last
        is now). Probabilities sum to 1 (up to the dropped combinations). The same as
        :meth:`paths_from` on :meth:`states`, which lets several plans share the history.
        """
        return self.paths_from(self.states(done, seen), plan, low, high)

    def states(self, done: Sequence[int], seen: Sequence[float]) -> History:
        """The paddle now, for each sticky explanation of the presses made, weighed by how
        well it explains the positions seen (weights sum to 1; those below
        ``min_probability`` are dropped)."""
        if len(seen) != len(done) + 1:
            raise ValueError(f"need one position more than presses: {len(seen)} for {len(done)}")
        done = list(done)
        made = sum(1 for a, b in zip(done, done[1:]) if a != b)
        weighed = []
        for combo in itertools.product(self.delays(), repeat=min(2, made)):
            delays = [0] * (made - len(combo)) + [k for k, _ in combo]
            prior = math.prod(q for _, q in combo)
            path, set_point = self._run(self.inputs(done, delays, done[0] if done else 0))
            weighed.append((prior * self._likelihood(path, seen),
                            (path[-1] if path else 0.0, set_point)))
        total = sum(w for w, _ in weighed) or 1.0
        kept = [(w / total, d, s) for w, (d, s) in weighed if w / total >= self.min_probability]
        return History(kept, float(seen[-1]), done[-1] if done else None)

    def paths_from(self, history: History, plan: Sequence[int], low: float = -math.inf,
                   high: float = math.inf) -> list[Path]:
        """:meth:`paths` for a history from :meth:`states`."""
        plan = tuple(plan)
        if not plan:
            return []
        step, follow = self.step_px, self.follow
        out: list[Path] = []
        for weight, d0, s0 in history.states:
            base = history.seen - d0
            for frames, q in self._plan_inputs(plan, history.last, self.frameskip * len(plan)):
                p = weight * q
                if p < self.min_probability:
                    continue
                d, s, xs = d0, s0, []
                for u in frames:
                    d, s = d + (s - d) * follow, s + step * u
                    xs.append(min(max(base + d, low), high))
                out.append((xs, p))
        return out

    def hit_probability(self, history: History, plan: Sequence[int],
                        targets: Sequence[float | None], reach: float,
                        low: float = -math.inf, high: float = math.inf) -> float:
        """The chance that, over ``plan``, the drawn paddle is within ``reach`` of
        ``targets[k]`` after some frame k whose target is not None (e.g. the ball's x in the
        frames in which it can be met): the probabilities of the paths of :meth:`paths_from`
        that do, summed in the same order. Each path is followed only until it hits or its
        last target frame."""
        plan = tuple(plan)
        counted = [k for k, t in enumerate(targets) if t is not None]
        if not plan or not counted:
            return 0.0
        end = min(counted[-1] + 1, self.frameskip * len(plan))
        step, follow, floor = self.step_px, self.follow, self.min_probability
        combos = self._plan_inputs(plan, history.last, end)
        total = 0.0
        for weight, d0, s0 in history.states:
            base = history.seen - d0
            for frames, q in combos:
                p = weight * q
                if p < floor:
                    continue
                d, s = d0, s0
                for k, u in enumerate(frames):
                    d, s = d + (s - d) * follow, s + step * u
                    target = targets[k]
                    if target is not None and abs(target - min(max(base + d, low), high)) <= reach:
                        total += p
                        break
        return total

    @functools.lru_cache(maxsize=16384)  # noqa: B019 (the model is frozen and hashable)
    def _plan_inputs(self, plan: tuple[int, ...], last: int | None,
                     end: int) -> tuple[tuple[list[int], float], ...]:
        """Each sticky outcome of a plan's changes (``last``: the press before it, None for
        none) that can matter: its first ``end`` per-frame inputs and its probability. A pure
        function of the model and the plan, so kept (for every ``end`` of a four-step plan:
        81 plans x 4 presses before x 16 ends)."""
        return tuple((inputs[:end], q) for inputs, q in self._plan_outcomes(plan, last))

    @functools.lru_cache(maxsize=1024)  # noqa: B019 (the model is frozen and hashable)
    def _plan_outcomes(self, plan: tuple[int, ...],
                       last: int | None) -> tuple[tuple[list[int], float], ...]:
        """:meth:`_plan_inputs` over the plan's every frame.

        An outcome less likely than ``min_probability`` is left out: every use weighs it by a
        history state's weight (at most 1) and drops it below that floor, so leaving it out
        changes no number. A change of four-step plans has up to 5**4 sticky outcomes, of
        which a few dozen are above the floor."""
        before = plan[0] if last is None else last
        full = (before, *plan)
        changes = sum(1 for a, b in zip(full, full[1:]) if a != b)
        floor = self.min_probability
        outcomes = []
        for combo in itertools.product(self.delays(), repeat=changes):
            q = math.prod(q for _, q in combo)
            if q >= floor:
                outcomes.append((self.inputs(plan, [k for k, _ in combo], before), q))
        return tuple(outcomes)

    def _likelihood(self, path: Sequence[float], seen: Sequence[float]) -> float:
        """How well a modelled path explains the last two steps' seen motion."""
        fs, n = self.frameskip, len(seen) - 1
        like = 1.0
        for j in range(1, min(3, n + 1)):
            end = fs * (n - j + 1) - 1
            start = end - fs
            model = path[end] - (path[start] if start >= 0 else 0.0)
            real = seen[n - j + 1] - seen[n - j]
            like *= math.exp(-((model - real) ** 2) / (2.0 * self.motion_sigma ** 2))
        return like
