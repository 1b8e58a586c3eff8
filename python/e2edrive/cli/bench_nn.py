"""./e2e bench train|infer --model cnn|cnn_lstm: the neural network engine's speed.

train: full training steps (forward, MSE, backward, Adam) on random batches;
       JSON {"samples_per_s"} (+ "torch_samples_per_s", "speedup" with --vs-torch).
infer: predictions one batch at a time (batch 1: the driving loop's latency);
       JSON {"latency_ms"} (+ "torch_latency_ms", "speedup" with --vs-torch).
With --vs-torch PyTorch runs the same architecture, batch and thread count: this Python's own
(Debian's python3-torch, in the same process) and, when a second PyTorch is installed in a
virtualenv (scripts/install-torch-peer: a current 2.x from PyPI), that one in a process of its own
(torch_bench_worker.py; skipped with a note when absent). Rounds alternate between the engines so
that all see the same machine load, and the best round of each is reported."""
import json
import os
import subprocess
import sys
import time

import numpy as np

from .usage import UsageError

SAMPLE_NOTE = 'samples are sequences of 5 frames for cnn_lstm'


def register(kinds):
    for kind, help_text, batch in (('train', 'training steps per second', 32),
                                   ('infer', 'prediction latency', 1)):
        q = kinds.add_parser(kind, help=help_text, description=__doc__)
        q.add_argument('--model', choices=('cnn', 'cnn_lstm'), default='cnn')
        q.add_argument('--batch', type=int, default=batch, help='samples per step (%d)' % batch)
        q.add_argument('--threads', type=int, default=2, help='threads for both engines (2)')
        q.add_argument('--rounds', type=int, default=5, help='timed rounds; the best counts (5)')
        q.add_argument('--seconds', type=float, default=1.5 if kind == 'train' else 0.5,
                       help='minimum length of one timed round')
        q.add_argument('--vs-torch', action='store_true',
                       help="measure PyTorch too: this Python's (Debian's python3-torch) and, "
                            'where it is installed, a current one in a virtualenv '
                            '(scripts/install-torch-peer)')
        q.add_argument('--torch-peer', metavar='PYTHON', default=None,
                       help='the Python of the second PyTorch peer (default $E2E_TORCH_PEER or '
                            '.venv-torch2/bin/python in the repository)')
        if kind == 'train':
            q.add_argument('--profile', action='store_true',
                           help='per-layer time and GFLOP/s of our engine, and the whole step '
                                'against the fp32 peak (docs/BENCHMARKS.md)')
            q.add_argument('--clock-ghz', type=float, default=0.0,
                           help='core clock for the peak (0: /proc/cpuinfo, the nominal clock)')
            q.add_argument('--shared-frames', action='store_true',
                           help='cnn_lstm: batches as the trainer draws them with shared frames '
                                '(runs of 8 windows one interval apart: 12 frames per run)')
        q.add_argument('--json', action='store_true', help='print JSON')
        q.set_defaults(func=run_train if kind == 'train' else run_infer)


def _check(args):
    if args.batch < 1 or args.batch > 4096:
        raise UsageError('--batch must be from 1 to 4096, got %d' % args.batch)
    if args.threads < 1 or args.threads > 256:
        raise UsageError('--threads must be from 1 to 256, got %d' % args.threads)
    if args.rounds < 1 or not args.seconds > 0:
        raise UsageError('--rounds must be at least 1 and --seconds positive')


def random_batch(model, batch):
    """The benchmark's batch: random images, features and targets of the paper's sizes, seed 0."""
    rng = np.random.RandomState(0)
    steps = (5,) if model == 'cnn_lstm' else ()
    images = rng.randint(0, 256, (batch,) + steps + (180, 300, 3)).astype(np.uint8)
    features = rng.uniform(0, 1, (batch,) + steps + (7,)).astype(np.float32)
    targets = rng.uniform(-1, 1, (batch, 3)).astype(np.float32)
    return images, features, targets


def rate(fn, seconds):
    """Calls per second of fn over one round of at least `seconds`."""
    calls, start = 0, time.perf_counter()
    while True:
        fn()
        calls += 1
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return calls / elapsed


def _measure(engines, args, peers=None):
    """Best calls/s of each engine (in this process) and peer (TorchPeer), rounds interleaved."""
    for fn in engines.values():  # warm-up: memory layout, caches, lazy initialisation
        for _ in range(3):
            fn()
    rounds = dict({name: (lambda s, fn=fn: rate(fn, s)) for name, fn in engines.items()},
                  **(peers or {}))
    best = {name: 0.0 for name in rounds}
    for _ in range(args.rounds):
        for name, round_fn in rounds.items():
            best[name] = max(best[name], round_fn(args.seconds))
    return best


def _measure_with_peers(engines, args, kind):
    """_measure over our engines and, with --vs-torch, the second PyTorch when it is there."""
    peers, peer_info = _peers(args, kind)
    try:
        return _measure(engines, args, peers), peer_info
    finally:
        for p in peers.values():
            p.close()


def _repo_root():
    return os.path.normpath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))


