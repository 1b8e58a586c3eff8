"""./e2e reproduce end to end at a micro scale (a tiny scale's settings overridden to seconds of
data and a few batches): every stage runs, the report has the paper's tables and report.json the
agreed keys, and an interrupted run resumed gives the same result as an uninterrupted one."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
MICRO = ['--train-observations', '240', '--test-observations', '60', '--episode-frames', '60',
         '--cnn-epochs', '2', '--lstm-epochs', '2', '--runs', '1', '--time-limit', '4',
         '--threads', '2', '--jobs', '2']


def _env():
    return dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))


def _reproduce(out, *extra):
    return subprocess.run([sys.executable, '-m', 'e2edrive', 'reproduce', '--scale', 'tiny',
                           '--out', str(out)] + MICRO + list(extra), env=_env(),
                          capture_output=True, text=True, timeout=900)


@pytest.fixture(scope='module')
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp('repro') / 'a'
    r = _reproduce(out)
    assert r.returncode == 0, r.stderr[-3000:]
    return out, r


def test_report_holds_the_papers_tables_and_ours(uninterrupted):
    out, r = uninterrupted
    report = (out / 'report.md').read_text()
    for needle in ('Table 1', 'Table 2', 'Table 3', 'Table 4', 'CNN-LSTM (paper) | 5/10 | 81% +/- 9',
                   'CNN (ours)', 'CNN-LSTM (ours)', 'Autopilot (ours)', '117 889'):
        assert needle in report, needle
    assert 'Route completions' in r.stdout
    data = json.loads((out / 'report.json').read_text())
    for agent in ('cnn', 'cnn_lstm', 'autopilot'):
        assert set(data[agent]) >= {'runs', 'summary'}
        assert data[agent]['summary']['runs'] == 1
    for model in ('cnn', 'cnn_lstm'):
        loss = data['test_loss'][model]
        assert loss['items'] > 0 and loss['loss'] >= 0
        assert set(loss['per_output']) == {'steer', 'throttle', 'brake'}
        assert (out / model / 'best.e2e').exists()
        assert data['training'][model]['epochs_completed'] == 2
    assert data['datasets']['train']['observations'] == 240
    # Diagnostics: the training town's result, junction outcomes and offline errors per HLC.
    for model in ('cnn', 'cnn_lstm'):
        assert data['training_town'][model]['summary']['runs'] == 1
        outcomes = data['diagnostics']['junctions'][model][0]
        assert outcomes and {o['outcome'] for o in outcomes} <= {
            'passed', 'not_reached', 'wrong_turn', 'stuck', 'collision', 'time_limit',
            'wrong_turn_before', 'stuck_before', 'collision_before', 'time_limit_before'}
        offline = data['diagnostics']['offline_test_set'][model]
        assert offline['by_hlc'] and offline['by_steer']
        assert all(s['items'] > 0 for s in offline['by_hlc'].values())
        assert offline['by_light'] and set(offline['by_light']) <= {
            'red, moving', 'red, standing', 'no red, moving'}
    assert 'outcome at each junction' in report and 'training town' in report
    assert not [p for _, _, files in os.walk(out) for p in files if '.tmp.' in p]


def test_rerun_of_a_finished_reproduction_changes_nothing(uninterrupted):
    out, _ = uninterrupted
    before = (out / 'report.json').read_text()
    best = (out / 'cnn_lstm' / 'best.e2e').read_bytes()
    r = _reproduce(out)
    assert r.returncode == 0, r.stderr[-3000:]
    after = json.loads((out / 'report.json').read_text())
    expected = json.loads(before)
    for key in ('cnn', 'cnn_lstm', 'autopilot', 'test_loss', 'training', 'datasets'):
        assert after[key] == expected[key], key
    assert (out / 'cnn_lstm' / 'best.e2e').read_bytes() == best


def _resume_to_the_same_result(a, b):
    """Runs the reproduction in `b` to its end: its report and checkpoints are `a`'s."""
    r = _reproduce(b)
    assert r.returncode == 0, r.stderr[-3000:]
    ra = json.loads((a / 'report.json').read_text())
    rb = json.loads((b / 'report.json').read_text())
    for key in ('cnn', 'cnn_lstm', 'autopilot', 'test_loss', 'training', 'datasets'):
        assert ra[key] == rb[key], key
    for model in ('cnn', 'cnn_lstm'):
        assert (a / model / 'best.e2e').read_bytes() == (b / model / 'best.e2e').read_bytes()


