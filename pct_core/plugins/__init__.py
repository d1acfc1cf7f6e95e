"""Plugins: perception providers found through the ``pctagent`` entry-point group (see :mod:`pct_core.api`)."""
