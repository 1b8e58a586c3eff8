"""Training from Python with your own loop: e2edrive.Dataset gives decoded, augmented batches of a
prepared set, e2edrive.Model takes one Adam step per batch on the engine's kernels.

Records a few seconds of the expert, prepares the paper's training set, trains the paper's CNN for
a few batches and prints the loss as it falls; the checkpoint it saves drives in ./e2e evaluate.

    /usr/bin/python3 examples/python/train_from_python.py [OUT_DIR] [BATCHES]
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
import numpy as np  # noqa: E402

from e2edrive import Model  # noqa: E402
from e2edrive.data import Dataset, collect, prepare  # noqa: E402


def main(out, batches=20):
    rec, data = os.path.join(out, 'recording'), os.path.join(out, 'set')
    collect(rec, town='town1', observations=120, episode_frames=40, weathers=('ClearNoon',),
            vehicles=(0,), seed=2)
    if not os.path.exists(os.path.join(data, 'set.json')):
        prepare(rec, data)
    losses = []
    with Model('cnn', seed=1) as model, Dataset(data, split='train', batch_size=16) as ds:
        for b in range(batches):
            images, measurements, hlc, targets, _ = ds.next()
            onehot = np.eye(4, dtype=np.float32)[hlc[:, 0]]
            losses.append(model.train_step(images[:, 0], (measurements[:, 0], onehot), targets))
            if b % 5 == 0:
                print('batch %d: loss %.4f' % (b, losses[-1]))
        path = os.path.join(out, 'model.e2e')
        model.save(path)
    print('first 5 batches %.4f, last 5 %.4f; saved %s'
          % (np.mean(losses[:5]), np.mean(losses[-5:]), path))


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix='train_example_'),
         *(int(a) for a in sys.argv[2:3]))
