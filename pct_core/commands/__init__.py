"""Sub-commands of ``pct``. Each module has ``add_parser(subparsers)`` setting ``handler``."""

from pct_core.commands import (
                               bench,
                               draw,
                               eval,
                               explore,
                               new,
                               plot,
                               plugins_cmd,
                               record,
                               reorganise,
                               report,
                               run,
                               schema,
                               trace,
                               tune,
                               validate,
)

COMMANDS = (run, validate, schema, plugins_cmd, eval, bench, report, record, trace, plot, draw,
            tune, reorganise, explore, new)
