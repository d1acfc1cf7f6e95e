"""`pct explore` names the agent's own object by controllability, on eight ALE games.

Each game runs explore's own steps in-process with short options (2 probe starts, a short
script), and the object it names is checked against a known answer:

* the RAM as the oracle (the agent never reads it) for Skiing, Tennis, Freeway and Boxing,
  with the addresses of OCAtari (k4ntz/OC_Atari, ``ocatari/ram/<game>.py``): Skiing's skier
  x is ram[25] (a 10 x 18 box); Tennis's player is ram[26]/ram[24] (x + 1, 166 - y) while
  ram[80] is 0 (it plays the upper court) and ram[27]/ram[25] while it is 1; Freeway's chicken
  is at x 44, y 193 - ram[14]; Boxing's player at (ram[32] + 5, ram[34] + 38), 14 x 46. Each
  oracle is first checked against the pixels: the game's own colour for that object is drawn
  in that box.
* hand labels for Breakout, Pong, Kaboom! and Demon Attack (read off the frames, as in
  test_explore.py): a colour of the player and the rows or columns it must lie in.

Every candidate suggested.yaml of every game must pass the spec checker (`pct validate`
in-process).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.explore.analysis import Exploration, explore
from pct_core.explore.control import judge, run_probes
from pct_core.explore.script import run_script
from pct_core.explore.suggest import best_of, candidates, other_player
from pct_core.explore.trial import trial_score
from pct_core.spec.model import EnvKwargs, EnvSpec

pytestmark = pytest.mark.slow(seconds=10)

Box = tuple[int, int, int, int]  # x, y, w, h
PRESS, RELEASE, STARTS = 8, 8, 2
TREE = ("distance", "direction", "position", "press")


def skiing(ram: np.ndarray) -> Box:
    return int(ram[25]), 40, 10, 20  # the skier stays on rows 40-58 (checked: the pixels)


def tennis(ram: np.ndarray) -> Box:
    x, y = (ram[26], ram[24]) if ram[80] == 0 else (ram[27], ram[25])
    return int(x) - 1, 166 - int(y), 13, 23


def freeway(ram: np.ndarray) -> Box:
    return 44, 193 - int(ram[14]), 6, 8


def boxing(ram: np.ndarray) -> Box:
    return int(ram[32]) + 5, int(ram[34]) + 38, 14, 46


@dataclass(frozen=True)
class Known:
    colour: tuple[int, int, int]
    """A colour of the agent's object."""
    oracle: Callable[[np.ndarray], Box] | None = None
    """Its box from the RAM."""
    rows: tuple[int, int] | None = None
    """Hand label: the rows (or columns) the player lies in."""
    columns: tuple[int, int] | None = None


KNOWN = {
    "BreakoutNoFrameskip-v4": Known((200, 72, 72), rows=(189, 192)),
    "ALE/Pong-v5": Known((92, 186, 92), columns=(140, 143)),
    "ALE/Kaboom-v5": Known((84, 92, 214), rows=(148, 187)),
    "ALE/DemonAttack-v5": Known((184, 70, 162), rows=(160, 190)),  # cannon and its shot
    "ALE/Skiing-v5": Known((214, 92, 92), skiing),
    "ALE/Tennis-v5": Known((240, 128, 128), tennis),
    "ALE/Freeway-v5": Known((252, 252, 84), freeway),
    "ALE/Boxing-v5": Known((214, 214, 214), boxing),
}


@pytest.fixture(scope="module", params=sorted(KNOWN))
def explored(request) -> tuple[str, Exploration]:
    env_id = request.param
    control = judge(run_probes(env_id, starts=STARTS, press=8))
    run = run_script(env_id, press=PRESS, release=RELEASE)
    return env_id, explore(run, control)


def rams_at(env_id: str, actions: tuple[str, ...], frames: list[int]) -> dict[int, np.ndarray]:
    """The RAM after each of the script's first ``frames`` steps (the script replayed once:
    it is deterministic without sticky actions)."""
    env = make_env(EnvSpec(id=env_id, kwargs=EnvKwargs(frameskip=1,
                                                        repeat_action_probability=0.0)))
    try:
        meanings = env.unwrapped.get_action_meanings()
        env.reset(seed=0)
        rams = {0: env.unwrapped.ale.getRAM().copy()} if 0 in frames else {}
        for step, action in enumerate(actions[:max(frames)], start=1):
            env.step(meanings.index(action))
            if step in frames:
                rams[step] = env.unwrapped.ale.getRAM().copy()
        return rams
    finally:
        env.close()


