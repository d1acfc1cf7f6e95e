"""The generic `objects` perception: YAML-configured objects, signals named after them, real frames."""

from __future__ import annotations

import functools
import importlib.util

import numpy as np
import pytest
from support import HIERARCHIES

from pct_core.api import EnvInfo
from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.cli import main
from pct_core.play.agent import Agent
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


def _skier_frame() -> np.ndarray:
    """A gray field (0) with, in colour 9: a 4x6 skier (24 px), a 60 px line across (a course
    line of the skier's colour) and single dots (snow) above and below the skier."""
    frame = np.zeros((60, 64), dtype=np.uint8)
    frame[20:24, 30:36] = 9  # the skier
    frame[40, 2:62] = 9  # the line
    for y, x in ((5, 3), (12, 50), (30, 10), (50, 40), (55, 33)):
        frame[y, x] = 9
    return frame


def _see(obj: dict, frame: np.ndarray, detector: str = "numpy") -> dict[str, float]:
    info = EnvInfo("test", frame.shape, "grayscale", 1, ("NOOP", "RIGHT", "LEFT"))
    params = ObjectsParams.model_validate({
        "player": "p", "detector": detector,
        "objects": {"p": {"colours": [77], "rows": [58, 60]}, "o": obj}})
    perceiver = ObjectsPerceiver(params, info)
    perceiver.reset(frame)
    return dict(perceiver.perceive(frame))


DETECTORS = ["numpy", pytest.param("numba", marks=pytest.mark.skipif(
    importlib.util.find_spec("numba") is None, reason="numba is not installed"))]


@pytest.mark.parametrize("detector", DETECTORS)
def test_size_filters_and_largest_keep_the_skier_not_the_dots_or_the_line(detector):
    frame = _skier_frame()
    _one = functools.partial(_see, detector=detector)
    everything = _one({"colours": [9]}, frame)
    assert (everything["o_x"], everything["o_y"]) == ((2 + 61) / 2, (5 + 55) / 2)
    skier = (32.5, 21.5)  # the box 30-35 x 20-23
    for obj in ({"colours": [9], "min_area": 2, "max_area": 59},  # not the dots, not the line
                {"colours": [9], "pick": "largest", "max_area": 59},
                {"colours": [9], "pick": "lowest", "band": 8, "min_area": 2, "max_area": 40}):
        s = _one(obj, frame)
        assert (s["o_x"], s["o_y"], s["o_present"]) == (*skier, 1.0), obj
    line = _one({"colours": [9], "pick": "largest"}, frame)
    assert (line["o_x"], line["o_y"]) == (31.5, 40.0)
    lowest_dot = _one({"colours": [9], "pick": "lowest", "band": 3, "max_area": 1}, frame)
    assert (lowest_dot["o_x"], lowest_dot["o_y"]) == (33.0, 55.0)
    none = _one({"colours": [9], "min_area": 61}, frame)
    assert none["o_present"] == 0.0


@pytest.mark.parametrize("detector", DETECTORS)
def test_largest_of_equal_blobs_is_the_one_whose_first_pixel_comes_first(detector):
    _one = functools.partial(_see, detector=detector)
    frame = np.zeros((60, 64), dtype=np.uint8)
    frame[12:14, 3:5] = 9  # 4 px, first pixel (12, 3)
    frame[10:12, 30:32] = 9  # 4 px, first pixel (10, 30): first row by row
    frame[11, 20] = frame[12, 21] = frame[13, 20] = 9  # 3 px, diagonally connected
    s = _one({"colours": [9], "pick": "largest"}, frame)
    assert (s["o_x"], s["o_y"]) == (30.5, 10.5)
    frame[14, 20] = 9  # the diagonal blob grows to 4 px; its first pixel (11, 20) is later
    assert (_one({"colours": [9], "pick": "largest"}, frame)["o_x"]) == 30.5
    frame[15, 21] = 9  # 5 px (8-connected): now the largest
    s = _one({"colours": [9], "pick": "largest"}, frame)
    assert (s["o_x"], s["o_y"]) == (20.5, 13.0)


