"""./e2e bench vecenv --envs N --town TOWN --vehicles V --steps S --json: env-steps per second of
VecEnv(N) (the worlds stepped together by one e2e_world_step_many call on native threads) against
one Env on the same settings, both driven by the expert, no cameras, measured in one run with
rounds alternating: JSON {"vecenv_steps_per_s", "single_steps_per_s", "speedup", ...}. An
env-step is one world advancing one control step; VecEnv's auto-resets count as steps."""
import json

from ..env import Env
from ..vec_env import VecEnv
from .bench_nn import rate
from .usage import UsageError


def register(bench_sub):
    p = bench_sub.add_parser('vecenv', help='VecEnv env-steps per second against one world',
                             description=__doc__)
    p.add_argument('--envs', type=int, default=4, help='worlds in the VecEnv (4)')
    p.add_argument('--town', default='town1')
    p.add_argument('--vehicles', type=int, default=20)
    p.add_argument('--threads', type=int, default=0, help='VecEnv threads (0: all cores)')
    p.add_argument('--seconds', type=float, default=2.0, help='length of one timed round')
    p.add_argument('--rounds', type=int, default=3, help='timed rounds of each; the best counts')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--json', action='store_true', help='print JSON')
    p.set_defaults(func=run)


def measure(envs, town, vehicles, threads=0, seconds=2.0, rounds=3, seed=0):
    if envs < 1:
        raise UsageError('--envs must be at least 1, got %d' % envs)
    if rounds < 1 or not seconds > 0:
        raise UsageError('--rounds must be at least 1 and --seconds positive')
    with VecEnv(envs, town=town, vehicles=vehicles, seed=seed, threads=threads) as venv, \
            Env(town=town, vehicles=vehicles, seed=seed) as env:
        venv.reset(seed=seed)
        env.reset(seed=seed)

        def single():
            _, _, terminated, truncated, _ = env.step_expert()
            if terminated or truncated:
                env.reset()
        best = {'vecenv': 0.0, 'single': 0.0}
        for _ in range(rounds):
            best['vecenv'] = max(best['vecenv'], envs * rate(venv.step_expert, seconds))
            best['single'] = max(best['single'], rate(single, seconds))
    return {'vecenv_steps_per_s': best['vecenv'], 'single_steps_per_s': best['single'],
            'speedup': best['vecenv'] / best['single'], 'envs': envs, 'town': town,
            'vehicles': vehicles, 'threads': threads}


def run(args):
    r = measure(args.envs, args.town, args.vehicles, args.threads, args.seconds, args.rounds,
                args.seed)
    if args.json:
        print(json.dumps(r))
    else:
        print('VecEnv(%d): %.0f env-steps/s, one world %.0f: %.2fx (%s, %d vehicles)' % (
            r['envs'], r['vecenv_steps_per_s'], r['single_steps_per_s'], r['speedup'], r['town'],
            r['vehicles']))
