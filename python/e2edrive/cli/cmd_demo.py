"""./e2e demo: the main job on the built-in default, the tiny reproduction of the paper's
experiment (./e2e reproduce --scale tiny): collect expert driving in town1, train the CNN and the
CNN-LSTM, evaluate them and the autopilot in the unseen town2, and print the paper's tables beside
ours. Writes DIR/report.md and DIR/report.json; rerun, it resumes and reprints."""
from .cmd_reproduce import OVERRIDES, run_reproduction


def register(sub):
    p = sub.add_parser('demo', help='the main job on the built-in default (tiny reproduction)',
                       description=__doc__)
    p.add_argument('--out', default='demo', metavar='DIR', help='report folder (default: demo)')
    p.add_argument('--seed', type=int, default=0)
    p.set_defaults(func=run, town_train='town1', town_test='town2', jobs=0, threads=0,
                   json=False, **{key: None for _, key, _, _ in OVERRIDES})
    for option, key, kind, text in OVERRIDES:
        p.add_argument(option, dest=key, type=kind, default=None, help=text)


def run(args):
    run_reproduction(args, 'tiny')
