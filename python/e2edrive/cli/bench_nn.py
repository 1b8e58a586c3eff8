"""./e2e bench train|infer --model cnn|cnn_lstm: the neural network engine's speed.

train: full training steps (forward, MSE, backward, Adam) on random batches;
       JSON {"samples_per_s"} (+ "torch_samples_per_s", "speedup" with --vs-torch).
infer: predictions one batch at a time (batch 1: the driving loop's latency);
       JSON {"latency_ms"} (+ "torch_latency_ms", "speedup" with --vs-torch).
With --vs-torch PyTorch (python3-torch) runs the same architecture, batch and thread count in
the same process; rounds alternate between the two so both see the same machine load, and the
best round of each is reported."""
import json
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
        q.add_argument('--vs-torch', action='store_true', help='measure PyTorch too')
        if kind == 'train':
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


def _data(model, batch):
    rng = np.random.RandomState(0)
    steps = (5,) if model == 'cnn_lstm' else ()
    images = rng.randint(0, 256, (batch,) + steps + (180, 300, 3)).astype(np.uint8)
    features = rng.uniform(0, 1, (batch,) + steps + (7,)).astype(np.float32)
    targets = rng.uniform(-1, 1, (batch, 3)).astype(np.float32)
    return images, features, targets


def _rate(fn, seconds):
    """Calls per second of fn over one round of at least `seconds`."""
    calls, start = 0, time.perf_counter()
    while True:
        fn()
        calls += 1
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return calls / elapsed


def _measure(engines, args):
    """Best calls/s of each engine, rounds interleaved."""
    for fn in engines.values():  # warm-up: memory layout, caches, lazy initialisation
        for _ in range(3):
            fn()
    best = {name: 0.0 for name in engines}
    for _ in range(args.rounds):
        for name, fn in engines.items():
            best[name] = max(best[name], _rate(fn, args.seconds))
    return best


def _torch_engines(args, images, features, targets, train):
    try:
        from . import torch_bench_models as tm
    except ImportError as e:
        raise UsageError('--vs-torch needs PyTorch (Debian: python3-torch): %s' % e)
    import torch
    model, optimiser = tm.build(args.model, args.threads)
    ti, tf = torch.from_numpy(images), torch.from_numpy(features)
    if train:
        tt = torch.from_numpy(targets)
        return lambda: tm.train_step(model, optimiser, ti, tf, tt)
    model.eval()

    def infer():
        with torch.inference_mode():
            model(ti, tf)
    return infer


def _report(args, result, what):
    print('bench %s: %s, batch %d, %d threads, best of %d rounds%s' %
          (args.bench_kind, args.model, args.batch, args.threads, args.rounds,
           ' (%s)' % SAMPLE_NOTE if args.model == 'cnn_lstm' else ''), file=sys.stderr)
    if args.json:
        print(json.dumps(result))
    else:
        for k, v in result.items():
            print('%-20s %.3f%s' % (k, v, what.get(k, '')))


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


def run_train(args):
    _check(args)
    from ..model import Model
    if getattr(args, 'shared_frames', False) and args.model != 'cnn_lstm':
        raise UsageError('--shared-frames is for --model cnn_lstm')
    images, features, targets = _data(args.model, args.batch)
    with Model(args.model, threads=args.threads) as m:
        if getattr(args, 'shared_frames', False):
            frames, frame_features, frame_of = _shared_data(args.batch)
            engines = {'ours': lambda: m.train_step_shared(frames, frame_features, frame_of,
                                                           targets)}
        else:
            engines = {'ours': lambda: m.train_step(images, features, targets)}
        if args.vs_torch:
            engines['torch'] = _torch_engines(args, images, features, targets, train=True)
        best = _measure(engines, args)
    result = {'samples_per_s': best['ours'] * args.batch}
    if args.vs_torch:
        result['torch_samples_per_s'] = best['torch'] * args.batch
        result['speedup'] = result['samples_per_s'] / result['torch_samples_per_s']
    _report(args, result, {'samples_per_s': ' samples/s', 'torch_samples_per_s': ' samples/s'})


def run_infer(args):
    _check(args)
    from ..model import Model
    images, features, _ = _data(args.model, args.batch)
    with Model(args.model, threads=args.threads) as m:
        engines = {'ours': lambda: m.predict(images, features)}
        if args.vs_torch:
            engines['torch'] = _torch_engines(args, images, features, None, train=False)
        best = _measure(engines, args)
    result = {'latency_ms': 1000.0 / best['ours']}
    if args.vs_torch:
        result['torch_latency_ms'] = 1000.0 / best['torch']
        result['speedup'] = result['torch_latency_ms'] / result['latency_ms']
    _report(args, result, {'latency_ms': ' ms', 'torch_latency_ms': ' ms'})