def test_interrupted_and_resumed_equals_uninterrupted(uninterrupted, tmp_path):
    a, _ = uninterrupted
    b = tmp_path / 'b'
    cmd = [sys.executable, '-m', 'e2edrive', 'reproduce', '--scale', 'tiny', '--out', str(b)] + MICRO
    proc = subprocess.Popen(cmd, env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    # Interrupt in the middle of the second training (the first has then finished).
    seen = ''
    for line in proc.stderr:
        seen += line
        if line.startswith('== train cnn_lstm'):
            time.sleep(1.0)
            proc.send_signal(signal.SIGINT)
            break
    _, rest = proc.communicate(timeout=300)
    assert proc.returncode != 0, 'the run finished before it could be interrupted'
    assert 'interrupted' in (seen + rest)
    assert not (b / 'report.json').exists()
    _resume_to_the_same_result(a, b)


def _json_files_whole(folder):
    """Every JSON file under `folder` parses: a kill left none half-written (temporaries aside,
    which the next run removes)."""
    for top, _, files in os.walk(folder):
        for name in files:
            if name.endswith('.json') and '.tmp.' not in name:
                with open(os.path.join(top, name)) as f:
                    json.load(f)


def test_kill_9_at_random_points_then_resume_equals_uninterrupted(uninterrupted, tmp_path):
    """SIGKILL (no handler runs) three times, each a seeded random time after a seeded random
    stage began, into the same folder; then a run to the end gives the uninterrupted result."""
    import random
    a, _ = uninterrupted
    b = tmp_path / 'b'
    cmd = [sys.executable, '-m', 'e2edrive', 'reproduce', '--scale', 'tiny', '--out', str(b)] + MICRO
    rng = random.Random(20261218)
    kills = 0
    for _ in range(3):
        stage, delay = rng.randint(1, 4), rng.uniform(0.0, 1.5)
        proc = subprocess.Popen(cmd, env=_env(), stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)
        seen = 0
        for line in proc.stderr:
            if line.startswith('== '):
                seen += 1
                if seen == stage:
                    time.sleep(delay)
                    proc.send_signal(signal.SIGKILL)
                    break
        proc.communicate(timeout=300)
        if proc.returncode == -signal.SIGKILL:
            kills += 1
        _json_files_whole(b)
    assert kills >= 2, 'the runs finished before they could be killed'
    _resume_to_the_same_result(a, b)
    left = [os.path.join(top, p) for top, _, files in os.walk(b) for p in files if '.tmp.' in p]
    assert not left, left


def test_other_settings_into_the_same_folder_are_refused(uninterrupted):
    out, _ = uninterrupted
    r = _reproduce(out, '--seed', '5')
    assert r.returncode == 2
    assert 'other settings' in r.stderr and 'seed' in r.stderr


def test_bad_arguments_exit_2(tmp_path):
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'reproduce', '--out', str(tmp_path),
                        '--runs', '0'], env=_env(), capture_output=True, text=True)
    assert r.returncode == 2 and '--runs' in r.stderr
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'reproduce', '--scale', 'huge', '--out',
                        str(tmp_path)], env=_env(), capture_output=True, text=True)
    assert r.returncode == 2


def test_demo_is_the_tiny_reproduction(uninterrupted):
    """./e2e demo runs `reproduce --scale tiny`: into a finished micro reproduction of the same
    settings it resumes (nothing to do) and prints the same tables."""
    out, _ = uninterrupted
    micro = [a for a in MICRO[:-4]]  # without --threads/--jobs, which are not settings
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'demo', '--out', str(out)] + micro,
                       env=_env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert (out / 'report.md').read_text() in r.stdout
    assert 'Failures per run (paper Table 4)' in r.stdout


