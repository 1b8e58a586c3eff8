"""./e2e bench collect --json: recorded observations per second end to end (the paper's three
cameras, simulation, expert, PNG writes; all cores unless --jobs), from the start of a campaign
to its last episode on disk, town loading and renderer start-up included.
./e2e bench read --json: training samples per second out of the batch reader (PNG decode,
augmentation, RGB conversion on all cores, prefetched), over a set prepared from that campaign."""
import json
import os
import shutil
import tempfile
import time

from ..data import Dataset, collect, prepare
from .usage import UsageError


def register(bench_sub):
    p = bench_sub.add_parser('collect', help='recorded observations per second, end to end',
                             description=__doc__)
    _common(p)
    p.set_defaults(func=run_collect)
    p = bench_sub.add_parser('read', help='batch reader samples per second', description=__doc__)
    _common(p)
    p.add_argument('--batch-size', type=int, default=64)
    p.add_argument('--batches', type=int, default=40)
    p.add_argument('--sequences', action='store_true', help='CNN-LSTM sequences of 5 images')
    p.set_defaults(func=run_read)


def _common(p):
    p.add_argument('--town', default='town1')
    p.add_argument('--observations', type=int, default=600)
    p.add_argument('--jobs', type=int, default=0, help='workers (0: all cores)')
    p.add_argument('--episode-frames', type=int, default=150)
    p.add_argument('--keep', metavar='DIR', help='record into DIR and keep it (default: a '
                   'temporary folder, deleted afterwards)')
    p.add_argument('--json', action='store_true', help='print JSON')


def _recording(args):
    if args.observations < 1:
        raise UsageError('--observations must be at least 1')
    if args.keep:
        if os.path.exists(args.keep):
            raise UsageError('--keep %s exists already; give a new folder' % args.keep)
        return args.keep, None
    tmp = tempfile.mkdtemp(prefix='e2e_bench_collect_')
    return os.path.join(tmp, 'rec'), tmp


def measure_collect(out, town, observations, jobs, episode_frames):
    r = collect(out, town=town, observations=observations, jobs=jobs,
                episode_frames=episode_frames, seed=1)
    return {'obs_per_s': r['obs_per_s'], 'observations': r['recorded_observations'],
            'episodes': r['recorded_episodes'], 'seconds': r['elapsed_s'], 'town': town,
            'jobs': jobs or os.cpu_count(), 'cameras': 3, 'width': 300, 'height': 180,
            'images_per_s': 3 * r['obs_per_s']}


def run_collect(args):
    out, tmp = _recording(args)
    try:
        r = measure_collect(out, args.town, args.observations, args.jobs, args.episode_frames)
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    print(json.dumps(r) if args.json else '%.1f observations/s (%d in %.1f s, %d jobs)' %
          (r['obs_per_s'], r['observations'], r['seconds'], r['jobs']))


def run_read(args):
    if args.batch_size < 1 or args.batches < 1:
        raise UsageError('--batch-size and --batches must be at least 1')
    out, tmp = _recording(args)
    try:
        collect(out, town=args.town, observations=args.observations, jobs=args.jobs,
                episode_frames=args.episode_frames, seed=1)
        set_dir = out + '_set'
        prepare(out, set_dir)
        with Dataset(set_dir, batch_size=args.batch_size, sequences=args.sequences) as ds:
            ds.next()  # the first batch includes the reader's start-up
            t0 = time.perf_counter()
            items = 0
            for _ in range(args.batches):
                items += ds.next()[3].shape[0]
            seconds = time.perf_counter() - t0
            steps = ds.steps
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    r = {'samples_per_s': items / seconds, 'images_per_s': items * steps / seconds,
         'items': items, 'seconds': seconds, 'batch_size': args.batch_size,
         'sequences': bool(args.sequences), 'threads': os.cpu_count()}
    print(json.dumps(r) if args.json else '%.0f samples/s (%.0f images/s)' %
          (r['samples_per_s'], r['images_per_s']))
