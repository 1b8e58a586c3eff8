"""./e2e evaluate --agent autopilot --town TOWN --route default --runs N --vehicles V --json:
closed-loop driving on a town's route, N runs cycling the paper's four weathers, with the paper's
failure counts by severity and CARLA's driving score. Progress goes to stderr; with --json stdout
holds only the JSON."""
import json
import os

from ..atomic import write_text_atomic
from ..evaluate import evaluate
from ..world import PAPER_WEATHERS
from .progress_bar import ProgressBar
from .usage import UsageError


def register(sub):
    p = sub.add_parser('evaluate', help='closed-loop benchmark of an agent on a route',
                       description=__doc__)
    p.add_argument('--agent', default='autopilot',
                   help="'autopilot' (trained-model checkpoints: not available yet)")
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
    p.add_argument('--json', action='store_true', help='print JSON')
    p.add_argument('--out', metavar='DIR', help='also write DIR/evaluation.json')
    p.add_argument('--video', metavar='RUN.mp4', help='top-down video of the first run')
    p.add_argument('--video-scale', type=float, default=None, metavar='PX_PER_M',
                   help='pixels per metre of the video (default 2.5)')
    p.set_defaults(func=run)


def _check_agent(agent):
    if agent == 'autopilot':
        return
    if os.sep in agent or agent.endswith('.e2e') or os.path.exists(agent):
        raise UsageError('--agent %s: driving a trained model checkpoint is not available yet; '
                         'use --agent autopilot' % agent)
    raise UsageError("--agent %r: unknown agent; the available one is 'autopilot'" % agent)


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
    try:
        result = evaluate(agent=args.agent, town=args.town, route=args.route, runs=args.runs,
                          vehicles=args.vehicles, seed=args.seed, weathers=args.weathers,
                          time_limit_s=args.time_limit, end_on_collision=args.end_on_collision,
                          video=args.video, video_pixels_per_m=args.video_scale, progress=bar)
    finally:
        bar.finish()
    if args.out:
        write_text_atomic(os.path.join(args.out, 'evaluation.json'), json.dumps(result, indent=1))
    if args.json:
        print(json.dumps(result))
    else:
        _print_table(result)
