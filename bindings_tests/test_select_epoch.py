"""./e2e select-epoch: every epoch of a run driven in a training town, the one that drives best
kept as RUN/selected.e2e; resumable; bad input one line."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
sys.path.insert(0, os.path.join(ROOT, 'python'))


def cli(*args):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    return subprocess.run([sys.executable, '-m', 'e2edrive'] + list(args), env=env,
                          capture_output=True, text=True, timeout=600)


def _constant_model(path, steer, throttle, brake):
    """A CNN whose output is the constant control (its last layer's weights zero)."""
    np = pytest.importorskip('numpy')
    import e2edrive
    model = e2edrive.Model('cnn', threads=1)
    npz = str(path) + '.npz'
    model.export_npz(npz)
    weights = dict(np.load(npz))
    weights['dense4.weight'][:] = 0
    weights['dense4.bias'][:] = (steer, throttle, brake)
    np.savez(npz, **weights)
    model.import_npz(npz)
    os.unlink(npz)
    model.save(str(path))


@pytest.fixture(scope='module')
def run_dir(tmp_path_factory):
    """A run whose epoch 1 stands still (full brake) and epoch 2 drives straight on."""
    run = tmp_path_factory.mktemp('sel') / 'run'
    (run / 'epochs').mkdir(parents=True)
    _constant_model(run / 'epochs' / 'epoch_001.e2e', 0.0, 0.0, 1.0)
    _constant_model(run / 'epochs' / 'epoch_002.e2e', 0.0, 0.6, 0.0)
    return run


ARGS = ['--town', 'town1', '--runs', '1', '--vehicles', '0', '--time-limit', '6',
        '--model-threads', '1']


def test_the_epoch_that_drives_is_selected_and_a_rerun_drives_nothing(run_dir):
    r = cli('select-epoch', '--run', str(run_dir), *ARGS, '--json')
    assert r.returncode == 0, r.stderr
    sel = json.loads(r.stdout)
    assert [e['epoch'] for e in sel['epochs']] == [1, 2]
    standing, driving = sel['epochs']
    assert standing['route_completion_mean'] < driving['route_completion_mean']
    assert sel['selected_epoch'] == 2 and sel['selected'] == 'selected.e2e'
    assert (run_dir / 'selected.e2e').read_bytes() == \
        (run_dir / 'epochs' / 'epoch_002.e2e').read_bytes()
    assert json.loads((run_dir / 'selection.json').read_text()) == sel
    for e in (1, 2):
        assert (run_dir / 'selection' / ('epoch_%03d' % e) / 'evaluation.json').exists()
    # Resumed: the evaluations are read, not driven again.
    stamp = os.path.getmtime(run_dir / 'selection' / 'epoch_001' / 'evaluation.json')
    r2 = cli('select-epoch', '--run', str(run_dir), *ARGS)
    assert r2.returncode == 0, r2.stderr
    assert 'selected' in r2.stdout and 'evaluate' not in r2.stderr
    assert os.path.getmtime(run_dir / 'selection' / 'epoch_001' / 'evaluation.json') == stamp
    assert not [p for _, _, files in os.walk(run_dir) for p in files if '.tmp.' in p]


def test_other_settings_into_the_same_selection_are_refused(run_dir):
    cli('select-epoch', '--run', str(run_dir), *ARGS)
    r = cli('select-epoch', '--run', str(run_dir), *ARGS[:-2], '--seed', '5')
    assert r.returncode == 2 and 'seed' in r.stderr and len(r.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize('args, needle', [
    (['--run', '/nonexistent/run'], '--run'),
    (['--run', ROOT], 'epochs/'),
    (['--run', ROOT, '--runs', '0'], '--runs'),
])
def test_bad_input_is_one_line(args, needle):
    r = cli('select-epoch', *args)
    assert r.returncode == 2 and needle in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
