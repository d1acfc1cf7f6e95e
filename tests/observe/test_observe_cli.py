"""`pct record / trace / plot / draw` as a user runs them, on short real episodes: in this
process, and as a subprocess where the process matters (matplotlib shadowed on PYTHONPATH)."""

from __future__ import annotations

import csv
import re
import shutil
import subprocess
from pathlib import Path

import cv2
import pytest
from support import HIERARCHIES, ROOT, one_line_error, pct_inprocess, run_pct

from pct_core.binding.check import load_checked_spec
from pct_core.observe.trace import STEP_COLUMNS, UNIT_QUANTITIES

pytestmark = pytest.mark.slow(seconds=20)

FRAMES = 300
GAMES = ["breakout", "pong"]
SUMMARY = re.compile(r": (\d+) steps \(seed (\d+), score (-?[\d.]+), frames (\d+)\)")

try:
    import matplotlib  # noqa: F401
    HAVE_MATPLOTLIB = True
except ImportError:
    HAVE_MATPLOTLIB = False
try:
    import PIL  # noqa: F401
    HAVE_PILLOW = True
except ImportError:
    HAVE_PILLOW = False

needs_matplotlib = pytest.mark.skipif(not HAVE_MATPLOTLIB,
                                      reason="matplotlib is not installed (pctagent[plot])")


def spec(game: str) -> Path:
    path = HIERARCHIES / f"{game}.yaml"
    if not path.exists():
        pytest.skip(f"{path.name} is not in hierarchies/ yet")
    return path


def steps_of(result: subprocess.CompletedProcess[str]) -> int:
    match = SUMMARY.search(result.stdout)
    assert match, result.stdout
    return int(match.group(1))


@pytest.fixture(scope="module", params=GAMES)
def traced(request, tmp_path_factory):
    """A short real episode of each game traced to CSV (shared by the trace and plot tests)."""
    game = request.param
    out = tmp_path_factory.mktemp(f"trace-{game}") / "trace.csv"
    result = pct_inprocess("trace", str(spec(game)), "--max-frames", str(FRAMES), "--out", str(out))
    assert result.returncode == 0, result.stderr
    return game, out, result


@pytest.fixture(scope="module")
def breakout_trace(tmp_path_factory):
    """One short Breakout trace for the tests of options and errors."""
    out = tmp_path_factory.mktemp("trace") / "breakout.csv"
    result = pct_inprocess("trace", str(spec("breakout")), "--max-frames", str(FRAMES), "--out",
                           str(out))
    assert result.returncode == 0, result.stderr
    return out


# --------------------------------------------------------------------- record

@pytest.mark.parametrize("game", GAMES)
def test_record_writes_an_mp4_with_one_frame_per_step(game, tmp_path):
    out = tmp_path / "videos" / f"{game}.mp4"  # the directory is created
    result = pct_inprocess("record", str(spec(game)), "--max-frames", str(FRAMES), "--out",
                           str(out), "--still", "100")
    assert result.returncode == 0, result.stderr
    steps = steps_of(result)
    assert steps == FRAMES  # NoFrameskip: one agent step per emulator frame, no no-op start
    capture = cv2.VideoCapture(str(out))
    assert capture.isOpened()
    width, height = (int(capture.get(cv2.CAP_PROP_FRAME_WIDTH)),
                     int(capture.get(cv2.CAP_PROP_FRAME_HEIGHT)))
    assert (width, height) == (160 * 3 + 400, 210 * 3)
    assert int(capture.get(cv2.CAP_PROP_FRAME_COUNT)) == steps
    decoded = 0
    while True:
        ok, image = capture.read()
        if not ok:
            break
        assert image.shape == (height, width, 3)
        decoded += 1
    capture.release()
    assert decoded == steps
    still = cv2.imread(str(out.with_name(f"{game}-step100.png")))
    assert still is not None and still.shape == (height, width, 3)
    assert f"still: {out.with_name(f'{game}-step100.png')}" in result.stdout


def test_record_scale_sets_the_video_size(tmp_path):
    out = tmp_path / "small.mp4"
    result = pct_inprocess("record", str(spec("breakout")), "--max-frames", "30", "--scale", "2",
                           "--fps", "30", "--out", str(out))
    assert result.returncode == 0, result.stderr
    capture = cv2.VideoCapture(str(out))
    assert (int(capture.get(cv2.CAP_PROP_FRAME_WIDTH)),
            int(capture.get(cv2.CAP_PROP_FRAME_HEIGHT))) == (160 * 2 + 400, 210 * 2)
    assert int(capture.get(cv2.CAP_PROP_FRAME_COUNT)) == 30
    assert round(capture.get(cv2.CAP_PROP_FPS)) == 30


