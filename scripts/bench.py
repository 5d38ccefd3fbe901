#!/usr/bin/env python
"""Benchmark racemj on this machine: ``python scripts/bench.py [--sweep] [--json]`` (same as ``racemj bench``)."""

import sys

from racemj.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