def test_refused_size_and_pick_combinations_are_one_line(write_yaml, capsys):
    bomb = "bomb: {not_colours: [[82, 126, 45]], rows: [53, 146], columns: [8, 152], pick: nearest"
    cases = {
        "pick: all, band: 4": "band applies only with pick nearest, lowest, highest, leftmost, "
                              "rightmost (pick is all)",
        "pick: largest, split_wider: 4": "split_wider applies only with pick nearest, lowest, "
                                         "highest, leftmost, rightmost (pick is largest)",
        "pick: nearest, min_area: 5, max_area: 4": "min_area 5 is more than max_area 4",
    }
    for keys, message in cases.items():
        bad = write_yaml(SPEC.replace(bomb, bomb.replace("pick: nearest", keys)))
        assert main(["validate", str(bad)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "perception.params.objects.bomb" in err[0], err
        assert message in err[0], (keys, err)


@pytest.mark.parametrize("detector", DETECTORS)
def test_extent_signals_are_the_box_and_stay_while_absent(detector):
    info = EnvInfo("test", (60, 64), "grayscale", 1, ("NOOP", "RIGHT", "LEFT"))
    params = ObjectsParams.model_validate({
        "player": "p", "target": "o", "detector": detector,
        "objects": {"p": {"colours": [77], "rows": [56, 60]},
                    "o": {"colours": [9], "rows": [0, 56], "pick": "largest", "extent": True}}})
    names = list(signals_for(params))
    assert names[-6:] == ["o_w", "o_h", "o_left", "o_right", "o_top", "o_bottom"]
    assert "p_w" not in names  # only the objects that ask
    perceiver = ObjectsPerceiver(params, info)
    empty = np.zeros((60, 64), dtype=np.uint8)
    perceiver.reset(empty)
    s = dict(perceiver.perceive(empty))
    assert list(s) == names
    # before it is first seen: 0 wide, at the region's centre (its x and y)
    assert [s[f"o_{k}"] for k in ("w", "h", "left", "right", "top", "bottom")] == \
        [0.0, 0.0, 31.5, 31.5, 27.5, 27.5] and (s["o_x"], s["o_y"]) == (31.5, 27.5)
    s = dict(perceiver.perceive(_skier_frame()))
    assert [s[f"o_{k}"] for k in ("w", "h", "left", "right", "top", "bottom")] == \
        [60.0, 1.0, 2.0, 61.0, 40.0, 40.0]  # the line, the largest blob
    s = dict(perceiver.perceive(empty))  # absent: the last values
    assert s["o_present"] == 0.0 and (s["o_w"], s["o_left"], s["o_x"]) == (60.0, 2.0, 31.5)


def test_nearest_is_refused_where_it_has_no_meaning(write_yaml, capsys):
    cases = {  # (the YAML edit, the one-line message)
        "buckets: {not_colours: [[82, 126, 45]], rows: [146, 176], columns: [8, 152]}":
            ("buckets: {not_colours: [[82, 126, 45]], rows: [146, 176], columns: [8, 152], "
             "pick: nearest}",
             "objects.buckets.pick: nearest on the player itself has no meaning (allowed: all, "
             "lowest, highest, leftmost, rightmost, largest)"),
        "rows: [53, 146], columns: [8, 152], pick: nearest":
            ("rows: [146, 176], columns: [8, 152], pick: nearest",
             "objects.bomb.pick: nearest needs the object's rows centred before or after the "
             "player's (they share a centre): use lowest or highest"),
    }
    for old, (new, message) in cases.items():
        assert old in SPEC
        bad = write_yaml(SPEC.replace(old, new))
        assert main(["validate", str(bad)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "perception.params" in err[0] and message in err[0], err


@pytest.mark.parametrize("detector", DETECTORS)
def test_split_wider_keeps_the_part_at_the_picked_edge_not_the_one_nearest_along_the_axis(
        detector):
    """The documented rule: nearest (here lowest, the region above the player) splits a wide
    band and keeps its lowest part, even when another part is nearer the player along x."""
    info = EnvInfo("test", (60, 64), "grayscale", 1, ("NOOP", "RIGHT", "LEFT"))
    params = ObjectsParams.model_validate({
        "player": "p", "target": "t", "detector": detector,
        "objects": {"p": {"colours": [77], "rows": [56, 60]},
                    "t": {"colours": [9], "rows": [0, 56], "pick": "nearest", "band": 8,
                          "split_wider": 10}}})
    frame = np.zeros((60, 64), dtype=np.uint8)
    frame[57:59, 50:56] = 77  # the player, at the right
    frame[40:44, 5:9] = 9  # the lowest part, far from the player along x
    frame[38:42, 48:52] = 9  # a part 2 rows higher, above the player
    perceiver = ObjectsPerceiver(params, info)
    perceiver.reset(frame)
    s = perceiver.perceive(frame)
    assert (s["t_x"], s["t_y"]) == (6.5, 41.5)


@pytest.mark.parametrize("detector", DETECTORS)
def test_without_a_player_the_objects_signals_only(detector):
    info = EnvInfo("test", (60, 64), "grayscale", 1, ("NOOP", "RIGHT", "LEFT"))
    params = ObjectsParams.model_validate({
        "detector": detector,
        "objects": {"skier": {"colours": [9], "pick": "largest", "max_area": 59, "extent": True},
                    "flag": {"colours": [5], "rows": [0, 30]}}})
    names = list(signals_for(params))
    assert not {"player_pos", "player_v", "target_pos", "distance"} & set(names)
    perceiver = ObjectsPerceiver(params, info)
    assert perceiver.player is None
    frame = _skier_frame()
    perceiver.reset(frame)
    s = dict(perceiver.perceive(frame))
    assert list(s) == names
    assert (s["skier_x"], s["skier_y"], s["skier_w"]) == (32.5, 21.5, 6.0)
    # never seen: the region's centre; seen, then gone: its last position
    assert (s["flag_present"], s["flag_x"], s["flag_y"]) == (0.0, 31.5, 14.5)  # (columns clipped to the frame)
    frame[3:5, 10:12] = 5
    assert perceiver.perceive(frame)["flag_x"] == 10.5
    frame[3:5, 10:12] = 0
    s = perceiver.perceive(frame)
    assert (s["flag_present"], s["flag_x"], s["flag_y"]) == (0.0, 10.5, 3.5)


def test_without_a_player_target_and_nearest_are_refused(write_yaml, capsys):
    no_player = SPEC.replace("    player: buckets\n", "")
    assert main(["validate", str(write_yaml(no_player))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "target needs a player (its crossing of the player's line is " \
        "predicted): give player (allowed: bomb, buckets)" in err[0], err
    no_target = no_player.replace("    target: bomb\n", "")
    assert main(["validate", str(write_yaml(no_target))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "objects.bomb.pick: nearest needs a player (allowed without one: " \
        "all, lowest, highest, leftmost, rightmost, largest)" in err[0], err


@pytest.mark.parametrize("detector", DETECTORS)
def test_excluded_rectangles_and_a_union_of_regions(detector):
    """Tennis: the court's side lines share the player's colour; excluded, the player's box is
    the player's. ``regions``: only their union is searched."""
    frame = np.zeros((60, 64), dtype=np.uint8)
    frame[20:24, 30:36] = 9  # the player
    frame[:, 2] = frame[:, 61] = 9  # the side lines
    frame[50, 20] = 9  # a dot low in the middle
    _one = functools.partial(_see, detector=detector)
    s = _one({"colours": [9]}, frame)
    assert (s["o_x"], s["o_y"]) == (31.5, 29.5)  # the lines widen it to the whole court
    s = _one({"colours": [9], "exclude": [[0, 60, 0, 4], [0, 60, 60, 64]]}, frame)
    assert (s["o_x"], s["o_y"]) == (27.5, 35.0)  # the player and the dot
    s = _one({"colours": [9], "rows": [10, 60], "regions": [[10, 40, 4, 60]]}, frame)
    assert (s["o_x"], s["o_y"]) == (32.5, 21.5)  # the player only
    s = _one({"colours": [9], "rows": [10, 60], "regions": [[10, 40, 4, 60], [45, 55, 10, 30]],
              "pick": "lowest", "band": 3}, frame)
    assert (s["o_x"], s["o_y"]) == (20.0, 50.0)  # the dot, in the second rectangle
    s = _one({"colours": [9], "exclude": [[0, 60, 30, 64]]}, frame)
    assert (s["o_x"], s["o_y"]) == (11.0, 29.5)  # a line and the dot: the rest left out


def test_bad_rectangles_are_one_line(write_yaml, capsys):
    bomb = "bomb: {not_colours: [[82, 126, 45]], rows: [53, 146], columns: [8, 152]"
    cases = {
        "regions: [[60, 200, 8, 100]]": "regions[0] [60, 200, 8, 100] must lie inside rows "
                                        "[53, 146] and columns [8, 152]",
        "exclude: [[0, 10, 5, 5]]": "exclude[0] must be [top, bottom, left, right) with "
                                    "0 <= top < bottom and 0 <= left < right, got [0, 10, 5, 5]",
    }
    for keys, message in cases.items():
        bad = write_yaml(SPEC.replace(bomb, f"{bomb}, {keys}"))
        assert main(["validate", str(bad)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "perception.params.objects.bomb" in err[0], err
        assert message in err[0], (keys, err)
