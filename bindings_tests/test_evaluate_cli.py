"""./e2e evaluate and ./e2e bench sim|locate through the CLI: the JSON contract, a trained-model
checkpoint as the agent (with the --out files) and bad input."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
SEVERITIES = {'minor', 'moderate', 'severe', 'catastrophic'}


def cli(*args):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    return subprocess.run([sys.executable, '-m', 'e2edrive'] + list(args), env=env,
                          capture_output=True, text=True, timeout=300)


def test_evaluate_json_keys(tmp_path):
    r = cli('evaluate', '--agent', 'autopilot', '--town', 'town2', '--route', 'default',
            '--runs', '1', '--vehicles', '5', '--seed', '3', '--time-limit', '60', '--json',
            '--out', str(tmp_path))
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)  # stdout is pure JSON; progress went to stderr
    assert 'evaluate' in r.stderr
    assert set(out) >= {'runs', 'summary'}
    (run,) = out['runs']
    assert set(run) >= {'completed', 'route_completion', 'failures', 'infractions',
                        'driving_score'}
    assert set(run['failures']) == SEVERITIES
    assert 'red_light_run' in run['infractions'] and 'vehicle_collision' in run['infractions']
    assert 0 < run['route_completion'] <= 1
    assert abs(run['driving_score'] - run['route_completion'] * run['penalty']) < 1e-12
    s = out['summary']
    assert set(s) >= {'runs', 'completions', 'route_completion_mean', 'route_completion_std',
                      'failures_per_run', 'driving_score_mean'}
    assert set(s['failures_per_run']) == SEVERITIES
    assert s['runs'] == 1 and s['route_completion_std'] == 0
    assert json.load(open(tmp_path / 'evaluation.json')) == out


def test_evaluate_video(tmp_path):
    cv2 = pytest.importorskip('cv2')
    video = tmp_path / 'run.mp4'
    r = cli('evaluate', '--town', 'town2', '--runs', '1', '--vehicles', '3', '--time-limit', '8',
            '--json', '--video', str(video), '--video-scale', '1.5')
    assert r.returncode == 0, r.stderr
    frames = json.loads(r.stdout)['video_frames']
    cap = cv2.VideoCapture(str(video))
    assert int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) == frames > 20
    ok, frame = cap.read()
    assert ok and frame.std() > 10


@pytest.mark.parametrize('args, needle', [
    (['--town', 'town9'], 'unknown town'),
    (['--weathers', 'Foggy'], 'Foggy'),
    (['--agent', 'runs/best.e2e'], 'no such checkpoint file'),
    (['--agent', 'human'], "'autopilot'"),
    (['--runs', '0'], '--runs'),
    (['--sequence-interval', '0'], '--sequence-interval'),
    (['--model-threads', '-1'], '--model-threads'),
])
def test_evaluate_bad_input_one_line(args, needle):
    r = cli('evaluate', '--runs', '1', '--vehicles', '0', '--time-limit', '1', '--json', *args)
    assert r.returncode != 0
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and needle in lines[0], r.stderr
    assert r.stdout == ''


def _checkpoint(tmp_path, spec='cnn', name='best.e2e'):
    """An untrained model's checkpoint: random weights drive badly, but they drive."""
    sys.path.insert(0, os.path.join(ROOT, 'python'))
    import e2edrive
    path = tmp_path / 'run' / name
    path.parent.mkdir(exist_ok=True)
    e2edrive.Model(spec, threads=1).save(str(path))
    return path


