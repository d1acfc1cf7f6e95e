"""The paper's perception (plugin pct_paper) on synthetic frames and on the real emulator.

Synthetic frames check the perceptions exactly (the landing point, the phase) and, fed
through the units of ``hierarchies/breakout-paper.yaml``, the paper's control (the target and
dead band by phase, the MD comparator and its wall rule); the emulator runs check that paddle and ball are found where
an independent oracle, the RAM (allowed in tests only; addresses annotated by OCAtari and AtariARI), puts them.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from pct_paper.perception import (
    BreakoutPaperParams,
    PaperPerceiver,
    PongPaperParams,
    line_landing,
)

from pct_core.binding.check import check_spec
from pct_core.binding.envs import register_ale
from pct_core.control.hierarchy import Hierarchy
from pct_core.plugins.registry import load_plugins
from pct_core.spec.load import load_spec

PAPER_YAML = Path(__file__).resolve().parents[2] / "hierarchies" / "breakout-paper.yaml"

RED = (200, 72, 72)


def breakout_frame(paddle_left: int, ball: tuple[int, int] | None, width: int = 16) -> np.ndarray:
    """A black frame with a Breakout paddle (rows 189-192) and a 2x4 ball at (left x, top y)."""
    frame = np.zeros((210, 160, 3), np.uint8)
    frame[189:193, paddle_left:paddle_left + width] = RED
    if ball is not None:
        x, y = ball
        frame[y:y + 4, x:x + 2] = RED
    frame[57:93, 8:152] = (66, 72, 200)  # bricks: outside the crop, never seen
    return frame


def perceiver(**params) -> PaperPerceiver:
    p = PaperPerceiver(BreakoutPaperParams(**params), None, "x")
    p.reset(breakout_frame(72, None))
    return p


class Controlled:
    """The perceiver with breakout-paper.yaml's units: signals plus the paper's control values."""

    def __init__(self, yaml_text: str | None = None, tmp_path: Path | None = None) -> None:
        path = PAPER_YAML
        if yaml_text is not None:
            path = tmp_path / "paper.yaml"
            path.write_text(yaml_text, encoding="utf-8")
        self.hierarchy = Hierarchy(check_spec(load_spec(path), load_plugins()))
        self.hierarchy.reset(0)
        self.perceiver = perceiver()

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        s = self.perceiver.perceive(frame)
        self.hierarchy.step({**s, "press_rate": 0.0})
        units = self.hierarchy.units
        target = units["target"].output
        return {**s, "target_x": target, "target_dx": target - s["paddle_x"],
                "dead_band": units["band"].output, "move_direction": units["md"].output}


def test_line_landing_is_the_straight_line_without_reflections():
    assert line_landing(10.0, 100.0, 12.0, 104.0, 188.0) == pytest.approx(12.0 + 84 * 0.5)
    assert line_landing(10.0, 100.0, 6.0, 104.0, 188.0) == pytest.approx(6.0 - 84.0)  # off-field
    assert line_landing(10.0, 100.0, 10.0, 104.0, 188.0) == 10.0  # straight down


def test_one_object_means_press_fire_and_two_are_paddle_and_ball():
    p = perceiver()
    s = p.perceive(breakout_frame(40, None))
    assert s["objects"] == 1 and s["one_object"] == 1 and s["ball_present"] == 0
    assert s["paddle_x"] == 48.0 and s["paddle_y"] == 189 and s["paddle_width"] == 16
    s = p.perceive(breakout_frame(40, (100, 120)))
    assert s["objects"] == 2 and s["one_object"] == 0 and s["ball_present"] == 1
    assert (s["ball_x"], s["ball_y"]) == (101.0, 120.0)  # box centre x + w/2, top y


def test_descending_targets_the_landing_point_with_a_6px_dead_band():
    p = Controlled()
    p.perceive(breakout_frame(40, (100, 120)))
    s = p.perceive(breakout_frame(40, (102, 124)))  # down and right, 2 px per 4 rows
    assert s["ball_descending"] == 1
    assert s["landing_x"] == pytest.approx(103.0 + (188 - 124) * 0.5)
    assert s["target_x"] == s["landing_x"] and s["dead_band"] == 6.0
    assert s["target_dx"] == pytest.approx(s["landing_x"] - 48.0)
    assert s["move_direction"] == 1.0
    # within 6 px of the landing point: no press
    p = Controlled()
    p.perceive(breakout_frame(40, (50, 120)))
    s = p.perceive(breakout_frame(40, (50, 124)))
    assert s["landing_x"] == 51.0 and abs(s["target_dx"]) < 6 and s["move_direction"] == 0.0
    s = p.perceive(breakout_frame(40, (48, 128)))  # landing 49 - 60/2 = 19: far left
    assert s["move_direction"] == -1.0


def test_the_papers_division_by_zero_landing_is_an_option():
    frames = [breakout_frame(40, (100, 120)), breakout_frame(40, (100, 124))]  # straight down
    p = perceiver()
    assert [p.perceive(f) for f in frames][-1]["landing_x"] == 101.0  # the true intersection
    p = perceiver(degenerate_landing=14.0)  # the paper's code: x = 5 of its crop
    assert [p.perceive(f) for f in frames][-1]["landing_x"] == 14.0


def test_ascending_recentres_with_half_the_paddle_as_dead_band():
    p = Controlled()
    p.perceive(breakout_frame(100, (30, 150)))
    s = p.perceive(breakout_frame(100, (32, 146)))
    assert s["ball_descending"] == 0 and s["target_x"] == 79.0 and s["dead_band"] == 8.0
    assert s["move_direction"] == -1.0  # paddle centre 108: go left to the middle
    p.perceive(breakout_frame(64, (34, 142)))
    s = p.perceive(breakout_frame(64, (36, 138)))  # centre 72: 7 px off, inside 8
    assert s["move_direction"] == 0.0
    s = p.perceive(breakout_frame(63, (38, 134), width=12))  # a 12-px paddle: band 6
    assert s["dead_band"] == 6.0 and s["target_dx"] == 10.0 and s["move_direction"] == 1.0


def test_no_right_press_at_the_right_wall_and_the_multi_mode_band(tmp_path):
    p = Controlled()
    p.perceive(breakout_frame(136, (100, 120)))  # paddle centre 144
    s = p.perceive(breakout_frame(136, (110, 124)))
    assert s["target_dx"] > 6 and s["move_direction"] == 1.0
    # the paddle slides under the right wall (x up to 159); the crop cuts it at 149
    s = p.perceive(breakout_frame(142, (120, 128)))  # 142-149 seen: centre 146 > 145
    assert s["paddle_width"] == 8 and s["paddle_x"] == 146.0
    assert s["target_dx"] > 6 and s["move_direction"] == 0.0
    # the paper's "multi" rule: stop when |bx - fx| + 5 < w/2 - 0.25, i.e. |d| < 2.75 px
    text = PAPER_YAML.read_text(encoding="utf-8")
    approach = "inputs: [{signal: paddle_width, scale: 0.5}, 6.0]"
    assert approach in text
    p = Controlled(text.replace(approach, "inputs: [{signal: paddle_width, scale: 0.5}, "
                                          "{signal: paddle_width, scale: 0.5, offset: -5.25}]"),
                   tmp_path)
    p.perceive(breakout_frame(40, (51, 120)))
    s = p.perceive(breakout_frame(40, (51, 124)))
    assert s["dead_band"] == 2.75 and s["target_dx"] == 4.0 and s["move_direction"] == 1.0


def test_unchanged_height_zero_or_many_objects_keep_the_last_control_signals():
    p = Controlled()
    p.perceive(breakout_frame(40, (100, 120)))
    before = p.perceive(breakout_frame(40, (102, 124)))
    same_row = p.perceive(breakout_frame(44, (104, 124)))  # the ball did not move vertically
    for name in ("target_x", "move_direction", "ball_descending", "landing_x"):
        assert same_row[name] == before[name], name
    assert before["ball_moved"] == 1.0 and same_row["ball_moved"] == 0.0
    assert same_row["paddle_x"] == 52.0 and same_row["ball_x"] == 105.0
    empty = p.perceive(np.zeros((210, 160, 3), np.uint8))
    assert empty["objects"] == 0 and empty["paddle_x"] == 52.0 and empty["ball_present"] == 0
    frame = breakout_frame(44, (104, 128))
    frame[150:154, 20:22] = RED  # a third object
    many = p.perceive(frame)
    assert many["objects"] == 3 and many["target_x"] == before["target_x"]


def test_grayscale_frames_give_the_same_signals():
    p, q = perceiver(), perceiver()
    for ball in [(100, 120), (102, 124), (104, 128)]:
        rgb = breakout_frame(40, ball)
        gray = rgb @ np.array([0.299, 0.587, 0.114])
        assert p.perceive(rgb) == q.perceive(gray.astype(np.uint8))


# ---------------------------------------------------------------- the real emulator


def make(env_id: str) -> gym.Env:
    register_ale()
    return gym.make(env_id, disable_env_checker=True)


def test_breakout_paddle_and_ball_agree_with_the_ram():
    env = make("BreakoutNoFrameskip-v4")
    frame, _ = env.reset(seed=0)
    p = PaperPerceiver(BreakoutPaperParams(), None, "x")
    p.reset(frame)
    counts: Counter[str] = Counter()
    for _ in range(2500):
        ram = env.unwrapped.ale.getRAM()
        bx, px = int(ram[99]) - 49, int(ram[72]) - 47
        action = 1 if ram[101] == 0 else 2 if bx > px + 9 else 3 if bx < px + 5 else 0
        frame, _, terminated, truncated, _ = env.step(action)
        s = p.perceive(frame)
        ram = env.unwrapped.ale.getRAM()
        bx, by, px = int(ram[99]) - 49, int(ram[101]) + 9, int(ram[72]) - 47
        if ram[101] != 0 and 94 <= by <= 184:  # the ball is in the crop, above the paddle
            counts["ball"] += 1
            if s["objects"] == 2:
                counts["found"] += 1
                counts["x_ok"] += abs(s["ball_x"] - (bx + 1)) <= 0.5  # 2 px wide: x + w/2
                counts["y_ok"] += s["ball_y"] == by
        elif ram[101] != 0 and by < 90:  # among or above the bricks: only the paddle is seen
            counts["hidden"] += 1
            counts["one"] += s["one_object"] == 1
        if 9 <= px and px + 16 <= 150 and s["paddle_width"] == 16:  # not cut by the crop
            counts["paddle"] += 1
            counts["paddle_ok"] += s["paddle_x"] == px + 8
        if terminated or truncated:
            break
    env.close()
    assert counts["ball"] > 1500 and counts["paddle"] > 1500, counts
    assert counts["found"] >= 0.97 * counts["ball"], counts
    assert counts["x_ok"] == counts["y_ok"] == counts["found"], counts
    assert counts["one"] == counts["hidden"], counts
    assert counts["paddle_ok"] == counts["paddle"], counts


def test_pong_paddle_and_ball_agree_with_the_ram():
    env = make("PongNoFrameskip-v4")
    frame, _ = env.reset(seed=0)
    p = PaperPerceiver(PongPaperParams(), None, "y")
    p.reset(frame)
    counts: Counter[str] = Counter()
    for _ in range(2500):
        ram = env.unwrapped.ale.getRAM()
        by, top = int(ram[54]) - 14, int(ram[51]) - 13
        action = 2 if by + 2 < top + 6 else 3 if by + 2 > top + 10 else 0  # RIGHT up, LEFT down
        frame, _, terminated, truncated, _ = env.step(action)
        s = p.perceive(frame)
        ram = env.unwrapped.ale.getRAM()
        bx, by, top = int(ram[49]) - 49, int(ram[54]) - 14, int(ram[51]) - 13
        if 22 <= bx <= 136 and 36 <= by <= 188:  # in the crop, clear of both paddles
            counts["ball"] += 1
            if s["objects"] == 2:
                counts["found"] += 1
                counts["x_ok"] += s["ball_x"] == bx
                counts["y_ok"] += abs(s["ball_y"] - (by + 2)) <= 1  # RAM y is +-1
        if 36 <= top <= 176:  # the paddle clear of the borders: 16 rows, centre top + 8
            counts["paddle"] += 1
            counts["paddle_ok"] += abs(s["paddle_y"] - (top + 8)) <= 1
        if terminated or truncated:
            break
    env.close()
    assert counts["ball"] > 1500 and counts["paddle"] > 1500, counts
    assert counts["found"] >= 0.97 * counts["ball"], counts
    assert counts["x_ok"] == counts["y_ok"] == counts["found"], counts
    assert counts["paddle_ok"] >= 0.995 * counts["paddle"], counts


def test_annotations_show_the_boxes_and_the_target():
    p = perceiver()
    p.perceive(breakout_frame(40, (100, 120)))
    p.perceive(breakout_frame(40, (102, 124)))
    labels = [shape.label for shape in p.annotations()]
    assert labels == ["paddle", "ball", "landing"]
