#!/usr/bin/env python3
"""scripts/junction_outcomes.py EVAL/evaluation.json TOWN: the outcome at each junction of TOWN's
default route over an evaluation's runs (passed, wrong turn, stuck, collision), as the table
reproduce's report.md prints (e2edrive.diagnostics.junction_outcomes)."""
import json
import sys

from e2edrive import Map
from e2edrive.diagnostics import junction_outcomes, junction_table

if len(sys.argv) != 3:
    sys.exit(__doc__)
with open(sys.argv[1]) as f:
    evaluation = json.load(f)
print(junction_table(junction_outcomes(evaluation, Map(sys.argv[2]).default_route().maneuvers())))
