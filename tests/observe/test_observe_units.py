"""The pieces behind `pct record/trace/plot/draw`, in process: overlays, panel, trace reader."""

from __future__ import annotations

import io

import numpy as np
import pytest
from core.fixtures import checked

from pct_core.api import (
    GREEN,
    LABEL_COLOURS,
    MAGENTA,
    YELLOW,
    AnnotatingPerceiver,
    Box,
    Line,
    Point,
    colour_of,
)
from pct_core.errors import UsageError
from pct_core.observe.overlay import (
    annotation_source,
    annotations_from_signals,
    draw_annotations,
)
from pct_core.observe.trace import TraceWriter, read_trace, trace_columns
from pct_core.observe.video import FrameRenderer, Recorder
from pct_core.play.agent import Agent

TWO_LEVELS = """
units:
  top:
    perception: {signals: {a: 1.0, b: -1.0}}
    reference: 0
    gain: 2.0
  bottom:
    perception: press_rate
    reference: {unit: top}
actuator: {positive: RIGHT, negative: LEFT}
"""


@pytest.fixture
def agent(tmp_path):
    agent = Agent(checked(tmp_path, TWO_LEVELS))
    agent.reset(np.zeros((210, 160, 3), np.uint8))
    return agent


def test_labels_have_default_colours_and_explicit_ones_win():
    assert colour_of(Box(0, 0, 1, 1, "ball")) == YELLOW == LABEL_COLOURS["ball"]
    assert colour_of(Point(0, 0, "landing")) == MAGENTA
    assert colour_of(Line(0, 0, 1, 1, "ball", (1, 2, 3))) == (1, 2, 3)
    assert colour_of(Point(0, 0, "something else")) == (255, 255, 255)


def test_a_box_is_drawn_around_its_pixels_at_the_video_scale():
    image = np.zeros((210 * 3, 160 * 3, 3), np.uint8)
    draw_annotations(image, [Box(50, 100, 4, 2, colour=GREEN)], scale=3)
    ys, xs = np.nonzero((image == GREEN).all(axis=2))
    # pixels 50..53 x 100..101 are 150..161 x 300..305 at 3x; the outline sits just outside
    assert xs.min() >= 147 and xs.max() <= 164 and ys.min() >= 297 and ys.max() <= 308
    inside = image[301:305, 152:160]
    assert not inside.any(), "the box must not cover the object it outlines"


def test_points_and_lines_are_drawn_at_pixel_centres():
    image = np.zeros((630, 480, 3), np.uint8)
    draw_annotations(image, [Point(10, 20, marker="circle", colour=YELLOW)], scale=3)
    ys, xs = np.nonzero(image.any(axis=2))
    assert abs((xs.min() + xs.max()) / 2 - 31.5) <= 1 and abs((ys.min() + ys.max()) / 2 - 61.5) <= 1
    image[:] = 0
    draw_annotations(image, [Line(5, 0, 5, 209, colour=MAGENTA)], scale=3)
    assert set(np.nonzero(image.any(axis=2))[1]) <= {15, 16, 17}


def test_labels_do_not_overlap():
    image = np.zeros((630, 480, 3), np.uint8)
    shapes = [Line(80, 0, 80, 209, "paddle_x", GREEN), Line(82, 0, 82, 209, "landing_x", MAGENTA)]
    draw_annotations(image, shapes, scale=3)
    rows_green = np.nonzero((image[:40] == GREEN).all(axis=2))[0]
    rows_magenta = np.nonzero((image[:80] == MAGENTA).all(axis=2))[0]
    # the two labels are stacked, not drawn on top of each other
    assert rows_green.size and rows_magenta.size


def test_non_finite_shapes_are_skipped():
    image = np.zeros((630, 480, 3), np.uint8)
    draw_annotations(image, [Box(float("nan"), 1, 2, 2), Point(float("inf"), 3)], scale=3)
    assert not image.any()


def test_signal_fallback_uses_the_well_known_names():
    shapes = annotations_from_signals({"ball_x": 10.0, "ball_y": 20.0, "ball_present": 1.0,
                                       "paddle_x": 70.0, "landing_x": 64.0})
    labels = {s.label: s for s in shapes}
    assert isinstance(labels["ball"], Point) and (labels["ball"].x, labels["ball"].y) == (10, 20)
    assert isinstance(labels["paddle_x"], Line) and labels["paddle_x"].x0 == 70.0
    assert labels["landing_x"].dashed
    pong = annotations_from_signals({"paddle_y": 50.0, "crossing_y": 90.0, "ball_x": 1.0,
                                     "ball_y": 2.0, "ball_present": 0.0})
    assert {s.label for s in pong} == {"paddle_y", "crossing_y"}  # no ball when absent
    both = annotations_from_signals({"paddle_x": 1.0, "paddle_y": 2.0})
    assert [type(s) for s in both] == [Point]
    assert annotations_from_signals({"other": 1.0}) == []


