"""The control graph: fan-in references, the perceptual hierarchy, step order, registry functions."""

from pathlib import Path

import pytest
from core.fixtures import PROVIDER, checked, hierarchy

from pct_core.binding.check import check_spec
from pct_core.control.functions import (
    TRANSFORMS,
    EColi,
    FunctionParams,
    Latch,
    OutputFunctionEntry,
    Choose,
    Cycle,
    Selector,
    builtin_functions,
)
from pct_core.control.units import Proportional
from pct_core.observe.graph import actuator_lines
from pct_core.plugins.registry import PluginInfo, PluginRegistry
from pct_core.spec.load import load_spec
from pct_core.spec.model import TransformName

ACTUATOR = "actuator: {input: low, positive: RIGHT, negative: LEFT, launch: {enabled: false}}\n"


# --- fan-in references and levels ------------------------------------------------

FAN_IN = """
units:
  a: {perception: a, reference: 10}
  b: {perception: b, reference: 1, gain: 2}
  low:
    perception: a
    reference: {units: {a: 0.5, b: -1}, signals: {b: 2}, value: 3}
""" + ACTUATOR


def test_fan_in_reference_is_the_weighted_sum_of_this_steps_outputs(tmp_path):
    h = hierarchy(tmp_path, FAN_IN)
    h.step({"a": 4.0, "b": 0.5})
    a, b, low = h.units["a"].output, h.units["b"].output, h.units["low"].reference
    assert (a, b) == (6.0, 1.0)
    assert low == 0.5 * 6.0 - 1.0 * 1.0 + 2 * 0.5 + 3


def test_fan_in_level_is_one_more_than_the_highest_source(tmp_path):
    spec = checked(tmp_path, FAN_IN.replace("b: {perception: b, reference: 1",
                                            "b: {perception: b, reference: {unit: a}"))
    assert spec.levels == {"a": 1, "b": 2, "low": 3}
    assert spec.order == ("a", "b", "low")
    spec = checked(tmp_path, FAN_IN)
    assert spec.levels == {"a": 1, "b": 1, "low": 2}  # two units on level 1


def test_scale_and_offset_apply_to_the_whole_sum(tmp_path):
    h = hierarchy(tmp_path, FAN_IN.replace("value: 3}", "value: 3, scale: 2, offset: -1}"))
    h.step({"a": 4.0, "b": 0.5})
    assert h.units["low"].reference == (3.0 - 1.0 + 1.0 + 3) * 2 - 1


def test_short_forms_keep_their_meaning(tmp_path):
    spec = load_spec(_write(tmp_path, FAN_IN)).spec
    assert not spec.units["a"].reference.is_sum
    assert spec.units["low"].reference.unit_weights() == {"a": 0.5, "b": -1}


# --- the perceptual hierarchy and the order of one step ----------------------------

PERCEPTUAL = """
units:
  top:
    perception: {units: {low: 1.0, mid: -2.0}, bias: 1}
    reference: 0
  mid: {perception: {units: {low: 3.0}}, reference: {unit: top}}
  low: {perception: a, reference: {unit: mid}}
""" + ACTUATOR


def test_perceptions_are_computed_bottom_up_before_any_comparator(tmp_path):
    spec = checked(tmp_path, PERCEPTUAL)
    assert spec.perception_order == ("low", "mid", "top")
    assert spec.order == ("top", "mid", "low")
    h = hierarchy(tmp_path, PERCEPTUAL)
    h.step({"a": 2.0, "b": 0.0})
    u = h.units
    assert (u["low"].perception, u["mid"].perception) == (2.0, 6.0)
    assert u["top"].perception == 2.0 - 12.0 + 1
    assert u["top"].output == 0 - u["top"].perception  # then control top-down, same step
    assert u["mid"].reference == u["top"].output
    assert u["low"].reference == u["mid"].output == u["mid"].reference - 6.0


def test_transforms_apply_to_unit_perceptions_too(tmp_path):
    h = hierarchy(tmp_path, PERCEPTUAL.replace("bias: 1}", "bias: 1, transform: abs}"))
    h.step({"a": 2.0, "b": 0.0})
    assert h.units["top"].perception == 9.0


def test_a_unit_can_perceive_a_higher_units_perception_but_not_form_a_loop(tmp_path):
    body = PERCEPTUAL.replace("low: {perception: a,", "low: {perception: {units: {top: 1}},")
    with pytest.raises(Exception, match="perceptions form a cycle"):
        checked(tmp_path, body)


