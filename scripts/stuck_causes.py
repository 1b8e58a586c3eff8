#!/usr/bin/env python3
"""Why evaluation runs ended stuck: for every run whose last event is `stuck` (standing still
until the benchmark's limit), the kind of the last failure event before it, counted per file and
over all files given:

    python3 scripts/stuck_causes.py EVAL/evaluation.json [EVAL2/evaluation.json ...]

`static_no_recovery` is a static object hit and not left again (a model without reverse cannot
back off a curb, post or wall); `none` is a run that stopped with no failure before it.
Evaluations from before per-run events were recorded are skipped, named on stderr."""
import collections
import json
import sys


def causes(evaluation):
    out = collections.Counter()
    for run in evaluation['runs']:
        events = run.get('events')
        if run.get('status') != 'stuck' or events is None:
            continue
        before = [e for e in events if e['kind'] != 'stuck' and e.get('severity') != 'none']
        out[before[-1]['kind'] if before else 'none'] += 1
    return out


def main(paths):
    if not paths:
        print(__doc__, file=sys.stderr)
        return 2
    total = collections.Counter()
    for path in paths:
        with open(path) as f:
            evaluation = json.load(f)
        if any('events' not in r for r in evaluation['runs']):
            print('%s: no per-run events (an older evaluation); skipped' % path, file=sys.stderr)
            continue
        c = causes(evaluation)
        total.update(c)
        print('%s: %s' % (path, dict(c.most_common())))
    print('all: %d stuck runs: %s' % (sum(total.values()), dict(total.most_common())))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
