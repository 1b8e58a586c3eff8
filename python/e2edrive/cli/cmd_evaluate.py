"""./e2e evaluate --agent autopilot|RUN/best.e2e --town TOWN --route default --runs N --vehicles V
--json --out EVAL: closed-loop driving on a town's route, N runs cycling the paper's four weathers,
with the paper's failure counts by severity and CARLA's driving score. A checkpoint drives from the
centre camera (docs/EVALUATE.md). --out writes EVAL/evaluation.json, report.md, trajectories.png
and run1.mp4. Progress goes to stderr; with --json stdout holds only the JSON."""
import json
import os
import sys
import time

from ..evaluate import evaluate
from ..world import PAPER_WEATHERS
from .progress_bar import ProgressBar
from .usage import UsageError


def register(sub):
    p = sub.add_parser('evaluate', help='closed-loop benchmark of an agent on a route',
                       description=__doc__)
    p.add_argument('--agent', default='autopilot',
                   help="'autopilot' or a trained model's checkpoint (RUN/best.e2e)")
    p.add_argument('--town', default='town2', help='town1, town2, gen:<seed> or an .xodr path')
    p.add_argument('--route', default='default', choices=['default', 'random'],
                   help="the town's evaluation route, or a random route per run")
    p.add_argument('--runs', type=int, default=10)
    p.add_argument('--vehicles', type=int, default=-1,
                   help="traffic vehicles (-1: the town's regular traffic, 20 / 15)")
    p.add_argument('--seed', type=int, default=0, help='base seed; each run derives its own')
    p.add_argument('--weathers', nargs='+', metavar='NAME', default=None,
                   help='weathers cycled over the runs (default: %s)' % ' '.join(PAPER_WEATHERS))
    p.add_argument('--time-limit', type=float, default=0.0, metavar='S',
                   help='seconds per run (0: route length at 10 km/h + 10 s + 30 s per lit '
                        'junction)')
    p.add_argument('--end-on-collision', action='store_true',
                   help='a collision ends the run (NoCrash)')
    p.add_argument('--brake-threshold', type=float, default=0.4, metavar='B',
                   help='a model brakes only when its predicted brake is above B (default 0.4)')
    p.add_argument('--sequence-interval', type=int, default=3, metavar='K',
                   help="steps between a sequence model's frames (default 3, as trained)")
    p.add_argument('--model-threads', type=int, default=0, metavar='T',
                   help="the model's threads (0: automatic, 1; see docs/EVALUATE.md)")
    p.add_argument('--json', action='store_true', help='print JSON')
    p.add_argument('--out', metavar='DIR',
                   help='write DIR/evaluation.json, report.md, trajectories.png and run1.mp4')
    p.add_argument('--video', metavar='RUN.mp4',
                   help='video of the first run (top-down; a model: camera beside it)')
    p.add_argument('--video-scale', type=float, default=None, metavar='PX_PER_M',
                   help='pixels per metre of the video (default 2.5)')
    p.set_defaults(func=run)


def _check_agent(agent):
    """'autopilot' or a checkpoint file; a corrupt checkpoint is the engine's error (exit 1)."""
    if agent == 'autopilot':
        return
    if os.sep in agent or agent.endswith('.e2e') or os.path.exists(agent):
        if os.path.isdir(agent):
            raise UsageError('--agent %s: is a folder; give the checkpoint file (e.g. %s)'
                             % (agent, os.path.join(agent, 'best.e2e')))
        if not os.path.isfile(agent):
            raise UsageError('--agent %s: no such checkpoint file' % agent)
        return
    raise UsageError("--agent %r: unknown agent; use 'autopilot' or a checkpoint path "
                     "(RUN/best.e2e)" % agent)


def _check(args):
    _check_agent(args.agent)
    if args.runs < 1:
        raise UsageError('--runs must be at least 1, got %d' % args.runs)
    if args.vehicles < -1:
        raise UsageError('--vehicles must be -1 (town default) or more, got %d' % args.vehicles)
    if args.time_limit < 0:
        raise UsageError('--time-limit must not be negative')
    if args.video and not args.video.lower().endswith('.mp4'):
        raise UsageError('--video must name an .mp4 file, got %r' % args.video)
    if args.sequence_interval < 1:
        raise UsageError('--sequence-interval must be at least 1, got %d' % args.sequence_interval)
    if args.model_threads < 0:
        raise UsageError('--model-threads must be 0 (automatic) or more, got %d'
                         % args.model_threads)
    if args.out and os.path.exists(args.out) and not os.path.isdir(args.out):
        raise UsageError('--out %s: exists and is not a folder' % args.out)


def _print_table(result):
    s = result['summary']
    print('%-4s %-13s %-10s %6s %5s %5s %5s %5s %6s' % ('run', 'weather', 'status', 'route',
                                                       'minor', 'mod', 'sev', 'cat', 'score'))
    for r in result['runs']:
        f = r['failures']
        print('%-4d %-13s %-10s %5.1f%% %5d %5d %5d %5d %6.3f' % (
            r['index'] + 1, r['weather'], r['status'], 100 * r['route_completion'], f['minor'],
            f['moderate'], f['severe'], f['catastrophic'], r['driving_score']))
    fp = s['failures_per_run']
    print('completed %d/%d, route %.1f%% +- %.1f, failures per run: minor %.2f, moderate %.2f, '
          'severe %.2f, catastrophic %.2f; driving score %.3f' % (
              s['completions'], s['runs'], 100 * s['route_completion_mean'],
              100 * s['route_completion_std'], fp['minor'], fp['moderate'], fp['severe'],
              fp['catastrophic'], s['driving_score_mean']))


def run(args):
    _check(args)
    bar = ProgressBar('evaluate %s on %s' % (args.agent, args.town))
    start = time.monotonic()
    try:
        result = evaluate(agent=args.agent, town=args.town, route=args.route, runs=args.runs,
                          vehicles=args.vehicles, seed=args.seed, weathers=args.weathers,
                          time_limit_s=args.time_limit, end_on_collision=args.end_on_collision,
                          video=args.video, video_pixels_per_m=args.video_scale, progress=bar,
                          brake_threshold=args.brake_threshold,
                          sequence_interval=args.sequence_interval,
                          model_threads=args.model_threads, out=args.out)
    finally:
        bar.finish()
    wall = time.monotonic() - start
    steps = sum(r['steps'] for r in result['runs'])
    # Wall time includes loading the town, the model and the renderer.
    print('%d steps in %.1f s: %.1f steps/s (real time is 20)' % (steps, wall, steps / wall),
          file=sys.stderr)
    if args.json:
        print(json.dumps(result))
    else:
        _print_table(result)
