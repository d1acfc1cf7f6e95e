"""Property-based fuzzing of the spec loader and checker (issue 10), with Hypothesis.

Random mutations of the shipped hierarchies (values replaced by random scalars,
NaN, huge numbers, strings or nested junk; keys deleted, inserted or renamed),
random edits of their YAML text, and random YAML-ish text go through
:func:`pct_core.binding.check.load_checked_spec`, the function ``pct validate``
uses; a batch also goes through the real ``pct validate`` subprocess. Whatever
the input: only :class:`~pct_core.errors.SpecError` may come out, within
seconds, and every problem is one line ``FILE[:LINE]: KEY: MESSAGE``.

Derandomized (the same examples on every run, no example database), so a
failure in CI reproduces locally.
"""

from __future__ import annotations

import functools
import re
import signal
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import HIERARCHIES, run_pct

from pct_core.binding.check import load_checked_spec
from pct_core.errors import SpecError
from pct_core.plugins.registry import PluginRegistry, load_plugins

SHIPPED = sorted(p for p in HIERARCHIES.glob("*.yaml") if p.name != "bench.yaml")  # no manifest
TEXTS = [path.read_text() for path in SHIPPED]
DATA = [yaml.safe_load(text) for text in TEXTS]
EXAMPLE_SECONDS = 10
"""An example taking longer than this is a hang (the loader itself takes milliseconds)."""

FUZZ = settings(derandomize=True, database=None, deadline=None, print_blob=False,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.filter_too_much])


@functools.cache
def registry() -> PluginRegistry:
    return load_plugins()


# --- strategies -------------------------------------------------------------

scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-2**70, max_value=2**70),
    st.sampled_from([0, 1, -1, 2**31, 2**32, 2**63, 10**20, 1e309, -1e309, 0.5, "0.5", "7",
                     "true", "", "../../x", "NOOP", "FIRE", "RIGHT", "paddle_x", "press_rate",
                     "proportional", "leaky_integrator", "sign", "BreakoutNoFrameskip-v4",
                     "ALE/Pong-v5", "CartPole-v1", "breakout", "pong", "pong_paper"]),
    st.text(max_size=12),
    st.booleans(),
    st.none(),
)
junk = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=8)
keys = st.one_of(st.sampled_from(["gain", "limit", "unit", "signal", "value", "scale", "slow",
                                  "dead_band", "function", "signals", "bias", "transform",
                                  "kwargs", "frameskip", "params", "seed", "episodes", "<<"]),
                 st.text(max_size=8), st.integers(-3, 3))


