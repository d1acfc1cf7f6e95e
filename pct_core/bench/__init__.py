"""``pct bench``: many games under one protocol, beside a random agent and the published table."""
