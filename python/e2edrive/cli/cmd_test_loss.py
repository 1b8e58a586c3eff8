"""./e2e test-loss --agent RUN/best.e2e --data SET [--split all|train|val] [--json]: the offline
prediction error of a trained model on a prepared set (the paper's Table 2, usually a set made
from a recording in the test town): the mean squared error of each output and their mean, over
the set's samples (a CNN) or sequences (a sequence model). Progress goes to stderr; with --json
stdout holds only {"loss", "per_output", "items", "split"}."""
import json
import os

from ..train import test_loss
from .cmd_collect import RateBar
from .usage import UsageError


def register(sub):
    p = sub.add_parser('test-loss', help='offline MSE of a trained model on a dataset',
                       description=__doc__)
    p.add_argument('--agent', required=True, metavar='CHECKPOINT', help='e.g. RUN/best.e2e')
    p.add_argument('--data', required=True, metavar='SET', help='a prepared training set')
    p.add_argument('--split', default='all', choices=('all', 'train', 'val'),
                   help="the set's split (default all)")
    p.add_argument('--batch', type=int, default=64, metavar='B', help='default 64')
    p.add_argument('--threads', type=int, default=0, metavar='N', help='model threads (0: all)')
    p.add_argument('--json', action='store_true', help='print the result as JSON')
    p.set_defaults(func=run)


def run(args):
    if os.path.isdir(args.agent):
        raise UsageError('--agent %s: is a folder; give the checkpoint file (e.g. %s)'
                         % (args.agent, os.path.join(args.agent, 'best.e2e')))
    if not os.path.isfile(args.agent):
        raise UsageError('--agent %s: no such checkpoint' % args.agent)
    if not os.path.isdir(args.data):
        raise UsageError('--data %s: no such training set folder' % args.data)
    if args.batch < 1 or args.threads < 0:
        raise UsageError('--batch must be at least 1 and --threads at least 0')
    bar = RateBar('test-loss')
    try:
        r = test_loss(args.agent, args.data, split=args.split, batch=args.batch,
                      threads=args.threads, progress=bar)
    finally:
        bar.finish()
    if args.json:
        print(json.dumps(r))
        return
    per = ', '.join('%s %.5f' % kv for kv in r['per_output'].items())
    print('%s on %s (%s, %d items): MSE %.5f (%s)'
          % (args.agent, args.data, r['split'], r['items'], r['loss'], per))
