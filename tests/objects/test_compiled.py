"""The optional compiled detector (``detector: numba``) sees exactly what the default one sees."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from support import HIERARCHIES

from pct_core.api import EnvInfo
from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.errors import PerceptionError
from pct_core.play.agent import Agent
import pct_objects
from pct_objects.params import ObjectsParams
from pct_objects.perception import ObjectsPerceiver

numba = pytest.importorskip("numba", reason="numba is not installed (pip install 'pctagent[fast]')")

PICKS = ("all", "lowest", "highest", "rightmost", "leftmost")


def _edge(pick: str, **keys) -> dict:
    """``keys`` (band, split_wider) for a pick that keeps one of several, none for ``all``
    (where they are refused)."""
    return {"pick": pick, **({} if pick == "all" else keys)}


def _both(params: dict, info: EnvInfo) -> tuple[ObjectsPerceiver, ObjectsPerceiver]:
    default = ObjectsPerceiver(ObjectsParams.model_validate(params), info)
    fast = ObjectsPerceiver(ObjectsParams.model_validate({**params, "detector": "numba"}), info)
    return default, fast


def _random_frames(rng: np.random.Generator, shape: tuple[int, ...], field, others, steps: int):
    """Frames of a plain field with drifting, jumping, vanishing blobs of a few colours."""
    blobs = rng.integers(0, shape[1], size=(5, 2)).astype(float)
    frame = np.empty(shape, dtype=np.uint8)
    for _ in range(steps):
        blobs += rng.normal(0, 3, size=blobs.shape)
        if rng.random() < 0.1:
            blobs[rng.integers(5)] = rng.integers(0, shape[1], size=2)
        frame[...] = field
        for y, x in blobs[: rng.integers(0, 6)]:
            y, x = int(y) % shape[0], int(x) % shape[1]
            frame[y:y + rng.integers(1, 5), x:x + rng.integers(1, 14)] = \
                others[rng.integers(len(others))]
        if rng.random() < 0.05:
            frame[: shape[0] // 2] = others[0]  # a flash: bigger than max_size
        yield frame


@pytest.mark.parametrize("rgb", [False, True], ids=["gray", "rgb"])
@pytest.mark.parametrize("pick", PICKS)
def test_compiled_boxes_and_signals_equal_the_default_detectors(rgb, pick):
    rng = np.random.default_rng(PICKS.index(pick) + 10 * rgb)
    shape = (60, 64, 3) if rgb else (60, 64)
    field, others = ((50, 60, 70), [(1, 2, 3), (9, 9, 9), (50, 60, 71)]) if rgb else (50, [1, 9, 51])
    key = (lambda c: list(c)) if rgb else (lambda c: c)
    info = EnvInfo("test", shape, "rgb" if rgb else "grayscale", 1, ("NOOP", "RIGHT", "LEFT"))
    params = {
        "player": "p", "target": "t",
        "objects": {
            # one colour (the vectorised path for gray), not-colour, several colours
            "p": {"not_colours": [key(field)], "rows": [52, 60]},
            "t": {"not_colours": [key(field)], "rows": [3, 52], "columns": [2, 61],
                  **_edge(pick, band=6), "max_size": 20, "extent": True},
            "a": {"colours": [key(others[1])], "rows": [0, 60], **_edge(pick, band=3)},
            "b": {"colours": [key(others[0]), key(others[2])], "rows": [5, 55], "columns": [7, 60],
                  **_edge(pick, split_wider=4), "max_size": 25},
            # connected blobs: size filters (with the pick, the split), the largest blob
            "m": {"not_colours": [key(field)], "rows": [1, 58], "columns": [3, 63],
                  "min_area": 6, "max_area": 30, **_edge(pick, band=4, split_wider=5)},
            "n": {"colours": [key(others[1])], "rows": [0, 60], "pick": pick, "max_area": 12},
            "L": {"colours": [key(others[0]), key(others[1])], "rows": [2, 59], "pick": "largest",
                  "extent": True},
            "M": {"not_colours": [key(field)], "rows": [0, 60], "pick": "largest", "min_area": 3,
                  "max_area": 40, "max_size": 30},
            # several rectangles: a union, excluded ones (some reaching out of the region)
            "R": {"not_colours": [key(field)], "rows": [2, 58], "columns": [1, 63],
                  "regions": [[2, 30, 1, 20], [20, 58, 15, 40], [40, 50, 50, 63]],
                  "exclude": [[25, 45, 10, 30]], **_edge(pick, band=5, split_wider=4),
                  "extent": True},
            "X": {"colours": [key(others[1]), key(others[2])], "rows": [0, 60],
                  "exclude": [[0, 60, 0, 6], [10, 20, 30, 70]], "min_area": 4, "pick": pick},
            "Y": {"not_colours": [key(field)], "rows": [5, 60], "pick": "largest",
                  "regions": [[5, 60, 0, 32]], "exclude": [[30, 35, 0, 64]]},
        }}
    default, fast = _both(params, info)
    seen = filtered = masked = 0
    for step, frame in enumerate(_random_frames(rng, shape, field, others, 150)):
        if step == 0:
            default.reset(frame)
            fast.reset(frame)
        a, b = dict(default.perceive(frame)), dict(fast.perceive(frame))
        assert [t.rect for t in fast.tracks] == [t.rect for t in default.tracks], (pick, step)
        assert list(b) == list(a) and b == a, (pick, step)
        assert fast.annotations() == default.annotations()
        seen += b["t_present"] + b["b_present"]
        filtered += b["m_present"] + b["n_present"] + b["L_present"] + b["M_present"]
        masked += b["R_present"] + b["X_present"] + b["Y_present"]
    assert 0 < seen < 300  # seen and not seen, both
    assert 0 < filtered < 600 and 0 < masked < 450


@pytest.mark.parametrize("layout", ["x-walls-line", "y", "y-line-walls", "no-target",
                                    "no-player"])
def test_compiled_signals_equal_the_python_bookkeeping_for_every_layout(layout):
    """The compiled bookkeeping (tracks, velocities over several steps, the crossing with
    reflections, a vertical axis, a fixed line, no target) gives the Python one's numbers."""
    rng = np.random.default_rng(100 + len(layout))
    shape = (64, 60)
    info = EnvInfo("test", shape, "grayscale", 1, ("NOOP", "RIGHT", "LEFT"))
    vertical = layout.startswith("y")
    player = ({"not_colours": [50], "columns": [54, 60]} if vertical
              else {"not_colours": [50], "rows": [56, 64]})
    target = ({"not_colours": [50], "columns": [0, 54], "pick": "nearest", "band": 5,
               "max_jump": 6.0} if vertical
              else {"not_colours": [50], "rows": [0, 56], "pick": "nearest", "band": 5,
                    "max_jump": 6.0})
    params: dict = {"player": "p", "axis": "y" if vertical else "x", "velocity_steps": 4,
                    "objects": {"p": player, "t": target,
                                "c": {"colours": [9], "rows": [10, 50], "pick": "all",
                                      "extent": True}}}
    if layout == "no-player":
        del params["player"]
        params["objects"]["t"]["pick"] = "lowest"
    elif layout != "no-target":
        params["target"] = "t"
    if "line" in layout:
        params["line"] = 53.5
    if "walls" in layout:
        params["walls"] = [3.0, 41.0]
    default, fast = _both(params, info)
    seen = 0
    for step, frame in enumerate(_random_frames(rng, shape, 50, [1, 9, 51], 300)):
        if step % 100 == 0:  # a few episodes: the reset forgets the histories
            default.reset(frame)
            fast.reset(frame)
        a, b = dict(default.perceive(frame)), dict(fast.perceive(frame))
        assert list(b) == list(a) and b == a, (layout, step)
        assert [(t.rect, t.x, t.y, t.vx, t.vy) for t in fast.tracks] == \
            [(t.rect, t.x, t.y, t.vx, t.vy) for t in default.tracks], (layout, step)
        assert fast.crossing == default.crossing and fast.annotations() == default.annotations()
        seen += b["t_present"]
    assert 0 < seen < 300


