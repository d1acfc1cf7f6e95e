"""The generic `objects` perception: YAML-configured objects, signals named after them, real frames."""

from __future__ import annotations

import numpy as np
from support import HIERARCHIES

from pct_core.api import EnvInfo
from pct_core.cli import main
from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.spec.check import load_checked_spec
from pct_objects.params import ObjectsParams
from pct_objects.perception import ObjectsPerceiver, signals_for

SPEC = """\
name: t
env:
  id: ALE/Kaboom-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: buckets
    target: bomb
    objects:
      buckets: {not_colours: [[82, 126, 45]], rows: [146, 176], columns: [8, 152]}
      bomb: {not_colours: [[82, 126, 45]], rows: [53, 146], columns: [8, 152], pick: nearest}
units:
  follow:
    perception: distance
    reference: 0
    gain: 0.5
    output: {function: limit, limit: [-2, 2]}
  press:
    perception: press_rate
    reference: {unit: follow}
actuator: {positive: RIGHT, negative: LEFT, launch: {action: FIRE, when: bomb_absent}}
"""


def test_signal_names_come_from_the_objects_in_the_yaml():
    params = ObjectsParams.model_validate({
        "player": "paddle", "target": "ball",
        "objects": {"paddle": {"colours": [[1, 2, 3]]}, "ball": {"colours": [[4, 5, 6]]}}})
    names = list(signals_for(params))
    assert names[:6] == ["paddle_x", "paddle_y", "paddle_vx", "paddle_vy", "paddle_present",
                         "paddle_absent"]
    assert {"ball_x", "player_pos", "player_v", "target_pos", "target_steps", "distance"} <= set(names)