def test_extra_training_towns_are_recorded_and_linked_into_one_recording(tmp_path):
    """The multitown scale's training data: each town recorded on its own, one training recording
    of links to all their episodes, prepared like any other."""
    from e2edrive.reproduce import _Stages, make_config
    config = make_config('tiny', train_observations=40, test_observations=20, episode_frames=20,
                         extra_train_towns=['gen:1'], extra_observations=40,
                         light_input='not_green')
    stages = _Stages(str(tmp_path), config, 2, 2, lambda line: None, None)
    result = stages.collect()
    assert result['train'] == {'town': 'town1 + gen:1', 'observations': 80, 'episodes': 4}
    rec = tmp_path / 'data' / 'train_recording'
    assert sorted(os.listdir(rec)) == ['0_town1_ep00000', '0_town1_ep00001', '1_gen_1_ep00000',
                                       '1_gen_1_ep00001']
    from e2edrive.reproduce import _folder_name
    assert _folder_name('../shared/maps/Town01.xodr') == 'Town01'  # no leading dot: not hidden
    with pytest.raises(ValueError, match='named twice'):
        make_config('tiny', extra_train_towns=['gen:1', 'gen:1'], extra_observations=5)
    towns = {json.loads((rec / n / 'meta.json').read_text())['town'] for n in os.listdir(rec)}
    assert towns == {'town1', 'gen:1'}
    sets = stages.prepare()
    assert sets['train']['train_samples'] > 0
    set_json = json.loads((tmp_path / 'data' / 'train_set' / 'set.json').read_text())
    assert set_json['light_input'] == 'not_green'  # light_input reaches prepare
    with pytest.raises(ValueError, match='light_input'):
        make_config('tiny', light_input='amber')
    with pytest.raises(ValueError, match='extra_observations'):
        make_config('tiny', extra_train_towns=['gen:1'])
    # Runs committed before these settings resume as they were.
    from e2edrive.reproduce import _check_out
    old = make_config('medium')
    out = tmp_path / 'old'
    out.mkdir()
    legacy = {k: v for k, v in old.items()
              if k not in ('extra_train_towns', 'extra_observations', 'large_steer',
                           'lstm_freeze_features', 'keyframe_copies', 'light_input')}
    (out / 'reproduce.json').write_text(json.dumps({'config': legacy}))
    _check_out(str(out), old)


def test_multitown_trains_the_cnn_lstm_head_on_the_cnns_frozen_convolutions(tmp_path, monkeypatch):
    """The multitown scale's CNN-LSTM: warm-started from the stage's CNN, every fitting layer
    from it and the convolutions frozen; other scales train the whole model as before."""
    import e2edrive.train
    from e2edrive.reproduce import _Stages, make_config
    calls = []
    monkeypatch.setattr(e2edrive.train, 'train', lambda **kw: calls.append(kw) or {})
    for scale, frozen in (('multitown', True), ('medium', False), ('tiny', False)):
        config = make_config(scale)
        assert config['lstm_freeze_features'] is frozen
        assert config['keyframe_copies'] == (3 if frozen else 0)
        assert config['select_epoch_runs'] == (10 if frozen else 0)
        stages = _Stages(str(tmp_path / scale), config, 2, 2, lambda line: None, None)
        stages.train('cnn_lstm')
        stages.train('cnn')
        lstm, cnn = calls[-2], calls[-1]
        assert lstm['freeze_features'] is frozen and lstm['init_all'] is frozen
        assert (lstm['init_from'] is not None) == config['lstm_init_from_cnn']
        assert not cnn['freeze_features'] and cnn['init_from'] is None


def test_epochs_chosen_by_driving_the_training_town(tmp_path):
    """--select-epoch-runs: every epoch of both models driven in the training town, the chosen
    one (RUN/selected.e2e) is what the test loss and the evaluations use."""
    out = tmp_path / 'sel'
    r = _reproduce(out, '--select-epoch-runs', '1')
    assert r.returncode == 0, r.stderr[-3000:]
    data = json.loads((out / 'report.json').read_text())
    assert data['config']['select_epoch_runs'] == 1
    for model in ('cnn', 'cnn_lstm'):
        t = data['training'][model]
        sel = json.loads((out / model / 'selection.json').read_text())
        assert t['selected_epoch'] == sel['selected_epoch'] in (1, 2)
        assert [e['epoch'] for e in t['selection']] == [1, 2]
        assert (out / model / 'selected.e2e').read_bytes() == (
            out / model / 'epochs' / ('epoch_%03d.e2e' % sel['selected_epoch'])).read_bytes()
        assert 'select %s epoch in town1' % model in r.stderr
    assert 'chosen by driving' in (out / 'report.md').read_text()
    # Resumed: nothing is driven again.
    r2 = _reproduce(out, '--select-epoch-runs', '1')
    assert r2.returncode == 0 and '== select' not in r2.stderr, r2.stderr[-2000:]
