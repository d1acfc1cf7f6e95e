"""``pct plugins``: the installed perception plugins and their signals."""

from __future__ import annotations

import argparse

from pct_core.binding.check import CORE_SIGNALS, PRESS_RATE_PREFIX
from pct_core.commands import summary
from pct_core.plugins.registry import DISABLE_AUTOLOAD_ENV, load_plugins


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plugins", help=summary("plugins"),
                       description="List every plugin found in the 'pctagent' entry-point group "
                       "with its distribution, version, perceptions and signals; plugins that "
                       f"failed to load are listed with the reason. {DISABLE_AUTOLOAD_ENV}=1 "
                       "loads only the built-in plugins.")
    p.add_argument("--params", action="store_true", help="also list each perception's parameters")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    registry = load_plugins()
    for info in registry.plugins:
        print(f"{info.name}  ({info.distribution} {info.version})")
        for provider in info.providers:
            helpers = []
            if provider.launch_action:
                helpers.append(f"launch: {provider.launch_action} while {provider.launch_signal}")
            if provider.requires_obs_type:
                helpers.append(f"needs obs_type {provider.requires_obs_type}")
            print(f"  perception '{provider.name}': {provider.description}"
                  + (f"  [{'; '.join(helpers)}]" if helpers else ""))
            for name, text in provider.signals.items():
                print(f"    {name:18s} {text}")
            if args.params and provider.params_model is not None:
                print("    parameters:")
                for field_name, field in provider.params_model.model_fields.items():
                    print(f"      {field_name} = {field.default!r}  {field.description or ''}")
            for kind, text in provider.states.items():
                print(f"    state '{kind}': {text}")
        for entry in info.functions:
            print(f"  output function '{entry.name}': {entry.summary}")
        for model in info.forward_models:
            print(f"  forward model '{model.name}' (reads state '{model.state}'): "
                  f"{model.summary}")
            if args.params and model.params_model is not None:
                print("    parameters:")
                for field_name, field in model.params_model.model_fields.items():
                    print(f"      {field_name} = {field.default!r}  {field.description or ''}")
    print("core signals (every hierarchy):")
    for name, text in CORE_SIGNALS.items():
        print(f"    {name:18s} {text}")
    print(f"    {PRESS_RATE_PREFIX + '<axis>':18s} the same, per axis of an actuator with axes")
    for failure in registry.failures:
        print(f"FAILED {failure.name}  ({failure.distribution}): {failure.reason}")
    if registry.skipped:
        print(f"not loaded ({DISABLE_AUTOLOAD_ENV} is set): {', '.join(registry.skipped)}")
    return 0