def test_validate_accepts_the_declared_objects_signals_and_rejects_others(write_yaml, capsys):
    assert main(["validate", str(write_yaml(SPEC))]) == 0
    bad = write_yaml(SPEC.replace("    perception: distance", "    perception: bucket_x"))
    assert main(["validate", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert ":15: units.follow.perception.signals.bucket_x: unknown signal 'bucket_x' of " \
           "perception 'objects' (allowed: " in err[0] and "buckets_x" in err[0]


def test_bad_params_are_one_line_with_the_allowed_names(write_yaml, capsys):
    bad = write_yaml(SPEC.replace("    player: buckets", "    player: bucket"))
    assert main(["validate", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "perception.params" in err and "player 'bucket' is not an object (allowed: bomb, " \
           "buckets)" in err
    both = write_yaml(SPEC.replace("{not_colours: [[82, 126, 45]], rows: [146, 176]",
                                   "{colours: [[1, 2, 3]], not_colours: [[1, 2, 3]], rows: [146, 176]"))
    assert main(["validate", str(both)]) == 2
    assert "give exactly one of colours, not_colours" in capsys.readouterr().err


def test_a_plugin_without_launch_helpers_plays_without_launching(write_yaml, capsys):
    no_launch = write_yaml(SPEC.replace(", launch: {action: FIRE, when: bomb_absent}", ""))
    assert main(["validate", str(no_launch)]) == 0
    checked = load_checked_spec(no_launch)
    assert Agent(checked).hierarchy.actuator.launch_signal is None
    half = write_yaml(SPEC.replace("launch: {action: FIRE, when: bomb_absent}",
                                   "launch: {when: bomb_absent}"))
    assert main(["validate", str(half)]) == 2
    assert "has no launch action: set launch.action (e.g. FIRE), or launch.enabled: false" in \
        capsys.readouterr().err


def test_real_kaboom_frames_give_buckets_bomb_and_its_crossing(write_yaml):
    checked = load_checked_spec(write_yaml(SPEC))
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    frame, _ = env.reset(seed=0)
    agent.reset(frame)
    seen_bomb = False
    for _ in range(400):
        frame, *_ = env.step(agent.act(frame))
        s = agent.signals
        assert 146 <= s["buckets_y"] <= 176 and 8 <= s["buckets_x"] <= 152
        if s["bomb_present"]:
            seen_bomb = True
            assert 53 <= s["bomb_y"] < 146
            assert s["distance"] == s["player_pos"] - s["target_pos"]
    env.close()
    assert seen_bomb  # FIRE (launch while bomb_absent) started a wave


def test_flash_and_absence_keep_the_last_position():
    info = EnvInfo("test", (20, 20, 3), "rgb", 1, ("NOOP", "RIGHT", "LEFT"))
    params = ObjectsParams.model_validate({
        "player": "p", "target": "t",
        "objects": {"p": {"colours": [[9, 9, 9]], "rows": [15, 20]},
                    "t": {"colours": [[7, 7, 7]], "rows": [0, 15], "max_size": 5}}})
    perceiver = ObjectsPerceiver(params, info)
    frame = np.zeros((20, 20, 3), dtype=np.uint8)
    frame[16:18, 4:8] = 9
    frame[5:7, 10:12] = 7
    perceiver.reset(frame)
    s = dict(perceiver.perceive(frame))
    assert (s["p_x"], s["t_x"], s["t_present"]) == (5.5, 10.5, 1.0)
    assert s["target_pos"] == 10.5 and s["distance"] == -5.0
    flash = frame.copy()
    flash[0:15] = 7  # the whole target region lit: bigger than max_size, not the target
    s = perceiver.perceive(flash)
    assert s["t_present"] == 0.0 and s["t_x"] == 10.5 and s["target_pos"] == 10.5


def test_shipped_objects_hierarchies_validate():
    for name in ("kaboom-objects.yaml", "lostluggage-objects.yaml"):
        checked = load_checked_spec(HIERARCHIES / name)
        assert checked.provider.name == "objects"


def _whole_region_rect(frame, colour, rows, columns, pick, band):
    """The picked object's (x0, y0, x1, y1) by the definition, over the whole region (numpy)."""
    region = frame[rows[0]:rows[1], columns[0]:columns[1]]
    selected = region != colour if region.ndim == 2 else np.any(region != colour, axis=2)
    ys, xs = np.nonzero(selected)
    if not len(ys):
        return None
    keep = {"lowest": ys > ys.max() - band, "highest": ys < ys.min() + band,
            "rightmost": xs > xs.max() - band, "leftmost": xs < xs.min() + band}[pick]
    ys, xs = ys[keep], xs[keep]
    return (xs.min() + columns[0], ys.min() + rows[0], xs.max() + columns[0], ys.max() + rows[0])


def test_windowed_search_finds_what_a_search_of_the_whole_region_finds():
    # Blobs that drift, jump, vanish and reappear, so the search around the last edge misses,
    # falls back to the rest of the region, and has bands reaching out of its window.
    rng = np.random.default_rng(3)
    for shape, colour in (((60, 64), 50), ((60, 64, 3), (50, 60, 70))):
        for pick in ("lowest", "highest", "rightmost", "leftmost"):
            info = EnvInfo("test", shape, "rgb" if len(shape) == 3 else "grayscale", 1,
                           ("NOOP", "RIGHT", "LEFT"))
            key = [list(colour)] if len(shape) == 3 else [colour]
            params = ObjectsParams.model_validate({
                "player": "p", "target": "t",
                "objects": {"p": {"not_colours": key, "rows": [52, 60]},
                            "t": {"not_colours": key, "rows": [3, 52], "columns": [2, 61],
                                  "pick": pick, "band": 6}}})
            perceiver = ObjectsPerceiver(params, info)
            blobs = rng.integers(0, 64, size=(4, 2)).astype(float)
            frame = np.empty(shape, dtype=np.uint8)
            for step in range(150):
                blobs += rng.normal(0, 3, size=blobs.shape)
                if rng.random() < 0.1:
                    blobs[rng.integers(4)] = rng.integers(0, 64, size=2)
                frame[...] = colour
                for y, x in blobs[: rng.integers(0, 5)]:
                    y, x = int(y) % 60, int(x) % 64
                    frame[y:y + 3, x:x + 2] = rng.integers(0, 40)
                if step == 0:
                    perceiver.reset(frame)
                else:
                    perceiver.perceive(frame)
                assert perceiver.target.rect == _whole_region_rect(frame, colour, (3, 52), (2, 61), pick, 6), \
                    (shape, pick, step)


def test_a_target_region_one_px_wide_on_the_axis_needs_walls(write_yaml, capsys):
    thin = SPEC.replace("bomb: {not_colours: [[82, 126, 45]], rows: [53, 146], columns: [8, 152]",
                        "bomb: {not_colours: [[82, 126, 45]], rows: [53, 146], columns: [80, 81]")
    assert main(["validate", str(write_yaml(thin))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "perception.params" in err[0]
    assert "the target 'bomb' has columns [80, 81), one px wide" in err[0] and "give walls" in err[0]
    walled = thin.replace("    target: bomb\n", "    target: bomb\n    walls: [8, 151]\n")
    assert main(["validate", str(write_yaml(walled))]) == 0
