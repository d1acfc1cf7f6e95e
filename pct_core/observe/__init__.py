"""Seeing the agent work: videos with overlays, step-by-step traces, plots, hierarchy drawings.

* :mod:`pct_core.observe.trace` - the trace CSV (``pct trace``) and reading it back;
* :mod:`pct_core.observe.video` / :mod:`~pct_core.observe.overlay` /
  :mod:`~pct_core.observe.panel` - annotated video frames (``pct record``);
* :mod:`pct_core.observe.plot` - signal plots of a trace (``pct plot``, needs matplotlib);
* :mod:`pct_core.observe.graph` - the hierarchy as DOT, Mermaid or PNG (``pct draw``);
* :mod:`pct_core.observe.session` - playing one observed episode.

All of it hangs off :func:`pct_core.play.runner.run_episode`'s ``observer``: an
episode played without one (``pct run``, ``pct eval``) does none of this work.
See docs/observing.md.
"""
