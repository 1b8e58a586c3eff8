"""./e2e bench sim --town TOWN --vehicles V --steps N --json: simulation speed, the ego driven by
the expert on the town's default route with V traffic vehicles; one thread, no rendering. The
clock runs over the steps only (an episode that ends is reset outside it)."""
import json
import time

from ..world import World
from .usage import UsageError


def register(bench_sub):
    p = bench_sub.add_parser('sim', help='world steps per second (expert driving, no rendering)',
                             description=__doc__)
    p.add_argument('--town', default='town1')
    p.add_argument('--vehicles', type=int, default=20)
    p.add_argument('--steps', type=int, default=5000)
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--json', action='store_true', help='print JSON')
    p.set_defaults(func=run)


def measure(town, vehicles, steps, seed=0):
    if steps < 1:
        raise UsageError('--steps must be at least 1, got %d' % steps)
    if vehicles < -1:
        raise UsageError('--vehicles must be -1 (town default) or more, got %d' % vehicles)
    with World() as w:
        control_dt = 0.05
        params = dict(town=town, vehicles=vehicles, seed=seed, control_dt=control_dt)
        t0 = time.perf_counter()
        w.reset(**params)
        reset_s = time.perf_counter() - t0
        elapsed, done_steps, resets = 0.0, 0, 0
        while done_steps < steps:
            t0 = time.perf_counter()
            n = 0
            while n < steps - done_steps and not w.done:
                w.step_expert()
                n += 1
            elapsed += time.perf_counter() - t0
            done_steps += n
            if done_steps < steps:
                resets += 1
                w.reset(**dict(params, seed=seed + resets))
    return {'steps_per_s': done_steps / elapsed, 'steps': done_steps, 'seconds': elapsed,
            'realtime_factor': done_steps * control_dt / elapsed, 'town': town, 'vehicles': vehicles,
            'threads': 1, 'first_reset_s': reset_s, 'episode_resets': resets}


def run(args):
    r = measure(args.town, args.vehicles, args.steps, args.seed)
    if args.json:
        print(json.dumps(r))
    else:
        print('%.0f steps/s (%.0fx real time) in %s with %d vehicles, %d steps' % (
            r['steps_per_s'], r['realtime_factor'], r['town'], r['vehicles'], r['steps']))
