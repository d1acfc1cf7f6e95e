"""Example pctagent plugin: perceive the laser cannon and its nearest target in Atari Space Invaders."""
