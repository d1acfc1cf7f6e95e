"""Deprecated alias of the provider and perceiver types in :mod:`pct_core.api` (kept for 0.1 plugins)."""

from pct_core.api import EnvInfo, Perceiver, PerceptionProvider

__all__ = ["EnvInfo", "PerceptionProvider", "Perceiver"]