@pytest.mark.skipif(not HAVE_PILLOW, reason="Pillow is not installed (pctagent[gif])")
def test_record_writes_an_animated_gif(tmp_path):
    from PIL import Image

    out = tmp_path / "clip.gif"
    result = pct_inprocess("record", str(spec("breakout")), "--max-frames", "40", "--scale", "2",
                           "--out", str(out))
    assert result.returncode == 0, result.stderr
    with Image.open(out) as gif:
        assert gif.format == "GIF" and gif.is_animated
        assert gif.n_frames == steps_of(result) == 40
        assert gif.size == (160 * 2 + 400, 210 * 2)


def test_record_bad_extension_is_a_one_line_error(tmp_path):
    line = one_line_error(pct_inprocess("record", str(spec("breakout")), "--out",
                                        str(tmp_path / "video.avi")))
    assert "unknown extension '.avi'" in line and "(allowed: .mp4, .gif)" in line


def test_record_still_after_the_end_is_a_one_line_error(tmp_path):
    result = pct_inprocess("record", str(spec("breakout")), "--max-frames", "20", "--still", "50",
                           "--out", str(tmp_path / "v.mp4"))
    line = one_line_error(result)
    assert "--still 50: the episode ended after 20 steps" in line


def test_record_needs_out():
    result = pct_inprocess("record", str(spec("breakout")))
    line = one_line_error(result)
    assert "--out" in line


# --------------------------------------------------------------------- trace

def test_trace_has_one_row_per_step_and_the_documented_columns(traced):
    game, out, result = traced
    steps = steps_of(result)
    with open(out, newline="", encoding="utf-8") as stream:
        reader = csv.reader(stream)
        header = next(reader)
        rows = list(reader)
    assert len(rows) == steps == FRAMES
    assert [int(r[0]) for r in rows] == list(range(1, steps + 1))
    checked = load_checked_spec(spec(game))
    expected = list(STEP_COLUMNS)
    for name in checked.order:
        expected += [f"L{checked.levels[name]}.{name}.{q}" for q in UNIT_QUANTITIES]
    expected += [f"signal.{name}" for name in checked.signals] + ["signal.press_rate",
                                                                "signal.episode_step", "signal.episode_frame"]
    assert header == expected
    # every row is complete and numeric where it should be
    meanings = set(checked.env_info.action_meanings)
    for row in rows:
        assert len(row) == len(header)
        assert row[header.index("action_meaning")] in meanings
        for column, value in zip(header, row):
            if column != "action_meaning":
                float(value)
    # the error column is reference - perception
    for row in rows[:50]:
        for name in checked.order:
            level = checked.levels[name]
            ref, per, err = (float(row[header.index(f"L{level}.{name}.{q}")])
                             for q in ("reference", "perception", "error"))
            assert err == pytest.approx(ref - per, rel=1e-4, abs=1e-3)


def test_trace_columns_are_the_ones_docs_observing_names(traced):
    _, out, _ = traced
    doc = (ROOT / "docs" / "observing.md").read_text(encoding="utf-8")
    header = out.read_text(encoding="utf-8").splitlines()[0].split(",")
    for column in STEP_COLUMNS:
        assert f"`{column}`" in doc, f"docs/observing.md does not name the column {column}"
    for pattern in ("`L<level>.<unit>.reference`", "`L<level>.<unit>.perception`",
                    "`L<level>.<unit>.error`", "`L<level>.<unit>.output`", "`signal.<name>`"):
        assert pattern in doc
    assert all(c in STEP_COLUMNS or re.match(r"^(L\d+\.\w+\.\w+|signal\.\w+)$", c)
               for c in header)


def test_trace_score_matches_pct_run(traced):
    game, out, result = traced
    run = pct_inprocess("run", str(spec(game)), "--max-frames", str(FRAMES))
    assert run.returncode == 0, run.stderr
    run_score = float(re.search(r"score (-?[\d.]+)", run.stdout).group(1))
    with open(out, newline="", encoding="utf-8") as stream:
        rows = list(csv.DictReader(stream))
    assert float(rows[-1]["score"]) == run_score == float(SUMMARY.search(result.stdout).group(3))
    assert sum(float(r["reward"]) for r in rows) == run_score


def test_trace_is_deterministic(tmp_path):
    first, second = tmp_path / "a.csv", tmp_path / "b.csv"
    for out in (first, second):
        result = pct_inprocess("trace", str(spec("breakout")), "--max-frames", "200", "--seed", "3",
                               "--noop-max", "30", "--out", str(out))
        assert result.returncode == 0, result.stderr
    assert first.read_bytes() == second.read_bytes()


