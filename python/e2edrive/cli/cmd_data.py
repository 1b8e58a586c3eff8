"""./e2e data stats DIR [--json] [--plot stats.png] [--skip-bad] [--check-images]: what a recording
holds: observations and episodes, counts per HLC, per traffic-light state, per weather and per
traffic setting, a steering histogram, and the shares of stationary, noisy and recovering frames.
Bad data (a missing meta.json, a malformed log row, with --check-images a missing or truncated
image) is an error naming the file and line; --skip-bad counts it under "skipped" instead."""
import json

from ..data import stats
from .usage import UsageError


def register(sub):
    p = sub.add_parser('data', help='describe recorded driving data', description=__doc__)
    dsub = p.add_subparsers(dest='data_command', metavar='SUBCOMMAND')
    dsub.required = True
    q = dsub.add_parser('stats', help='counts, shares and the steering histogram of a recording')
    q.add_argument('dir', metavar='DIR')
    q.add_argument('--json', action='store_true', help='print JSON')
    q.add_argument('--plot', metavar='F.png', help='draw the distributions (matplotlib)')
    q.add_argument('--skip-bad', action='store_true', help='count bad data instead of failing')
    q.add_argument('--check-images', action='store_true',
                   help='also check that every image is there and whole')
    q.add_argument('--bins', type=int, default=20, help='steering histogram bins (default 20)')
    q.set_defaults(func=run_stats)


def plot(s, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    edges, counts = s['steering_histogram']['edges'], s['steering_histogram']['counts']
    widths = [b - a for a, b in zip(edges, edges[1:])]
    axes[0][0].bar(edges[:-1], counts, width=widths, align='edge', edgecolor='black')
    axes[0][0].set_yscale('log')
    axes[0][0].set_title('steering (expert label)')
    for ax, key, title in ((axes[0][1], 'per_hlc', 'high-level command'),
                           (axes[1][0], 'per_traffic_light', 'traffic light'),
                           (axes[1][1], 'per_weather', 'weather')):
        ax.bar(list(s[key].keys()), list(s[key].values()), edgecolor='black')
        ax.set_title(title)
        ax.tick_params(axis='x', labelrotation=20)
    fig.suptitle('%d observations in %d episodes; stationary %.0f%%, noise %.0f%%, recovery %.0f%%'
                 % (s['observations'], s['episodes'], 100 * s['stationary_share'],
                    100 * s['noise_share'], 100 * s['recovery_share']))
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def run_stats(args):
    if args.bins < 1:
        raise UsageError('--bins must be at least 1, got %d' % args.bins)
    s = stats(args.dir, skip_bad=args.skip_bad, check_images=args.check_images,
              steer_bins=args.bins)
    if args.plot:
        plot(s, args.plot)
    if args.json:
        print(json.dumps(s))
        return
    print('%-22s %d in %d episodes (%.0f s simulated)' %
          ('observations', s['observations'], s['episodes'], s['duration_s']))
    for key in ('per_hlc', 'per_traffic_light', 'per_weather', 'per_vehicles'):
        print('%-22s %s' % (key, ', '.join('%s %d' % kv for kv in s[key].items())))
    for key in ('stationary_share', 'noise_share', 'recovery_share', 'noise_episode_share',
                'recovery_episode_share'):
        print('%-22s %.3f' % (key, s[key]))
    sk = s['skipped']
    if sk['episodes'] or sk['rows'] or sk['frames']:
        print('%-22s %d episodes, %d rows, %d frames' %
              ('skipped (bad data)', sk['episodes'], sk['rows'], sk['frames']))
    if args.plot:
        print(args.plot)
