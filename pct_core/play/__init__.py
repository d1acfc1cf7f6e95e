"""Playing: the game environments and the per-step episode loop."""
