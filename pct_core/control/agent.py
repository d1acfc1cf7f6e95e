"""Moved to :mod:`pct_core.play.agent` in pctagent 0.3 (the control graph no longer needs gymnasium
or the plugins).

This name is kept so that code written against 0.2 (the tests `pct new` generated, for one)
keeps working; new code imports :mod:`pct_core.play.agent`.
"""

from pct_core.play.agent import *  # noqa: F401,F403