@pytest.mark.parametrize("width", [64, 62])
def test_compiled_regions_of_any_width_and_alignment(width):
    """Narrow and wide regions starting and ending anywhere (in or across 8-pixel blocks:
    vectorised loops' edges), with a one-gray-level colour or not-colour key, give the default
    detector's boxes."""
    rng = np.random.default_rng(width)
    shape = (48, width)
    info = EnvInfo("test", shape, "grayscale", 1, ("NOOP", "RIGHT", "LEFT"))
    objects: dict = {"p": {"not_colours": [50], "rows": [40, 48]}}
    for i, (left, right) in enumerate([(3, 6), (0, 8), (5, 13), (7, 9), (8, 16), (9, 62),
                                       (1, 2), (15, 17)]):
        for j, pick in enumerate(("all", "lowest", "rightmost", "leftmost", "highest")):
            objects[f"o{i}{j}n"] = {"not_colours": [50], "rows": [0, 40],
                                    "columns": [left, right], **_edge(pick, band=3)}
            objects[f"o{i}{j}c"] = {"colours": [9], "rows": [0, 40], "columns": [left, right],
                                    **_edge(pick, band=2)}
    default, fast = _both({"player": "p", "objects": objects}, info)
    # 137 = 9 ^ 0x80 and 178 = 50 ^ 0x80: a test that looked at 7 bits of a byte would take them
    for step, frame in enumerate(_random_frames(rng, shape, 50, [1, 9, 51, 137, 178], 120)):
        if step == 0:
            default.reset(frame)
            fast.reset(frame)
        a, b = dict(default.perceive(frame)), dict(fast.perceive(frame))
        assert [t.rect for t in fast.tracks] == [t.rect for t in default.tracks], step
        assert b == a, step


