"""A spec bound to what it plays with: its perception plugin, its functions and its game.

- :mod:`~pct_core.binding.envs`: the ALE environments (gymnasium ids, kwargs, action sets);
- :mod:`~pct_core.binding.check`: the cross-checks of a loaded spec against the installed
  plugins and the environment, giving a :class:`~pct_core.binding.check.CheckedSpec`;
- :mod:`~pct_core.binding.docs`: ``docs/spec.md`` and ``pct schema --markdown`` (the format and
  the registered functions).
"""
