"""Optional compiled kernels: a function of a module that imports numba, or what to install.

The compiled paths (the ``objects`` detector's ``detector: numba``, ``paddle_response``'s
``kernel: numba``) live in modules of their own that import numba at the top, so importing the
perception without numba costs nothing. :func:`compiled` imports one of them when it is asked
for; Python keeps the module, so a second call is a dictionary look-up.
"""

from __future__ import annotations

import importlib
from typing import Any


def compiled(module: str, name: str, install: str) -> Any:
    """``module.name`` (numba compiles it at its first call, or loads it from its on-disk
    cache); ImportError saying ``install`` when numba is missing (any other missing module is
    raised as it is)."""
    try:
        found = importlib.import_module(module)
    except ImportError as exc:
        if exc.name != "numba":
            raise
        raise ImportError(install) from None
    return getattr(found, name)
