"""./e2e collect --town TOWN --observations N --weathers W1,W2 --vehicles 0,20 --noise P
--recovery P --seed S --jobs J --out DIR: records the expert driving random routes with the paper's
three cameras, episodes spread evenly over the weathers and traffic settings, a share P of them
with noise bursts and a share P starting in a state to recover from. J native workers each run
their own world and renderer; PNGs are written on further threads. Rerunning an interrupted
campaign with the same arguments keeps what is complete and records only what is missing.
Progress (rate, ETA) goes to stderr; with --json stdout holds only the result."""
import json
import sys

from ..data import PAPER_WEATHERS, collect
from .usage import UsageError


def register(sub):
    p = sub.add_parser('collect', help='record expert driving (three cameras, log, meta)',
                       description=__doc__)
    p.add_argument('--town', default='town1', help='town1, town2, gen:<seed> or an .xodr path')
    p.add_argument('--observations', type=int, default=1000, metavar='N',
                   help='recorded frames in all (default 1000)')
    p.add_argument('--weathers', default=','.join(PAPER_WEATHERS), metavar='W1,W2,...',
                   help="comma-separated CARLA weather names (default the paper's four)")
    p.add_argument('--vehicles', default='0,20', metavar='V1,V2,...',
                   help='traffic settings, other vehicles per episode (default 0,20)')
    p.add_argument('--noise', type=float, default=0.2, metavar='P',
                   help='share of episodes with noise bursts (default 0.2)')
    p.add_argument('--recovery', type=float, default=0.2, metavar='P',
                   help='share of episodes starting off the lane centre (default 0.2)')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--jobs', type=int, default=0, metavar='J', help='workers (0: all cores)')
    p.add_argument('--frame-stride', type=int, default=1, metavar='K',
                   help='record every K-th step of 0.05 s (default 1)')
    p.add_argument('--episode-frames', type=int, default=400, metavar='F',
                   help='recorded frames per episode at most (default 400)')
    p.add_argument('--route-length', type=float, default=0.0, metavar='M',
                   help='random route length in metres (0: fitted to --episode-frames)')
    p.add_argument('--png-compression', type=int, default=1, metavar='L',
                   help='deflate level of the PNG files: 0 stored, 1 (default) fastest .. 9 '
                   'smallest')
    p.add_argument('--smooth-stops', action='store_true',
                   help="the expert's smooth stops of old (brake below the driver's 0.4) instead "
                        'of decisive ones')
    p.add_argument('--learner', metavar='RUN/best.e2e', default=None,
                   help='DAgger: this trained model drives from the centre camera, the expert '
                        'labels every frame (docs/DATA.md)')
    p.add_argument('--expert-share', type=float, default=0.0, metavar='BETA',
                   help="with --learner: probability that a step is driven by the expert's "
                        'command instead of the model (default 0)')
    p.add_argument('--learner-interval', type=int, default=3, metavar='K',
                   help="with --learner: steps between a sequence model's frames (default 3; "
                        "the training set's sequence interval times its frame stride)")
    p.add_argument('--out', required=True, metavar='DIR')
    p.add_argument('--json', action='store_true', help='print the result as JSON')
    p.set_defaults(func=run)


def parse_vehicles(text):
    try:
        values = [int(v) for v in text.split(',')]
    except ValueError:
        raise UsageError('--vehicles must be integers separated by commas, got %r' % text)
    if any(v < 0 or v > 300 for v in values):
        raise UsageError('--vehicles must each be 0..300, got %r' % text)
    return values


def _check(args):
    if args.observations < 1:
        raise UsageError('--observations must be at least 1, got %d' % args.observations)
    for name in ('noise', 'recovery'):
        v = getattr(args, name)
        if not 0.0 <= v <= 1.0:
            raise UsageError('--%s must be a share in 0..1, got %g' % (name, v))
    if args.jobs < 0:
        raise UsageError('--jobs must be 0 (all cores) or more, got %d' % args.jobs)
    if args.frame_stride < 1 or args.episode_frames < 1:
        raise UsageError('--frame-stride and --episode-frames must be at least 1')
    if not 0 <= args.png_compression <= 9:
        raise UsageError('--png-compression must be 0..9, got %d' % args.png_compression)
    if not 0.0 <= args.expert_share <= 1.0:
        raise UsageError('--expert-share must be a share in 0..1, got %g' % args.expert_share)
    if args.learner is None and args.expert_share != 0.0:
        raise UsageError('--expert-share needs --learner')
    if args.learner_interval < 1:
        raise UsageError('--learner-interval must be at least 1, got %d' % args.learner_interval)
    weathers = [w.strip() for w in args.weathers.split(',')]
    if not all(weathers):
        raise UsageError('--weathers has an empty name: %r' % args.weathers)
    return weathers, parse_vehicles(args.vehicles)


class RateBar:
    """One line on stderr: a bar, done/total and the engine's message (rate and ETA); redrawn in
    place on a terminal, printed every few seconds otherwise."""

    def __init__(self, label, stream=None, every_s=5.0):
        self.label, self.stream = label, stream or sys.stderr
        self.tty = self.stream.isatty()
        self.every_s, self._last, self._line = every_s, None, None

    def __call__(self, done, total, message):
        frac = done / total if total else 0.0
        line = '%s [%-30s] %d/%d %s' % (self.label, '#' * int(30 * frac), done, total, message)
        if line == self._line:
            return False
        self._line = line
        if self.tty:
            self.stream.write('\r\x1b[K' + line)
        else:
            import time
            now = time.monotonic()
            if self._last is not None and now - self._last < self.every_s and done < total:
                return False
            self._last = now
            self.stream.write(line + '\n')
        self.stream.flush()
        return False

    def finish(self):
        if self.tty:
            self.stream.write('\n')
            self.stream.flush()


def run(args):
    weathers, vehicles = _check(args)
    bar = RateBar('collect')
    try:
        result = collect(args.out, town=args.town, observations=args.observations,
                         weathers=weathers, vehicles=vehicles, noise=args.noise,
                         recovery=args.recovery, seed=args.seed, jobs=args.jobs,
                         frame_stride=args.frame_stride, episode_frames=args.episode_frames,
                         route_length_m=args.route_length,
                         png_compression=args.png_compression,
                         smooth_stops=args.smooth_stops, learner=args.learner,
                         expert_share=args.expert_share,
                         learner_sequence_interval=args.learner_interval, progress=bar)
    finally:
        bar.finish()
    if args.json:
        print(json.dumps(result))
    else:
        print('%s: %d episodes, %d observations (%d recorded now at %.1f obs/s, %d kept)' %
              (args.out, result['episodes'], result['observations'],
               result['recorded_observations'], result['obs_per_s'], result['kept_episodes']))
