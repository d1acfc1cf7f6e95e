"""Which section a results directory holds (pct_core.spec.section_hash): `pct reorganise`'s
run directory and `pct eval --agent reorganising`'s results directory.

- the recorded hash counts only the keys set away from their defaults: a key written at its
  default is the same run as one left out, so a release that adds a key with a default does
  not make earlier directories foreign;
- a directory recorded the earlier way (every key, defaults included) is recognised when the
  keys added since hold their defaults, and continues; a different section is still refused
  in one line;
- the real emulator: a finished run recorded the earlier way runs again as "nothing to play",
  and its run.json is then written the new way;
- a reorganising evaluation recorded the earlier way is the same evaluation, another
  section's is refused in one line.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from support import HIERARCHIES, one_line_error, pct_inprocess

from pct_core.errors import UsageError
from pct_core.evaluation.agents import REORGANISING
from pct_core.evaluation.plan import spec_hash
from pct_core.evaluation.setup import plan_of
from pct_core.evaluation.store import check_same_evaluation
from pct_core.plugins.registry import load_plugins
from pct_core.reorganisation.session import RUN_FILE
from pct_core.spec.model import ReorganisationSpec
from pct_core.spec.section_hash import digest, matches_legacy, section_hash

SECTION = {"units": ["distance", "press"], "parameters": {"gain": {"low": 0.005, "high": 20.0}},
           "rate": 0.2, "seed": 3, "gate": {"signal": "steps_to_landing", "below": 1.5}}


def _section(**extra: object) -> ReorganisationSpec:
    return ReorganisationSpec.model_validate({**SECTION, **extra})


def _as_released_without(section: ReorganisationSpec, *paths: tuple[str, ...],
                         prefix: str = "") -> str:
    """The old-form hash a release that did not yet have the keys ``paths`` recorded."""
    data = section.model_dump(mode="json", exclude_none=True)
    for path in paths:
        node = data
        for key in path[:-1]:
            node = node[key]
        del node[path[-1]]
    return digest(prefix + json.dumps(data, sort_keys=True))


def test_a_key_written_at_its_default_is_the_same_section():
    assert section_hash(_section(tumble="rises", walk="play")) == section_hash(_section())
    assert section_hash(_section(tumble="unless_falls")) != section_hash(_section())
    assert section_hash(_section(rate=0.3)) != section_hash(_section())


def test_an_earlier_release_s_hash_is_recognised_when_the_new_keys_hold_their_defaults():
    section = _section()
    assert matches_legacy(section, _as_released_without(section))  # by the last release
    # a release before walk and the gate's outside existed
    assert matches_legacy(section, _as_released_without(section, ("walk",),
                                                        ("gate", "outside")))
    # a section that set one of those keys away from its default is another section
    walking = _section(walk="episodes")
    assert not matches_legacy(walking, _as_released_without(section, ("walk",)))
    assert not matches_legacy(_section(rate=0.3), _as_released_without(section))
    assert not matches_legacy(section, None) and not matches_legacy(section, ["a", "list"])


FRAMES = 800
REORG = ("\nreorganisation:\n  units: [distance, press]\n"
         "  parameters: {gain: {low: 0.005, high: 20.0}}\n  rate: 0.2\n  seed: 3\n"
         "  gate: {signal: steps_to_landing, below: 1.5}\n")


@pytest.mark.slow(seconds=4)
def test_a_finished_run_recorded_the_earlier_way_runs_again_and_is_rewritten(tmp_path):
    spec = tmp_path / "breakout-reorg.yaml"
    spec.write_text((HIERARCHIES / "breakout.yaml").read_text(encoding="utf-8") + REORG,
                    encoding="utf-8")
    out = tmp_path / "run"
    command = ("reorganise", str(spec), "--protocol", "paper", "--episodes", "1", "--seed",
               "1000", "--max-frames", str(FRAMES), "--out", str(out))
    assert pct_inprocess(*command, timeout=300).returncode == 0
    run = json.loads((out / RUN_FILE).read_text(encoding="utf-8"))
    section = _section()  # the section REORG writes
    # as an earlier release wrote it: the old key, without walk (added since)
    identity = {k: v for k, v in run["identity"].items() if k != "reorganisation_section"}
    identity["reorganisation"] = _as_released_without(section, ("walk",))
    (out / RUN_FILE).write_text(json.dumps({**run, "identity": identity}), encoding="utf-8")
    again = pct_inprocess(*command, timeout=300)
    assert again.returncode == 0 and "nothing to play" in again.stdout, again.stderr
    rewritten = json.loads((out / RUN_FILE).read_text(encoding="utf-8"))["identity"]
    assert rewritten == run["identity"]  # the new form, as a run of today writes it
    # recorded the earlier way for another section: refused in one line, nothing lost
    identity["reorganisation"] = _as_released_without(_section(rate=0.3), ("walk",))
    (out / RUN_FILE).write_text(json.dumps({**run, "identity": identity}), encoding="utf-8")
    refused = pct_inprocess(*command, timeout=300)
    assert "holds another reorganisation run" in one_line_error(refused)
    assert json.loads((out / RUN_FILE).read_text(encoding="utf-8"))["identity"] == identity


def test_a_reorganising_evaluation_recorded_the_earlier_way_is_the_same_evaluation(tmp_path):
    registry = load_plugins()
    spec = tmp_path / "breakout-reorg.yaml"
    spec.write_text((HIERARCHIES / "breakout.yaml").read_text(encoding="utf-8") + REORG,
                    encoding="utf-8")
    plan, _ = plan_of(str(spec), REORGANISING, "paper", seed=0, max_frames=FRAMES, force=False,
                      registry=registry)
    assert plan.section_in_hash
    base = spec_hash(plan.spec_data)  # the spec without the section
    earlier = dict(plan.identity(), spec_hash=_as_released_without(
        _section(), ("walk",), ("gate", "outside"), prefix=base))
    check_same_evaluation(tmp_path, earlier, plan)  # the same evaluation: no error
    other = dict(earlier, spec_hash=_as_released_without(_section(rate=0.3), ("walk",),
                                                         prefix=base))
    with pytest.raises(UsageError, match="holds another evaluation"):
        check_same_evaluation(tmp_path, other, plan)
    hierarchy, _ = plan_of(str(spec), "hierarchy", "paper", seed=0, max_frames=FRAMES,
                           force=False, registry=registry)
    assert not hierarchy.is_earlier_hash(earlier["spec_hash"])  # the section is not its
