"""./e2e train / ./e2e test-loss and e2edrive.train / test_loss on a tiny recording (town2, 80
observations) with a tiny model on the real 180x300 images: the run folder and its files, the JSON
contracts, a run cancelled mid-epoch (or killed with SIGKILL at random moments) and resumed ending
with the bytes of an uninterrupted one, Ctrl-C on the command line, and bad arguments."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

import e2edrive
from e2edrive.data import collect, prepare
from e2edrive.errors import E2EError
from e2edrive.train import read_history, train
from e2edrive.train import test_loss as offline_loss  # not collected as a test

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
TINY_SPEC = """model tiny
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
dropout 0.1
dense 3
output steer throttle brake
"""
TINY_LSTM = TINY_SPEC.replace('input hlc 4\n', 'input hlc 4\nsequence 5\n').replace(
    'dense 16 relu\ndropout 0.1\n', 'dense 16\nlstm 6\n').replace('model tiny', 'model tiny_lstm')
RESULT_KEYS = {'epochs_completed', 'epochs_run', 'best_epoch', 'best_val_loss', 'stopped_early',
               'finished', 'resumed', 'train_items', 'val_items', 'items_per_s', 'elapsed_s',
               'best', 'time_s'}
COLUMNS = ['epoch', 'train_loss', 'train_steer', 'train_throttle', 'train_brake', 'val_loss',
           'val_steer', 'val_throttle', 'val_brake', 'seconds', 'best']


def cli(*args, **kw):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    return subprocess.run([sys.executable, '-m', 'e2edrive'] + list(args), env=env,
                          capture_output=True, text=True, timeout=300, **kw)


@pytest.fixture(scope='module')
def tiny(tmp_path_factory):
    root = tmp_path_factory.mktemp('train')
    collect(str(root / 'rec'), town='town2', observations=80, episode_frames=20, jobs=2,
            weathers=('ClearNoon',), vehicles=(0,), seed=4)
    prepare(str(root / 'rec'), str(root / 'set'), threads=2)
    spec = root / 'tiny.spec'
    spec.write_text(TINY_SPEC)
    return {'root': root, 'set': str(root / 'set'), 'spec': str(spec)}


def fit(tiny, out, **kw):
    args = dict(model=TINY_SPEC, out=out, epochs=2, batch=16, seed=3, threads=2, reader_threads=2,
                max_batches=4)
    args.update(kw)
    return train(tiny['set'], **args)


def without_seconds(run):
    return [{k: v for k, v in row.items() if k != 'seconds'} for row in read_history(run)]


def test_cli_trains_and_writes_the_run_folder(tiny, tmp_path):
    run = str(tmp_path / 'run')
    r = cli('train', '--data', tiny['set'], '--model', tiny['spec'], '--epochs', '2', '--batch',
            '16', '--out', run, '--max-batches', '3', '--threads', '2', '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out) == RESULT_KEYS
    assert out['epochs_completed'] == 2 and out['finished'] and not out['resumed']
    assert out['best'] == os.path.join(run, 'best.e2e')
    assert 1 <= out['best_epoch'] <= 2 and out['best_val_loss'] > 0
    for name in ('train.json', 'history.csv', 'best.e2e', 'last.e2e', 'loss.png',
                 'epochs/epoch_001.e2e', 'epochs/epoch_002.e2e'):
        assert os.path.exists(os.path.join(run, name)), name
    with open(os.path.join(run, 'history.csv')) as f:
        assert f.readline().strip().split(',') == COLUMNS
    assert 'items/s' in r.stderr and 'ETA' in r.stderr  # the progress bar
    assert 'epoch 2/2 train_loss' in r.stderr          # the per-epoch lines (stderr with --json)
    with open(os.path.join(run, 'loss.png'), 'rb') as f:
        assert f.read(8) == b'\x89PNG\r\n\x1a\n'

    r = cli('test-loss', '--agent', os.path.join(run, 'best.e2e'), '--data', tiny['set'],
            '--split', 'val', '--json')
    assert r.returncode == 0, r.stderr
    loss = json.loads(r.stdout)
    assert set(loss) == {'loss', 'per_output', 'items', 'split'}
    assert loss['split'] == 'val' and loss['items'] == out['val_items']
    assert list(loss['per_output']) == ['steer', 'throttle', 'brake']
    assert loss['loss'] == pytest.approx(sum(loss['per_output'].values()) / 3)

    r = cli('train', '--data', tiny['set'], '--model', tiny['spec'], '--epochs', '2', '--batch',
            '16', '--out', run, '--max-batches', '3', '--threads', '2', '--resume')
    assert r.returncode == 0, r.stderr
    assert 'already finished' in r.stdout


def test_bench_epoch_reports_an_epoch_and_its_parts(tiny):
    r = cli('bench', 'epoch', '--data', tiny['set'], '--model', 'cnn', '--max-batches', '2',
            '--threads', '2', '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out) == {'epoch_s', 'data_s', 'forward_s', 'backward_s', 'optimizer_s',
                        'validation_s', 'train_items', 'val_items', 'items_per_s', 'model',
                        'shared_frames', 'exact_validation', 'pixel_cache', 'threads', 'cpu',
                        'isa'}
    assert out['epoch_s'] > 0 and out['forward_s'] > 0 and out['backward_s'] > 0
    assert out['forward_s'] + out['backward_s'] + out['validation_s'] <= out['epoch_s'] * 1.01
    assert out['isa'] in ('avx512', 'avx2', 'portable') and out['cpu']
    assert out['pixel_cache'] is False
    r = cli('bench', 'epoch', '--data', tiny['set'], '--model', 'cnn', '--max-batches', '2',
            '--threads', '2', '--pixel-cache', '--json')
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)['pixel_cache'] is True
    assert os.path.isfile(os.path.join(tiny['set'], 'pixels.cache'))
    r = cli('bench', 'epoch', '--data', str(tiny['root'] / 'nothing'), '--json')
    assert r.returncode == 2 and 'set.json' in r.stderr
    r = cli('bench', 'epoch', '--data', tiny['set'], '--model', 'cnn_lstm', '--exact-validation',
            '--json')
    assert r.returncode == 2 and '--shared-frames' in r.stderr


def test_api_history_and_test_loss(tiny, tmp_path):
    run = str(tmp_path / 'run')
    r = fit(tiny, run, max_batches=0)
    assert r['epochs_completed'] == 2 and r['epochs_run'] == 2
    assert [h['epoch'] for h in r['history']] == [1, 2]
    assert list(r['history'][0]) == COLUMNS
    best = [h for h in r['history'] if h['best']][-1]
    assert best['epoch'] == r['best_epoch'] and best['val_loss'] == r['best_val_loss']
    # Without max_batches the validation loss of the best epoch is the test loss on val.
    val = offline_loss(r['best'], tiny['set'], split='val', threads=2)
    assert val['items'] == r['val_items']
    assert val['loss'] == pytest.approx(r['best_val_loss'], rel=1e-6)
    assert val['per_output']['steer'] == pytest.approx(best['val_steer'], rel=1e-6)
    every = offline_loss(r['best'], tiny['set'], threads=2)
    assert every['items'] == r['train_items'] + r['val_items'] and every['split'] == 'all'
    assert callable(e2edrive.train) and e2edrive.test_loss is offline_loss


def test_sequence_models_train_on_sequences(tiny, tmp_path):
    r = fit(tiny, str(tmp_path / 'run'), model=TINY_LSTM, epochs=1, max_batches=2)
    with open(os.path.join(tiny['set'], 'set.json')) as f:
        summary = json.load(f)['summary']
    assert r['train_items'] == summary['train_sequences']
    assert r['val_items'] == summary['val_sequences']


def test_exact_validation_reaches_the_engine(tiny, tmp_path):
    # The shared validation is named in the run's identity; exact_validation=True leaves it out
    # and validates every window as test_loss scores it.
    runs, exact = str(tmp_path / 'runs'), str(tmp_path / 'exact')
    fit(tiny, runs, model=TINY_LSTM, epochs=1, max_batches=0)
    r = fit(tiny, exact, model=TINY_LSTM, epochs=1, max_batches=0, exact_validation=True)
    identity = lambda run: json.load(open(os.path.join(run, 'train.json')))['identity']
    assert identity(runs)['validation'] == 'augmented windows in runs of 8'
    assert 'validation' not in identity(exact)
    val = offline_loss(r['best'], tiny['set'], split='val', threads=2)
    assert val['loss'] == pytest.approx(r['best_val_loss'], rel=1e-5)


def test_cancel_mid_epoch_then_resume_equals_an_uninterrupted_run(tiny, tmp_path):
    whole, cut = str(tmp_path / 'whole'), str(tmp_path / 'cut')
    fit(tiny, whole, epochs=2)
    with open(os.path.join(tiny['set'], 'set.json')) as f:
        val_batches = min(4, -(-json.load(f)['summary']['val_samples'] // 16))
    per_epoch = 4 + val_batches  # progress counts training and validation batches
    with pytest.raises(E2EError) as err:  # cancelled at epoch 2, batch 2
        fit(tiny, cut, epochs=2, progress=lambda done, total, msg: done == per_epoch + 2)
    assert err.value.status_name == 'E2E_ERR_BAD_STATE' and 'cancelled' in str(err.value)
    assert len(read_history(cut)) == 1
    r = fit(tiny, cut, epochs=2, resume=True)
    assert r['resumed'] and r['epochs_run'] == 1 and r['epochs_completed'] == 2
    for name in ('best.e2e', 'last.e2e', 'epochs/epoch_002.e2e'):
        with open(os.path.join(whole, name), 'rb') as a, open(os.path.join(cut, name), 'rb') as b:
            assert a.read() == b.read(), name
    assert without_seconds(whole) == without_seconds(cut)


def test_ctrl_c_stops_cleanly_and_the_run_resumes(tiny, tmp_path):
    run = str(tmp_path / 'run')
    args = ['--data', tiny['set'], '--model', tiny['spec'], '--batch', '16', '--out', run,
            '--max-batches', '3', '--threads', '2']
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    p = subprocess.Popen([sys.executable, '-m', 'e2edrive', 'train', '--epochs', '200'] + args,
                         env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while len(read_history(run)) < 1 and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert 'interrupted' in err
    done = len(read_history(run))
    assert 1 <= done < 200
    with open(os.path.join(run, 'train.json')) as f:
        assert json.load(f)['epochs_done'] == done
    r = cli('train', '--epochs', str(done + 1), '--resume', '--json', *args)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out['resumed'] and out['epochs_run'] == 1 and out['epochs_completed'] == done + 1


def test_kill_9_at_random_points_then_resume_equals_an_uninterrupted_run(tiny, tmp_path):
    """SIGKILL (no handler runs) at seeded random moments of `./e2e train`, a resume after each:
    the run folder is readable after every kill, and the finished run has the bytes of an
    uninterrupted one."""
    import random
    whole, cut = str(tmp_path / 'whole'), str(tmp_path / 'cut')
    args = ['--data', tiny['set'], '--model', tiny['spec'], '--batch', '16', '--epochs', '3',
            '--max-batches', '4', '--threads', '2', '--reader-threads', '2', '--seed', '3']
    r = cli('train', '--out', whole, '--json', *args)
    assert r.returncode == 0, r.stderr
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    rng = random.Random(17)
    kills = 0
    for attempt in range(8):
        cmd = [sys.executable, '-m', 'e2edrive', 'train', '--out', cut, '--json'] + args
        if os.path.exists(os.path.join(cut, 'train.json')):
            cmd.append('--resume')
        p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
        try:
            p.wait(timeout=rng.uniform(0.5, 3.0))
        except subprocess.TimeoutExpired:
            p.kill()  # SIGKILL
            kills += 1
        out, err = p.communicate(timeout=120)
        if os.path.exists(os.path.join(cut, 'train.json')):  # whole, whatever the moment
            with open(os.path.join(cut, 'train.json')) as f:
                json.load(f)
            read_history(cut)
        if p.returncode == 0 and json.loads(out)['finished']:
            break
    else:
        # A loaded machine may start each attempt too slowly to finish within its 3 s: the last
        # resume then runs without a kill (the kills above still landed at random points).
        r = cli('train', '--out', cut, '--json', '--resume', *args)
        p, err = r, r.stderr
    assert kills >= 1, 'no kill landed: the run finished before the first one'
    assert p.returncode == 0, err
    for name in ('best.e2e', 'last.e2e', 'epochs/epoch_003.e2e'):
        with open(os.path.join(whole, name), 'rb') as a, open(os.path.join(cut, name), 'rb') as b:
            assert a.read() == b.read(), name
    assert without_seconds(whole) == without_seconds(cut)
    assert not [n for n in os.listdir(cut) if '.tmp.' in n]


def test_bad_arguments_exit_2_with_one_line(tiny, tmp_path):
    run = str(tmp_path / 'run')
    base = ['train', '--data', tiny['set'], '--out', run, '--epochs', '1', '--max-batches', '1']
    for extra, part in ((['--model', 'resnet'], '--model must be cnn or cnn_lstm'),
                        (['--model', tiny['spec'], '--batch', '0'], '--batch must be at least 1'),
                        (['--model', tiny['spec'], '--lr', '-1'], '--lr must be positive')):
        r = cli(*base, *extra)
        assert r.returncode == 2, r.stderr
        assert part in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    r = cli('train', '--data', str(tmp_path / 'nope'), '--out', run)
    assert r.returncode == 2 and 'no such training set' in r.stderr

    assert cli(*base, '--model', tiny['spec']).returncode == 0
    r = cli(*base, '--model', tiny['spec'])
    assert r.returncode == 2 and '--resume' in r.stderr
    r = cli(*base, '--model', tiny['spec'], '--resume', '--batch', '8')
    assert r.returncode == 1 and "batch: the run has '32', this call '8'" in r.stderr, r.stderr
    r = cli(*base, '--model', 'cnn', '--resume')  # the paper's CNN is not this run's model
    assert r.returncode == 1 and 'model: the run has' in r.stderr, r.stderr

    r = cli('test-loss', '--agent', str(tmp_path / 'none.e2e'), '--data', tiny['set'])
    assert r.returncode == 2 and 'no such checkpoint' in r.stderr
    r = cli('test-loss', '--agent', run, '--data', tiny['set'])
    assert r.returncode == 2 and 'is a folder' in r.stderr
    r = cli('test-loss', '--agent', os.path.join(run, 'best.e2e'), '--data', tiny['set'],
            '--split', 'test')
    assert r.returncode == 2
    bad = tmp_path / 'bad.e2e'
    bad.write_bytes(b'E2EMODEL garbage')
    r = cli('test-loss', '--agent', str(bad), '--data', tiny['set'])
    assert r.returncode == 1 and 'E2E_ERR_FORMAT' in r.stderr


def test_api_errors(tiny, tmp_path):
    with pytest.raises(E2EError) as err:
        fit(tiny, str(tmp_path / 'run3'), model=TINY_LSTM.replace('sequence 5', 'sequence 3'))
    assert 'takes sequences of 3 steps' in str(err.value)
    with pytest.raises(E2EError) as err:
        offline_loss(str(tmp_path / 'missing.e2e'), tiny['set'])
    assert err.value.status_name == 'E2E_ERR_IO'