def torch_peer_python(args):
    """The second PyTorch's interpreter, or None when there is none."""
    path = args.torch_peer or os.environ.get('E2E_TORCH_PEER') or os.path.join(
        _repo_root(), '.venv-torch2', 'bin', 'python')
    return path if os.path.isfile(path) and os.access(path, os.X_OK) else None


class TorchPeer:
    """A PyTorch in another interpreter (torch_bench_worker.py), timed round by round."""

    def __init__(self, python, kind, args):
        from .. import _lib
        env = dict(os.environ, PYTHONPATH=os.path.join(_repo_root(), 'python'))
        if _lib.openmp_policy_defaulted:  # the peer runs as its users run it
            env.pop('OMP_WAIT_POLICY', None)
        self.proc = subprocess.Popen(
            [python, '-m', 'e2edrive.cli.torch_bench_worker', '--kind', kind, '--model',
             args.model, '--batch', str(args.batch), '--threads', str(args.threads)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            env=env)
        line = self.proc.stdout.readline().split()
        if len(line) != 2 or line[0] != 'ready':
            err = self.proc.stderr.read().strip().splitlines()
            self.close()
            raise RuntimeError(err[-1] if err else 'the peer ended without a word')
        self.version = line[1]

    def __call__(self, seconds):
        self.proc.stdin.write('round %r\n' % seconds)
        self.proc.stdin.flush()
        return float(self.proc.stdout.readline())

    def close(self):
        if self.proc.stdin:
            self.proc.stdin.close()
        self.proc.wait(timeout=60)


def _peers(args, kind):
    """{'torch2': TorchPeer} when the second PyTorch is there, and what to report either way."""
    if not args.vs_torch:
        return {}, {}
    python = torch_peer_python(args)
    if python is None:
        note = ('the second PyTorch peer was skipped: no %s (scripts/install-torch-peer '
                'installs a current PyTorch there)' % (args.torch_peer or '.venv-torch2'))
        print('bench %s: %s' % (kind, note), file=sys.stderr)
        return {}, {'torch2_skipped': note}
    try:
        peer = TorchPeer(python, kind, args)
    except (OSError, RuntimeError, ValueError) as e:
        note = 'the second PyTorch peer (%s) did not start: %s' % (python, e)
        print('bench %s: %s' % (kind, note), file=sys.stderr)
        return {}, {'torch2_skipped': note}
    return {'torch2': peer}, {'torch2_version': peer.version}


def _torch_engine(args, kind):
    """This Python's PyTorch on the same model, batch and threads (torch_bench_worker.engine)."""
    try:
        import torch  # noqa: F401
    except ImportError as e:
        raise UsageError('--vs-torch needs PyTorch (Debian: python3-torch): %s' % e)
    from .torch_bench_worker import engine
    return engine(kind, args.model, args.batch, args.threads)


def _report(args, result, what):
    from .. import cpu_name, nn_isa
    result.update({'threads': args.threads, 'cpu': cpu_name(), 'isa': nn_isa()})
    print('bench %s: %s, batch %d, %d threads, best of %d rounds%s' %
          (args.bench_kind, args.model, args.batch, args.threads, args.rounds,
           ' (%s)' % SAMPLE_NOTE if args.model == 'cnn_lstm' else ''), file=sys.stderr)
    if args.json:
        print(json.dumps(result))
    else:
        for k, v in result.items():
            if isinstance(v, float):
                print('%-20s %.3f%s' % (k, v, what.get(k, '')))
            elif not isinstance(v, dict):
                print('%-20s %s' % (k, v))


def _shared_data(batch, run=8):
    """A batch of windows in runs of `run` neighbours: window j of a run takes its run's frames
    j..j+4, so a run of 8 holds 12 distinct frames; (frames, frame features, frame_of)."""
    rng = np.random.RandomState(0)
    frame_of, frames = [], 0
    for start in range(0, batch, run):
        n = min(run, batch - start)
        frame_of += [[frames + j + k for k in range(5)] for j in range(n)]
        frames += n + 4
    images = rng.randint(0, 256, (frames, 180, 300, 3)).astype(np.uint8)
    features = rng.uniform(0, 1, (frames, 7)).astype(np.float32)
    return images, features, np.array(frame_of, dtype=np.int32)


# fp32 FLOPs per cycle and core of each kernel path: two FMA pipes of 8 (AVX2) or 16 (AVX-512)
# lanes, 2 FLOPs each. The portable path is given AVX2's, as the compiler vectorises it for SSE.
FLOPS_PER_CYCLE = {'avx512': 64, 'avx2': 32, 'portable': 32}


def _clock_ghz():
    """The nominal clock of this CPU as /proc/cpuinfo states it (boost clocks may be higher)."""
    try:
        with open('/proc/cpuinfo') as f:
            for line in f:
                if line.startswith('cpu MHz'):
                    return float(line.split(':')[1]) / 1000.0
    except (OSError, ValueError):
        pass
    return 0.0


def _profile(m, step, steps_per_s, args):
    """Per-layer time and GFLOP/s over a second of steps, and the step's share of the peak."""
    from .. import nn_isa
    m.set_profiling(True)
    steps, start = 0, time.perf_counter()
    while steps < 3 or time.perf_counter() - start < args.seconds:
        step()
        steps += 1
    m.set_profiling(False)
    layers = []
    for e in m.layer_profile():
        seconds = (e['forward_s'] + e['backward_s']) / steps
        flops = (e['forward_flops'] + e['backward_flops']) / steps
        if seconds <= 0 and flops <= 0:
            continue
        layers.append({'layer': e['name'], 'forward_ms': 1000 * e['forward_s'] / steps,
                       'backward_ms': 1000 * e['backward_s'] / steps,
                       'mflop_per_step': flops / 1e6,
                       'gflops_per_s': flops / seconds / 1e9 if seconds > 0 else 0.0})
    step_flops = sum(l['mflop_per_step'] for l in layers) * 1e6
    ghz = args.clock_ghz or _clock_ghz()
    isa = nn_isa()
    peak = args.threads * ghz * FLOPS_PER_CYCLE.get(isa, 32)
    achieved = step_flops * steps_per_s / 1e9
    return {'layers': layers, 'gflop_per_step': step_flops / 1e9, 'gflops_per_s': achieved,
            'clock_ghz': ghz, 'flops_per_cycle': FLOPS_PER_CYCLE.get(isa, 32),
            'peak_gflops_per_s': peak, 'peak_share': achieved / peak if peak > 0 else 0.0,
            'isa': isa}


def _print_profile(p, threads):
    print('%-10s %10s %11s %12s %8s' % ('layer', 'fwd ms', 'bwd ms', 'MFLOP/step', 'GFLOP/s'),
          file=sys.stderr)
    for l in p['layers']:
        print('%-10s %10.2f %11.2f %12.1f %8.1f' % (l['layer'], l['forward_ms'], l['backward_ms'],
                                                     l['mflop_per_step'], l['gflops_per_s']),
              file=sys.stderr)
    print('step: %.3f GFLOP, %.1f GFLOP/s = %.0f%% of the fp32 peak %.1f GFLOP/s (%d threads x '
          '%.3f GHz x %d FLOP/cycle, %s path)' %
          (p['gflop_per_step'], p['gflops_per_s'], 100 * p['peak_share'], p['peak_gflops_per_s'],
           threads, p['clock_ghz'], p['flops_per_cycle'], p['isa']), file=sys.stderr)


def run_train(args):
    _check(args)
    from ..model import Model
    if getattr(args, 'shared_frames', False) and args.model != 'cnn_lstm':
        raise UsageError('--shared-frames is for --model cnn_lstm')
    images, features, targets = random_batch(args.model, args.batch)
    with Model(args.model, threads=args.threads) as m:
        if getattr(args, 'shared_frames', False):
            frames, frame_features, frame_of = _shared_data(args.batch)
            engines = {'ours': lambda: m.train_step_shared(frames, frame_features, frame_of,
                                                           targets)}
        else:
            engines = {'ours': lambda: m.train_step(images, features, targets)}
        if args.vs_torch:
            engines['torch'] = _torch_engine(args, 'train')
        best, peer_info = _measure_with_peers(engines, args, 'train')
        profile = _profile(m, engines['ours'], best['ours'], args) if args.profile else None
    result = {'samples_per_s': best['ours'] * args.batch}
    if args.vs_torch:
        import torch
        result['torch_samples_per_s'] = best['torch'] * args.batch
        result['speedup'] = result['samples_per_s'] / result['torch_samples_per_s']
        result['torch_version'] = torch.__version__
        result.update(peer_info)
        if 'torch2' in best:
            result['torch2_samples_per_s'] = best['torch2'] * args.batch
            result['speedup_torch2'] = result['samples_per_s'] / result['torch2_samples_per_s']
    if profile is not None:
        _print_profile(profile, args.threads)
        result['profile'] = profile
    _report(args, result, {'samples_per_s': ' samples/s', 'torch_samples_per_s': ' samples/s',
                           'torch2_samples_per_s': ' samples/s'})


def run_infer(args):
    _check(args)
    from ..model import Model
    images, features, _ = random_batch(args.model, args.batch)
    with Model(args.model, threads=args.threads) as m:
        engines = {'ours': lambda: m.predict(images, features)}
        if args.vs_torch:
            engines['torch'] = _torch_engine(args, 'infer')
        best, peer_info = _measure_with_peers(engines, args, 'infer')
    result = {'latency_ms': 1000.0 / best['ours']}
    if args.vs_torch:
        import torch
        result['torch_latency_ms'] = 1000.0 / best['torch']
        result['speedup'] = result['torch_latency_ms'] / result['latency_ms']
        result['torch_version'] = torch.__version__
        result.update(peer_info)
        if 'torch2' in best:
            result['torch2_latency_ms'] = 1000.0 / best['torch2']
            result['speedup_torch2'] = result['torch2_latency_ms'] / result['latency_ms']
    _report(args, result, {'latency_ms': ' ms', 'torch_latency_ms': ' ms',
                           'torch2_latency_ms': ' ms'})
