"""Hostile but realistic specs (issue 10): each is one line `file:line: key: message`, exit 2.

Every case edits the shipped ``hierarchies/breakout.yaml`` (or pong.yaml) the way a
user might, and runs ``pct validate`` in-process through the same function the
command uses; a few run as real subprocesses for exit codes and no traceback.
"""

from __future__ import annotations

import re
from pathlib import Path

import fixtures
import pytest
from support import HIERARCHIES, run_pct

from pct_core.binding.check import check_spec, load_checked_spec
from pct_core.cli import main
from pct_core.spec.load import load_spec

pytestmark = pytest.mark.slow(seconds=15)

BREAKOUT = (HIERARCHIES / "breakout.yaml").read_text()
PONG = (HIERARCHIES / "pong.yaml").read_text()
LINE = re.compile(r"^(?P<file>[^:]+)(?::(?P<line>\d+))?: (?P<key>\(top level\)|\S+): "
                  r"(?P<message>.+)$")


def edit(old: str, new: str, text: str = BREAKOUT) -> str:
    assert text.count(old) == 1, old
    return text.replace(old, new)


def line_of(text: str, fragment: str) -> int:
    """The 1-based line of the first line containing ``fragment``."""
    for number, line in enumerate(text.splitlines(), start=1):
        if fragment in line:
            return number
    raise AssertionError(fragment)


def validate(path: Path, capsys) -> tuple[int, list[str]]:
    code = main(["validate", str(path)])
    out = capsys.readouterr()
    assert "Traceback" not in out.err
    return code, out.err.strip().splitlines()


def alias_bomb(levels: int = 9, width: int = 9) -> str:
    names = [f"l{i}" for i in range(levels)]
    lines = [f"{names[0]}: &{names[0]} [{', '.join(['x'] * width)}]"]
    for previous, name in zip(names, names[1:]):
        lines.append(f"{name}: &{name} [{', '.join(['*' + previous] * width)}]")
    return "\n".join(lines) + "\n"


# name -> (spec text, fragment of the line the error must name or None, key, message part)
CASES: dict[str, tuple[str, str | None, str, str]] = {
    "NUL byte in a value": (edit("name: breakout", "name: break\x00out"), "name: break",
                            "(top level)", "character #x0000 is not allowed in YAML"),
    "[ nested 5,000 deep": (edit("name: breakout", "name: " + "[" * 5000), "name: [[",
                            "name[0]", "nested deeper than 50 levels"),
    "{a: nested 3,000 deep": (edit("name: breakout", "name: " + "{a: " * 3000), "name: {a:",
                              "name.a", "nested deeper than 50 levels"),
    "recursive alias": (edit("name: breakout", "name: &n [*n]"), "name: &n", "name[0]",
                        "alias *n is inside the node &n it refers to (a recursive alias)"),
    "complex key": (BREAKOUT + "? [a, b]\n: 1\n", "? [a, b]", "(top level)",
                    "a key must be a single value, not a sequence"),
    "alias bomb 9 x 9": (alias_bomb() + BREAKOUT, "l5: &l5", "l5[0]",
                         "more than 100000 values, counting every use of an alias"),
    "undefined alias": (edit("  seed: 0", "  seed: *nowhere"), "seed: *nowhere", "run.seed",
                        "alias *nowhere refers to no anchor"),
    "two documents": (BREAKOUT + "---\nname: again\n", "---", "(top level)",
                      "a spec file holds one YAML document"),
    "non-ALE env": (edit("  id: BreakoutNoFrameskip-v4\n  kwargs: {obs_type: grayscale}",
                         "  id: CartPole-v1"), "id: CartPole-v1", "env.id",
                    "'CartPole-v1' is not an ALE Atari environment: only ALE Atari games are "
                    "supported"),
    "unknown tag": (edit("name: breakout", "name: !foo breakout"), "name: !foo", "name",
                    "unsupported YAML tag '!foo' (allowed: no tag, or !!str, !!int"),
    "python tag": (edit("  seed: 0", "  seed: !!python/object:os.system 0"), "seed: !!python",
                   "run.seed", "unsupported YAML tag '!!python/object:os.system'"),
    "bad !!int": (edit("  seed: 0", "  seed: !!int zero"), "seed: !!int", "run.seed",
                  "cannot read 'zero' as !!int"),
    "merge key with a scalar": (edit("  dead_band: 0.5\n", "  dead_band: 0.5\n  <<: 5\n"),
                                "<<: 5", "actuator.<<",
                                "a merge key `<<` takes a mapping or a sequence of mappings, "
                                "got 5"),
    "duplicate key after a merge is still a duplicate": (
        edit("    gain: 0.0833333\n", "    <<: {gain: 9.0}\n    gain: 0.0833333\n"
             "    gain: 0.1\n"), "gain: 0.1", "units.position.gain", "duplicate key"),
}


