"""Closed-loop evaluation of a checkpoint from Python: the paper's protocol on a town's default
route, the failures by severity and CARLA's driving score, and the same for the expert autopilot
beside it.

    /usr/bin/python3 examples/python/evaluate_checkpoint.py RUN/best.e2e [RUNS] [TIME_LIMIT_S]

With no checkpoint it evaluates the autopilot alone.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
from e2edrive.evaluate import evaluate  # noqa: E402


def line(name, result):
    s, f = result['summary'], result['summary']['failures_per_run']
    return ('%-12s %d/%d routes, %.0f%% of the route on average; failures per run: minor %.1f, '
            'moderate %.1f, severe %.1f, catastrophic %.1f; driving score %.3f' % (
                name, s['completions'], s['runs'], 100 * s['route_completion_mean'],
                f['minor'], f['moderate'], f['severe'], f['catastrophic'],
                s['driving_score_mean']))


def main(checkpoint=None, runs=2, time_limit_s=0.0):
    agents = ['autopilot'] + ([checkpoint] if checkpoint else [])
    for agent in agents:
        result = evaluate(agent, town='town2', route='default', runs=runs, vehicles=15,
                          time_limit_s=time_limit_s)
        print(line(os.path.basename(agent), result))


if __name__ == '__main__':
    args = sys.argv[1:]
    main(args[0] if args and args[0] != '-' else None, *(int(a) for a in args[1:2]),
         *(float(a) for a in args[2:3]))
