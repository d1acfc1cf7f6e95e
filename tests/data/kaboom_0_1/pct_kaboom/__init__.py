"""Example pctagent plugin: perceive the buckets and the lowest bomb in Atari Kaboom!"""
