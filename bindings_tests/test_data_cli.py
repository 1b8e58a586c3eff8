"""./e2e collect / data stats / prepare / bench collect through the CLI, and the Python data API:
the recording layout and JSON contracts, a campaign killed mid-way and rerun (nothing lost,
nothing duplicated), bad data and bad arguments."""
import csv
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from e2edrive.data import Dataset, collect, prepare, stats
from e2edrive.errors import E2EError
from e2edrive.model import Model

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
COLUMNS = ['frame', 'time_s', 'town', 'weather', 'steer', 'throttle', 'brake', 'speed_kmh',
           'speed_limit_kmh', 'traffic_light', 'hlc', 'noise_active', 'recovery', 'x', 'y', 'yaw',
           'lane_offset_m', 'route_progress', 'light_distance_m']
SMALL = ['--town', 'town2', '--observations', '80', '--episode-frames', '20', '--jobs', '2',
         '--weathers', 'ClearNoon,ClearSunset', '--vehicles', '0,5', '--seed', '4']


def cli_cmd(*args):
    return [sys.executable, '-m', 'e2edrive'] + list(args)


def cli_env():
    return dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))


def cli(*args):
    return subprocess.run(cli_cmd(*args), env=cli_env(), capture_output=True, text=True,
                          timeout=300)


def episodes(rec):
    return sorted(d for d in os.listdir(rec) if os.path.isdir(os.path.join(rec, d)))


