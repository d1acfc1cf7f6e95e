"""The generic ``objects`` perception: named objects by colour and region, all in YAML.

For games that need no Python: see docs/new-game.md. ``pct explore ENV_ID``
suggests the parameters.
"""
