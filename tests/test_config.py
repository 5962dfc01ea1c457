"""The strict YAML -> dataclass loader."""

from dataclasses import dataclass, field

import pytest

from ecqa.config import ConfigError, load_config


@dataclass
class Inner:
    rate: float = 0.5
    names: list[str] = field(default_factory=list)


@dataclass
class Outer:
    steps: int = 10
    name: str = "x"
    pair: tuple[int, int] = (1, 2)
    inner: Inner = field(default_factory=Inner)
    flag: bool = False


def write(tmp_path, text):
    p = tmp_path / "c.yaml"
    p.write_text(text)
    return p


def test_defaults_file_and_overrides(tmp_path):
    p = write(tmp_path, "steps: 20\ninner:\n  rate: 1\n")
    cfg = load_config(Outer, p, ["inner.names=[a, b]", "flag=true"])
    assert (cfg.steps, cfg.inner.rate, cfg.inner.names, cfg.flag, cfg.pair) == (20, 1.0, ["a", "b"], True, (1, 2))


@pytest.mark.parametrize("text,needle", [
    ("stepz: 3\n", "unknown key(s) ['stepz']"),
    ("inner:\n  rat: 3\n", "inner: unknown key(s) ['rat']"),
    ("steps: 3.5\n", "steps: expected an integer"),
    ("steps: true\n", "steps: expected an integer"),
    ("flag: 1\n", "flag: expected true or false"),
    ("pair: [1, 2, 3]\n", "pair: expected 2 items"),
    ("inner: 3\n", "inner: expected a mapping"),
    ("- a\n- b\n", "expected a mapping at the top level"),
    ("steps: [\n", "not valid YAML"),
])
def test_errors_name_the_key_and_file(tmp_path, text, needle):
    p = write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        load_config(Outer, p)
    assert needle in str(info.value) and str(p) in str(info.value)


def test_missing_file(tmp_path):
    with pytest.raises(ConfigError, match="no such config file"):
        load_config(Outer, tmp_path / "nope.yaml")


def test_bad_override():
    with pytest.raises(ConfigError, match="expected key=value"):
        load_config(Outer, None, ["steps"])