def test_fused_and_two_pass_orders_give_the_same_numbers(tmp_path):
    """Without unit perceptions the hierarchy runs one fused pass; the two-pass order agrees."""
    body = """
units:
  top: {perception: a, reference: 10, gain: 0.5}
  mid: {perception: {signals: {a: 1.0, b: -1.0}}, reference: {unit: top}, gain: 2.0}
  low: {perception: b, reference: {unit: mid}, output: {function: integrator}}
""" + ACTUATOR
    fused = hierarchy(tmp_path, body)
    # the same perceptions through a unit's perception (weight 1): forces two passes
    two = hierarchy(tmp_path, body.replace("low: {perception: b,",
                                           "low: {perception: {units: {copy: 1}},")
                    .replace("actuator:", "  copy: {perception: b}\nactuator:"))
    assert fused._perceive == [] and two._perceive
    for a, b in ((4.0, 1.0), (3.0, -2.0), (0.5, 0.25)):
        fused.step({"a": a, "b": b})
        two.step({"a": a, "b": b})
        for name in ("top", "mid", "low"):
            f, t = fused.units[name], two.units[name]
            assert (f.reference, f.perception, f.error, f.output) == \
                (t.reference, t.perception, t.error, t.output)


# --- functions from the registry ----------------------------------------------------

def test_latch_takes_a_new_sample_only_when_the_trigger_rises():
    trigger = {"v": 0.0}
    f = Latch(lambda: trigger["v"], threshold=0.5, initial=-1.0, low=-5.0, high=5.0)
    got = []
    for drive, t in ((3.0, 0.0), (4.0, 1.0), (7.0, 1.0), (2.0, 0.0), (9.0, 0.9), (1.0, 0.2)):
        trigger["v"] = t
        got.append(f(drive))
    assert got == [-1.0, 4.0, 4.0, 4.0, 5.0, 5.0]  # 9 is clipped to the limit
    f.reset()
    trigger["v"] = 1.0
    assert f(2.0) == 2.0  # high on the first step counts as a rise


def test_latch_can_sample_another_source_and_release_when_the_trigger_falls():
    trigger, other = {"v": 0.0}, {"v": 2.0}
    f = Latch(lambda: trigger["v"], threshold=0.5, initial=0.0, sample=lambda: other["v"],
              release=True)
    got = []
    for t, o in ((0.0, 2.0), (1.0, 3.0), (1.0, 8.0), (0.0, 8.0), (1.0, -4.0)):
        trigger["v"], other["v"] = t, o
        got.append(f(100.0))  # the drive is not what is sampled
    assert got == [0.0, 3.0, 3.0, 0.0, -4.0]


def test_cycle_steps_through_its_values_once_per_period():
    f = Cycle(period=600.0, values=[1.0, -1.0])
    assert [f(d) for d in (0.0, 599.0, 600.0, 1199.0, 1200.0)] == [1.0, 1.0, -1.0, -1.0, 1.0]
    assert f(-1.0) == -1.0  # floor(-1/600) = -1: the last value
    g = Cycle(period=1.0, values=[0.0, 3.0, -3.0])
    assert [g(d) for d in (0.0, 1.0, 2.0, 3.0, 4.5)] == [0.0, 3.0, -3.0, 0.0, 3.0]


def test_choose_takes_the_best_score_above_the_minimum_and_keeps_a_working_plan():
    scores, gate, hold = [0.0, 0.0, 0.0], {"v": 1.0}, {"v": 0.0}
    f = Choose([lambda i=i: scores[i] for i in range(3)], minimum=1.0, default=0,
               enable=lambda: gate["v"], keep_while=lambda: hold["v"], keep_above=1.0)
    def step(s, enable=1.0, keep=0.0):
        scores[:], gate["v"], hold["v"] = s, enable, keep
        return f(123.0)
    assert step([0.0, 0.5, 0.2]) == 0.0  # the best other option is below the minimum
    assert step([0.0, 2.0, 2.0]) == 1.0  # a tie: the lowest index
    assert step([0.0, 1.0, 5.0]) == 1.0  # option 1 still scores >= keep_above: kept
    assert step([0.0, 0.5, 5.0]) == 2.0  # it no longer does: the best
    assert step([0.0, 9.0, -1.0], keep=1.0) == 2.0  # keep_while high: kept whatever its score
    assert step([0.0, 9.0, 0.0], enable=0.0) == 0.0  # disabled: the default, and forgotten
    assert step([3.0, 2.0, 0.0], keep=1.0) == 0.0  # the default is never "kept"
    assert step([0.0, 2.0, 0.0]) == 1.0


