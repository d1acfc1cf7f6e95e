# The games of `pct bench` and, per game, the spec each protocol plays (paths relative to this
# file). `paper` is frameskip 1 with 0-30 no-op starts, `machado` frameskip 4 with sticky actions
# (docs/protocols.md). A game without a spec for a protocol is skipped under it (and the table
# says so); a single path is used for both protocols. Add your game here when its spec is in.
games:
  Breakout: {paper: breakout.yaml, machado: breakout-v5.yaml}
  Pong: {paper: pong.yaml, machado: pong-v5.yaml}
  Kaboom: kaboom-objects.yaml
  LostLuggage: lostluggage-objects.yaml
  Skiing: skiing.yaml
  Freeway: freeway.yaml
  Boxing: {paper: boxing.yaml, machado: boxing-v5.yaml}
  Bowling: bowling.yaml
  Atlantis: atlantis.yaml
  DemonAttack: demonattack.yaml
  Enduro: enduro.yaml
  VideoPinball: videopinball.yaml
  FishingDerby: fishingderby.yaml
  Riverraid: riverraid.yaml
  Gopher: gopher.yaml
  NameThisGame: namethisgame.yaml
  Tennis: tennis.yaml
  SpaceInvaders: spaceinvaders.yaml
