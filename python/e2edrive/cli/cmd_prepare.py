"""./e2e prepare DIR --out SET [--json]: the paper's training set (section 4.2) from a recording:
centre-camera samples, left/right samples with steering +/-SHIFT, one augmented copy per sample
(brightness, contrast, Gaussian noise, blur or dark polygons, drawn from the seed and applied when
reading), steering balance (small angles downsampled, large ones duplicated), junction-HLC
balance, stationary frames downsampled, noisy frames left out, a 70/30 split by episode, and
CNN-LSTM sequences of 5 frames 3 apart. SET is an index pointing at DIR's images (no copies).
Prints {"train_samples", "val_samples", "train_sequences", "val_sequences", ...}, also stored in
SET/set.json."""
import json

from ..data import prepare
from .usage import UsageError


def register(sub):
    p = sub.add_parser('prepare', help='make a training set (index) from a recording',
                       description=__doc__)
    p.add_argument('dir', metavar='DIR', help='the recording (./e2e collect --out DIR)')
    p.add_argument('--out', required=True, metavar='SET')
    p.add_argument('--json', action='store_true', help='print JSON')
    p.add_argument('--side-shift', type=float, default=None, metavar='S',
                   help='steering added for the left camera, taken for the right (default 0.2: '
                        "the paper's 0.1 in CARLA's steering units, whose full lock is twice ours)")
    p.add_argument('--no-side-cameras', action='store_true', help='centre camera only')
    p.add_argument('--no-augment', action='store_true', help='no augmented copies')
    p.add_argument('--include-noisy', action='store_true', help='keep frames under noise')
    p.add_argument('--small-steer', type=float, default=None, metavar='A',
                   help='|steer| below A is small (default 0.1)')
    p.add_argument('--small-keep', type=float, default=0.3, metavar='P',
                   help='share of |steer| < A observations kept (default 0.3)')
    p.add_argument('--large-steer', type=float, default=None, metavar='A',
                   help='|steer| above A is large (default 0.4)')
    p.add_argument('--large-copies', type=int, default=1, metavar='N',
                   help='extra copies of |steer| > A observations (default 1)')
    p.add_argument('--red-light-horizon', type=float, default=None, metavar='M',
                   help='the red-light input is on within M metres of the stop line (default 12, '
                        "the paper's; 0: the route's light up to 60 m ahead)")
    p.add_argument('--light-input', choices=('red', 'not_green'), default=None,
                   help="the lights the red-light input marks: red (default, the paper's) or "
                        'not_green (yellow too: the expert stops on both)')
    p.add_argument('--per-camera-balance', action='store_true',
                   help='balance each camera sample on its shifted label (as sets made before)')
    p.add_argument('--no-start-windows', action='store_true',
                   help='CNN-LSTM windows only once whole (none repeat the first frame)')
    p.add_argument('--keyframe-copies', type=int, default=0, metavar='N',
                   help='extra copies of CNN-LSTM windows whose expert label changes from the '
                        "window's previous step (kept whatever their speed and steering; "
                        'default 0: off)')
    p.add_argument('--keyframe-change', type=float, default=None, metavar='D',
                   help='the change in steer, throttle or brake that makes a keyframe '
                        '(default 0.1)')
    p.add_argument('--brake-copies', type=int, default=0, metavar='N',
                   help='extra copies of observations where the expert brakes past 0.4 while '
                        'moving (kept whatever their steering; default 0: off)')
    p.add_argument('--no-hlc-balance', action='store_true')
    p.add_argument('--stationary-keep', type=float, default=0.2, metavar='P')
    p.add_argument('--train-share', type=float, default=0.7, metavar='P',
                   help='share of episodes for training (default 0.7)')
    p.add_argument('--sequence-length', type=int, default=5)
    p.add_argument('--sequence-interval', type=int, default=3)
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--skip-bad', action='store_true', help='count bad data instead of failing')
    p.set_defaults(func=run)


def _check(args):
    for name in ('small_keep', 'stationary_keep'):
        if not 0.0 <= getattr(args, name) <= 1.0:
            raise UsageError('--%s must be a share in 0..1' % name.replace('_', '-'))
    if not 0.0 < args.train_share <= 1.0:
        raise UsageError('--train-share must be in (0, 1], got %g' % args.train_share)
    if args.sequence_length < 1 or args.sequence_interval < 1:
        raise UsageError('--sequence-length and --sequence-interval must be at least 1')
    if args.red_light_horizon is not None and not 0.0 <= args.red_light_horizon <= 1000.0:
        raise UsageError('--red-light-horizon must be 0..1000 metres, got %g'
                         % args.red_light_horizon)
    if args.large_copies < 0:
        raise UsageError('--large-copies must not be negative')
    if not 0 <= args.keyframe_copies <= 10:
        raise UsageError('--keyframe-copies must be 0..10, got %d' % args.keyframe_copies)
    if args.keyframe_change is not None and not 0.0 <= args.keyframe_change <= 2.0:
        raise UsageError('--keyframe-change must be in 0..2, got %g' % args.keyframe_change)
    if not 0 <= args.brake_copies <= 10:
        raise UsageError('--brake-copies must be 0..10, got %d' % args.brake_copies)


def run(args):
    _check(args)
    r = prepare(args.dir, args.out, side_cameras=not args.no_side_cameras,
                side_steer_shift=args.side_shift, augment=not args.no_augment,
                include_noisy=args.include_noisy, small_steer=args.small_steer,
                small_steer_keep=args.small_keep, large_steer=args.large_steer,
                large_steer_copies=args.large_copies, balance_hlc=not args.no_hlc_balance,
                stationary_keep=args.stationary_keep, train_share=args.train_share,
                sequence_length=args.sequence_length, sequence_interval=args.sequence_interval,
                seed=args.seed, skip_bad=args.skip_bad,
                red_light_horizon_m=args.red_light_horizon, light_input=args.light_input,
                per_camera_balance=args.per_camera_balance,
                start_windows=not args.no_start_windows,
                keyframe_copies=args.keyframe_copies, keyframe_change=args.keyframe_change,
                brake_copies=args.brake_copies)
    if args.json:
        print(json.dumps(r))
    else:
        for k, v in r.items():
            print('%-26s %s' % (k, v))