def test_evaluate_checkpoint_agent_writes_the_report_files(tmp_path):
    checkpoint = _checkpoint(tmp_path)
    out_dir = tmp_path / 'eval'
    r = cli('evaluate', '--agent', str(checkpoint), '--town', 'town2', '--runs', '1',
            '--vehicles', '2', '--time-limit', '3', '--model-threads', '1', '--json',
            '--out', str(out_dir))
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out) >= {'runs', 'summary'}
    (run,) = out['runs']
    assert set(run) >= {'completed', 'route_completion', 'failures', 'infractions',
                        'driving_score', 'trajectory'}
    assert run['steps'] == 60 and run['status'] == 'time_limit'
    # A point at the start, every 0.5 s (10 steps) and at the end (step 60 is one of them).
    assert len(run['trajectory']) == 7
    assert out['summary']['runs'] == 1
    assert 'steps/s' in r.stderr
    assert json.load(open(out_dir / 'evaluation.json')) == out
    report = (out_dir / 'report.md').read_text()
    assert 'run/best.e2e (ours)' in report and 'CNN-LSTM (paper)' in report
    assert '| 1 | ClearNoon | time_limit |' in report
    # The outcome at each of town2's junctions: a 3 s run reaches none (time_limit_before at the
    # first, the rest not reached).
    assert '## At each junction' in report
    assert '| 1 | right | 0 of 1 reached | time_limit_before 1 |' in report
    assert '| 2 | straight | 0 of 0 reached | - |' in report
    assert '## Severe and catastrophic failures' in report
    assert run['events'] == [] or {e['kind'] for e in run['events']} <= set(run['infractions'])
    assert not [f for f in os.listdir(out_dir) if '.tmp' in f]
    cv2 = pytest.importorskip('cv2')
    plot = cv2.imread(str(out_dir / 'trajectories.png'))
    assert plot is not None and plot.shape[0] > 100
    cap = cv2.VideoCapture(str(out_dir / 'run1.mp4'))
    frames = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    assert frames == out['video_frames'] > 10
    ok, frame = cap.read()
    # The camera (300 x 180 scaled to the map's height) to the right of the square-ish map.
    assert ok and frame.shape[1] > 2 * frame.shape[0]
    for _ in range(5):
        ok, frame = cap.read()
    assert ok and frame[:, -frame.shape[0]:].std() > 10  # a rendered camera view, not black


def test_evaluate_cnn_lstm_checkpoint_in_python(tmp_path):
    sys.path.insert(0, os.path.join(ROOT, 'python'))
    from e2edrive.evaluate import evaluate
    checkpoint = _checkpoint(tmp_path, 'cnn_lstm')
    out = evaluate(agent=checkpoint, town='town2', runs=1, vehicles=0, time_limit_s=2,
                   sequence_interval=2, brake_threshold=0.9, model_threads=1)
    (run,) = out['runs']
    assert run['steps'] == 40 and len(run['trajectory']) == 5
    assert all(abs(x) < 1e4 and abs(y) < 1e4 for x, y in run['trajectory'])


@pytest.mark.parametrize('kind, needle, code', [
    ('missing', 'no such checkpoint file', 2),
    ('folder', 'is a folder', 2),
    ('garbage', 'not an e2edrive model checkpoint', 1),
    ('truncated', 'truncated', 1),
    ('small_images', '12x16x3', 1),
])
def test_evaluate_bad_checkpoint_one_line(tmp_path, kind, needle, code):
    if kind == 'missing':
        agent = tmp_path / 'run' / 'best.e2e'
    elif kind == 'folder':
        agent = tmp_path
    elif kind == 'garbage':
        agent = tmp_path / 'garbage.e2e'
        agent.write_bytes(os.urandom(200))
    elif kind == 'truncated':
        good = _checkpoint(tmp_path)
        agent = tmp_path / 'truncated.e2e'
        agent.write_bytes(good.read_bytes()[:5000])
    else:
        spec = ('model small\nimage 12x16x3\ninput measurements 3\ninput hlc 4\ncrop top=2\n'
                'normalise\nconv 4 3x3 stride=2 relu\nflatten\nconcat measurements hlc\n'
                'dense 3\noutput steer throttle brake\n')
        agent = _checkpoint(tmp_path, spec, 'small.e2e')
    r = cli('evaluate', '--agent', str(agent), '--runs', '1', '--vehicles', '0',
            '--time-limit', '1', '--json')
    assert r.returncode == code, r.stderr
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and needle in lines[0], r.stderr
    if code == 1:
        assert str(agent) in lines[0] or 'small' in lines[0]
    assert r.stdout == ''


def _bench_available():
    return os.path.exists(os.path.join(ROOT, 'python', 'e2edrive', 'cli', 'cmd_bench.py'))


