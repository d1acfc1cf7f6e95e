"""Breakout's look-ahead: the ``paddle_response`` forward model, and the ``catch_chances`` alias.

The Breakout perceiver reports the state ``paddle_ball``
(:class:`pct_perception.paddle_contact.PaddleBallState`: the presses made, the paddle
positions seen, its width, the ball, the field's geometry) and chooses nothing. The forward
model ``paddle_response`` (:data:`FORWARD_MODEL`, registered through the plugin API) gives the
chance that a plan of presses meets the ball; the core's look-ahead (a spec's ``lookahead:``)
scores each candidate press with the best follow-up presses, and a ``choose`` switch picks::

    lookahead:
      catch: {model: paddle_response, candidates: {rest: 0, right: 1, left: -1}, horizon: 2}

``catch_chances: true`` (the 0.3 perception parameter) still works, as an alias of that
look-ahead: the perceiver then also reports ``contact_near``, ``catch_rest``,
``catch_right`` and ``catch_left``, the same numbers the section gives as ``catch.active``,
``catch.rest``, ``catch.right`` and ``catch.left``, computed by the same search
(:class:`pct_core.api.Lookahead`).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from pct_core.api import EnvInfo, ForwardModelEntry, Lookahead
from pct_perception.paddle_contact import PaddleBallState, PaddleContact, press_of
from pct_perception.paddle_response import PaddleResponse

__all__ = ["CATCH_SIGNALS", "FORWARD_MODEL", "CatchChances", "PaddleResponseParams", "press_of"]

STATE = "paddle_ball"
"""The kind of state the Breakout perceiver reports for the model."""
STATES = {STATE: "the paddle's presses made (as the agent reports them) and positions seen, "
          "its width, the ball's centre and velocity, and where the paddle meets the ball "
          "(pct_perception.paddle_contact.PaddleBallState)"}

CATCH_SIGNALS: dict[str, str] = {
    "contact_near": "1 while the descending ball reaches the paddle's rows within catch_steps "
                    "steps (the catch chances are computed), else 0 (needs catch_chances: true; "
                    "the same as a lookahead's <name>.active)",
    "catch_rest": "chance (0..1) that the paddle meets the ball if this step rests (NOOP) and "
                  "the next steps press as well as they can; 0 unless contact_near "
                  "(needs catch_chances: true)",
    "catch_right": "the same, if this step presses RIGHT (needs catch_chances: true)",
    "catch_left": "the same, if this step presses LEFT (needs catch_chances: true)",
}
"""The signals ``catch_chances: true`` adds."""

CANDIDATES = (("rest", 0), ("right", 1), ("left", -1))
"""The alias's candidates, in the order of :data:`CATCH_SIGNALS`."""


class PaddleResponseParams(BaseModel):
    """Parameters of the ``paddle_response`` forward model (defaults: Breakout's, measured)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    step_px: float = Field(5.5, gt=0, description="px the paddle's set-point moves per frame "
                           "of a held button")
    follow: float = Field(0.5, gt=0, le=1, description="share of its gap to the set-point the "
                          "drawn paddle closes each frame")
    sticky: float | None = Field(None, ge=0, lt=1, description="the chance that a frame "
                                 "repeats the previous input; null: the environment's "
                                 "repeat_action_probability (ALE v5: 0.25)")
    max_delay: int = Field(4, ge=0, le=16, description="longest sticky delay of a change "
                           "considered (frames)")
    motion_sigma: float = Field(1.5, gt=0, description="px: spread of a step's seen motion "
                                "around the model's, for weighing past delays")
    min_probability: float = Field(1e-4, ge=0, lt=1, description="paths less likely than "
                                   "this are dropped")
    kernel: Literal["python", "numba"] = Field(
        "python", description="python: plain Python (no extra dependency); numba: the same "
        "hit probabilities, bit for bit, from a compiled kernel (pip install 'pctagent[fast]')")


def paddle_model(step_px: float, follow: float, sticky: float | None, env: EnvInfo | None,
                 frameskip: int, compiled: bool = False, **more: float) -> PaddleContact:
    """The forward model for one environment (``sticky`` None: the environment's)."""
    if sticky is None:
        sticky = env.repeat_action_probability if env is not None else 0.0
    response = PaddleResponse(step_px, follow, frameskip, sticky, **more)  # type: ignore[arg-type]
    return PaddleContact(response, compiled)


def make_forward_model(params: PaddleResponseParams | None, env: EnvInfo) -> PaddleContact:
    """The registered factory of ``paddle_response``."""
    p = params or PaddleResponseParams()
    return paddle_model(p.step_px, p.follow, p.sticky, env, max(1, env.frameskip),
                        p.kernel == "numba", max_delay=p.max_delay, motion_sigma=p.motion_sigma,
                        min_probability=p.min_probability)


FORWARD_MODEL = ForwardModelEntry(
    name="paddle_response",
    summary="the chance (0..1) that a plan of presses meets the ball: a lagging two-stage "
            "paddle under sticky actions against the ball's straight path off the side walls",
    state=STATE,
    factory=make_forward_model,
    params_model=PaddleResponseParams,
)


class CatchChances:
    """``catch_chances: true``: the look-ahead ``catch`` run by the perceiver itself, for the
    specs written before ``lookahead:`` (the same model and the core's same search)."""

    def __init__(self, model: PaddleContact, steps: int) -> None:
        self.model = model
        self.look = Lookahead("catch", model, CANDIDATES, steps, STATE)

    def values(self, state: PaddleBallState) -> list[float]:
        """``[contact_near, catch_rest, catch_right, catch_left]`` for this frame."""
        return self.look.values(state)
