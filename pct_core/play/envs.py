"""Moved to :mod:`pct_core.binding.envs` in pctagent 0.3 (making environments belongs to binding a
spec to its game).

This name is kept so that code written against 0.2 (the tests `pct new` generated, for one)
keeps working; new code imports :mod:`pct_core.binding.envs`.
"""

from pct_core.binding.envs import *  # noqa: F401,F403
