"""./e2e evaluate and ./e2e bench sim|locate through the CLI: the JSON contract and bad input."""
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
    (['--agent', 'runs/best.e2e'], 'not available yet'),
    (['--agent', 'human'], "'autopilot'"),
    (['--runs', '0'], '--runs'),
])
def test_evaluate_bad_input_one_line(args, needle):
    r = cli('evaluate', '--runs', '1', '--vehicles', '0', '--time-limit', '1', '--json', *args)
    assert r.returncode != 0
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and needle in lines[0], r.stderr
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
