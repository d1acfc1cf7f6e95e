# Published scores that `pct report` and `pct bench` print beside our runs: Breakout and Pong in
# detail, and for all 57 games of the Atari-57 benchmark the random and human rows (the ones
# human-normalised scores are computed from: (score - random) / (human - random), as dqn_zoo's
# atari_data.py does), DQN (Nature, 49 games), Agent57 and MuZero.
#
# Where the 57-game figures come from: random and human (Rainbow / Agent57 tables) as in dqn_zoo's
# atari_data.py (checked figure by figure against it); DQN (Nature) and its human row from the
# rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb,
# rldb/db/paper__dqn), marked approx; Agent57 and MuZero as commonly tabulated (approx).
# Under sticky actions, Dopamine's DQN, C51, Rainbow and IQN for the 55 Atari-57 games its
# baselines/atari/data/<game>.json files have (all but Defender and Surround): the mean over its 5
# seeds of the training return at the last iteration, computed from those files (the same
# computation gives the Breakout and Pong figures below, read earlier from the same files).
#
# Every figure is cited (`source`, one of the keys under `sources`) and labelled with the
# evaluation protocol it was measured under. `approx: true` marks a figure (or a training-frame
# count) that is taken as commonly tabulated rather than checked against the paper's own table:
# check the paper before quoting it; `approx: [mean]` marks only the listed figures. All figures
# are raw game scores averaged over evaluation episodes (`mean`) unless a `note` says otherwise;
# `max` is a best single episode.
#
# `mean_range: [low, high]` gives a range where the source has several figures (variants of one
# agent) and no single one to quote.
#
# Protocols, briefly (docs/protocols.md has the details). `protocol_id` groups the rows that were
# measured under the same protocol, so that `pct report` can put like beside like; each of our
# protocols (pct_core/evaluation/protocols.py) names the ids it is comparable with:
#   noop_starts: up to 30 random no-op actions at the start of each episode, no sticky actions,
#     frameskip 4 (Mnih et al. 2015 and the later DeepMind papers);
#   sticky_actions: sticky actions with probability 0.25 at frameskip 4, no life-loss signal,
#     episodes to game over or 108,000 frames (Machado et al. 2018): our `machado` protocol;
#   pct_paper: the PCT paper's own setting (Gulrez & Mansell 2021), NoFrameskip-v4 with and without
#     frameskip, and a -1 per life lost (Breakout) or opponent point (Pong) folded into its figures;
#   none: not an evaluation protocol (a human world record).

# The 57 games of the Atari-57 benchmark (Badia et al. 2020), named as in env ids: the games
# `pct bench` aggregates human-normalised scores over.
atari57:
  [Alien, Amidar, Assault, Asterix, Asteroids, Atlantis, BankHeist, BattleZone, BeamRider, Berzerk,
   Bowling, Boxing, Breakout, Centipede, ChopperCommand, CrazyClimber, Defender, DemonAttack,
   DoubleDunk, Enduro, FishingDerby, Freeway, Frostbite, Gopher, Gravitar, Hero, IceHockey,
   Jamesbond, Kangaroo, Krull, KungFuMaster, MontezumaRevenge, MsPacman, NameThisGame, Phoenix,
   Pitfall, Pong, PrivateEye, Qbert, Riverraid, RoadRunner, Robotank, Seaquest, Skiing, Solaris,
   SpaceInvaders, StarGunner, Surround, Tennis, TimePilot, Tutankham, UpNDown, Venture,
   VideoPinball, WizardOfWor, YarsRevenge, Zaxxon]

sources:
  mnih2015:
    cite: "Mnih et al. 2015, Human-level control through deep reinforcement learning, Nature 518:529-533"
    url: https://doi.org/10.1038/nature14236
  hessel2018:
    cite: "Hessel et al. 2018, Rainbow: Combining Improvements in Deep Reinforcement Learning, AAAI"
    url: https://arxiv.org/abs/1710.02298
  horgan2018:
    cite: "Horgan et al. 2018, Distributed Prioritized Experience Replay (Ape-X), ICLR"
    url: https://arxiv.org/abs/1803.00933
  espeholt2018:
    cite: "Espeholt et al. 2018, IMPALA: Scalable Distributed Deep-RL with Importance Weighted Actor-Learner Architectures, ICML"
    url: https://arxiv.org/abs/1802.01561
  kapturowski2019:
    cite: "Kapturowski et al. 2019, Recurrent Experience Replay in Distributed Reinforcement Learning (R2D2), ICLR"
    url: https://openreview.net/forum?id=r1lyTjAqYX
  badia2020:
    cite: "Badia et al. 2020, Agent57: Outperforming the Atari Human Benchmark, ICML"
    url: https://arxiv.org/abs/2003.13350
  schrittwieser2020:
    cite: "Schrittwieser et al. 2020, Mastering Atari, Go, Chess and Shogi by Planning with a Learned Model (MuZero), Nature 588"
    url: https://arxiv.org/abs/1911.08265
  dqn_zoo:
    cite: "DeepMind DQN Zoo, dqn_zoo/atari_data.py (random-agent scores, 1-30 no-op starts)"
    url: https://github.com/deepmind/dqn_zoo/blob/master/dqn_zoo/atari_data.py
  atari_leaderboard:
    cite: "Human world records as tabulated by the Atari leaderboards (the games' maximum scores)"
  machado2018:
    cite: "Machado et al. 2018, Revisiting the Arcade Learning Environment: Evaluation Protocols and Open Problems for General Agents, JAIR 61:523-562"
    url: https://arxiv.org/abs/1709.06009
  dopamine:
    cite: "Castro et al. 2018, Dopamine: A Research Framework for Deep Reinforcement Learning; baselines/atari/data/<game>.json"
    url: https://github.com/google/dopamine/tree/master/baselines/atari
  cleanba:
    cite: "Huang et al. 2023, Cleanba: A Reproducible and Efficient Distributed Reinforcement Learning Platform (its static score data)"
    url: https://github.com/vwxyzjn/cleanba
  hafner2023:
    cite: "Hafner et al. 2023, Mastering Diverse Domains through World Models (DreamerV3); scores/atari57-*.json.gz of its repository"
    url: https://github.com/danijar/dreamerv3
  gulrez2021:
    cite: "Gulrez & Mansell 2021, High Performance Across Two Atari Paddle Games Using the Same Perceptual Control Architecture Without Training, arXiv:2108.01895"
    url: https://arxiv.org/abs/2108.01895

