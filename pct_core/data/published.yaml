# Published Breakout and Pong scores that `pct report` prints beside our runs.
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
    cite: "Castro et al. 2018, Dopamine: A Research Framework for Deep Reinforcement Learning; baselines/atari/data/{breakout,pong}.json"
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
      Breakout: {mean: 1.7}
      Pong: {mean: -20.7}
  - name: human (DQN Nature table)
    protocol: no-op starts
    protocol_id: noop_starts
    training_frames: "-"
    source: mnih2015
    scores:
      Breakout: {mean: 31.8}
      Pong: {mean: 9.3}
  - name: human (Rainbow / Agent57 tables)
    protocol: no-op starts
    protocol_id: noop_starts
    training_frames: "-"
    source: hessel2018
    scores:
      Breakout: {mean: 30.5}
      Pong: {mean: 14.6}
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
      Breakout: {mean: 401.2}
      Pong: {mean: 18.9}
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
      Breakout: {mean: 790.4, approx: true}
      Pong: {mean: 20.7, approx: true}
  - name: MuZero
    protocol: no-op starts (up to 30), as tabulated
    protocol_id: noop_starts
    training_frames: 20B
    training_frames_approx: true
    source: schrittwieser2020
    scores:
      Breakout: {mean: 864.0, approx: true}
      Pong: {mean: 21.0, approx: true}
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
      Breakout: {mean: 96, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Pong: {mean: 16.6, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
  - name: Dopamine C51
    protocol: sticky actions 0.25, frameskip 4, 27,000-step cap
    protocol_id: sticky_actions
    training_frames: 200M
    source: dopamine
    scores:
      Breakout: {mean: 202, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Pong: {mean: 19.3, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
  - name: Dopamine Rainbow
    protocol: sticky actions 0.25, frameskip 4, 27,000-step cap
    protocol_id: sticky_actions
    training_frames: 200M
    source: dopamine
    scores:
      Breakout: {mean: 120, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Pong: {mean: 20.2, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
  - name: Dopamine IQN
    protocol: sticky actions 0.25, frameskip 4, 27,000-step cap
    protocol_id: sticky_actions
    training_frames: 200M
    source: dopamine
    scores:
      Breakout: {mean: 80, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
      Pong: {mean: 20.1, approx: true, note: "training return at the last iteration, mean of 5 seeds, rounded"}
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
