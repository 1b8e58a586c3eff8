"""./e2e bench soak --steps N --observations M --json: a long run's memory. One Env driven by the
expert for N world steps without cameras, then one with the three cameras for M rendered
observations, both resetting at every episode's end (new episodes, new traffic); the process's
resident memory (RSS, /proc/self/statm) is sampled --samples times along each part. JSON
{"world": {...}, "cameras": {...}}, each with "steps", "episodes", "seconds", "rss_mb" (a list of
[step, MB]), "rss_growth_mb" (last sample minus the one at a tenth of the run, after the warm-up
that fills caches and pools) and "rss_max_mb". Flat memory is a growth near zero however long the
run; a leak grows with the steps."""
import json
import os
import time

from ..env import Env
from .usage import UsageError

_PAGE = os.sysconf('SC_PAGE_SIZE')


def rss_mb():
    """This process's resident memory in MB (Linux)."""
    with open('/proc/self/statm') as f:
        return int(f.read().split()[1]) * _PAGE / 1e6


def register(bench_sub):
    p = bench_sub.add_parser('soak', help='memory over a long run of world steps and renders',
                             description=__doc__)
    p.add_argument('--steps', type=int, default=1000000,
                   help='world steps without cameras (1,000,000; 0: skip)')
    p.add_argument('--observations', type=int, default=100000,
                   help='rendered observations, three cameras each (100,000; 0: skip)')
    p.add_argument('--town', default='town1')
    p.add_argument('--vehicles', type=int, default=20)
    p.add_argument('--samples', type=int, default=20, help='RSS samples per part (20)')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--json', action='store_true', help='print JSON')
    p.set_defaults(func=run)


def soak(steps, town, vehicles, cameras, samples, seed):
    """Steps one Env for `steps` control steps; RSS every steps/samples steps."""
    every = max(1, steps // max(1, samples))
    points, episodes = [], 0
    start = time.monotonic()
    with Env(town=town, vehicles=vehicles, seed=seed, cameras=cameras) as env:
        env.reset(seed=seed)
        points.append([0, rss_mb()])
        for i in range(1, steps + 1):
            _, _, terminated, truncated, _ = env.step_expert()
            if terminated or truncated:
                episodes += 1
                env.reset()
            if i % every == 0 or i == steps:
                points.append([i, rss_mb()])
    warm = next(mb for step, mb in points if step >= steps // 10)
    return {'steps': steps, 'episodes': episodes, 'seconds': time.monotonic() - start,
            'rss_mb': points, 'rss_growth_mb': points[-1][1] - warm,
            'rss_max_mb': max(mb for _, mb in points), 'town': town, 'vehicles': vehicles,
            'cameras': 3 if cameras else 0}


def run(args):
    if args.steps < 0 or args.observations < 0 or args.steps + args.observations == 0:
        raise UsageError('--steps and --observations must not be negative, and one above 0')
    if args.samples < 1:
        raise UsageError('--samples must be at least 1, got %d' % args.samples)
    out = {}
    if args.steps:
        out['world'] = soak(args.steps, args.town, args.vehicles, False, args.samples, args.seed)
    if args.observations:
        out['cameras'] = soak(args.observations, args.town, args.vehicles, True, args.samples,
                              args.seed)
    if args.json:
        print(json.dumps(out))
    else:
        for part, r in out.items():
            print('%-8s %9d steps, %4d episodes, %6.0f s: RSS %.1f -> %.1f MB (growth after '
                  'warm-up %+.1f MB, max %.1f)' % (part, r['steps'], r['episodes'], r['seconds'],
                                                  r['rss_mb'][0][1], r['rss_mb'][-1][1],
                                                  r['rss_growth_mb'], r['rss_max_mb']))
    return 0
