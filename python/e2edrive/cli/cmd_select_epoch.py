"""./e2e select-epoch --run RUN --town town1 [--runs 10] [--vehicles V] [--sequence-interval K]
[--json]: which epoch of a training run drives best, by closed loop in a training town (never the
test town): every RUN/epochs/epoch_NNN.e2e driven on the town's default route (RUN/selection/),
the highest mean route completion wins; RUN/selection.json and RUN/selected.e2e. Resumable: an
epoch already evaluated is not driven again. With --json stdout holds only selection.json's
{"settings", "epochs", "selected_epoch", "selected"}."""
import json
import os

from ..epoch_selection import select_epoch
from .progress_bar import ProgressBar
from .usage import UsageError


def register(sub):
    p = sub.add_parser('select-epoch', help="choose a run's epoch by driving in a training town",
                       description=__doc__)
    p.add_argument('--run', required=True, metavar='RUN', help='a folder of ./e2e train')
    p.add_argument('--town', default='town1', help='a town the model was trained in (town1)')
    p.add_argument('--runs', type=int, default=10)
    p.add_argument('--vehicles', type=int, default=-1,
                   help="traffic vehicles (-1: the town's regular traffic)")
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--sequence-interval', type=int, default=3, metavar='K',
                   help="steps between a sequence model's frames (default 3, as trained)")
    p.add_argument('--brake-threshold', type=float, default=0.4, metavar='B')
    p.add_argument('--time-limit', type=float, default=0.0, metavar='S',
                   help='seconds per run (0: from the route, as evaluate)')
    p.add_argument('--model-threads', type=int, default=0, metavar='T')
    p.add_argument('--json', action='store_true', help='print JSON')
    p.set_defaults(func=run)


def run(args):
    if args.runs < 1 or args.sequence_interval < 1 or args.model_threads < 0:
        raise UsageError('--runs and --sequence-interval must be at least 1, --model-threads at '
                         'least 0')
    if args.time_limit < 0:
        raise UsageError('--time-limit must be 0 or more seconds')
    if not os.path.isdir(args.run):
        raise UsageError('--run %s: no such training run folder' % args.run)
    if not os.path.isdir(os.path.join(args.run, 'epochs')):
        raise UsageError('--run %s: no epochs/ folder (not a run of ./e2e train?)' % args.run)
    bar = ProgressBar('select-epoch')
    try:
        sel = select_epoch(args.run, town=args.town, runs=args.runs, vehicles=args.vehicles,
                           seed=args.seed, sequence_interval=args.sequence_interval,
                           brake_threshold=args.brake_threshold, model_threads=args.model_threads,
                           time_limit_s=args.time_limit, progress=bar)
    except (FileNotFoundError, ValueError) as e:
        raise UsageError(str(e))
    finally:
        bar.finish()
    if args.json:
        print(json.dumps(sel))
        return
    for e in sel['epochs']:
        print('epoch %d: %d/%d completed, route %.0f%% +/- %.0f, driving score %.3f%s' % (
            e['epoch'], e['completions'], sel['settings']['runs'],
            100 * e['route_completion_mean'], 100 * e['route_completion_std'],
            e['driving_score_mean'], '  <- selected' if e['epoch'] == sel['selected_epoch'] else ''))
    print('%s' % os.path.join(args.run, sel['selected']))
