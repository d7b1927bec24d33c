#!/usr/bin/env python3
"""Exits 0 when a run folder's checkpoint was made by the run that `evodyn evolve OPTIONS` would
make today (same config, same body and fixed controller), 1 when it was not, so that the
acceptance scripts reuse a finished run only when it is the run they ask for, by the rule
experiments/reproduce.py applies (reproduction/runs.py, made_as).

    run_is_current.py --evodyn build/bin/evodyn RUN_FOLDER -- --config configs/x.toml --seed 1 ...
"""
import argparse
import json
import sys
from pathlib import Path

from reproduction.runs import Evodyn, made_as

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--evodyn", default="build/bin/evodyn")
parser.add_argument("folder", type=Path)
parser.add_argument("options", nargs=argparse.REMAINDER, help="after --: the options of evodyn evolve, less --out")
args = parser.parse_args()
options = args.options[1:] if args.options[:1] == ["--"] else args.options
evodyn = Evodyn(args.evodyn, Path(__file__).resolve().parent.parent)
try:
    checkpoint = json.loads((args.folder / "checkpoint.json").read_text())
except (OSError, json.JSONDecodeError):
    sys.exit(1)  # no readable checkpoint: nothing to reuse
sys.exit(0 if made_as(evodyn, checkpoint, options) else 1)
