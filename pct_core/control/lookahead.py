"""Look-ahead: the core scores candidate presses with a forward model; the hierarchy picks.

A spec's ``lookahead:`` section names, for each look-ahead, a forward model (registered by a
plugin, :class:`ForwardModel`), the candidates (a name for each press the agent might make
this step) and a horizon of steps. Every step the core asks the model, once, what the
perceiver's reported state means for the coming ``horizon`` steps (its *situation*: ``None``
when no plan can score, e.g. no ball on its way), then scores every candidate: the best score
over the plans that begin with the candidate's press and go on with any ``horizon - 1``
follow-up presses (the candidates' presses, or ``follow``). The scores become signals
``<name>.<candidate>`` (and ``<name>.active``: 1 while there was a situation), which a
``choose`` switch of the YAML picks from. The perceiver reports what is; the model predicts;
the core searches; the YAML chooses.

This module is the search and the per-step evaluation only: pure Python, no emulator and no
plugin machinery (the models come through the plugin API, :mod:`pct_core.api`).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

Plan = tuple[int, ...]
"""One press per step (for a button axis: +1, -1, 0), the first this step."""

ACTIVE = "active"
"""The candidate name reserved for the ``<name>.active`` signal."""


@runtime_checkable
class ForwardModel(Protocol):
    """What a forward model does for the core (see the module doc and docs/plugins.md)."""

    def situation(self, state: Any, horizon: int) -> Any | None:
        """What plans of ``horizon`` steps are scored against this step, from the state the
        perceiver reports; ``None`` when no plan can score (every candidate's signal is 0)."""
        ...

    def score(self, situation: Any, plan: Plan) -> float:
        """The score of ``plan`` (``horizon`` presses, the first this step) in ``situation``:
        higher is better, e.g. the chance that the plan meets a target. A pure function."""
        ...


# Optional, for speed: ``score_plans(situation, plans) -> Sequence[float]``, the score of each
# plan of ``plans`` (the same numbers ``score`` gives, in order). A model that has it is called
# once per step for every plan of every candidate instead of once per plan.


def follow_ups(presses: Sequence[int], horizon: int) -> tuple[Plan, ...]:
    """Every sequence of ``horizon - 1`` presses from ``presses`` (in their order, the last
    varying fastest): what may follow a candidate's first press. ``((),)`` for horizon 1."""
    if horizon < 1:
        raise ValueError(f"horizon must be at least 1, got {horizon}")
    return tuple(itertools.product(tuple(presses), repeat=horizon - 1))


def best_scores(score: Callable[[Any, Plan], float], situation: Any, firsts: Sequence[int],
                follow: Sequence[Plan]) -> list[float]:
    """For each first press, the highest ``score(situation, (first, *rest))`` over ``rest`` in
    ``follow`` (at least one): the value of pressing it now and then as well as possible."""
    return [max(score(situation, (first, *rest)) for rest in follow) for first in firsts]


@dataclass(frozen=True)
class Lookahead:
    """One look-ahead of a spec, ready to run: its model, candidates and search."""

    name: str
    model: ForwardModel
    candidates: tuple[tuple[str, int], ...]
    """(name, first press) of each candidate, in the YAML's order."""
    horizon: int
    state: str
    """The kind of state the model reads from the perceiver (``model_state(state)``)."""
    follow: tuple[Plan, ...] = ()
    """The follow-up presses searched (:func:`follow_ups`); empty: of the candidates' presses."""
    _plans: tuple[tuple[Plan, ...], ...] = field(init=False, repr=False, compare=False)
    """Every candidate's plans, built once: :func:`best_scores` without building tuples."""
    _single: tuple[Plan, ...] | None = field(init=False, repr=False, compare=False)
    """With one plan per candidate (horizon 1): those plans, scored with no max."""
    _flat: tuple[Plan, ...] = field(init=False, repr=False, compare=False)
    """Every candidate's plans, one after the other (for the model's ``score_plans``)."""
    _batch: Callable[[Any, Sequence[Plan]], Sequence[float]] | None = field(
        init=False, repr=False, compare=False)
    """The model's optional ``score_plans``, or None."""

    def __post_init__(self) -> None:
        if not self.follow:
            object.__setattr__(self, "follow",
                               follow_ups([press for _, press in self.candidates], self.horizon))
        plans = tuple(tuple((first, *rest) for rest in self.follow) for _, first in self.candidates)
        object.__setattr__(self, "_plans", plans)
        object.__setattr__(self, "_single", tuple(p[0] for p in plans)
                           if all(len(p) == 1 for p in plans) else None)
        object.__setattr__(self, "_flat", tuple(plan for group in plans for plan in group))
        batch = getattr(self.model, "score_plans", None)
        object.__setattr__(self, "_batch", batch if callable(batch) else None)

    @property
    def signal_names(self) -> tuple[str, ...]:
        """``<name>.active``, then ``<name>.<candidate>`` for each candidate, in order."""
        return (signal_name(self.name, ACTIVE),
                *(signal_name(self.name, candidate) for candidate, _ in self.candidates))

    def values(self, state: Any) -> list[float]:
        """This step's signals (as :attr:`signal_names`) for the perceiver's ``state``."""
        model = self.model
        situation = model.situation(state, self.horizon)
        if situation is None:
            return [0.0] * (len(self.candidates) + 1)
        batch = self._batch
        if batch is not None:  # one call for every plan, then the same max per candidate
            scores = batch(situation, self._flat)
            if self._single is not None:
                return [1.0, *scores]
            values, start = [1.0], 0
            for plans in self._plans:
                values.append(max(scores[start:start + len(plans)]))
                start += len(plans)
            return values
        score = model.score
        single = self._single
        if single is not None:
            return [1.0, *[score(situation, plan) for plan in single]]
        return [1.0, *[max(score(situation, plan) for plan in plans)  # as best_scores does
                       for plans in self._plans]]


def signal_name(lookahead: str, candidate: str) -> str:
    """The signal of one candidate (or ``active``) of a look-ahead: ``catch.rest``."""
    return f"{lookahead}.{candidate}"
