"""Sub-commands of ``pct``. Each module has ``add_parser(subparsers)`` setting ``handler``."""

from pct_core.commands import (
                               draw,
                               eval,
                               explore,
                               new,
                               plot,
                               plugins_cmd,
                               record,
                               report,
                               run,
                               schema,
                               trace,
                               tune,
                               validate,
)

COMMANDS = (run, validate, schema, plugins_cmd, eval, report, record, trace, plot, draw, tune,
            explore, new)