def paths_of(data: Any, prefix: tuple = ()) -> list[tuple]:
    """Every key path in ``data`` (``()`` is the document)."""
    found = [prefix]
    if isinstance(data, dict):
        for key, value in data.items():
            found += paths_of(value, (*prefix, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            found += paths_of(value, (*prefix, index))
    return found


def get(data: Any, path: tuple) -> Any:
    for part in path:
        data = data[part]
    return data


@st.composite
def mutated_data(draw) -> Any:
    """A shipped hierarchy with one to four random edits of its keys and values."""
    data = yaml.safe_load(TEXTS[draw(st.integers(0, len(TEXTS) - 1))])
    for _ in range(draw(st.integers(1, 4))):
        paths = paths_of(data)
        path = draw(st.sampled_from(paths))
        kind = draw(st.sampled_from(["replace", "delete", "insert", "rename"]))
        if path == ():
            if kind == "replace":
                data = draw(junk)
            continue
        parent = get(data, path[:-1])
        last = path[-1]
        if kind == "replace":
            parent[last] = draw(junk)
        elif kind == "delete":
            del parent[last]
        elif kind == "insert" and isinstance(parent, dict):
            parent[draw(keys)] = draw(junk)
        elif kind == "insert":
            parent.insert(last, draw(junk))
        elif isinstance(parent, dict):
            parent[draw(keys)] = parent.pop(last)
    return data


def dump(data: Any) -> str:
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


TOKENS = ["a", "b", "name", "units", "gain", ":", ": ", " ", "  ", "\n", "\n  ", "- ", "[", "]",
          "{", "}", ",", "&a ", "*a", "&b ", "*b", "<<: ", "? ", "!foo ", "!!int ", "!!str ",
          "!!python/object:os.system ", "'", '"', "#", "|", ">", "---\n", "...", ".nan", ".inf",
          "1e309", "0.5", "-1", "999999999999999999999", "\t", "%YAML 1.1\n", "\\", "\x00",
          "\x85", "\ufeff", "é", "\r"]
yaml_ish = st.lists(st.sampled_from(TOKENS), max_size=60).map("".join)


@st.composite
def edited_text(draw) -> str:
    """A shipped hierarchy's YAML text with a few random insertions, deletions and swaps."""
    text = TEXTS[draw(st.integers(0, len(TEXTS) - 1))]
    for _ in range(draw(st.integers(1, 5))):
        at = draw(st.integers(0, len(text)))
        kind = draw(st.sampled_from(["insert", "delete", "swap_lines"]))
        if kind == "insert":
            text = text[:at] + draw(st.sampled_from(TOKENS)) + text[at:]
        elif kind == "delete":
            text = text[:at] + text[at + draw(st.integers(1, 30)):]
        else:
            lines = text.split("\n")
            i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
    return text


any_spec_text = st.one_of(mutated_data().map(dump), edited_text(), yaml_ish)


# --- the property -----------------------------------------------------------

class Hang(Exception):
    """An example ran longer than EXAMPLE_SECONDS."""


def _alarm(signum, frame):
    raise Hang(f"one spec took more than {EXAMPLE_SECONDS} s")


def assert_one_line_problems(path: Path, lines: list[str]) -> None:
    pattern = re.compile(rf"^{re.escape(str(path))}(:[1-9][0-9]*)?: (?P<key>[^\n]+?): "
                         r"(?P<message>[^\n]+)$")
    assert lines, "a SpecError without problems"
    for line in lines:
        assert line.splitlines() == [line], repr(line)  # no line break of any kind inside
        assert pattern.match(line), repr(line)
        assert "Traceback" not in line


def check_text(text: str, path: Path) -> None:
    """The property: ``text`` validates, or fails with one-line problems; nothing else."""
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, EXAMPLE_SECONDS)
    try:
        load_checked_spec(path, registry())
    except SpecError as exc:
        lines = str(exc).splitlines()
        assert len(lines) == len(exc.problems)
        assert_one_line_problems(path, lines)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


@settings(FUZZ, max_examples=80)
@given(data=mutated_data())
def test_mutated_hierarchies_give_only_one_line_problems(data, fuzz_dir):
    check_text(dump(data), fuzz_dir / "mutated.yaml")


@settings(FUZZ, max_examples=40)
@given(text=edited_text())
def test_edited_yaml_text_gives_only_one_line_problems(text, fuzz_dir):
    check_text(text, fuzz_dir / "edited.yaml")


@settings(FUZZ, max_examples=200)
@given(text=yaml_ish)
def test_random_yaml_gives_only_one_line_problems(text, fuzz_dir):
    check_text(text, fuzz_dir / "random.yaml")


@settings(FUZZ, max_examples=2)
@given(texts=st.lists(any_spec_text, min_size=12, max_size=12))
def test_pct_validate_subprocess_on_a_batch_of_random_specs(texts, fuzz_dir):
    paths = []
    for index, text in enumerate(texts):
        path = fuzz_dir / f"batch{index}.yaml"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        paths.append(path)
    result = run_pct("validate", *map(str, paths), timeout=120)
    assert result.returncode in (0, 2), result.stderr
    assert "Traceback" not in result.stderr
    assert result.stdout.count(": ok (") + len({line.split(":")[0] for line in
                                                  result.stderr.splitlines()}) == len(paths)
    for line in result.stderr.splitlines():
        path = next((p for p in paths if line.startswith(f"{p}:")), None)
        assert path is not None, line
        assert_one_line_problems(path, [line])