@pytest.mark.skipif(not _bench_available(), reason='the bench command (cmd_bench.py) is not there')
def test_bench_sim_and_locate_json():
    r = cli('bench', 'sim', '--town', 'town2', '--vehicles', '5', '--steps', '300', '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out['steps_per_s'] > 0 and out['steps'] == 300
    r = cli('bench', 'locate', '--town', 'town2', '--points', '2000', '--json')
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)['locates_per_s'] > 0


def _circling_checkpoint(tmp_path):
    """A model whose output is a constant: full throttle, steer 0.5, no brake (its last layer's
    weights zero, its bias that control), so it leaves the road within seconds."""
    np = pytest.importorskip('numpy')
    sys.path.insert(0, os.path.join(ROOT, 'python'))
    import e2edrive
    model = e2edrive.Model('cnn', threads=1)
    model.export_npz(str(tmp_path / 'w.npz'))
    weights = dict(np.load(str(tmp_path / 'w.npz')))
    weights['dense4.weight'][:] = 0
    weights['dense4.bias'][:] = (0.5, 1.0, 0.0)  # steer, throttle, brake
    np.savez(str(tmp_path / 'w.npz'), **weights)
    model.import_npz(str(tmp_path / 'w.npz'))
    path = tmp_path / 'run' / 'best.e2e'
    path.parent.mkdir(exist_ok=True)
    model.save(str(path))
    return path


def test_evaluation_events_are_the_runs_infractions(tmp_path):
    """A model that drives in circles: each run's "events" are its infraction counts one by
    one, in time order, and report.md lists the severe and catastrophic ones."""
    sys.path.insert(0, os.path.join(ROOT, 'python'))
    from e2edrive.evaluate import evaluate
    checkpoint = _circling_checkpoint(tmp_path)
    out = evaluate(str(checkpoint), town='town2', runs=1, vehicles=0, time_limit_s=20,
                   model_threads=1, out=str(tmp_path / 'eval'))
    (run,) = out['runs']
    assert run['events'], 'the untrained model drove 20 s without an infraction'
    counts = {}
    for e in run['events']:
        counts[e['kind']] = counts.get(e['kind'], 0) + 1
        assert e['severity'] in SEVERITIES and 0 <= e['time_s'] <= run['duration_s']
    assert counts == {k: v for k, v in run['infractions'].items() if v}
    assert [e['time_s'] for e in run['events']] == sorted(e['time_s'] for e in run['events'])
    report = (tmp_path / 'eval' / 'report.md').read_text()
    serious = [e for e in run['events'] if e['severity'] in ('severe', 'catastrophic')]
    section = report.split('## Severe and catastrophic failures')[1].split('## Beside')[0]
    assert section.count('| 1 | ClearNoon |') == len(serious)
    for e in serious:
        assert '| %s | %s |' % (e['kind'], e['severity']) in section


def test_failure_table_lists_severe_and_catastrophic_events_only():
    sys.path.insert(0, os.path.join(ROOT, 'python'))
    from e2edrive.diagnostics import failure_table
    ev = lambda kind, sev, t: {'kind': kind, 'severity': sev, 'time_s': t, 'x': 1.0, 'y': -2.5,
                               'ego_speed_kmh': 18.04}
    evaluation = {'runs': [
        {'index': 0, 'weather': 'ClearSunset',
         'events': [ev('lane_line_touch', 'minor', 1.0), ev('red_light_run', 'catastrophic', 9.5),
                    dict(ev('red_light_run', 'catastrophic', 20), light_red_s=0.349),
                    dict(ev('red_light_run', 'catastrophic', 30), light_red_s=-1)]},
        {'index': 1, 'weather': 'CloudyNoon', 'events': [ev('vehicle_collision', 'moderate', 3)]}]}
    table = failure_table(evaluation)
    assert table.splitlines()[2:] == [
        '| 1 | ClearSunset | 9.5 | red_light_run | catastrophic | 18.0 | - | 1.0, -2.5 |',
        '| 1 | ClearSunset | 20.0 | red_light_run | catastrophic | 18.0 | 0.35 | 1.0, -2.5 |',
        '| 1 | ClearSunset | 30.0 | red_light_run | catastrophic | 18.0 | start | 1.0, -2.5 |']
    assert failure_table({'runs': [{'index': 0, 'weather': 'ClearNoon'}]}) == '(none)'
