"""`pct report`: our runs beside the published agents, as Markdown."""

from __future__ import annotations

from eval_support import BREAKOUT, pct_eval, rows
from support import pct_inprocess


def test_report_puts_a_run_beside_the_published_agents(tmp_path):
    out = tmp_path / "paper"
    assert pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2).returncode == 0
    result = pct_inprocess("report", str(out))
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
    result = pct_inprocess("report", str(tmp_path))
    assert result.returncode == 2
    assert result.stderr.strip() == (f"pct report: error: {tmp_path}: not a pct eval results "
                                     "directory (no run.json)")
    missing = pct_inprocess("report", str(tmp_path / "nothing"))
    assert missing.returncode == 2 and "no such results directory" in missing.stderr
    (tmp_path / "episodes.csv").write_text("episode\n")
    a_file = pct_inprocess("report", str(tmp_path / "episodes.csv"))
    assert a_file.returncode == 2 and a_file.stderr.count("\n") == 1
    assert f"{tmp_path / 'episodes.csv'}: is a file, not a results directory" in a_file.stderr


def _table_rows(text: str, heading: str) -> list[str]:
    lines = text.splitlines()
    start = lines.index(heading)
    table = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        table.append(line)
    return table[2:]  # past the header and the rule


def test_a_machado_run_is_listed_with_the_sticky_action_anchors_first(tmp_path):
    out = tmp_path / "machado"
    result = pct_eval(BREAKOUT, out, "--backend", "serial", "--force", protocol="machado",
                      episodes=1)
    assert result.returncode == 0, result.stderr
    report = pct_inprocess("report", str(out))
    assert report.returncode == 0, report.stderr
    table = _table_rows(report.stdout, "### Breakout, machado protocol")
    agents = [line.split(" | ")[0].lstrip("| ") for line in table]
    protocols = [line.split(" | ")[1] for line in table]
    assert "(this run)" in agents[0] and protocols[0].startswith("machado: ALE/Breakout-v5")
    sticky = [i for i, p in enumerate(protocols[1:], start=1) if "different protocol" not in p
              and p != "-"]
    different = [i for i, p in enumerate(protocols) if p.startswith("different protocol: ")]
    assert sticky and different and max(sticky) < min(different)
    sticky_agents = {agents[i].split(" [")[0] for i in sticky}
    assert {"DQN (Machado et al. 2018)", "Dopamine Rainbow", "Cleanba IMPALA", "DreamerV3",
            "PPO (DreamerV3's baseline)"} <= sticky_agents
    rainbow = table[agents.index("Dopamine Rainbow [5]" if "Dopamine Rainbow [5]" in agents
                                 else "Dopamine Rainbow")]
    assert "| ≈120 |" in rainbow and "| 200M |" in rainbow
    nature = table[agents.index("DQN (Nature)")]
    assert "different protocol: no-op starts" in nature and "| 401.2 |" in nature
    assert "≈422-460" in table[agents.index(next(a for a in agents if a.startswith("Cleanba PPO")))]


def test_a_paper_run_has_the_paper_row_first_and_no_sticky_rows_as_like_for_like(tmp_path):
    out = tmp_path / "paper"
    assert pct_eval(BREAKOUT, out, "--backend", "serial", episodes=1).returncode == 0
    report = pct_inprocess("report", str(out))
    table = _table_rows(report.stdout, "### Breakout, paper protocol")
    assert table[1].startswith("| PCT agent (the paper)")
    dreamer = next(line for line in table if line.startswith("| DreamerV3"))
    assert "| different protocol: sticky actions 0.25" in dreamer


def test_an_incomplete_and_an_empty_run_are_marked(tmp_path, capsys):
    from pct_core.cli import main

    out = tmp_path / "run"
    assert main(["eval", str(BREAKOUT), "--episodes", "2", "--protocol", "paper", "--out",
                 str(out), "--max-frames", "600", "--backend", "serial", "--no-plot"]) == 0
    lines = (out / "episodes.csv").read_text().splitlines(keepends=True)
    (out / "episodes.csv").write_text("".join(lines[:2]))  # as if stopped after one episode
    capsys.readouterr()
    assert main(["report", str(out)]) == 0
    text = capsys.readouterr().out
    run_line = next(line for line in text.splitlines() if "(this run)" in line)
    assert "| 1 (incomplete: 1 of 2 finished) |" in run_line
    assert "run its `pct eval` command again to resume it" in text
    (out / "episodes.csv").write_text(lines[0])  # no episode finished
    assert main(["report", str(out)]) == 0
    run_line = next(line for line in capsys.readouterr().out.splitlines() if "(this run)" in line)
    assert "| 0 (empty: no finished episode) |" in run_line
