"""./e2e bench epoch --data SET --model cnn|cnn_lstm --json: the wall time of one real epoch.

Trains the model for one epoch on the set (into a temporary run folder, removed afterwards):
the whole training split, then the validation split, as `./e2e train` does it. JSON:
{"epoch_s", "data_s", "forward_s", "backward_s", "optimizer_s", "validation_s", "train_items",
"val_items", "items_per_s", "model", "shared_frames", "exact_validation", "pixel_cache", "threads",
"cpu", "isa"}: data_s is the
time the trainer waited for the reader's batches (decoding that did not overlap the model's
work), forward_s (with the loss), backward_s and optimizer_s the model's step, validation_s the
validation pass. --max-batches N cuts both splits to N batches for a quick figure."""
import json
import os
import shutil
import sys
import tempfile

from .usage import UsageError


def register(kinds):
    q = kinds.add_parser('epoch', help='one real training epoch and its parts', description=__doc__)
    q.add_argument('--data', required=True, metavar='SET', help='a prepared training set')
    q.add_argument('--model', choices=('cnn', 'cnn_lstm'), default='cnn')
    q.add_argument('--batch', type=int, default=32)
    q.add_argument('--threads', type=int, default=0, help='model threads (0: all cores)')
    q.add_argument('--shared-frames', action='store_true',
                   help='cnn_lstm: runs of neighbouring windows, each frame once')
    q.add_argument('--exact-validation', action='store_true',
                   help="with --shared-frames: every augmented window validated with its own "
                        "augmentation, not its run's (as ./e2e train --exact-validation)")
    q.add_argument('--pixel-cache', action='store_true',
                   help="read the set's decoded images from SET/pixels.cache (built first if "
                        'missing; its build is not timed)')
    q.add_argument('--max-batches', type=int, default=0, metavar='N',
                   help='batches per split at most (0: the whole epoch)')
    q.add_argument('--json', action='store_true', help='print JSON')
    q.set_defaults(func=run)


def run(args):
    if not os.path.isfile(os.path.join(args.data, 'set.json')):
        raise UsageError('--data %s: not a prepared training set (no set.json)' % args.data)
    if args.batch < 1 or args.threads < 0 or args.max_batches < 0:
        raise UsageError('--batch must be positive, --threads and --max-batches not negative')
    if args.shared_frames and args.model != 'cnn_lstm':
        raise UsageError('--shared-frames is for --model cnn_lstm')
    if args.exact_validation and not args.shared_frames:
        raise UsageError('--exact-validation is for --shared-frames (plain windows always '
                         'validate exactly)')
    from .. import cpu_name, nn_isa
    from ..train import train
    out = tempfile.mkdtemp(prefix='e2e_bench_epoch_')
    try:
        if args.pixel_cache:  # built by a one-batch run first: the timed epoch only reads it
            train(args.data, model=args.model, out=os.path.join(out, 'warm'), epochs=1,
                  batch=args.batch, threads=args.threads, max_batches=1, pixel_cache=True)
        r = train(args.data, model=args.model, out=os.path.join(out, 'run'), epochs=1,
                  batch=args.batch, threads=args.threads, max_batches=args.max_batches,
                  shared_frames=args.shared_frames, pixel_cache=args.pixel_cache,
                  exact_validation=args.exact_validation)
    finally:
        shutil.rmtree(out, ignore_errors=True)
    t = r['time_s']
    result = {'epoch_s': r['elapsed_s'], 'data_s': t['data'], 'forward_s': t['forward'],
              'backward_s': t['backward'], 'optimizer_s': t['optimizer'],
              'validation_s': t['validation'], 'train_items': r['train_items'],
              'val_items': r['val_items'], 'items_per_s': r['items_per_s'], 'model': args.model,
              'shared_frames': bool(args.shared_frames),
              'exact_validation': bool(args.exact_validation), 'pixel_cache': bool(args.pixel_cache),
              'threads': args.threads or os.cpu_count(), 'cpu': cpu_name(), 'isa': nn_isa()}
    print('bench epoch: %s on %s, %s kernels' % (args.model, result['cpu'], result['isa']),
          file=sys.stderr)
    if args.json:
        print(json.dumps(result))
    else:
        for k, v in result.items():
            print('%-14s %s' % (k, '%.3f' % v if isinstance(v, float) else v))
