"""The perception of Gulrez & Mansell's PCT agent (arXiv:2108.01895) for Breakout and Pong.

Registered under the ``pctagent`` entry-point group as ``pct_paper.plugin``;
provides the perceptions ``breakout_paper`` and ``pong_paper`` used by
``hierarchies/breakout-paper.yaml`` and ``hierarchies/pong-paper.yaml``
(see ``docs/paper.md``).
"""

from pct_paper.perception import (
                                  BREAKOUT_SIGNALS,
                                  PONG_SIGNALS,
                                  BreakoutPaperParams,
                                  PaperPerceiver,
                                  PongPaperParams,
                                  line_landing,
)

__all__ = ["BREAKOUT_SIGNALS", "PONG_SIGNALS", "BreakoutPaperParams",
           "PaperPerceiver", "PongPaperParams", "line_landing"]
