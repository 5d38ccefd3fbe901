#!/usr/bin/env python
"""Does main still pass on the newest releases? Run the fast suite in a throwaway venv, unpinned.

    python scripts/upgrade_check.py               # newest releases: what changed vs constraints.txt, then pytest -q
    python scripts/upgrade_check.py -- -k models  # arguments after -- go to pytest
    python scripts/upgrade_check.py --write-lock  # also re-resolve constraints.txt (uv pip compile --upgrade)

The throwaway venv and numba's cache live in a temporary folder, removed at the end (``--keep`` keeps
them); the project's own ``.venv`` and tracked files are not touched unless ``--write-lock`` is given.
Upgrading is then a deliberate commit: the new ``constraints.txt``, the models regenerated with
``racemj build --all`` if MuJoCo's XML writer changed, and any README figure the tests say moved.
Exit status: pytest's (0 when the newest releases pass).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LOCK = ROOT / "constraints.txt"
EXTRAS = "dev,cluster"
COMPILE = ["pip", "compile", "pyproject.toml", "--extra", "dev", "--extra", "cluster",
           "--python-version", "3.11", "--universal", "-o", "constraints.txt"]


def pins(text: str) -> dict[str, str]:
    """``name → version`` of ``name==version`` lines (environment markers: the first pin wins)."""
    out: dict[str, str] = {}
    for m in re.finditer(r"^([A-Za-z0-9_.\-]+)==([^\s;]+)", text, flags=re.M):
        out.setdefault(m.group(1).lower().replace("_", "-"), m.group(2))
    return out


def changes(locked: dict[str, str], newest: dict[str, str]) -> list[str]:
    """One line per package whose version differs, appears or disappears."""
    lines = []
    for name in sorted(set(locked) | set(newest)):
        a, b = locked.get(name, "—"), newest.get(name, "—")
        if a != b:
            lines.append(f"  {name}: {a} → {b}")
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--write-lock", action="store_true", help="re-resolve constraints.txt to the newest releases")
    ap.add_argument("--keep", action="store_true", help="keep the throwaway venv and print its path")
    ap.add_argument("pytest_args", nargs="*", help="arguments for pytest (after --)")
    args = ap.parse_args(argv)

    tmp = Path(tempfile.mkdtemp(prefix="racemj-upgrade-"))
    venv = tmp / "venv"
    py = venv / "bin" / "python"
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp / "numba"), "PIP_DISABLE_PIP_VERSION_CHECK": "1"}
    env.pop("VIRTUAL_ENV", None)
    try:
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        subprocess.run([py, "-m", "pip", "install", "-q", "--upgrade", "pip"], check=True, env=env)
        print(f"installing the newest releases of .[{EXTRAS}] into {venv} …", flush=True)
        subprocess.run([py, "-m", "pip", "install", "-q", "-e", f".[{EXTRAS}]"], check=True, cwd=ROOT, env=env)
        frozen = subprocess.run([py, "-m", "pip", "freeze", "--exclude-editable"], check=True,
                                capture_output=True, text=True, env=env).stdout
        diff = changes(pins(LOCK.read_text()), pins(frozen))
        print("changed against constraints.txt:" if diff else "no version differs from constraints.txt")
        print("\n".join(diff))
        if args.write_lock:
            subprocess.run([py, "-m", "pip", "install", "-q", "uv"], check=True, env=env)
            subprocess.run([venv / "bin" / "uv", *COMPILE, "--upgrade"], check=True, cwd=ROOT, env=env)
            print("constraints.txt re-resolved; review `git diff constraints.txt`")
        rc = subprocess.run([py, "-m", "pytest", "-q", "-p", "no:cacheprovider", *args.pytest_args],
                            cwd=ROOT, env=env).returncode
        print(f"fast suite on the newest releases: {'passed' if rc == 0 else f'FAILED (pytest exit {rc})'}")
        return rc
    finally:
        if args.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