def test_choose_checks_its_default_and_reads_its_sources_in_a_hierarchy(tmp_path):
    with pytest.raises(Exception, match="default 3 is not an option"):
        builtin_functions()["choose"].params.model_validate({"scores": [1, 2], "default": 3})
    h = hierarchy(tmp_path, """
units:
  better: {perception: a, reference: 0, gain: -1}
  low:
    perception: b
    output: {function: choose, scores: [{signal: b}, {unit: better}], enable: go}
""" + ACTUATOR)
    assert h.levels == {"better": 1, "low": 2}
    h.step({"a": 4.0, "b": 1.0, "go": 1.0})
    assert h.units["low"].output == 1.0
    h.step({"a": 4.0, "b": 1.0, "go": 0.0})
    assert h.units["low"].output == 0.0


def test_cycle_and_a_sampling_latch_in_a_hierarchy(tmp_path):
    h = hierarchy(tmp_path, """
units:
  wave:
    perception: a
    reference: 0
    gain: -1
    output: {function: cycle, period: 2, values: [1, -1]}
  low:
    perception: b
    reference: {unit: wave}
    output: {function: latch, trigger: go, sample: {unit: wave, scale: 10}, release: true}
""" + ACTUATOR)
    assert h.levels == {"wave": 1, "low": 2}
    got = []
    for a, go in ((0.0, 0.0), (1.0, 1.0), (3.0, 1.0), (3.0, 0.0), (3.0, 1.0)):
        h.step({"a": a, "b": 0.0, "go": go})
        got.append((h.units["wave"].output, h.units["low"].output))
    assert got == [(1.0, 0.0), (1.0, 10.0), (-1.0, 10.0), (-1.0, 0.0), (-1.0, -10.0)]


def test_selector_passes_the_input_chosen_by_rounding_and_clipping():
    by = {"v": 0.0}
    f = Selector(lambda: by["v"], [lambda: 10.0, None, lambda: 30.0])
    got = []
    for choice in (0.0, 0.6, 1.4, 2.0, 7.0, -3.0):
        by["v"] = choice
        got.append(f(-2.0))
    assert got == [10.0, -2.0, -2.0, 30.0, 30.0, 10.0]


def _ecoli(seed: int, patience: int = 3) -> EColi:
    import numpy as np
    return EColi(lambda: np.random.default_rng(seed), -1.0, 1.0, patience, start=0.25)


def test_ecoli_keeps_its_output_while_the_error_falls_and_jumps_when_it_stalls():
    f = _ecoli(5)
    falling = [f(d) for d in (10.0, 8.0, 6.0, 3.0, 1.0)]
    assert falling == [0.25] * 5
    stalled = [f(d) for d in (1.0, 1.5, 2.0)]  # three steps without a fall
    assert stalled[:2] == [0.25, 0.25] and stalled[2] != 0.25 and -1.0 <= stalled[2] <= 1.0
    again = [f(d) for d in (2.0, 2.0)]  # the count starts again after a jump
    assert again == [stalled[2]] * 2


def test_ecoli_replays_with_the_same_seed_and_differs_with_another():
    drives = [1.0] * 30
    def run(seed):
        f = _ecoli(seed, patience=2)
        return [f(d) for d in drives]
    assert run(3) == run(3)
    assert run(3) != run(4)


def test_ecoli_in_a_hierarchy_is_seeded_by_the_episode(tmp_path):
    h = hierarchy(tmp_path, """
units:
  low: {perception: a, output: {function: ecoli, low: -5, high: 5, patience: 1}}
""" + ACTUATOR)
    def episode(seed):
        h.reset(seed)
        outputs = []
        for _ in range(10):
            h.step({"a": 1.0, "b": 0.0})
            outputs.append(h.units["low"].output)
        return outputs
    assert episode(7) == episode(7)
    assert episode(7) != episode(8)
    assert all(-5 <= v <= 5 for v in episode(9))


def test_latch_and_selector_read_signals_and_units_in_a_hierarchy(tmp_path):
    h = hierarchy(tmp_path, """
units:
  high: {perception: a, reference: 10}
  hold: {perception: b, output: {function: latch, trigger: go}}
  low:
    perception: b
    output: {function: selector, by: go, inputs: [{unit: high}, drive, 7]}
""" + ACTUATOR)
    spec = h.levels
    assert spec == {"high": 1, "hold": 1, "low": 2}  # a selector input is a source too
    h.step({"a": 4.0, "b": 1.0, "go": 0.0})
    assert h.units["low"].output == 6.0 and h.units["hold"].output == 0.0
    h.step({"a": 4.0, "b": 1.0, "go": 1.0})
    assert h.units["low"].output == -1.0 and h.units["hold"].output == -1.0
    h.step({"a": 4.0, "b": 3.0, "go": 2.0})
    assert h.units["low"].output == 7.0 and h.units["hold"].output == -1.0


