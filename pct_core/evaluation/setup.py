"""Setting an evaluation up from the command line's words: a spec or a game, an agent, a protocol.

Shared by ``pct eval`` and ``pct bench``, so both plan (and check) an
evaluation the same way.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from pct_core.errors import UsageError
from pct_core.evaluation.agents import RANDOM, REORGANISING
from pct_core.evaluation.episode import prepare, versions_of
from pct_core.evaluation.fit import check_fit
from pct_core.evaluation.plan import EvalPlan, is_spec_path, make_plan, make_random_plan
from pct_core.evaluation.protocols import PROTOCOLS
from pct_core.play.reorganise import ReorganisingAgent
from pct_core.plugins.registry import PluginRegistry
from pct_core.spec.load import LoadedSpec, load_spec
from pct_core.spec.section_hash import digest, section_text


def plan_of(source: str, agent: str, protocol: str, *, seed: int | None,
            max_frames: int | None, force: bool, registry: PluginRegistry,
            loaded: LoadedSpec | None = None) -> tuple[EvalPlan, tuple[Any, str]]:
    """The plan of ``pct eval`` (also ``pct bench``) and what its agent kind prepares.

    A hierarchy is checked for the protocol's frameskip unless ``force``; the
    random agent fits every protocol. The spec file is read once, here (or by
    the caller, as ``loaded``); the workers get the plan's data, not the file.
    """
    if agent == RANDOM:
        plan = make_random_plan(source, protocol, seed=seed, max_frames=max_frames,
                                loaded=loaded)
        return plan, prepare(plan, registry)
    if loaded is None and not is_spec_path(source):
        raise UsageError(f"{source}: not a spec file (a game name is enough only for "
                         "--agent random)")
    loaded = loaded if loaded is not None else load_spec(source)
    if not force:
        check_fit(source, loaded.spec.env, PROTOCOLS[protocol])
    plan, checked = make_plan(source, protocol, seed=seed, max_frames=max_frames,
                              registry=registry, loaded=loaded)
    if agent == REORGANISING:
        plan = reorganising_plan(plan, checked)
    return plan, (checked, versions_of(checked, registry))


def reorganising_plan(plan: EvalPlan, checked: Any) -> EvalPlan:
    """``plan`` for the reorganising agent: its section is checked and joins the spec hash
    (it changes how the episodes play), by the keys it sets away from their defaults
    (:mod:`pct_core.spec.section_hash`)."""
    if checked.spec.reorganisation is None:
        raise UsageError(f"{plan.spec_file}: --agent {REORGANISING} needs a reorganisation: "
                         "section (see docs/reorganisation.md)")
    try:
        ReorganisingAgent(checked)
    except ValueError as exc:
        raise UsageError(f"{plan.spec_file}: reorganisation: {exc}") from None
    mixed = digest(plan.spec_hash + section_text(checked.spec.reorganisation))
    return replace(plan, agent=REORGANISING, spec_hash=mixed, section_in_hash=True)


def default_out(plan: EvalPlan) -> Path:
    name = {RANDOM: f"random-{plan.game}",
            REORGANISING: f"{plan.spec_name}-{REORGANISING}"}.get(plan.agent, plan.spec_name)
    return Path(f"pct-eval/{name}-{plan.protocol}-seed{plan.seed}")