agents:
  - name: random
    protocol: no-op starts (1-30)
    protocol_id: noop_starts
    training_frames: "0"
    source: dqn_zoo
    scores:
      Alien: {mean: 227.8}
      Amidar: {mean: 5.8}
      Assault: {mean: 222.4}
      Asterix: {mean: 210}
      Asteroids: {mean: 719.1}
      Atlantis: {mean: 12850}
      BankHeist: {mean: 14.2}
      BattleZone: {mean: 2360}
      BeamRider: {mean: 363.9}
      Berzerk: {mean: 123.7}
      Bowling: {mean: 23.1}
      Boxing: {mean: 0.1}
      Breakout: {mean: 1.7}
      Centipede: {mean: 2090.9}
      ChopperCommand: {mean: 811}
      CrazyClimber: {mean: 10780.5}
      Defender: {mean: 2874.5}
      DemonAttack: {mean: 152.1}
      DoubleDunk: {mean: -18.6}
      Enduro: {mean: 0}
      FishingDerby: {mean: -91.7}
      Freeway: {mean: 0}
      Frostbite: {mean: 65.2}
      Gopher: {mean: 257.6}
      Gravitar: {mean: 173}
      Hero: {mean: 1027}
      IceHockey: {mean: -11.2}
      Jamesbond: {mean: 29}
      Kangaroo: {mean: 52}
      Krull: {mean: 1598}
      KungFuMaster: {mean: 258.5}
      MontezumaRevenge: {mean: 0}
      MsPacman: {mean: 307.3}
      NameThisGame: {mean: 2292.3}
      Phoenix: {mean: 761.4}
      Pitfall: {mean: -229.4}
      Pong: {mean: -20.7}
      PrivateEye: {mean: 24.9}
      Qbert: {mean: 163.9}
      Riverraid: {mean: 1338.5}
      RoadRunner: {mean: 11.5}
      Robotank: {mean: 2.2}
      Seaquest: {mean: 68.4}
      Skiing: {mean: -17098.1}
      Solaris: {mean: 1236.3}
      SpaceInvaders: {mean: 148}
      StarGunner: {mean: 664}
      Surround: {mean: -10}
      Tennis: {mean: -23.8}
      TimePilot: {mean: 3568}
      Tutankham: {mean: 11.4}
      UpNDown: {mean: 533.4}
      Venture: {mean: 0}
      VideoPinball: {mean: 16256.9, note: "dqn_zoo's figure (it notes that the random agent's Video Pinball score can exceed the human one under other evaluation methods); some tables give 0"}
      WizardOfWor: {mean: 563.5}
      YarsRevenge: {mean: 3092.9}
      Zaxxon: {mean: 32.5}
  - name: human (DQN Nature table)
    protocol: no-op starts
    protocol_id: noop_starts
    training_frames: "-"
    source: mnih2015
    scores:
      Alien: {mean: 6875.40, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Amidar: {mean: 1675.80, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Assault: {mean: 1496.40, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Asterix: {mean: 8503.30, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Asteroids: {mean: 13156.70, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Atlantis: {mean: 29028.10, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      BankHeist: {mean: 734.40, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      BattleZone: {mean: 37800.0, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      BeamRider: {mean: 5774.70, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Bowling: {mean: 154.80, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Boxing: {mean: 4.30, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Breakout: {mean: 31.8}
      Centipede: {mean: 11963.20, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      ChopperCommand: {mean: 9881.80, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      CrazyClimber: {mean: 35410.50, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      DemonAttack: {mean: 3401.30, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      DoubleDunk: {mean: -15.50, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Enduro: {mean: 309.60, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      FishingDerby: {mean: 5.50, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Freeway: {mean: 29.60, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Frostbite: {mean: 4334.70, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Gopher: {mean: 2321.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Gravitar: {mean: 2672.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Hero: {mean: 25762.50, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      IceHockey: {mean: 0.90, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Jamesbond: {mean: 406.70, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Kangaroo: {mean: 3035.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Krull: {mean: 2394.60, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      KungFuMaster: {mean: 22736.20, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      MontezumaRevenge: {mean: 4366.70, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      MsPacman: {mean: 15693.40, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      NameThisGame: {mean: 4076.20, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Pong: {mean: 9.3}
      PrivateEye: {mean: 69571.30, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Qbert: {mean: 13455.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Riverraid: {mean: 13513.30, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      RoadRunner: {mean: 7845.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Robotank: {mean: 11.90, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Seaquest: {mean: 20181.80, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      SpaceInvaders: {mean: 1652.30, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      StarGunner: {mean: 10250.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Tennis: {mean: -8.90, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      TimePilot: {mean: 5925.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Tutankham: {mean: 167.60, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      UpNDown: {mean: 9082.00, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Venture: {mean: 1187.50, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      VideoPinball: {mean: 17297.60, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      WizardOfWor: {mean: 4756.50, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Zaxxon: {mean: 9173.30, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
  - name: human (Rainbow / Agent57 tables)
    protocol: no-op starts
    protocol_id: noop_starts
    training_frames: "-"
    source: hessel2018
    scores:
      Alien: {mean: 7127.7}
      Amidar: {mean: 1719.5}
      Assault: {mean: 742}
      Asterix: {mean: 8503.3}
      Asteroids: {mean: 47388.7}
      Atlantis: {mean: 29028.1}
      BankHeist: {mean: 753.1}
      BattleZone: {mean: 37187.5}
      BeamRider: {mean: 16926.5}
      Berzerk: {mean: 2630.4}
      Bowling: {mean: 160.7}
      Boxing: {mean: 12.1}
      Breakout: {mean: 30.5}
      Centipede: {mean: 12017}
      ChopperCommand: {mean: 7387.8}
      CrazyClimber: {mean: 35829.4}
      Defender: {mean: 18688.9}
      DemonAttack: {mean: 1971}
      DoubleDunk: {mean: -16.4}
      Enduro: {mean: 860.5}
      FishingDerby: {mean: -38.7}
      Freeway: {mean: 29.6}
      Frostbite: {mean: 4334.7}
      Gopher: {mean: 2412.5}
      Gravitar: {mean: 3351.4}
      Hero: {mean: 30826.4}
      IceHockey: {mean: 0.9}
      Jamesbond: {mean: 302.8}
      Kangaroo: {mean: 3035}
      Krull: {mean: 2665.5}
      KungFuMaster: {mean: 22736.3}
      MontezumaRevenge: {mean: 4753.3}
      MsPacman: {mean: 6951.6}
      NameThisGame: {mean: 8049}
      Phoenix: {mean: 7242.6}
      Pitfall: {mean: 6463.7}
      Pong: {mean: 14.6}
      PrivateEye: {mean: 69571.3}
      Qbert: {mean: 13455}
      Riverraid: {mean: 17118}
      RoadRunner: {mean: 7845}
      Robotank: {mean: 11.9}
      Seaquest: {mean: 42054.7}
      Skiing: {mean: -4336.9}
      Solaris: {mean: 12326.7}
      SpaceInvaders: {mean: 1668.7}
      StarGunner: {mean: 10250}
      Surround: {mean: 6.5}
      Tennis: {mean: -8.3}
      TimePilot: {mean: 5229.2}
      Tutankham: {mean: 167.6}
      UpNDown: {mean: 11693.2}
      Venture: {mean: 1187.5}
      VideoPinball: {mean: 17667.9}
      WizardOfWor: {mean: 4756.5}
      YarsRevenge: {mean: 54576.9}
      Zaxxon: {mean: 9173.3}
  - name: human world record
    protocol: "-"
    protocol_id: none
    training_frames: "-"
    source: atari_leaderboard
    scores:
      Breakout: {max: 864}
      Pong: {max: 21}
  - name: DQN (Nature)
    protocol: no-op starts (up to 30)
    protocol_id: noop_starts
    training_frames: 50M
    source: mnih2015
    scores:
      Alien: {mean: 3069, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Amidar: {mean: 739.5, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Assault: {mean: 3359, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Asterix: {mean: 6012, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Asteroids: {mean: 1629, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Atlantis: {mean: 85641, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      BankHeist: {mean: 429.7, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      BattleZone: {mean: 26300, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      BeamRider: {mean: 6846, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Bowling: {mean: 42.4, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Boxing: {mean: 71.8, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Breakout: {mean: 401.2}
      Centipede: {mean: 8309, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      ChopperCommand: {mean: 6687, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      CrazyClimber: {mean: 114103, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      DemonAttack: {mean: 9711, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      DoubleDunk: {mean: -18.1, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Enduro: {mean: 301.8, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      FishingDerby: {mean: -0.8, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Freeway: {mean: 30.3, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Frostbite: {mean: 328.3, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Gopher: {mean: 8520, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Gravitar: {mean: 306.7, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Hero: {mean: 19950, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      IceHockey: {mean: -1.6, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Jamesbond: {mean: 576.7, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Kangaroo: {mean: 6740, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Krull: {mean: 3805, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      KungFuMaster: {mean: 23270, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      MontezumaRevenge: {mean: 0, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      MsPacman: {mean: 2311, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      NameThisGame: {mean: 7257, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Pong: {mean: 18.9}
      PrivateEye: {mean: 1788, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Qbert: {mean: 10596, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Riverraid: {mean: 8316, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      RoadRunner: {mean: 18257, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Robotank: {mean: 51.6, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Seaquest: {mean: 5286, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      SpaceInvaders: {mean: 1976, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      StarGunner: {mean: 57997, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Tennis: {mean: -2.5, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      TimePilot: {mean: 5947, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Tutankham: {mean: 186.7, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      UpNDown: {mean: 8456, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Venture: {mean: 380.0, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      VideoPinball: {mean: 42684, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      WizardOfWor: {mean: 3393, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
      Zaxxon: {mean: 4977, approx: true, note: "read from the rldb parse of the Nature paper's Extended Data Table 2 (seungjaeryanlee/rldb), not checked against the paper"}
  - name: Rainbow
    protocol: no-op starts (up to 30)
    protocol_id: noop_starts
    training_frames: 200M
    source: hessel2018
    scores:
      Breakout: {mean: 417.5}
      Pong: {mean: 20.9}
  - name: Ape-X DQN
    protocol: no-op starts (up to 30)
    protocol_id: noop_starts
    training_frames: 22.8B
    training_frames_approx: true
    source: horgan2018
    scores:
      Breakout: {mean: 800.9}
      Pong: {mean: 20.9}
  - name: IMPALA
    protocol: no-op starts (up to 30)
    protocol_id: noop_starts
    training_frames: 200M+
    training_frames_approx: true
    source: espeholt2018
    scores:
      Breakout: {mean: 787.3}
      Pong: {mean: 21.0}
  - name: R2D2
    protocol: no-op starts (up to 30), as tabulated
    protocol_id: noop_starts
    training_frames: 10B
    training_frames_approx: true
    source: kapturowski2019
    scores:
      Breakout: {mean: 837.7, approx: true}
      Pong: {mean: 21.0, approx: true}
  - name: Agent57
    protocol: no-op starts (up to 30), as tabulated
    protocol_id: noop_starts
    training_frames: 90B
    training_frames_approx: true
    source: badia2020
    scores:
      Alien: {mean: 297638, approx: true}
      Amidar: {mean: 29660.1, approx: true}
      Assault: {mean: 67212.7, approx: true}
      Asterix: {mean: 991384, approx: true}
      Asteroids: {mean: 150855, approx: true}
      Atlantis: {mean: 1528840.0, approx: true}
      BankHeist: {mean: 23071.5, approx: true}
      BattleZone: {mean: 934135, approx: true}
      BeamRider: {mean: 300510, approx: true}
      Berzerk: {mean: 61507.8, approx: true}
      Bowling: {mean: 251.18, approx: true}
      Boxing: {mean: 100, approx: true}
      Breakout: {mean: 790.4, approx: true}
      Centipede: {mean: 412848, approx: true}
      ChopperCommand: {mean: 999900, approx: true}
      CrazyClimber: {mean: 565910, approx: true}
      Defender: {mean: 677643, approx: true}
      DemonAttack: {mean: 143161, approx: true}
      DoubleDunk: {mean: 23.93, approx: true}
      Enduro: {mean: 2367.71, approx: true}
      FishingDerby: {mean: 86.97, approx: true}
      Freeway: {mean: 32.59, approx: true}
      Frostbite: {mean: 541281, approx: true}
      Gopher: {mean: 117777, approx: true}
      Gravitar: {mean: 19214, approx: true}
      Hero: {mean: 114736, approx: true}
      IceHockey: {mean: 63.64, approx: true}
      Jamesbond: {mean: 135785, approx: true}
      Kangaroo: {mean: 24034.2, approx: true}
      Krull: {mean: 251997, approx: true}
      KungFuMaster: {mean: 206846, approx: true}
      MontezumaRevenge: {mean: 9352.01, approx: true}
      MsPacman: {mean: 63994.4, approx: true}
      NameThisGame: {mean: 54386.8, approx: true}
      Phoenix: {mean: 908264, approx: true}
      Pitfall: {mean: 18756, approx: true}
      Pong: {mean: 20.7, approx: true}
      PrivateEye: {mean: 79716.5, approx: true}
      Qbert: {mean: 580328, approx: true}
      Riverraid: {mean: 63318.7, approx: true}
      RoadRunner: {mean: 243026, approx: true}
      Robotank: {mean: 127.32, approx: true}
      Seaquest: {mean: 999998, approx: true}
      Skiing: {mean: -4202.6, approx: true}
      Solaris: {mean: 44199.9, approx: true}
      SpaceInvaders: {mean: 48680.9, approx: true}
      StarGunner: {mean: 839574, approx: true}
      Surround: {mean: 9.5, approx: true}
      Tennis: {mean: 23.84, approx: true}
      TimePilot: {mean: 405425, approx: true}
      Tutankham: {mean: 2354.91, approx: true}
      UpNDown: {mean: 623806, approx: true}
      Venture: {mean: 2623.71, approx: true}
      VideoPinball: {mean: 992341, approx: true}
      WizardOfWor: {mean: 157306, approx: true}
      YarsRevenge: {mean: 998532, approx: true}
      Zaxxon: {mean: 249809, approx: true}
  - name: MuZero
    protocol: no-op starts (up to 30), as tabulated
    protocol_id: noop_starts
    training_frames: 20B
    training_frames_approx: true
    source: schrittwieser2020
    scores:
      Alien: {mean: 741813, approx: true}
      Amidar: {mean: 28634.4, approx: true}
      Assault: {mean: 143972, approx: true}
      Asterix: {mean: 998425, approx: true}
      Asteroids: {mean: 6785560.0, approx: true}
      Atlantis: {mean: 1674770.0, approx: true}
      BankHeist: {mean: 1278.98, approx: true}
      BattleZone: {mean: 848623, approx: true}
      BeamRider: {mean: 4549990.0, approx: true}
      Berzerk: {mean: 85932.6, approx: true}
      Bowling: {mean: 260.13, approx: true}
      Boxing: {mean: 100, approx: true}
      Breakout: {mean: 864.0, approx: true}
      Centipede: {mean: 1159050.0, approx: true}
      ChopperCommand: {mean: 991040, approx: true}
      CrazyClimber: {mean: 458315, approx: true}
      Defender: {mean: 839643, approx: true}
      DemonAttack: {mean: 143964, approx: true}
      DoubleDunk: {mean: 23.94, approx: true}
      Enduro: {mean: 2382.44, approx: true}
      FishingDerby: {mean: 91.16, approx: true}
      Freeway: {mean: 33.03, approx: true}
      Frostbite: {mean: 631379, approx: true}
      Gopher: {mean: 130346, approx: true}
      Gravitar: {mean: 6682.7, approx: true}
      Hero: {mean: 49244.1, approx: true}
      IceHockey: {mean: 67.04, approx: true}
      Jamesbond: {mean: 41063.2, approx: true}
      Kangaroo: {mean: 16763.6, approx: true}
      Krull: {mean: 269358, approx: true}
      KungFuMaster: {mean: 204824, approx: true}
      MontezumaRevenge: {mean: 0, approx: true}
      MsPacman: {mean: 243401, approx: true}
      NameThisGame: {mean: 157178, approx: true}
      Phoenix: {mean: 955138, approx: true}
      Pitfall: {mean: 0, approx: true}
      Pong: {mean: 21.0, approx: true}
      PrivateEye: {mean: 15300, approx: true}
      Qbert: {mean: 72276, approx: true}
      Riverraid: {mean: 323417, approx: true}
      RoadRunner: {mean: 613412, approx: true}
      Robotank: {mean: 131.13, approx: true}
      Seaquest: {mean: 999977, approx: true}
      Skiing: {mean: -29968.4, approx: true}
      Solaris: {mean: 56.62, approx: true}
      SpaceInvaders: {mean: 74335.3, approx: true}
      StarGunner: {mean: 549272, approx: true}
      Surround: {mean: 9.99, approx: true}
      Tennis: {mean: 0, approx: true}
      TimePilot: {mean: 476764, approx: true}
      Tutankham: {mean: 491.48, approx: true}
      UpNDown: {mean: 715546, approx: true}
      Venture: {mean: 0.4, approx: true}
      VideoPinball: {mean: 981792, approx: true}
      WizardOfWor: {mean: 197126, approx: true}
      YarsRevenge: {mean: 553311, approx: true}
      Zaxxon: {mean: 725854, approx: true}
  - name: PCT agent (the paper)
    protocol: paper (NoFrameskip-v4; figures include -1 per life lost / opponent point)
    protocol_id: pct_paper
    training_frames: "0"
    source: gulrez2021
    scores:
      Breakout: {mean: 400, max: 862, approx: [mean], note: "~400 average, 862 best; not raw game scores"}
      Pong: {max: 18, note: "18 best, with frameskip; not raw game scores"}

  # Under sticky actions (repeat_action_probability 0.25, frameskip 4): like for like with our
  # `machado` protocol. Most of these are returns of the last training episodes or iterations,
  # not a separate evaluation phase; each note says which.
  - name: DQN (Machado et al. 2018)
    protocol: sticky actions 0.25, frameskip 4, full action set, game over
    protocol_id: sticky_actions
    training_frames: 200M
    source: machado2018
    scores:
      Breakout: {mean: 35.1, approx: true, note: "mean of the last 100 training episodes, 5 trials; 75.1 after 50M frames; read from a parse of Tables 8-9, check the paper before quoting"}
      Pong: {mean: 15.1, approx: true, note: "mean of the last 100 training episodes, 5 trials; read from a parse of Tables 8-9, check the paper before quoting"}
  - name: Sarsa(lambda) + Blob-PROST (Machado et al. 2018)
    protocol: sticky actions 0.25, frameskip 4, full action set, game over
    protocol_id: sticky_actions
    training_frames: 200M
    source: machado2018
    scores:
      Breakout: {mean: 20.2, approx: true, note: "mean of the last 100 training episodes; read from a parse of the paper's tables, check it before quoting"}
      Pong: {mean: 14.5, approx: true, note: "mean of the last 100 training episodes; read from a parse of the paper's tables, check it before quoting"}
  - name: Dopamine DQN
    protocol: sticky actions 0.25, frameskip 4, 27,000-step cap
    protocol_id: sticky_actions
    training_frames: 200M
    source: dopamine
    scores:
      Alien: {mean: 2484, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/alien.json"}
      Amidar: {mean: 1208, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/amidar.json"}
      Assault: {mean: 1525, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/assault.json"}
      Asterix: {mean: 2711, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asterix.json"}
      Asteroids: {mean: 698, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asteroids.json"}
      Atlantis: {mean: 853640, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/atlantis.json"}
      BankHeist: {mean: 602, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bankheist.json"}
      BattleZone: {mean: 17785, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/battlezone.json"}
      BeamRider: {mean: 5852, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/beamrider.json"}
      Berzerk: {mean: 487, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/berzerk.json"}
      Bowling: {mean: 30.1, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bowling.json"}
      Boxing: {mean: 78.0, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/boxing.json"}
      Breakout: {mean: 96, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Centipede: {mean: 2583, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/centipede.json"}
      ChopperCommand: {mean: 2691, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/choppercommand.json"}
      CrazyClimber: {mean: 104569, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/crazyclimber.json"}
      DemonAttack: {mean: 6362, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/demonattack.json"}
      DoubleDunk: {mean: -6.5, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/doubledunk.json"}
      Enduro: {mean: 629, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/enduro.json"}
      FishingDerby: {mean: 0.6, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/fishingderby.json"}
      Freeway: {mean: 26.3, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/freeway.json"}
      Frostbite: {mean: 367, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/frostbite.json"}
      Gopher: {mean: 5480, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gopher.json"}
      Gravitar: {mean: 330, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gravitar.json"}
      Hero: {mean: 17325, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/hero.json"}
      IceHockey: {mean: -5.8, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/icehockey.json"}
      Jamesbond: {mean: 573, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/jamesbond.json"}
      Kangaroo: {mean: 11486, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kangaroo.json"}
      Krull: {mean: 6098, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/krull.json"}
      KungFuMaster: {mean: 23435, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kungfumaster.json"}
      MontezumaRevenge: {mean: 0.0, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/montezumarevenge.json"}
      MsPacman: {mean: 3402, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/mspacman.json"}
      NameThisGame: {mean: 7279, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/namethisgame.json"}
      Phoenix: {mean: 4997, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/phoenix.json"}
      Pitfall: {mean: -73.8, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/pitfall.json"}
      Pong: {mean: 16.6, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      PrivateEye: {mean: -16.0, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/privateeye.json"}
      Qbert: {mean: 10118, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/qbert.json"}
      Riverraid: {mean: 11639, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/riverraid.json"}
      RoadRunner: {mean: 36925, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/roadrunner.json"}
      Robotank: {mean: 59.8, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/robotank.json"}
      Seaquest: {mean: 1601, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/seaquest.json"}
      Skiing: {mean: -15825, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/skiing.json"}
      Solaris: {mean: 1436, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/solaris.json"}
      SpaceInvaders: {mean: 1794, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/spaceinvaders.json"}
      StarGunner: {mean: 42165, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/stargunner.json"}
      Tennis: {mean: -1.5, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tennis.json"}
      TimePilot: {mean: 3654, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/timepilot.json"}
      Tutankham: {mean: 104, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tutankham.json"}
      UpNDown: {mean: 8488, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/upndown.json"}
      Venture: {mean: 39.1, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/venture.json"}
      VideoPinball: {mean: 63406, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/videopinball.json"}
      WizardOfWor: {mean: 2066, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/wizardofwor.json"}
      YarsRevenge: {mean: 23909, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/yarsrevenge.json"}
      Zaxxon: {mean: 4539, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/zaxxon.json"}
  - name: Dopamine C51
    protocol: sticky actions 0.25, frameskip 4, 27,000-step cap
    protocol_id: sticky_actions
    training_frames: 200M
    source: dopamine
    scores:
      Alien: {mean: 2475, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/alien.json"}
      Amidar: {mean: 1363, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/amidar.json"}
      Assault: {mean: 1800, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/assault.json"}
      Asterix: {mean: 13453, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asterix.json"}
      Asteroids: {mean: 1080, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asteroids.json"}
      Atlantis: {mean: 824994, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/atlantis.json"}
      BankHeist: {mean: 758, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bankheist.json"}
      BattleZone: {mean: 25502, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/battlezone.json"}
      BeamRider: {mean: 5332, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/beamrider.json"}
      Berzerk: {mean: 517, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/berzerk.json"}
      Bowling: {mean: 32.1, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bowling.json"}
      Boxing: {mean: 81.4, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/boxing.json"}
      Breakout: {mean: 202, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Centipede: {mean: 7595, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/centipede.json"}
      ChopperCommand: {mean: 5718, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/choppercommand.json"}
      CrazyClimber: {mean: 136041, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/crazyclimber.json"}
      DemonAttack: {mean: 7098, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/demonattack.json"}
      DoubleDunk: {mean: 1.3, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/doubledunk.json"}
      Enduro: {mean: 1284, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/enduro.json"}
      FishingDerby: {mean: 10.4, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/fishingderby.json"}
      Freeway: {mean: 33.7, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/freeway.json"}
      Frostbite: {mean: 4285, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/frostbite.json"}
      Gopher: {mean: 7173, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gopher.json"}
      Gravitar: {mean: 686, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gravitar.json"}
      Hero: {mean: 33753, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/hero.json"}
      IceHockey: {mean: -4.4, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/icehockey.json"}
      Jamesbond: {mean: 726, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/jamesbond.json"}
      Kangaroo: {mean: 7688, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kangaroo.json"}
      Krull: {mean: 6770, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/krull.json"}
      KungFuMaster: {mean: 24812, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kungfumaster.json"}
      MontezumaRevenge: {mean: 1045, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/montezumarevenge.json"}
      MsPacman: {mean: 3694, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/mspacman.json"}
      NameThisGame: {mean: 12594, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/namethisgame.json"}
      Phoenix: {mean: 5849, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/phoenix.json"}
      Pitfall: {mean: -18.4, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/pitfall.json"}
      Pong: {mean: 19.3, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      PrivateEye: {mean: 4207, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/privateeye.json"}
      Qbert: {mean: 9762, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/qbert.json"}
      Riverraid: {mean: 13514, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/riverraid.json"}
      RoadRunner: {mean: 48213, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/roadrunner.json"}
      Robotank: {mean: 60.5, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/robotank.json"}
      Seaquest: {mean: 31026, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/seaquest.json"}
      Skiing: {mean: -22231, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/skiing.json"}
      Solaris: {mean: 1962, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/solaris.json"}
      SpaceInvaders: {mean: 3984, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/spaceinvaders.json"}
      StarGunner: {mean: 34805, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/stargunner.json"}
      Tennis: {mean: 21.7, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tennis.json"}
      TimePilot: {mean: 8117, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/timepilot.json"}
      Tutankham: {mean: 241, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tutankham.json"}
      UpNDown: {mean: 8279, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/upndown.json"}
      Venture: {mean: 1339, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/venture.json"}
      VideoPinball: {mean: 405173, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/videopinball.json"}
      WizardOfWor: {mean: 3229, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/wizardofwor.json"}
      YarsRevenge: {mean: 11747, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/yarsrevenge.json"}
      Zaxxon: {mean: 6502, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/zaxxon.json"}
  - name: Dopamine Rainbow
    protocol: sticky actions 0.25, frameskip 4, 27,000-step cap
    protocol_id: sticky_actions
    training_frames: 200M
    source: dopamine
    scores:
      Alien: {mean: 3457, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/alien.json"}
      Amidar: {mean: 2529, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/amidar.json"}
      Assault: {mean: 3229, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/assault.json"}
      Asterix: {mean: 18367, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asterix.json"}
      Asteroids: {mean: 1484, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asteroids.json"}
      Atlantis: {mean: 802548, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/atlantis.json"}
      BankHeist: {mean: 1075, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bankheist.json"}
      BattleZone: {mean: 40061, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/battlezone.json"}
      BeamRider: {mean: 6290, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/beamrider.json"}
      Berzerk: {mean: 833, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/berzerk.json"}
      Bowling: {mean: 42.9, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bowling.json"}
      Boxing: {mean: 98.6, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/boxing.json"}
      Breakout: {mean: 120, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Centipede: {mean: 6510, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/centipede.json"}
      ChopperCommand: {mean: 12338, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/choppercommand.json"}
      CrazyClimber: {mean: 145389, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/crazyclimber.json"}
      DemonAttack: {mean: 17071, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/demonattack.json"}
      DoubleDunk: {mean: 22.1, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/doubledunk.json"}
      Enduro: {mean: 2200, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/enduro.json"}
      FishingDerby: {mean: 41.8, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/fishingderby.json"}
      Freeway: {mean: 33.7, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/freeway.json"}
      Frostbite: {mean: 8208, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/frostbite.json"}
      Gopher: {mean: 10641, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gopher.json"}
      Gravitar: {mean: 1272, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gravitar.json"}
      Hero: {mean: 46675, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/hero.json"}
      IceHockey: {mean: -0.2, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/icehockey.json"}
      Jamesbond: {mean: 1097, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/jamesbond.json"}
      Kangaroo: {mean: 12748, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kangaroo.json"}
      Krull: {mean: 4066, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/krull.json"}
      KungFuMaster: {mean: 26475, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kungfumaster.json"}
      MontezumaRevenge: {mean: 500, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/montezumarevenge.json"}
      MsPacman: {mean: 3861, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/mspacman.json"}
      NameThisGame: {mean: 9026, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/namethisgame.json"}
      Phoenix: {mean: 8545, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/phoenix.json"}
      Pitfall: {mean: -19.8, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/pitfall.json"}
      Pong: {mean: 20.2, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      PrivateEye: {mean: 21334, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/privateeye.json"}
      Qbert: {mean: 17383, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/qbert.json"}
      Riverraid: {mean: 20756, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/riverraid.json"}
      RoadRunner: {mean: 54662, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/roadrunner.json"}
      Robotank: {mean: 65.5, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/robotank.json"}
      Seaquest: {mean: 9903, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/seaquest.json"}
      Skiing: {mean: -28708, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/skiing.json"}
      Solaris: {mean: 1583, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/solaris.json"}
      SpaceInvaders: {mean: 4131, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/spaceinvaders.json"}
      StarGunner: {mean: 57909, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/stargunner.json"}
      Tennis: {mean: -0.2, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tennis.json"}
      TimePilot: {mean: 12051, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/timepilot.json"}
      Tutankham: {mean: 239, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tutankham.json"}
      UpNDown: {mean: 34888, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/upndown.json"}
      Venture: {mean: 1529, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/venture.json"}
      VideoPinball: {mean: 466895, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/videopinball.json"}
      WizardOfWor: {mean: 7879, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/wizardofwor.json"}
      YarsRevenge: {mean: 45542, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/yarsrevenge.json"}
      Zaxxon: {mean: 14603, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/zaxxon.json"}
  - name: Dopamine IQN
    protocol: sticky actions 0.25, frameskip 4, 27,000-step cap
    protocol_id: sticky_actions
    training_frames: 200M
    source: dopamine
    scores:
      Alien: {mean: 4961, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/alien.json"}
      Amidar: {mean: 2393, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/amidar.json"}
      Assault: {mean: 4885, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/assault.json"}
      Asterix: {mean: 10374, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asterix.json"}
      Asteroids: {mean: 1585, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/asteroids.json"}
      Atlantis: {mean: 890214, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/atlantis.json"}
      BankHeist: {mean: 1052, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bankheist.json"}
      BattleZone: {mean: 40953, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/battlezone.json"}
      BeamRider: {mean: 7130, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/beamrider.json"}
      Berzerk: {mean: 648, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/berzerk.json"}
      Bowling: {mean: 39.4, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/bowling.json"}
      Boxing: {mean: 97.9, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/boxing.json"}
      Breakout: {mean: 80, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Centipede: {mean: 3728, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/centipede.json"}
      ChopperCommand: {mean: 9282, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/choppercommand.json"}
      CrazyClimber: {mean: 132738, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/crazyclimber.json"}
      DemonAttack: {mean: 15350, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/demonattack.json"}
      DoubleDunk: {mean: 21.1, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/doubledunk.json"}
      Enduro: {mean: 2203, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/enduro.json"}
      FishingDerby: {mean: 45.3, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/fishingderby.json"}
      Freeway: {mean: 33.7, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/freeway.json"}
      Frostbite: {mean: 7812, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/frostbite.json"}
      Gopher: {mean: 12108, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gopher.json"}
      Gravitar: {mean: 1347, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/gravitar.json"}
      Hero: {mean: 36058, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/hero.json"}
      IceHockey: {mean: -5.1, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/icehockey.json"}
      Jamesbond: {mean: 3166, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/jamesbond.json"}
      Kangaroo: {mean: 12602, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kangaroo.json"}
      Krull: {mean: 8844, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/krull.json"}
      KungFuMaster: {mean: 31653, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/kungfumaster.json"}
      MontezumaRevenge: {mean: 500, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/montezumarevenge.json"}
      MsPacman: {mean: 5218, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/mspacman.json"}
      NameThisGame: {mean: 6639, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/namethisgame.json"}
      Phoenix: {mean: 5102, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/phoenix.json"}
      Pitfall: {mean: -13.2, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/pitfall.json"}
      Pong: {mean: 20.1, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      PrivateEye: {mean: 4181, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/privateeye.json"}
      Qbert: {mean: 16730, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/qbert.json"}
      Riverraid: {mean: 15183, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/riverraid.json"}
      RoadRunner: {mean: 58966, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/roadrunner.json"}
      Robotank: {mean: 65.7, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/robotank.json"}
      Seaquest: {mean: 17039, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/seaquest.json"}
      Skiing: {mean: -11162, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/skiing.json"}
      Solaris: {mean: 1684, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/solaris.json"}
      SpaceInvaders: {mean: 4530, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/spaceinvaders.json"}
      StarGunner: {mean: 80003, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/stargunner.json"}
      Tennis: {mean: 22.5, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tennis.json"}
      TimePilot: {mean: 11666, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/timepilot.json"}
      Tutankham: {mean: 251, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/tutankham.json"}
      UpNDown: {mean: 59944, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/upndown.json"}
      Venture: {mean: 1313, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/venture.json"}
      VideoPinball: {mean: 415833, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/videopinball.json"}
      WizardOfWor: {mean: 5671, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/wizardofwor.json"}
      YarsRevenge: {mean: 84144, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/yarsrevenge.json"}
      Zaxxon: {mean: 11023, approx: true, note: "training return at the last iteration (198), mean of 5 seeds, rounded; computed from baselines/atari/data/zaxxon.json"}
  - name: Cleanba IMPALA
    protocol: Machado settings (sticky actions 0.25, frameskip 4, no life-loss signal)
    protocol_id: sticky_actions
    training_frames: 200M
    source: cleanba
    scores:
      Breakout: {mean: 482, approx: true}
      Pong: {mean: 19.1, approx: true}
  - name: Cleanba PPO
    protocol: Machado settings (sticky actions 0.25, frameskip 4, no life-loss signal)
    protocol_id: sticky_actions
    training_frames: 200M
    source: cleanba
    scores:
      Breakout: {mean_range: [422, 460], approx: true, note: "the range over Cleanba's PPO variants"}
      Pong: {mean_range: [18.1, 18.9], approx: true, note: "the range over Cleanba's PPO variants"}
  - name: DreamerV3
    protocol: sticky actions 0.25, frameskip 4, all 18 actions, up to 30 no-ops
    protocol_id: sticky_actions
    training_frames: 200M
    source: hafner2023
    scores:
      Breakout: {mean: 394, approx: true}
      Pong: {mean: 19.9, approx: true}
  - name: PPO (DreamerV3's baseline)
    protocol: sticky actions 0.25, frameskip 4, all 18 actions, up to 30 no-ops
    protocol_id: sticky_actions
    training_frames: 200M
    source: hafner2023
    scores:
      Breakout: {mean: 289, approx: true}
      Pong: {mean: 18.7, approx: true}
  - name: MuZero (curve shipped with DreamerV3's scores)
    protocol: sticky actions as labelled by DreamerV3's score files; not confirmed in the MuZero paper
    protocol_id: sticky_actions
    training_frames: 200M
    training_frames_approx: true
    source: hafner2023
    scores:
      Breakout: {mean: 799, approx: true, note: "final point of the curve, about 799; its sticky-action setting is not confirmed by the MuZero paper"}
      Pong: {mean: 20.9, approx: true, note: "final point of the curve; its sticky-action setting is not confirmed by the MuZero paper"}