@pytest.mark.parametrize("name", list(CASES))
def test_hostile_yaml_is_one_line_with_file_line_and_key(name, write_yaml, capsys):
    text, fragment, key, message = CASES[name]
    path = write_yaml(text)
    code, lines = validate(path, capsys)
    assert code == 2
    assert len(lines) == 1, lines
    match = LINE.match(lines[0])
    assert match, lines[0]
    assert match["file"] == str(path) and match["key"] == key, lines[0]
    assert message in match["message"], lines[0]
    if fragment is not None:
        assert match["line"] == str(line_of(text, fragment)), lines[0]


def test_alias_bomb_does_not_hang_or_blow_memory_in_a_subprocess(tmp_path):
    path = tmp_path / "bomb.yaml"
    path.write_text(alias_bomb() + BREAKOUT)
    for command in ("validate", "run"):
        result = run_pct(command, str(path), timeout=60)
        assert result.returncode == 2, result.stderr
        assert result.stderr.count("\n") == 1 and "alias bomb" in result.stderr
        assert "Traceback" not in result.stderr


def test_validate_reports_every_file_also_after_a_nul_byte(write_yaml, capsys):
    bad = write_yaml(edit("name: breakout", "name: break\x00out"), "bad.yaml")
    good = write_yaml(BREAKOUT, "good.yaml")
    other = write_yaml(edit("  seed: 0", "  seed: -1"), "other.yaml")
    assert main(["validate", str(good), str(bad), str(other)]) == 2
    out = capsys.readouterr()
    assert f"{good}: ok" in out.out
    errors = out.err.strip().splitlines()
    assert [e.split(":")[0] for e in errors] == [str(bad), str(other)], errors


# --- merge keys ------------------------------------------------------------

def test_a_local_key_overrides_a_merged_one(write_yaml):
    text = edit("    description: paddle position relative to the target, px\n", "")
    text = edit("    gain: 0.0833333\n", "    <<: {gain: 9.0, description: merged}\n"
                "    gain: 0.0833333\n    description: own\n", text)
    spec = load_spec(write_yaml(text)).spec
    assert spec.units["position"].gain == 0.0833333
    assert spec.units["position"].description == "own"


def test_merge_keys_take_anchored_mappings_and_lists_of_them(write_yaml):
    text = edit("  distance:\n", "  distance: &base\n")
    text = edit("  position:\n    description: paddle position relative to the target, px\n",
                "  position:\n    <<: [*base, {gain: 3.0}]\n", text)
    own = ("    perception: paddle_x\n"
           "    reference: {units: {direction: 1.0, aim: -1.0}, signals: {landing_x: 1.0}}\n"
           "    gain: 0.0833333\n")
    assert text.count(own) == 1
    text = text.replace(own, "    reference: {unit: direction}\n    gain: 0.0833333\n")
    spec = load_spec(write_yaml(text)).spec
    position, distance = spec.units["position"], spec.units["distance"]
    assert position.gain == 0.0833333  # its own key wins over both merged mappings
    assert position.perception == distance.perception  # merged from *base
    assert position.description == distance.description
    assert position.reference.unit == "direction"


def test_a_problem_in_a_merged_key_names_the_merge_line(write_yaml, capsys):
    text = edit("    gain: 0.0833333\n", "    <<: {gian: 9.0}\n    gain: 0.0833333\n")
    code, lines = validate(write_yaml(text), capsys)
    assert code == 2 and len(lines) == 1
    assert f":{line_of(text, '<<: {gian')}: units.position.gian: unknown key" in lines[0]


# --- nonsense numbers ------------------------------------------------------

