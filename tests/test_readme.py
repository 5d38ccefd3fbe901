"""Every ``racemj`` command line in the README's code blocks parses (fast) and runs as written (slow)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from racemj.cli import build_parser, main

README = Path(__file__).resolve().parents[1] / "README.md"
MY_YAML = "name: MYFRAME\nshape: NSY\nwheelbase_front_mm: 230\nwheelbase_rear_mm: 230\nalpha_deg: 68\nbeta_deg: 68\n"


def readme_commands() -> list[list[str]]:
    """``racemj …`` command lines of the fenced code blocks (``$`` prompts, ``&&`` chains and comments removed)."""
    blocks = re.findall(r"```[a-z]*\n(.*?)```", README.read_text(), flags=re.S)
    out = []
    for block in blocks:
        for line in block.splitlines():
            line = re.sub(r"\s+#.*$", "", line.strip().removeprefix("$ "))
            line = re.sub(r"\s+\(excerpt\)$", "", line)
            for part in line.split("&&"):
                part = part.strip()
                if part.startswith("racemj "):
                    out.append(shlex.split(part)[1:])
    return out


COMMANDS = readme_commands()


def test_readme_has_commands():
    assert len(COMMANDS) >= 4


@pytest.mark.parametrize("argv", COMMANDS, ids=[" ".join(a) for a in COMMANDS])
def test_readme_command_parses(argv):
    build_parser().parse_args(argv)


@pytest.mark.slow
@pytest.mark.parametrize("argv", COMMANDS, ids=[" ".join(a) for a in COMMANDS])
def test_readme_command_runs(argv, tmp_path_factory, monkeypatch):
    cwd = tmp_path_factory.getbasetemp() / "readme"
    cwd.mkdir(exist_ok=True)
    (cwd / "my.yaml").write_text(MY_YAML)
    monkeypatch.chdir(cwd)
    monkeypatch.delenv("DISPLAY", raising=False)
    assert main(argv) in (0, 1)  # 1: a design loop that misses a requirement, as the README shows
