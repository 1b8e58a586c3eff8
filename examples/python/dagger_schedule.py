"""DAgger with your own mixing schedule, in a few lines of e2edrive.

Trains a tiny model on a few seconds of the expert's driving, then runs two DAgger rounds in which
the expert's share of the steps falls linearly (0.6, then 0.3) instead of halving from 0.5, and
prints each round's closed-loop result. Sizes are minutes-small so that the tests run it; for a
real run give the checkpoint of `./e2e train` and the defaults of docs/DAGGER.md:

    /usr/bin/python3 examples/python/dagger_schedule.py [OUT_DIR]     (after ./e2e test or demo built it)
"""
import os
import sys
import tempfile

# Run from a clone: the package is in python/ (the library in build/, found by the package).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
import e2edrive  # noqa: E402
from e2edrive.dagger import dagger  # noqa: E402

SPEC = """model tiny
image 180x300x3
input measurements 3
input hlc 4
crop top=70
normalise
conv 4 5x5 stride=4 relu
conv 8 3x3 stride=3 relu
flatten
concat measurements hlc
dense 16 relu
dense 3
output steer throttle brake
"""


def main(out):
    rec, data, run = (os.path.join(out, n) for n in ('recording', 'set', 'run'))
    # Behaviour cloning: the expert's driving, the paper's preparation, a (very) short training.
    e2edrive.data.collect(rec, town='town1', observations=80, episode_frames=20,
                          weathers=('ClearNoon',), vehicles=(0,), seed=1)
    if not os.path.exists(os.path.join(data, 'set.json')):
        e2edrive.data.prepare(rec, data)
    e2edrive.train(data, model=SPEC, out=run, epochs=1, batch=16, max_batches=3,
                   resume=os.path.exists(os.path.join(run, 'train.json')))
    # DAgger with a linear schedule: beta_r = 0.9 - 0.3 r.
    report = dagger(os.path.join(run, 'best.e2e'), out=os.path.join(out, 'dagger'),
                    schedule=lambda r: max(0.0, 0.9 - 0.3 * r), rounds=2, observations=40,
                    episode_frames=20, epochs=1, max_batches=3, runs=1, time_limit_s=3.0,
                    vehicles=[0], weathers=['ClearNoon'])
    for row in report['rounds']:
        s = row['cnn']['summary']
        beta = row['models']['cnn']['expert_share']
        print('round %d: beta %s, %d observations, route completion %.0f%%' % (
            row['round'], '-' if beta is None else '%.2g' % beta, row['observations']['cnn'],
            100 * s['route_completion_mean']))


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix='dagger_example_'))
