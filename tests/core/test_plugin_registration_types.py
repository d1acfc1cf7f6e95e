"""A plugin's registrations are type-checked when it loads (issue 25, item 9).

A provider registered with ``signals`` as a list used to crash ``pct plugins``
(``AttributeError``) and its spec's run (``TypeError``); now the plugin is refused at load,
in one line naming the perception and the field.
"""

from __future__ import annotations

import pytest
from pydantic import BaseModel
from support import hook_plugin

from pct_core.api import OutputFunctionEntry, PerceptionProvider
from pct_core.control.functions import FunctionParams
from pct_core.plugins.registry import PluginError, functions_of, providers_of

GOOD = {"name": "p", "signals": {"x": "a signal"}, "factory": lambda params, env: None}


@pytest.mark.parametrize("field, value, message", [
    ("signals", ["x", "y"], "perception 'p': signals must be a mapping of signal name -> "
                            "description (both strings), got list ['x', 'y']"),
    ("signals", {"x": 3}, "signals must be a mapping"),
    ("factory", "make", "perception 'p': factory must be callable (params, env) -> perceiver"),
    ("params_model", dict, "params_model must be None or a pydantic model class"),
    ("requires_obs_type", "RGB", "requires_obs_type must be None, 'rgb' or 'grayscale'"),
    ("games", "breakout", "games must be a tuple of game names, got str 'breakout'"),
    ("launch_action", 1, "launch_action must be None or an action meaning"),
    ("signals_for", {"x": "y"}, "signals_for must be None or callable"),
    ("name", "", "a perception's name must be a non-empty string"),
])
def test_a_provider_with_a_field_of_the_wrong_type_is_refused_in_one_line(field, value,
                                                                          message):
    provider = PerceptionProvider(**{**GOOD, field: value})
    with pytest.raises(PluginError) as caught:
        providers_of(hook_plugin("pct_register_perceptions", provider), "theirs")
    text = str(caught.value)
    assert "\n" not in text and message in text
    assert text.startswith("pct_register_perceptions registered a bad PerceptionProvider: ")


def test_a_well_formed_provider_loads():
    class Params(BaseModel):
        k: int = 1

    provider = PerceptionProvider(**GOOD, params_model=Params, games=["breakout"])
    assert providers_of(hook_plugin("pct_register_perceptions", provider), "theirs") == (provider,)


def test_an_output_function_with_a_wrong_params_model_is_refused():
    class NotParams(BaseModel):
        pass

    entry = OutputFunctionEntry("f", "a summary", NotParams, lambda params, context: None)
    with pytest.raises(PluginError, match="output function 'f': params must be a "
                                          "FunctionParams subclass"):
        functions_of(hook_plugin("pct_register_functions", entry), "theirs")
    good = OutputFunctionEntry("f", "a summary", FunctionParams, lambda params, context: None)
    assert functions_of(hook_plugin("pct_register_functions", good), "theirs") == (good,)