FLOAT_PLACES = {
    "gain": ("    gain: 0.5\n", "    gain: {}\n"),
    "reference value": ("    reference: 1500.0\n", "    reference: {}\n"),
    "switch threshold": ("above: 1499.5}", "above: {}}}"),
    "reference scale": ("    reference: {unit: distance}\n",
                        "    reference: {{unit: distance, scale: {}}}\n"),
    "reference offset": ("    reference: {unit: distance}\n",
                         "    reference: {{unit: distance, offset: {}}}\n"),
    "signal weight": ("left_path_bricks: -1.0}}, above: 0}",
                      "left_path_bricks: {}}}}}, above: 0}}"),
    "bias": ("    perception: paddle_vx\n",
             "    perception: {{signals: {{paddle_vx: 1.0}}, bias: {}}}\n"),
    "limit": ("limit: [-12.0, 12.0]", "limit: [-12.0, {}]"),
    "actuator dead band": ("  dead_band: 0.5\n", "  dead_band: {}\n"),
    "press_rate_slow": ("  press_rate_slow: 1\n", "  press_rate_slow: {}\n"),
    "leaky integrator slow": ("    output: {function: proportional}\n",
                              "    output: {{function: leaky_integrator, slow: {}}}\n"),
    "sign dead band": ("    output: {function: proportional}\n",
                       "    output: {{function: sign, dead_band: {}}}\n"),
    "sticky actions": ("kwargs: {obs_type: grayscale}",
                       "kwargs: {{obs_type: grayscale, repeat_action_probability: {}}}"),
    "plugin parameter": ("    aim_spread: 2.0 ", "    aim_spread: {} "),
}


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf", "1e309", "-1e309"])
@pytest.mark.parametrize("place", list(FLOAT_PLACES))
def test_nan_and_infinities_are_refused_everywhere(place, value, write_yaml):
    old, new = FLOAT_PLACES[place]
    text = edit(old, new.format(value))
    with pytest.raises(Exception) as caught:
        load_checked_spec(write_yaml(text))
    problems = getattr(caught.value, "problems", None)
    assert problems is not None, caught.value  # a SpecError, nothing else
    assert len(problems) == 1, problems
    problem = problems[0]
    assert problem.line == line_of(text, new.format(value).strip().splitlines()[0])
    assert "expected a finite number, got " in problem.message, str(problem)


def test_exponent_numbers_are_numbers(write_yaml):
    spec = load_spec(write_yaml(edit("    gain: 0.5\n", "    gain: 5e-1\n"))).spec
    assert spec.units["distance"].gain == 0.5


# --- strict types ----------------------------------------------------------

STRICT = {
    "string for a number": (("    gain: 0.5\n", '    gain: "0.5"\n'), "units.distance.gain",
                            "expected a number, got the string '0.5'"),
    "boolean for a number": (("    gain: 0.5\n", "    gain: true\n"), "units.distance.gain",
                             "expected a number, got the boolean true"),
    "string for an integer": (("  seed: 0", '  seed: "7"'), "run.seed",
                              "expected an integer, got the string '7'"),
    "number for an integer": (("  seed: 0", "  seed: 7.0"), "run.seed",
                              "expected an integer, got the number 7.0"),
    "boolean for an integer": (("  episodes: 1", "  episodes: true"), "run.episodes",
                               "expected an integer, got the boolean true"),
    "integer for a boolean": (("  launch: {action: FIRE,", "  launch: {enabled: 1, action: FIRE,"),
                              "actuator.launch.enabled", "expected true or false, got the "
                              "integer 1"),
    "number for a string": (("  neutral: NOOP", "  neutral: 0"), "actuator.neutral",
                            "expected a string, got the integer 0"),
    "no for a name": (("name: breakout", "name: no"), "name",
                      "expected a string, got the boolean false"),
    "string for a plugin's number": (("    aim_spread: 2.0 ", '    aim_spread: "2.0" '),
                                     "perception.params.aim_spread",
                                     "expected a number, got the string '2.0'"),
    "list for a plugin's number": (("    aim_spread: 2.0 ", "    aim_spread: [1] "),
                                   "perception.params.aim_spread",
                                    "expected a number, got a list"),
    "string in an output function's limit": (("limit: [-12.0, 12.0]", 'limit: ["-12", 12.0]'),
                                             "units.distance.output.limit[0]",
                                             "expected a number, got the string '-12'"),
    "huge integer for a number": (("    gain: 0.5\n", "    gain: " + "9" * 400 + "\n"),
                                  "units.distance.gain", "expected a number, got an integer of 400 "
                                  "digits, too large for a number"),
}


@pytest.mark.parametrize("name", list(STRICT))
def test_the_format_is_strict(name, write_yaml, capsys):
    (old, new), key, message = STRICT[name]
    text = edit(old, new)
    code, lines = validate(write_yaml(text), capsys)
    assert code == 2 and len(lines) == 1, lines
    assert f":{line_of(text, new.strip())}: {key}: {message}" in lines[0], lines[0]


