"""Moved to :mod:`pct_core.binding.check` in pctagent 0.3 (the spec layer no longer needs the
emulator or the plugins).

This name is kept so that code written against 0.2 (the tests `pct new` generated, for one)
keeps working; new code imports :mod:`pct_core.binding.check`.
"""

from pct_core.binding.check import *  # noqa: F401,F403