@pytest.fixture(scope='module')
def recording(tmp_path_factory):
    rec = str(tmp_path_factory.mktemp('data') / 'rec')
    r = cli('collect', *SMALL, '--out', rec, '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out['observations'] == 80 and out['recorded_observations'] == 80
    assert 'obs/s' in r.stderr and 'ETA' in r.stderr  # the progress bar
    return rec


def test_recording_layout_and_columns(recording):
    names = episodes(recording)
    assert len(names) >= 4
    total = 0
    for name in names:
        ep = os.path.join(recording, name)
        meta = json.load(open(os.path.join(ep, 'meta.json')))
        assert set(meta) >= {'seed', 'town', 'weather', 'vehicles', 'cameras', 'software_version'}
        assert [c['name'] for c in meta['cameras']] == ['left', 'center', 'right']
        with open(os.path.join(ep, 'log.csv')) as f:
            rows = list(csv.reader(f))
        assert rows[0] == COLUMNS
        assert len(rows) - 1 == meta['frames']
        for row in rows[1:]:
            for cam in ('left', 'center', 'right'):
                assert os.path.exists(os.path.join(ep, 'images', '%06d_%s.png' % (int(row[0]), cam)))
        total += meta['frames']
    assert total == 80


def test_stats_json_and_plot(recording, tmp_path):
    plot = str(tmp_path / 'stats.png')
    r = cli('data', 'stats', recording, '--json', '--plot', plot)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s['observations'] == 80
    assert set(s['per_hlc']) == {'follow_lane', 'left', 'right', 'straight'}
    assert set(s['per_traffic_light']) == {'none', 'green', 'yellow', 'red'}
    assert set(s['per_weather']) == {'ClearNoon', 'ClearSunset'}
    assert set(s['per_vehicles']) == {'0', '5'}
    assert sum(s['steering_histogram']['counts']) == 80
    for key in ('stationary_share', 'noise_share', 'recovery_share'):
        assert 0 <= s[key] <= 1
    assert os.path.getsize(plot) > 1000
    assert stats(recording) == s


def test_prepare_json_is_stored_in_the_set_and_the_reader_reads_it(recording, tmp_path):
    set_dir = str(tmp_path / 'set')
    r = cli('prepare', recording, '--out', set_dir, '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    for key in ('train_samples', 'val_samples', 'train_sequences', 'val_sequences'):
        assert out[key] >= 0
    assert out['train_samples'] > 0
    assert json.load(open(os.path.join(set_dir, 'set.json')))['summary'] == out
    assert prepare(recording, str(tmp_path / 'set2')) == out  # same seed, same set
    with Dataset(set_dir, batch_size=8) as ds:
        images, meas, hlc, targets, epoch = ds.next()
        assert images.shape == (8, 1, 180, 300, 3) and images.dtype == np.uint8
        assert meas.shape == (8, 1, 3) and hlc.shape == (8, 1) and targets.shape == (8, 3)
        assert epoch == 0 and images.std() > 5
    if out['train_sequences']:
        with Dataset(set_dir, batch_size=2, sequences=True) as ds:
            assert ds.steps == 5 and ds.next()[0].shape == (2, 5, 180, 300, 3)


def test_keyframe_copies_add_cnn_lstm_windows_only(recording, tmp_path):
    plain = prepare(recording, str(tmp_path / 'plain'))
    r = cli('prepare', recording, '--out', str(tmp_path / 'kf'), '--keyframe-copies', '2',
            '--keyframe-change', '0', '--json')
    assert r.returncode == 0, r.stderr
    boosted = json.loads(r.stdout)
    assert plain['keyframe_windows'] == 0 and boosted['keyframe_windows'] > 0
    assert (boosted['train_samples'], boosted['val_samples']) == \
        (plain['train_samples'], plain['val_samples'])
    assert boosted['train_sequences'] + boosted['val_sequences'] > \
        plain['train_sequences'] + plain['val_sequences']
    options = json.load(open(str(tmp_path / 'kf' / 'set.json')))['options']
    assert options['keyframe_copies'] == 2 and options['keyframe_change'] == 0


def test_light_input_is_stored_with_the_set_and_the_checkpoint(recording, tmp_path):
    r = cli('prepare', recording, '--out', str(tmp_path / 'ng'), '--light-input', 'not_green',
            '--json')
    assert r.returncode == 0, r.stderr
    set_json = json.load(open(str(tmp_path / 'ng' / 'set.json')))
    assert set_json['light_input'] == 'not_green'
    assert set_json['options']['light_input'] == 'not_green'
    prepare(recording, str(tmp_path / 'red'))
    assert json.load(open(str(tmp_path / 'red' / 'set.json')))['light_input'] == 'red'
    r = cli('train', '--data', str(tmp_path / 'ng'), '--model', 'cnn', '--epochs', '1',
            '--max-batches', '1', '--out', str(tmp_path / 'run'), '--json')
    assert r.returncode == 0, r.stderr
    with Model.load(str(tmp_path / 'run' / 'best.e2e')) as m:
        spec = m.spec
    assert 'light_input not_green' in spec
    bad = cli('prepare', recording, '--out', str(tmp_path / 'bad'), '--light-input', 'amber')
    assert bad.returncode == 2 and 'light-input' in bad.stderr
    with pytest.raises(ValueError, match='light_input'):
        prepare(recording, str(tmp_path / 'bad2'), light_input='amber')
    assert not os.path.exists(str(tmp_path / 'bad2'))


def test_killed_campaign_resumes_without_loss_or_duplicates(tmp_path):
    rec = str(tmp_path / 'rec')
    args = ['collect', '--town', 'town2', '--observations', '120', '--episode-frames', '20',
            '--jobs', '2', '--seed', '9', '--out', rec]
    proc = subprocess.Popen(cli_cmd(*args), env=cli_env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    # Kill it once some episodes are complete and others are being written.
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        done = [d for d in (episodes(rec) if os.path.isdir(rec) else [])
                if os.path.exists(os.path.join(rec, d, 'meta.json'))]
        if len(done) >= 2:
            break
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    before = {d: open(os.path.join(rec, d, 'log.csv')).read() for d in episodes(rec)
              if not d.startswith('.') and os.path.exists(os.path.join(rec, d, 'meta.json'))}
    assert 2 <= len(before) < 6, 'the kill came too late to test a resume'
    r = cli(*args, '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out['observations'] == 120
    assert out['kept_episodes'] == len(before)
    names = episodes(rec)
    assert not [d for d in names if d.startswith('.')]  # temporaries removed
    frames = 0
    for name in names:
        log = open(os.path.join(rec, name, 'log.csv')).read()
        if name in before:
            assert log == before[name]  # kept as it was
        rows = log.splitlines()[1:]
        assert len({row.split(',')[0] for row in rows}) == len(rows)  # no duplicate frames
        frames += len(rows)
    assert frames == 120
    # The resumed campaign equals one that ran through without a kill.
    whole = str(tmp_path / 'whole')
    args[-1] = whole
    assert cli(*args).returncode == 0
    assert episodes(whole) == names
    for name in names:
        assert (open(os.path.join(whole, name, 'log.csv')).read() ==
                open(os.path.join(rec, name, 'log.csv')).read())


def test_bad_data_names_the_file_and_skip_bad_counts_it(recording, tmp_path):
    import shutil
    rec = str(tmp_path / 'bad')
    shutil.copytree(recording, rec)
    names = episodes(rec)
    os.remove(os.path.join(rec, names[0], 'meta.json'))
    log = os.path.join(rec, names[1], 'log.csv')
    lines = open(log).read().splitlines()
    lines[3] = '3,oops'
    open(log, 'w').write('\n'.join(lines) + '\n')
    r = cli('data', 'stats', rec, '--json')
    assert r.returncode == 1
    assert os.path.join(rec, names[0], 'meta.json') in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    r = cli('data', 'stats', rec, '--json', '--skip-bad')
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s['skipped']['episodes'] == 1 and s['skipped']['rows'] == 1
    os.remove(os.path.join(rec, names[2], 'images', '000005_left.png'))
    r = cli('prepare', rec, '--out', str(tmp_path / 'set'), '--skip-bad', '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out['skipped_frames'] == 1 and out['skipped_rows'] == 1
    r = cli('prepare', rec, '--out', str(tmp_path / 'set'))
    assert r.returncode == 1 and 'meta.json' in r.stderr
    with pytest.raises(E2EError) as e:
        stats(rec)
    assert e.value.status_name == 'E2E_ERR_IO'


@pytest.mark.parametrize('args', [
    ['collect', '--out', 'x', '--observations', '0'],
    ['collect', '--out', 'x', '--noise', '1.5'],
    ['collect', '--out', 'x', '--vehicles', 'a,b'],
    ['prepare', 'x', '--out', 'y', '--train-share', '0'],
    ['prepare', 'x', '--out', 'y', '--keyframe-copies', '11'],
    ['prepare', 'x', '--out', 'y', '--keyframe-change', '-1'],
    ['data', 'stats', 'x', '--bins', '0'],
])
def test_bad_arguments_exit_2_with_one_line(args):
    r = cli(*args)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_unknown_weather_is_an_engine_error(tmp_path):
    with pytest.raises(E2EError) as e:
        collect(str(tmp_path / 'r'), town='town2', observations=5, weathers=['Sunny'])
    assert e.value.status_name == 'E2E_ERR_INVALID_ARG' and 'Sunny' in str(e.value)


def test_ctrl_c_cancels_cleanly(tmp_path):
    rec = str(tmp_path / 'rec')
    proc = subprocess.Popen(cli_cmd('collect', '--town', 'town2', '--observations', '400',
                                    '--episode-frames', '100', '--jobs', '2', '--out', rec),
                            env=cli_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.time() + 120
    while time.time() < deadline and not (os.path.isdir(rec) and
                                          any(d.startswith('.tmp-') for d in os.listdir(rec))):
        time.sleep(0.02)
    time.sleep(0.3)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert 'interrupted' in err
    for d in os.listdir(rec):
        assert not d.startswith('.tmp-')
        if os.path.isdir(os.path.join(rec, d)):
            assert os.path.exists(os.path.join(rec, d, 'meta.json'))


def _train_lines(set_dir):
    with open(os.path.join(set_dir, 'samples.csv')) as f:
        return [row for row in csv.DictReader(f) if row['split'] == 'train']


def test_reader_skip_bad_leaves_out_images_that_went_bad_after_prepare(recording, tmp_path):
    import shutil
    rec, set_dir = str(tmp_path / 'rec'), str(tmp_path / 'set')
    shutil.copytree(recording, rec)
    prepare(rec, set_dir)
    lines = _train_lines(set_dir)

    def image(row):
        return os.path.join(rec, row['episode'], 'images',
                            '%06d_%s.png' % (int(row['frames']), row['camera']))
    gone, cut = image(lines[0]), next(image(r) for r in lines if image(r) != image(lines[0]))
    os.remove(gone)
    with open(cut, 'r+b') as f:
        f.truncate(os.path.getsize(cut) // 2)
    bad = sum(1 for r in lines if image(r) in (gone, cut))
    with pytest.raises(E2EError) as e:
        with Dataset(set_dir, batch_size=len(lines)) as ds:
            ds.next()
    assert gone in str(e.value) or cut in str(e.value)
    with Dataset(set_dir, batch_size=64, skip_bad=True) as ds:
        assert len(ds) == len(lines) and ds.skipped == 0 and ds.skipped_at_open == 0
        served = 0
        while True:
            images, _, _, targets, epoch = ds.next()
            if epoch:
                break
            assert 0 < images.shape[0] == targets.shape[0] <= 64
            served += images.shape[0]
        assert served == len(lines) - bad and ds.skipped == bad


def test_a_set_moved_with_its_recording_still_loads(recording, tmp_path):
    import shutil
    shutil.copytree(recording, str(tmp_path / 'a' / 'rec'))
    r = cli('prepare', str(tmp_path / 'a' / 'rec'), '--out', str(tmp_path / 'a' / 'set'), '--json')
    assert r.returncode == 0, r.stderr
    assert json.load(open(str(tmp_path / 'a' / 'set' / 'set.json')))['source'] == '../rec'
    os.rename(str(tmp_path / 'a'), str(tmp_path / 'b'))
    with Dataset(str(tmp_path / 'b' / 'set'), batch_size=4) as ds:
        assert ds.next()[0].shape == (4, 1, 180, 300, 3)


def test_expert_signals_script_reads_a_recording(recording):
    r = subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'expert_signals.py'),
                        recording], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s['frames'] == 80 and s['light_distance_logged']
    assert 0 <= s['stopping_over_threshold_share'] <= 1 and s['horizon_m'] == 12
    assert s['within_horizon']['red']['frames'] == s['red_within_horizon_frames']
    assert set(s['within_horizon']) == {'yellow', 'red'}
