"""./e2e dagger --init RUN/best.e2e [--init RUN2/best.e2e] --rounds N --out DIR: dataset
aggregation (DAgger, docs/DAGGER.md). Each round the current model drives in the training town
with the expert taking over each step with probability beta (halved every round from
--expert-share), every frame is labelled by the expert and recorded with the three cameras, the
new data are aggregated with the model's own training recording and all earlier rounds, prepared
as its training set was, and the model is fine-tuned (every layer, --epochs per round); then it is
evaluated on the unseen town's default route and in the training town. DIR/report.md holds a table
per model with a row per round, DIR/report.json {"rounds": [{"round", "observations", "cnn", "cnn_lstm", ...}]}.
Interrupted, it resumes where it stopped when run again with the same arguments."""
import json
import sys

from ..dagger import DEFAULTS, ConfigMismatch, DaggerError, dagger, make_config
from .progress_bar import ProgressBar
from .usage import UsageError

# Settings: (option, key, type, help).
SETTINGS = (
    ('--observations', 'observations', int, 'recorded frames per round and model'),
    ('--expert-share', 'expert_share', float, "beta of round 1: the expert's share of the steps"),
    ('--share-decay', 'share_decay', float, 'beta is multiplied by this every round'),
    ('--epochs', 'epochs', int, 'fine-tuning epochs per round'),
    ('--lr', 'learning_rate', float, 'Adam learning rate of the fine-tune'),
    ('--max-batches', 'max_batches', int, 'batches per epoch and split at most (0: all)'),
    ('--town', 'town', str, 'the training town, where the learner drives'),
    ('--extra-towns', 'extra_towns', lambda text: [t for t in text.split(',') if t],
     'more towns where the learner drives each round, comma-separated (gen:1,gen:2)'),
    ('--extra-observations', 'extra_observations', int,
     'recorded frames per round and model in each extra town'),
    ('--test-town', 'test_town', str, 'the unseen town of the evaluation'),
    ('--runs', 'runs', int, 'evaluation runs per town and round'),
    ('--episode-frames', 'episode_frames', int, 'recorded frames per episode at most'),
    ('--time-limit', 'time_limit_s', float, 'seconds per evaluation run (0: automatic)'),
    ('--seed', 'seed', int, 'collection, training and evaluation seed'),
)


def register(sub):
    p = sub.add_parser('dagger', help="dataset aggregation: the expert labels the learner's states",
                       description=__doc__)
    p.add_argument('--init', action='append', required=True, metavar='RUN/best.e2e',
                   help='a trained checkpoint to start from (at most one CNN and one CNN-LSTM)')
    p.add_argument('--rounds', type=int, default=DEFAULTS['rounds'])
    p.add_argument('--out', required=True, metavar='DIR')
    p.add_argument('--data', metavar='SET',
                   help="the checkpoints' training set (default: the set_dir of RUN/train.json)")
    p.add_argument('--jobs', type=int, default=0, help='collection workers (0: all cores)')
    p.add_argument('--threads', type=int, default=0, help='model threads (0: all cores)')
    p.add_argument('--json', action='store_true', help='print report.json instead of the tables')
    p.add_argument('--freeze-features', action='store_true', default=None,
                   help="fine-tune the head only: the convolutions keep the start checkpoint's "
                        'weights (train --freeze-features)')
    for option, key, kind, text in SETTINGS:
        p.add_argument(option, dest=key, type=kind, default=None,
                       help='%s (default %s)' % (text, DEFAULTS[key]))
    p.set_defaults(func=run)


def log(line):
    print(line, file=sys.stderr, flush=True)


def run(args):
    settings = {key: getattr(args, key) for _, key, _, _ in SETTINGS}
    settings['rounds'] = args.rounds
    settings['freeze_features'] = args.freeze_features
    if args.jobs < 0 or args.threads < 0:
        raise UsageError('--jobs and --threads must be 0 (all cores) or more')
    try:
        make_config(**settings)
    except ValueError as e:  # a bad setting
        raise UsageError(str(e))
    try:
        report = dagger(args.init, out=args.out, data=args.data, jobs=args.jobs,
                        threads=args.threads, log=log, make_bar=ProgressBar, **settings)
    except (ConfigMismatch, DaggerError) as e:
        raise UsageError(str(e))
    if args.json:
        print(json.dumps(report))
    else:
        with open('%s/report.md' % args.out) as f:
            print(f.read())
        print('report: %s/report.md' % args.out)
