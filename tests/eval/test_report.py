"""`pct report`: our runs beside the published agents, as Markdown."""

from __future__ import annotations

from eval_support import BREAKOUT, pct_eval, rows
from support import run_pct


def test_report_puts_a_run_beside_the_published_agents(tmp_path):
    out = tmp_path / "paper"
    assert pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2).returncode == 0
    result = run_pct("report", str(out))
    assert result.returncode == 0, result.stderr
    text = result.stdout
    assert "## Breakout" in text and "## Pong" not in text
    scores = [float(r["score"]) for r in rows(out)]
    mean_text = f"{sum(scores) / 2:.1f}"
    run_line = next(line for line in text.splitlines() if "(this run)" in line)
    assert ("| paper: BreakoutNoFrameskip-v4, frameskip 1, sticky 0, no-ops 0-30, stopped at "
            f"1200 frames | 2 | {mean_text} |") in run_line
    assert f"| 0 | `{out}` |" in run_line
    dqn = next(line for line in text.splitlines() if line.startswith("| DQN (Nature)"))
    assert "| 401.2 |" in dqn and "| 50M |" in dqn and "Mnih et al. 2015" in dqn
    muzero = next(line for line in text.splitlines() if line.startswith("| MuZero"))
    assert "| ≈864.0 |" in muzero and "≈20B" in muzero
    assert "PCT agent (the paper) [1]" in text and "not raw game scores" in text
    assert "A run stopped at a frame limit is not a full-length evaluation." in text


def test_report_of_a_directory_that_is_not_a_results_directory(tmp_path):
    result = run_pct("report", str(tmp_path))
    assert result.returncode == 2
    assert result.stderr.strip() == (f"pct report: error: {tmp_path}: not a pct eval results "
                                     "directory (no run.json)")
    missing = run_pct("report", str(tmp_path / "nothing"))
    assert missing.returncode == 2 and "no such results directory" in missing.stderr
