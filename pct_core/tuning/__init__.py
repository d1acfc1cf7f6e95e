"""`pct tune`: search a spec's numeric parameters for the best mean score under a protocol.

- :mod:`~pct_core.tuning.params`: the tunable parameters (paths, ranges, normalised coordinates);
- :mod:`~pct_core.tuning.spec_text`: the candidate spec's YAML, the original's comments kept;
- :mod:`~pct_core.tuning.ecoli`: Powers' e-coli reorganisation, the paper's named method;
- :mod:`~pct_core.tuning.optuna_study`: the Optuna storage and samplers (TPE, CMA-ES);
- :mod:`~pct_core.tuning.study`: the trial loop, resuming, and the outputs;
- :mod:`~pct_core.tuning.plot`: the curve of best score against episodes spent.
"""
