"""scripts/average_checkpoints.py: the mean of checkpoints' weights, the first one's spec; another
spec is refused."""
import os
import subprocess
import sys

import numpy as np

from e2edrive.model import Model
from test_train import TINY_SPEC

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))


def _run(*args):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    return subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'average_checkpoints.py')]
                          + [str(a) for a in args], env=env, capture_output=True, text=True)


def _weights(path, tmp_path, name):
    with Model.load(str(path)) as m:
        m.export_npz(str(tmp_path / name))
    with np.load(str(tmp_path / name)) as z:
        return {k: z[k] for k in z.files}


def test_the_average_is_the_mean_of_the_weights(tmp_path):
    paths = []
    for seed in (1, 2, 3):
        with Model(TINY_SPEC, seed=seed) as m:
            paths.append(tmp_path / ('m%d.e2e' % seed))
            m.save(str(paths[-1]))
    out = tmp_path / 'mean.e2e'
    r = _run(out, *paths)
    assert r.returncode == 0, r.stderr
    ws = [_weights(p, tmp_path, 'w%d.npz' % i) for i, p in enumerate(paths)]
    mean = _weights(out, tmp_path, 'mean.npz')
    assert set(mean) == set(ws[0])
    for k in mean:
        np.testing.assert_allclose(mean[k], (ws[0][k] + ws[1][k] + ws[2][k]) / 3, rtol=1e-6,
                                   atol=1e-7)
    with Model.load(str(out)) as m:
        assert 'model tiny' in m.spec
    with Model('cnn', seed=1) as other:
        other.save(str(tmp_path / 'cnn.e2e'))
    bad = _run(tmp_path / 'x.e2e', paths[0], tmp_path / 'cnn.e2e')
    assert bad.returncode == 2 and 'another model spec' in bad.stderr
    assert not os.path.exists(str(tmp_path / 'x.e2e'))
