"""Deprecated alias of the hook markers in :mod:`pct_core.api` (kept for plugins written for 0.1)."""

from pct_core.api import PROJECT_NAME, hookimpl, hookspec, pct_register_perceptions

__all__ = ["PROJECT_NAME", "hookimpl", "hookspec", "pct_register_perceptions"]
