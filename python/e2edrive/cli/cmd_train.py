"""./e2e train --data SET --model cnn|cnn_lstm|SPECFILE --epochs N --batch B --out RUN [--resume]
[--patience N] [--seed S] [--lr X] [--threads N] [--max-batches N] [--json]: trains a driving
model on a prepared training set (./e2e prepare): Adam on the mean squared error of steer,
throttle and brake, the validation loss after every epoch, a checkpoint per epoch in
RUN/epochs/, the lowest-validation one as RUN/best.e2e (the paper keeps it), RUN/history.csv and
the curves in RUN/loss.png. A CNN trains on the set's samples, a sequence model (cnn_lstm) on its
sequences. Interrupted (Ctrl-C, a kill), it resumes with --resume after the last completed epoch
and ends as an uninterrupted run would. Progress (rate, ETA) goes to stderr, a line per epoch to
stdout; with --json stdout holds only the result."""
import argparse
import json
import os
import sys

from ..train import train
from .cmd_collect import RateBar
from .usage import UsageError

BUILTIN_MODELS = ('cnn', 'cnn_lstm')


def register(sub):
    p = sub.add_parser('train', help='train a driving model on a training set',
                       description=__doc__)
    p.add_argument('--data', required=True, metavar='SET', help='a prepared training set')
    p.add_argument('--model', default='cnn', metavar='cnn|cnn_lstm|SPECFILE',
                   help='a built-in model or a model spec file (docs/NN.md); default cnn')
    p.add_argument('--epochs', type=int, default=100, metavar='N', help='default 100 (the paper)')
    p.add_argument('--batch', type=int, default=32, metavar='B', help='default 32 (the paper)')
    p.add_argument('--out', required=True, metavar='RUN', help='the run folder')
    p.add_argument('--resume', action='store_true',
                   help='continue RUN after its last completed epoch (starts it if it is new)')
    p.add_argument('--patience', type=int, default=0, metavar='N',
                   help='stop after N epochs without a better validation loss (0: off)')
    p.add_argument('--seed', type=int, default=0, help='weights, dropout and shuffles')
    p.add_argument('--lr', type=float, default=1e-3, metavar='X', help='Adam learning rate')
    p.add_argument('--clip-norm', type=float, default=0.0, metavar='X',
                   help='clip gradients to this global L2 norm (0: off)')
    p.add_argument('--threads', type=int, default=0, metavar='N',
                   help='model threads (0: all cores); results are bit-identical per count')
    p.add_argument('--reader-threads', type=int, default=0, metavar='N',
                   help='image decoders (0: all cores)')
    p.add_argument('--max-batches', type=int, default=0, metavar='N',
                   help='batches per epoch and split at most, for quick runs (0: all)')
    p.add_argument('--init-from', metavar='RUN/best.e2e',
                   help="warm start: a new run's convolutional layers from this checkpoint's (the "
                        "CNN-LSTM's extractor from a trained CNN)")
    p.add_argument('--init-all', action='store_true',
                   help='with --init-from: every layer of the same name and shape starts from '
                        'the checkpoint (a fine-tune), not only the convolutional ones')
    p.add_argument('--freeze-features', action='store_true',
                   help='train the head only: the convolutional feature extractor keeps its '
                        'starting weights (with --init-from, the checkpoint\'s) and its backward '
                        'pass is skipped')
    p.add_argument('--shared-frames', action=argparse.BooleanOptionalAction, default=True,
                   help='cnn_lstm: train on runs of neighbouring windows, each distinct frame '
                        'through the convolutions once (about 3x fewer CNN passes; the '
                        'default); --no-shared-frames: every window on its own')
    p.add_argument('--exact-validation', action='store_true',
                   help='cnn_lstm on shared frames: validate every augmented window with its '
                        "own augmentation (the plain pass's loss) instead of its run's, which "
                        'lets augmented windows share frames too (about a third of a validation '
                        'pass less; the default)')
    p.add_argument('--pixel-cache', action='store_true',
                   help="decode the set's images once into SET/pixels.cache (about 160 KB per "
                        'frame on disk) and read them from there in every epoch')
    p.add_argument('--json', action='store_true', help='print the result as JSON')
    p.set_defaults(func=run)


def model_text(model):
    """A built-in name as it is, a spec file as its text."""
    if model in BUILTIN_MODELS:
        return model
    if os.path.isfile(model):
        with open(model) as f:
            return f.read()
    raise UsageError('--model must be %s or a model spec file; %r is neither'
                     % (' or '.join(BUILTIN_MODELS), model))


def _check(args):
    if not os.path.isdir(args.data):
        raise UsageError('--data %s: no such training set folder' % args.data)
    if not args.resume and os.path.exists(os.path.join(args.out, 'train.json')):
        raise UsageError('--out %s already holds a training run; add --resume to continue it '
                         'or choose another folder' % args.out)
    for name, low in (('epochs', 1), ('batch', 1), ('patience', 0), ('threads', 0),
                      ('reader_threads', 0), ('max_batches', 0)):
        if getattr(args, name) < low:
            raise UsageError('--%s must be at least %d, got %d'
                             % (name.replace('_', '-'), low, getattr(args, name)))
    if args.init_from is not None and not os.path.isfile(args.init_from):
        raise UsageError('--init-from %s: no such checkpoint' % args.init_from)
    if args.init_all and args.init_from is None:
        raise UsageError('--init-all needs --init-from CHECKPOINT')
    if not args.lr > 0:
        raise UsageError('--lr must be positive, got %g' % args.lr)
    if not args.clip_norm >= 0:
        raise UsageError('--clip-norm must be 0 (off) or positive, got %g' % args.clip_norm)


def run(args):
    _check(args)
    spec = model_text(args.model)
    bar = RateBar('train')
    lines = sys.stderr if args.json else sys.stdout

    def on_epoch(_epoch, _epochs, summary):
        if bar.tty:
            bar.stream.write('\r\x1b[K')
        print(summary, file=lines, flush=True)

    try:
        result = train(args.data, model=spec, out=args.out, epochs=args.epochs, batch=args.batch,
                       seed=args.seed, threads=args.threads, reader_threads=args.reader_threads,
                       resume=args.resume, patience=args.patience, learning_rate=args.lr,
                       clip_norm=args.clip_norm, max_batches=args.max_batches,
                       init_from=args.init_from, init_all=args.init_all,
                       freeze_features=args.freeze_features, shared_frames=args.shared_frames,
                       pixel_cache=args.pixel_cache, exact_validation=args.exact_validation,
                       progress=bar,
                       on_epoch=on_epoch)
    finally:
        bar.finish()
    if args.json:
        print(json.dumps({k: v for k, v in result.items() if k != 'history'}))
        return
    if result['epochs_run'] == 0 and result['resumed']:
        print('%s: already finished (%d epochs, best epoch %d, val_loss %.5f); nothing to do'
              % (args.out, result['epochs_completed'], result['best_epoch'],
                 result['best_val_loss']))
        return
    print('%s: %d epochs (%d now, %.0f items/s)%s, best epoch %d val_loss %.5f -> %s'
          % (args.out, result['epochs_completed'], result['epochs_run'], result['items_per_s'],
             ', stopped early' if result['stopped_early'] else '', result['best_epoch'],
             result['best_val_loss'], result['best']))