def test_explore_names_the_object_the_agent_controls(explored):
    env_id, exploration = explored
    known = KNOWN[env_id]
    control, player = exploration.control, exploration.player
    assert control is not None and control.found
    assert known.colour in control.colours, control.verdict()
    assert player is not None and known.colour in player.colours()
    assert 0.0 < control.confidence <= control.responded <= 1.0
    if known.rows is not None:
        assert known.rows[0] <= player.rows()[0] and player.rows()[1] <= known.rows[1]
    if known.columns is not None:
        assert known.columns[0] <= player.columns()[0] and player.columns()[1] <= known.columns[1]


def test_the_named_object_is_where_the_ram_says_the_player_is(explored):
    env_id, exploration = explored
    known = KNOWN[env_id]
    if known.oracle is None:
        pytest.skip("hand-labelled game (see the other test)")
    run, player = exploration.run, exploration.player
    parts = {f: p for t in (player.track, *player.others) for f, p in t.parts.items()
             if f > run.noops // 2}  # (the first frames can be drawn before the RAM is set)
    frames = sorted(parts)
    checked = 0
    chosen = frames[::max(1, len(frames) // 4)][:4]
    rams = rams_at(env_id, run.actions, chosen)
    for frame in chosen:
        x, y, w, h = known.oracle(rams[frame])
        # the oracle against the pixels: the object's colour is drawn in its box
        window = run.rgb[frame][max(0, y):y + h, max(0, x):x + w]
        assert (window == known.colour).all(axis=2).sum() >= 4, (frame, (x, y, w, h))
        part = parts[frame]
        assert x - 6 <= part.cx <= x + w + 6 and y - 6 <= part.cy <= y + h + 6, \
            (frame, (x, y, w, h), part)
        checked += 1
    assert checked >= 2


def test_two_player_games_say_which_player_is_the_agents(explored):
    env_id, exploration = explored
    if env_id not in ("ALE/Tennis-v5", "ALE/Pong-v5"):
        pytest.skip("one player, or the other is not seen moving in the short script")
    other = other_player(exploration)
    assert other is not None
    assert KNOWN[env_id].colour not in other.track.colours()


def test_every_suggested_yaml_validates(explored, tmp_path):
    env_id, exploration = explored
    found = candidates(exploration, "game-objects")
    assert found
    for index, candidate in enumerate(found):
        path = tmp_path / f"candidate-{index}.yaml"
        path.write_text(candidate.yaml, encoding="utf-8")
        checked = load_checked_spec(path)  # raises SpecError on any problem
        units, actuator = checked.spec.units, checked.spec.actuator
        # the shared four-level tree (tests/test_tree_shape.py), drives the (first) axis;
        # any other unit (a both-axes candidate's across_ chain, its fire) is beside it
        low = checked.levels["distance"] - 1  # (1 below a unit above the tree: a side)
        assert [checked.levels[u] - low for u in TREE] == [1, 2, 3, 4], candidate.kind
        for u in TREE[1:]:  # (a unit above may shift a reference: a beside candidate's side)
            assert set(units[u].reference.unit_weights()) & set(TREE) == \
                {TREE[TREE.index(u) - 1]}
        assert all(not set(units[u].reference.unit_weights()) & set(TREE)
                   for u in units if u not in TREE)
        first = actuator.input if actuator.axes is None else \
            next(iter(actuator.axes.values())).input
        assert first == "press", candidate.kind
    if env_id == "ALE/Boxing-v5":  # a boxer moves on both axes: it meets the other on both
        both = [c for c in found if "+both" in c.kind or "+beside" in c.kind]
        kinds = {c.kind.split("+", 1)[1] for c in both}  # (of the target or the opponent)
        assert kinds >= {"both", "both+fire", "beside", "beside+fire"}


def test_a_trial_that_never_serves_is_stalled_and_one_that_launches_is_not(explored):
    """Tennis waits for the serve: a tree that only meets the ball never presses FIRE, so the
    game shows the same few screens (the trial ranks it below the others); `+launch` serves."""
    env_id, exploration = explored
    if env_id != "ALE/Tennis-v5":
        pytest.skip("the serve is Tennis's")
    found = {c.kind: c for c in candidates(exploration, "game-objects")}
    waiting = trial_score(found["target"].yaml, 1500)
    serving = trial_score(found["target+launch"].yaml, 1500)
    assert waiting.stalled and waiting.score == 0
    assert not serving.stalled
    assert best_of([waiting, serving]) == 1


def test_the_beside_candidate_lands_punches():
    """Boxing: the white boxer kept beside the other (a gap across, an offset along) with FIRE
    scores points in a short bout (meeting it head on, as the one-axis trees do, does not).
    Explored with explore's default script (the short one here sees too little of the ring)
    and one probe start."""
    env_id = "ALE/Boxing-v5"
    exploration = explore(run_script(env_id), judge(run_probes(env_id, starts=1)))
    beside = [c for c in candidates(exploration, "game-objects")
              if c.kind.endswith("+beside+fire")]
    assert beside
    assert max(trial_score(c.yaml, 3000).score for c in beside) > 0