def test_builtin_labels_are_the_name_and_non_default_parameters():
    functions = builtin_functions()
    def label(name, **params):
        entry = functions[name]
        return entry.label(entry.params.model_validate(params))
    assert label("proportional", limit=[-6, 6]) == "proportional [-6, 6]"
    assert label("leaky_integrator", slow=4) == "leaky_integrator slow 4"
    assert label("sign", dead_band=0.1) == "sign dead band 0.1"
    assert label("latch", trigger="go") == "latch trigger go"
    assert label("cycle", values=[1, -1], period=600) == "cycle values 2 period 600"
    assert label("ecoli", low=-1, high=1, patience=5) == "ecoli low -1 high 1 patience 5"


def test_transform_names_in_the_format_are_the_registry():
    import typing
    assert set(typing.get_args(TransformName)) == set(TRANSFORMS)


class DoubleParams(FunctionParams):
    factor: float = 2.0


def _double(params, context):
    return Proportional(-params.factor * 10, params.factor * 10)


def test_a_plugin_function_is_validated_and_built(tmp_path):
    entry = OutputFunctionEntry("clip_twice", "clip at 10 * factor.", DoubleParams, _double)
    plugin = PluginInfo("test-plugin", "tests", "0", (PROVIDER,), (entry,))
    path = _write(tmp_path, """
units:
  low: {perception: a, gain: -1, output: {function: clip_twice, factor: 0.5}}
""" + ACTUATOR)
    spec = check_spec(load_spec(path), PluginRegistry(plugins=[plugin]))
    assert spec.outputs["low"][1] == DoubleParams(factor=0.5)
    from pct_core.control.hierarchy import Hierarchy
    h = Hierarchy(spec)
    h.step({"a": 100.0, "b": 0.0})
    assert h.units["low"].output == 5.0


def test_a_builtin_name_cannot_be_registered_twice():
    functions = builtin_functions()
    with pytest.raises(ValueError, match="already registered"):
        functions.register(functions["sign"])


def _write(tmp_path, body):
    from core.fixtures import HEADER
    path = tmp_path / "h.yaml"
    path.write_text(HEADER + body, encoding="utf-8")
    return path


def test_trigger_and_choice_can_come_from_a_unit(tmp_path):
    h = hierarchy(tmp_path, """
units:
  low:
    perception: b
    output: {function: selector, by: {unit: chooser}, inputs: [10, 20]}
  hold: {perception: b, reference: 5, output: {function: latch, trigger: {unit: chooser}}}
  chooser: {perception: a, reference: 1}
""" + ACTUATOR)
    assert h.levels == {"chooser": 1, "low": 2, "hold": 2}
    assert h.order.index("chooser") < h.order.index("low")
    h.step({"a": 1.0, "b": 0.0, "go": 0.0})  # chooser's output 0: first input, trigger low
    assert (h.units["low"].output, h.units["hold"].output) == (10.0, 0.0)
    h.step({"a": 0.0, "b": 2.0, "go": 0.0})  # chooser's output 1: second input, trigger rises
    assert (h.units["low"].output, h.units["hold"].output) == (20.0, 3.0)


def test_sign_dead_band_can_be_a_signal_read_each_step(tmp_path):
    h = hierarchy(tmp_path, """
units:
  low: {perception: a, gain: -1, output: {function: sign, dead_band: b}}
""" + ACTUATOR)
    got = []
    for a, band in ((2.0, 3.0), (2.0, 1.0), (-2.0, 1.0), (-2.0, 2.0)):
        h.step({"a": a, "b": band})
        got.append(h.units["low"].output)
    assert got == [0.0, 1.0, -1.0, 0.0]
    constant = hierarchy(tmp_path, "units:\n  low: {perception: a, output: {function: sign, "
                         "dead_band: 0.5}}\n" + ACTUATOR)
    assert type(constant.units["low"].function).__name__ == "Sign"  # the constant stays cheap


def test_the_actuator_box_shows_a_dead_band_that_moves_with_signals_and_units():
    v5 = Path(__file__).resolve().parents[2] / "hierarchies" / "breakout-v5.yaml"
    lines = actuator_lines(load_spec(v5).spec.actuator)
    assert lines[1] == "dead band 0.35 + 0.025 paddle_width + 100 unit hold"