def test_integers_are_accepted_for_numbers(write_yaml):
    spec = load_spec(write_yaml(edit("    gain: 0.5\n", "    gain: 1\n"))).spec
    assert spec.units["distance"].gain == 1.0 and isinstance(spec.units["distance"].gain, float)


# --- bounds and names ------------------------------------------------------

BOUNDS = {
    "frameskip 1e20": ("kwargs: {obs_type: grayscale}",
                       "kwargs: {obs_type: grayscale, frameskip: 100000000000000000000}",
                       "env.kwargs.frameskip", "100000000000000000000 is out of range (allowed: 1 to 64)"),
    "frameskip 65": ("kwargs: {obs_type: grayscale}",
                     "kwargs: {obs_type: grayscale, frameskip: 65}",
                     "env.kwargs.frameskip", "65 is out of range (allowed: 1 to 64)"),
    "episode frame cap": ("kwargs: {obs_type: grayscale}",
                          "kwargs: {obs_type: grayscale, max_num_frames_per_episode: 2147483648}",
                          "env.kwargs.max_num_frames_per_episode",
                          "2147483648 is out of range (allowed: 1 to 10000000)"),
    "mode": ("kwargs: {obs_type: grayscale}", "kwargs: {obs_type: grayscale, mode: 1099511627776}",
             "env.kwargs.mode", "1099511627776 is out of range (allowed: 0 to 255)"),
    "difficulty": ("kwargs: {obs_type: grayscale}", "kwargs: {obs_type: grayscale, difficulty: -1}",
                   "env.kwargs.difficulty", "-1 is out of range (allowed: 0 to 255)"),
    "episodes": ("  episodes: 1", "  episodes: 1000000", "run.episodes",
                 "1000000 is out of range (allowed: 1 to 100000)"),
    "seed too large": ("  seed: 0", "  seed: 4294967296", "run.seed",
                       "4294967296 is out of range (allowed: 0 to 4294967295)"),
    "negative seed": ("  seed: 0", "  seed: -1", "run.seed", "-1 is out of range (allowed: 0 to 4294967295)"),
    "max_frames": ("  seed: 0", "  seed: 0\n  max_frames: 100000000000", "run.max_frames",
                   "100000000000 is out of range (allowed: 1 to 10000000)"),
    "name escaping the output directory": ("name: breakout", "name: ../../x", "name",
                                           "invalid name '../../x' (allowed: 1 to 64 letters, "
                                           "digits, -, _ and ., not starting with .)"),
    "name with a slash": ("name: breakout", "name: a/b", "name", "invalid name 'a/b'"),
    "hidden name": ("name: breakout", "name: .hidden", "name", "invalid name '.hidden'"),
    "empty name": ("name: breakout", "name: ''", "name", "invalid name ''"),
}


@pytest.mark.parametrize("name", list(BOUNDS))
def test_out_of_range_values_are_refused(name, write_yaml, capsys):
    old, new, key, message = BOUNDS[name]
    text = edit(old, new)
    code, lines = validate(write_yaml(text), capsys)
    assert code == 2 and len(lines) == 1, lines
    assert f": {key}: " in lines[0] and message in lines[0], lines[0]
    assert f":{line_of(text, new.strip().splitlines()[-1])}: " in lines[0], lines[0]


@pytest.mark.parametrize("name", ["breakout-v5", "pong_2.final", "0day"])
def test_safe_names_pass(name, write_yaml):
    assert load_spec(write_yaml(edit("name: breakout", f"name: {name}"))).spec.name == name


# --- a perception on another game --------------------------------------------

GAMES = [
    ("breakout", BREAKOUT, "BreakoutNoFrameskip-v4", "PongNoFrameskip-v4", "pong"),
    ("breakout", BREAKOUT, "BreakoutNoFrameskip-v4", "ALE/SpaceInvaders-v5", "space_invaders"),
    ("breakout", BREAKOUT, "BreakoutNoFrameskip-v4", "TennisNoFrameskip-v4", "tennis"),
    ("pong", PONG, "PongNoFrameskip-v4", "BreakoutNoFrameskip-v4", "breakout"),
    ("breakout_paper", (HIERARCHIES / "breakout-paper.yaml").read_text(),
     "BreakoutNoFrameskip-v4", "PongNoFrameskip-v4", "pong"),
    ("pong_paper", (HIERARCHIES / "pong-paper.yaml").read_text(),
     "PongNoFrameskip-v4", "BreakoutNoFrameskip-v4", "breakout"),
]


