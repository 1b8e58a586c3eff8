"""./e2e reproduce --scale tiny|small|medium|paper --out DIR: the paper's whole experiment. Collects
expert driving in the training town and a test set in the unseen test town, prepares both, trains
the CNN and the CNN-LSTM (keeping each one's best-validation epoch), measures their test loss,
drives the autopilot and both models on the test town's route, and writes DIR/report.md and
DIR/report.json with the paper's Tables 1-4 beside ours. Interrupted, it resumes where it stopped
when run again with the same arguments, to the same result. Scales: tiny (the demo, minutes),
small (20,000 training observations, hours), paper (117,889 and 23,173 observations, 100 epochs).
The --train-observations ... --time-limit options override a scale's settings for quick checks."""
import json
import sys

from ..reproduce import SCALES, ConfigMismatch, reproduce
from .progress_bar import ProgressBar
from .usage import UsageError

# Overridable settings of a scale: (option, key, type, help).
OVERRIDES = (
    ('--train-observations', 'train_observations', int, 'observations recorded in the training town'),
    ('--test-observations', 'test_observations', int, 'observations recorded in the test town'),
    ('--cnn-epochs', 'cnn_epochs', int, 'training epochs of the CNN'),
    ('--lstm-epochs', 'lstm_epochs', int, 'training epochs of the CNN-LSTM'),
    ('--episode-frames', 'episode_frames', int, 'recorded frames per episode at most'),
    ('--runs', 'runs', int, 'evaluation runs per agent'),
    ('--time-limit', 'time_limit_s', float, 'seconds per evaluation run (0: automatic)'),
    ('--extra-observations', 'extra_observations', int,
     'observations recorded in each extra training town'),
    ('--select-epoch-runs', 'select_epoch_runs', int,
     "choose each model's epoch by this many runs on the training town's route (select-epoch) "
     'instead of the lowest validation loss'),
    ('--light-input', 'light_input', str,
     "the lights the red-light input marks: red (the paper's) or not_green (prepare "
     '--light-input)'),
)


def town_list(text):
    towns = [t for t in text.split(',') if t]
    if not towns:
        raise ValueError('no town')
    return towns


def register(sub):
    p = sub.add_parser('reproduce', help="the paper's whole experiment, with its tables beside ours",
                       description=__doc__)
    p.add_argument('--scale', choices=sorted(SCALES), default='tiny')
    p.add_argument('--out', required=True, metavar='DIR')
    p.add_argument('--town-train', default='town1', help='training town (or a CARLA .xodr)')
    p.add_argument('--town-test', default='town2', help='test town (or a CARLA .xodr)')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--jobs', type=int, default=0, help='collection workers (0: all cores)')
    p.add_argument('--threads', type=int, default=0, help='training threads (0: all cores)')
    p.add_argument('--json', action='store_true', help='print report.json instead of the tables')
    for option, key, kind, text in OVERRIDES:
        p.add_argument(option, dest=key, type=kind, default=None, help=text)
    p.add_argument('--extra-towns', dest='extra_train_towns', type=town_list, default=None,
                   metavar='T1,T2,...', help='more training towns beside --town-train (e.g. '
                   'gen:1,gen:2; the multitown scale has gen:1 to gen:5)')
    p.set_defaults(func=run)


def log(line):
    print(line, file=sys.stderr, flush=True)


def run_reproduction(args, scale):
    """Shared with ./e2e demo: runs and prints the report."""
    overrides = {}
    for option, key, kind, _ in OVERRIDES:
        value = getattr(args, key, None)
        least = 0 if kind is float else 1
        if value is not None and value < least:
            raise UsageError('%s must be at least %d, got %s' % (option, least, value))
        overrides[key] = value
    overrides['extra_train_towns'] = getattr(args, 'extra_train_towns', None)
    try:
        report = reproduce(scale=scale, out=args.out, town_train=args.town_train,
                           town_test=args.town_test, seed=args.seed, jobs=args.jobs,
                           threads=args.threads, log=log, make_bar=ProgressBar, **overrides)
    except (ConfigMismatch, ValueError) as e:
        raise UsageError(str(e))
    if getattr(args, 'json', False):
        print(json.dumps(report))
    else:
        with open('%s/report.md' % args.out) as f:
            print(f.read())
        print('report: %s/report.md' % args.out)


def run(args):
    run_reproduction(args, args.scale)