@pytest.mark.parametrize("name", ["kaboom-objects.yaml", "lostluggage-objects.yaml"])
def test_compiled_detector_gives_the_same_signals_on_the_real_game(name):
    checked = load_checked_spec(HIERARCHIES / name)
    fast = ObjectsPerceiver(checked.params.model_copy(update={"detector": "numba"}),
                            checked.env_info)
    env = make_env(checked.spec.env)
    agent = Agent(checked)  # the default detector plays; the compiled one watches
    frame, _ = env.reset(seed=0)
    agent.reset(frame)
    fast.reset(frame)
    for _ in range(1500):
        action = agent.act(frame)
        seen = dict(fast.perceive(frame))
        assert seen == {name: agent.signals[name] for name in seen}  # (+ the actuator's signals)
        frame, *_ = env.step(action)
    env.close()


def test_without_numba_the_compiled_detector_fails_in_one_line(monkeypatch, write_yaml):
    monkeypatch.setitem(sys.modules, "numba", None)  # import numba -> ImportError
    monkeypatch.delitem(sys.modules, "pct_objects._kernel", raising=False)
    monkeypatch.delattr(pct_objects, "_kernel", raising=False)
    text = (HIERARCHIES / "kaboom-objects.yaml").read_text(encoding="utf-8")
    spec = write_yaml(text.replace("    player: buckets", "    player: buckets\n    detector: numba"))
    with pytest.raises(PerceptionError) as error:
        Agent(load_checked_spec(spec))
    message = str(error.value)
    assert "\n" not in message and "pip install 'pctagent[fast]'" in message


def test_velocities_per_frame_are_the_per_step_ones_over_the_frameskip_in_both_detectors():
    """``velocity_unit: frame`` divides every velocity by the frameskip (so ``target_steps``
    counts frames); the compiled detector gives the same numbers as the default one."""
    rng = np.random.default_rng(7)
    shape = (64, 60)
    info = EnvInfo("test", shape, "grayscale", 4, ("NOOP", "RIGHT", "LEFT"))
    params: dict = {"player": "p", "target": "t", "velocity_steps": 3,
                    "objects": {"p": {"not_colours": [50], "rows": [56, 64]},
                                "t": {"not_colours": [50], "rows": [0, 56], "pick": "nearest",
                                      "band": 5, "max_jump": 6.0}}}
    per_step, _ = _both(params, info)
    default, fast = _both({**params, "velocity_unit": "frame"}, info)
    moving = 0
    for step, frame in enumerate(_random_frames(rng, shape, 50, [1, 9, 51], 200)):
        if step == 0:
            for perceiver in (per_step, default, fast):
                perceiver.reset(frame)
        s, a, b = dict(per_step.perceive(frame)), dict(default.perceive(frame)), \
            dict(fast.perceive(frame))
        assert b == a, step
        for key in ("t_vx", "t_vy", "p_vx", "player_v"):
            assert a[key] == s[key] / 4
        moving += a["t_vy"] != 0
    assert moving > 20