def test_trace_to_standard_output():
    result = pct_inprocess("trace", str(spec("breakout")), "--max-frames", "20", "--out", "-")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("step,frame,action,action_meaning,")
    assert len(lines) == 21
    assert "20 steps" in result.stderr


def test_trace_missing_spec_is_a_one_line_error(tmp_path):
    line = one_line_error(pct_inprocess("trace", "no-such.yaml", "--out", str(tmp_path / "t.csv")))
    assert line == "no-such.yaml: (top level): file not found"


# --------------------------------------------------------------------- plot

@needs_matplotlib
def test_plot_writes_a_png_with_one_panel_per_level(traced, tmp_path):
    game, trace, _ = traced
    out = tmp_path / "signals.png"
    result = pct_inprocess("plot", str(trace), "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    image = cv2.imread(str(out))
    assert image is not None and image.shape[0] > 400 and image.shape[1] > 800
    assert image.std() > 10  # not a blank picture
    assert f"{FRAMES} steps, 8 level(s)" in result.stdout  # the aim or shot units, then the tree


@needs_matplotlib
def test_plot_a_range_of_steps_as_svg(breakout_trace, tmp_path):
    trace = breakout_trace
    out = tmp_path / "zoom.svg"
    result = pct_inprocess("plot", str(trace), "--start", "50", "--end", "150", "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert "<svg" in out.read_text(encoding="utf-8")[:500]
    assert "101 steps" in result.stdout


@needs_matplotlib
def test_plot_empty_range_is_a_one_line_error(breakout_trace, tmp_path):
    trace = breakout_trace
    line = one_line_error(pct_inprocess("plot", str(trace), "--start", "5000", "--out",
                                        str(tmp_path / "x.png")))
    assert "no steps in the range 5000..end" in line


def test_plot_missing_trace_is_a_one_line_error(tmp_path):
    line = one_line_error(pct_inprocess("plot", str(tmp_path / "none.csv"), "--out",
                                        str(tmp_path / "x.png")))
    if HAVE_MATPLOTLIB:
        assert line.endswith("none.csv: file not found")


@needs_matplotlib
def test_plot_of_a_file_that_is_not_a_trace_is_a_one_line_error(tmp_path):
    bogus = tmp_path / "bogus.csv"
    bogus.write_text("a,b\n1,2\n", encoding="utf-8")
    line = one_line_error(pct_inprocess("plot", str(bogus), "--out", str(tmp_path / "x.png")))
    assert "bogus.csv: not a pct trace" in line


def test_plot_bad_extension_is_a_one_line_error(breakout_trace, tmp_path):
    trace = breakout_trace
    line = one_line_error(pct_inprocess("plot", str(trace), "--out", str(tmp_path / "x.jpg")))
    assert "unknown extension '.jpg'" in line and "(allowed: .png, .svg, .pdf)" in line


def test_plot_without_matplotlib_names_the_extra(breakout_trace, tmp_path):
    trace = breakout_trace
    fake = tmp_path / "site"
    (fake / "matplotlib").mkdir(parents=True)
    (fake / "matplotlib" / "__init__.py").write_text(
        "raise ImportError(\"No module named 'matplotlib'\")\n", encoding="utf-8")
    result = run_pct("plot", str(trace), "--out", str(tmp_path / "x.png"),
                     env={"PYTHONPATH": str(fake)})
    line = one_line_error(result)
    assert "pip install 'pctagent[plot]'" in line
    assert not (tmp_path / "x.png").exists()


# --------------------------------------------------------------------- draw

WIRED = """\
name: wired
env: {id: BreakoutNoFrameskip-v4}
perception: {plugin: breakout}
units:
  aim:
    perception: {signals: {paddle_x: 1.0, landing_x: -1.0}}
    reference: 0
    gain: 0.5
    output: {function: proportional, limit: [-6, 6]}
  speed:
    perception: paddle_vx
    reference: {unit: aim, scale: 2.0}
    gain: 1.5
    output: {function: leaky_integrator, slow: 4}
  follow:
    perception: {signals: {paddle_x: 0.5}, bias: 1.0}
    reference: {signal: ball_x}
  press:
    perception: press_rate
    reference: {unit: speed}
actuator: {input: press, positive: RIGHT, negative: LEFT}
"""

DOT_EDGE = re.compile(r"^\s*(\w+) -> (\w+) \[(.*)\];$")


def dot_edges(text: str) -> set[tuple[str, str, str]]:
    edges = set()
    for line in text.splitlines():
        match = DOT_EDGE.match(line)
        if match:
            label = re.search(r'label="([^"]*)"', match.group(3))
            edges.add((match.group(1), match.group(2), label.group(1) if label else ""))
    return edges


def test_draw_dot_has_the_golden_shape(write_yaml, tmp_path):
    path = write_yaml(WIRED)
    out = tmp_path / "tree.dot"
    result = pct_inprocess("draw", str(path), "--out", str(out))
    assert result.returncode == 0, result.stderr
    text = out.read_text(encoding="utf-8")
    assert text.startswith('digraph "wired" {') and text.rstrip().endswith("}")
    assert text.count("{") == text.count("}")
    assert dot_edges(text) == {
        ("signal_paddle_x", "unit_aim", ""), ("signal_landing_x", "unit_aim", ""),
        ("unit_aim", "unit_speed", "reference x2"), ("signal_paddle_vx", "unit_speed", ""),
        ("signal_ball_x", "unit_follow", "reference"), ("signal_paddle_x", "unit_follow", "x0.5"),
        ("unit_speed", "unit_press", "reference"), ("signal_press_rate", "unit_press", ""),
        ("unit_press", "actuator", "output"), ("signal_ball_absent", "actuator", "launch"),
        ("actuator", "env", "action"), ("env", "perception", "frame"),
        ("perception", "signal_paddle_x", ""), ("perception", "signal_landing_x", ""),
        ("perception", "signal_paddle_vx", ""), ("perception", "signal_ball_x", ""),
        ("perception", "signal_ball_absent", ""), ("actuator", "signal_press_rate", ""),
    }
    # each unit shows its level, gain, input and output function
    assert 'unit_aim [label="aim\\nlevel 1  gain 0.5\\np = paddle_x - landing_x\\nr = 0\\n' \
           'out: proportional [-6, 6]"' in text
    assert "unit_speed [label=\"speed\\nlevel 2  gain 1.5\\np = paddle_vx\\n" \
           "out: leaky_integrator slow 4\"" in text
    assert "p = 0.5*paddle_x + 1" in text
    # one row per level, each signal beside the first unit that perceives it
    ranks = [set(r.split("; ")) for r in re.findall(r"\{ rank=same; (.*); \}", text)]
    assert ranks == [{"unit_aim", "unit_follow", "signal_paddle_x", "signal_landing_x",
                      "signal_ball_x"}, {"unit_speed", "signal_paddle_vx"},
                     {"unit_press", "signal_press_rate"}, {"actuator", "signal_ball_absent"},
                     {"env", "perception"}]
    if shutil.which("dot"):
        parsed = subprocess.run(["dot", "-Tcanon"], input=text, text=True, capture_output=True)
        assert parsed.returncode == 0, parsed.stderr


@pytest.mark.parametrize("game", GAMES)
def test_draw_markdown_holds_a_mermaid_chart(game, tmp_path):
    out = tmp_path / "tree.md"
    result = pct_inprocess("draw", str(spec(game)), "--out", str(out))
    assert result.returncode == 0, result.stderr
    text = out.read_text(encoding="utf-8")
    assert "```mermaid\nflowchart TD\n" in text and text.rstrip().endswith("```")
    checked = load_checked_spec(spec(game))
    for name in checked.order:  # a control unit in a rounded box, a switch in a hexagon
        shape = '{{"' if checked.spec.units[name].kind == "switch" else '("'
        assert f"unit_{name}{shape}<b>{name}</b><br/>level" in text
    assert "unit_distance ==>|reference| unit_direction" in text


@needs_matplotlib
@pytest.mark.parametrize("game", GAMES)
def test_draw_png(game, tmp_path):
    out = tmp_path / "tree.png"
    result = pct_inprocess("draw", str(spec(game)), "--out", str(out), "--engine", "matplotlib")
    assert result.returncode == 0, result.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    image = cv2.imread(str(out))
    assert image is not None and image.shape[0] > 500 and image.std() > 10
    assert "png via matplotlib" in result.stdout


def test_draw_bad_extension_is_a_one_line_error(tmp_path):
    line = one_line_error(pct_inprocess("draw", str(spec("breakout")), "--out",
                                        str(tmp_path / "tree.jpeg")))
    assert "unknown extension '.jpeg'" in line
    assert "(allowed: .dot, .gv, .md, .mmd, .png, .svg)" in line


@pytest.mark.parametrize("command", [["record"], ["trace"], ["plot"], ["draw"]])
def test_help_explains_the_command(command):
    result = pct_inprocess(*command, "--help")
    assert result.returncode == 0
    assert "usage: pct" in result.stdout and "--out" in result.stdout