@pytest.mark.parametrize("perception, text, own_id, other_id, game", GAMES,
                         ids=[f"{g[0]} on {g[4]}" for g in GAMES])
def test_a_perception_is_refused_on_another_game(perception, text, own_id, other_id, game,
                                                 write_yaml, capsys):
    text = text.replace(f"id: {own_id}", f"id: {other_id}", 1)
    code, lines = validate(write_yaml(text), capsys)
    assert code == 2
    wanted = (f"perception.plugin: perception '{perception}' is written for other games, not "
              f"{game} ({other_id}) (allowed: ")
    matching = [line for line in lines if wanted in line]
    assert matching, lines
    assert f":{line_of(text, 'plugin: ')}: " in matching[0]


def test_the_v5_ids_of_its_own_game_are_accepted(write_yaml):
    text = BREAKOUT.replace("id: BreakoutNoFrameskip-v4", "id: ALE/Breakout-v5")
    assert load_checked_spec(write_yaml(text)).provider.name == "breakout"


# --- as a user runs it -----------------------------------------------------

@pytest.mark.parametrize("command", ["validate", "run"])
def test_nan_gain_is_exit_2_and_one_line_from_the_command(command, tmp_path):
    path = tmp_path / "nan.yaml"
    text = edit("    gain: 0.5\n", "    gain: .nan\n")
    path.write_text(text)
    result = run_pct(command, str(path), timeout=60)
    assert result.returncode == 2
    assert result.stderr == (f"{path}:{line_of(text, 'gain: .nan')}: units.distance.gain: "
                             "expected a finite number, got nan\n")


def test_a_provider_without_games_accepts_any_game(tmp_path):
    """A 0.1 provider declares no games: it may be used on any ALE game."""
    assert fixtures.PROVIDER.games == ()
    path = tmp_path / "h.yaml"
    path.write_text(fixtures.HEADER.replace("BreakoutNoFrameskip-v4", "PongNoFrameskip-v4")
                    + "units:\n  u: {perception: a}\nactuator: {positive: RIGHT, negative: LEFT}\n")
    result = check_spec(load_spec(path), fixtures.registry())
    assert result.env_info.env_id == "PongNoFrameskip-v4"


def _chain(kind: str, n: int) -> str:
    """A spec whose units form one chain of ``n``, each reading the next one down the file (the
    order a depth-first walk goes deepest in): by reference or by perception."""
    lines = ["name: chain", "env: {id: ALE/Kaboom-v5, kwargs: {frameskip: 1, obs_type: grayscale}}",
             "perception:", "  plugin: objects", "  params:", "    player: buckets",
             "    objects:", "      buckets: {not_colours: [104], rows: [146, 176]}", "units:"]
    for i in range(n):
        last = i == n - 1
        if kind == "reference":
            ref = "0" if last else f"{{unit: u{i + 1}}}"
            lines.append(f"  u{i}: {{perception: player_pos, reference: {ref}, gain: 1.0}}")
        else:
            per = "player_pos" if last else f"{{units: {{u{i + 1}: 1.0}}}}"
            lines.append(f"  u{i}: {{perception: {per}, reference: 0, gain: 1.0}}")
    lines.append("actuator: {input: u0, positive: RIGHT, negative: LEFT}")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("kind", ["reference", "perception"])
def test_a_chain_of_1500_units_validates_and_plays(tmp_path, capsys, kind):
    """Issue 25 (7): a chain longer than Python's recursion limit (1,000) gave RecursionError
    in validate and run (a recursive walk); the audit used 3,001."""
    spec = tmp_path / "chain.yaml"
    spec.write_text(_chain(kind, 1500), encoding="utf-8")
    assert main(["validate", str(spec)]) == 0
    assert "1500 units" in capsys.readouterr().out
    assert main(["run", str(spec), "--max-frames", "5"]) == 0
    assert "frames 5" in capsys.readouterr().out


def test_a_long_cycle_is_one_problem(tmp_path, capsys):
    text = _chain("reference", 1500).replace("u1499: {perception: player_pos, reference: 0",
                                             "u1499: {perception: player_pos, reference: {unit: u0}")
    spec = tmp_path / "cycle.yaml"
    spec.write_text(text, encoding="utf-8")
    assert main(["validate", str(spec)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "references form a cycle: u0 -> u1 -> u2" in err[0]
    assert err[0].endswith("-> u1499 -> u0")