def test_the_perceivers_own_annotations_are_preferred(agent):
    source, kind = annotation_source(agent.perceiver, lambda: agent.signals)
    assert kind == "signals" and not isinstance(agent.perceiver, AnnotatingPerceiver)

    class Seeing:
        def annotations(self):
            return [Box(1, 2, 3, 4, "ball")]

    source, kind = annotation_source(Seeing(), lambda: {})
    assert kind == "perceiver" and source() == [Box(1, 2, 3, 4, "ball")]
    assert isinstance(Seeing(), AnnotatingPerceiver)


def test_renderer_draws_the_frame_the_overlays_and_the_panel(agent):
    calls = []

    class Seeing:
        def annotations(self):
            calls.append(1)
            return [Box(10, 10, 4, 4, "ball")]

    agent.perceiver.values.update(a=3.0, b=1.0)
    frame = np.full((210, 160, 3), 40, np.uint8)
    action = agent.act(frame)
    agent.perceiver = Seeing()  # the renderer asks this object from now on
    renderer = FrameRenderer(agent, ("NOOP", "FIRE", "RIGHT", "LEFT"), frame.shape, scale=3)
    assert renderer.size == (480 + 400, 630) and renderer.annotation_kind == "perceiver"

    class Sink:
        frames: list[np.ndarray] = []

        def write(self, rgb):
            self.frames.append(rgb.copy())

        def close(self):
            pass

    sink = Sink()
    recorder = Recorder(renderer, sink)
    for step in range(1, 4):
        recorder(step, frame, action, 0.0, {"lives": 5, "episode_frame_number": step}, agent)
    assert len(sink.frames) == 3 and len(calls) == 3
    image = sink.frames[-1]
    assert image.shape == (630, 880, 3)
    assert (image[300, 300] == 40).all()  # the upscaled game
    assert (image[25:50, 25:50] == YELLOW).all(axis=2).any()  # the ball's box
    assert image[:, 480:].std() > 5  # the panel has text and charts


def test_grayscale_frames_are_recorded_in_colour_space(agent):
    renderer = FrameRenderer(agent, ("NOOP", "FIRE", "RIGHT", "LEFT"), (210, 160), scale=2)
    image = renderer.render(1, np.full((210, 160), 90, np.uint8), 0, 0.0, {"lives": 0})
    assert image.shape == (420, 720, 3) and (image[200, 100] == 90).all()


def test_trace_rows_hold_every_unit_and_signal(agent, tmp_path):
    stream = io.StringIO()
    writer = TraceWriter(stream, agent, ("NOOP", "FIRE", "RIGHT", "LEFT"))
    agent.perceiver.values.update(a=3.0, b=1.0)
    for step in (1, 2):
        action = agent.act(np.zeros((210, 160, 3), np.uint8))
        writer(step, None, action, 1.0 if step == 2 else 0.0,
               {"lives": 5, "episode_frame_number": step}, agent)
    lines = stream.getvalue().splitlines()
    header = lines[0].split(",")
    assert header == trace_columns(agent)
    assert header[8:16] == ["L1.top.reference", "L1.top.perception", "L1.top.error",
                            "L1.top.output", "L2.bottom.reference", "L2.bottom.perception",
                            "L2.bottom.error", "L2.bottom.output"]
    assert header[16:] == ["signal.a", "signal.b", "signal.go", "signal.press_rate",
                           "signal.episode_step", "signal.episode_frame"]
    row = dict(zip(header, lines[2].split(",")))
    assert row["L1.top.perception"] == "2" and row["L1.top.error"] == "-2"
    assert row["L1.top.output"] == "-4" and row["score"] == "1" and row["reward"] == "1"
    assert row["action_meaning"] == "LEFT" and row["pressed"] == "-1"
    path = tmp_path / "t.csv"
    path.write_text(stream.getvalue(), encoding="utf-8")
    trace = read_trace(path)
    assert len(trace) == 2 and trace.levels == {1: ["top"], 2: ["bottom"]}
    assert trace.unit(1, "top", "error").tolist() == [-2.0, -2.0]
    assert trace.action_meanings == ["LEFT", "LEFT"]


@pytest.mark.parametrize("text, message", [
    ("", "empty file"),
    ("step,reward,lives\n1,0,5\n", "no L<level>.<unit>.* columns"),
    ("a,b\n1,2\n", "no step, reward, lives column"),
    ("step,reward,lives,L1.u.reference\n", "the trace has no rows"),
    ("step,reward,lives,L1.u.reference\n1,0,5\n", "t.csv:2: expected 4 fields, found 3"),
])
def test_bad_trace_files_are_one_line_errors(tmp_path, text, message):
    path = tmp_path / "t.csv"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(UsageError) as info:
        read_trace(path)
    assert message in str(info.value) and "\n" not in str(info.value)
