"""./e2e dagger and e2edrive.dagger at a micro scale (a tiny model, seconds of driving, a few
batches): every stage of a round runs, report.json has the agreed keys, the aggregate holds the
training recording and the round's, and a round interrupted in its fine-tune and resumed ends with
the bytes of an uninterrupted one."""
import json
import os
import subprocess
import sys

import pytest

from e2edrive.dagger import DaggerError, aggregate, dagger
from e2edrive.data import collect, prepare
from e2edrive.errors import E2EError
from e2edrive.train import train
from test_train import TINY_SPEC  # the tiny model of the training tests

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
MICRO = dict(rounds=1, observations=40, episode_frames=20, epochs=1, max_batches=3, runs=1,
             time_limit_s=3.0, vehicles=[0], weathers=['ClearNoon'], jobs=2, threads=2)


@pytest.fixture(scope='module')
def start(tmp_path_factory):
    root = tmp_path_factory.mktemp('dagger')
    collect(str(root / 'rec'), town='town1', observations=80, episode_frames=20, jobs=2,
            weathers=('ClearNoon',), vehicles=(0,), seed=5)
    prepare(str(root / 'rec'), str(root / 'set'), threads=2)
    train(str(root / 'set'), model=TINY_SPEC, out=str(root / 'run'), epochs=1, batch=16,
          threads=2, max_batches=3)
    return root


def run_micro(start, out, **kw):
    args = dict(MICRO)
    args.update(kw)
    return dagger([str(start / 'run' / 'best.e2e')], out=str(out), **args)


@pytest.fixture(scope='module')
def uninterrupted(start, tmp_path_factory):
    out = tmp_path_factory.mktemp('dagger_a') / 'a'
    return out, run_micro(start, out)


def test_a_round_records_aggregates_fine_tunes_and_reports(start, uninterrupted):
    out, report = uninterrupted
    assert [r['round'] for r in report['rounds']] == [0, 1]
    for row in report['rounds']:
        assert set(row) >= {'round', 'observations', 'cnn', 'training_town'}
        assert set(row['cnn']) == {'runs', 'summary'} and row['cnn']['summary']['runs'] == 1
        assert row['training_town']['cnn']['summary']['runs'] == 1
    r0, r1 = report['rounds']
    assert r0['observations']['cnn'] == 80
    assert r1['observations']['cnn'] == 80 + 40
    m = r1['models']['cnn']
    assert m['expert_share'] == 0.5 and m['recorded'] == 40 and 0 < m['learner_share'] < 1
    assert m['training']['epochs_completed'] == 1
    # The aggregate links the training recording's episodes and the round's.
    agg = out / 'cnn' / 'round_1' / 'aggregate'
    names = sorted(os.listdir(agg))
    assert [n for n in names if n.startswith('base_')] == ['base_ep%05d' % i for i in range(4)]
    assert [n for n in names if n.startswith('r1_')] == ['r1_ep%05d' % i for i in range(2)]
    assert all(os.path.islink(agg / n) for n in names)
    # The learner's episodes say who drove.
    meta = json.loads((agg / 'r1_ep00000' / 'meta.json').read_text())
    assert 'learner_share' in meta
    # The round-1 model is a fine-tune of the start: it starts from every weight.
    run = json.loads((out / 'cnn' / 'round_1' / 'run' / 'train.json').read_text())
    assert run['identity']['init_all'] == '1'
    text = (out / 'report.md').read_text()
    assert '## CNN' in text and '| 1 | 0.5 | 120 |' in text
    assert (out / 'completion.png').stat().st_size > 1000
    on_disk = json.loads((out / 'report.json').read_text())
    assert on_disk['rounds'][1]['cnn']['summary'] == r1['cnn']['summary']


def test_an_interrupted_round_resumes_to_the_same_result(start, uninterrupted, tmp_path):
    a, report_a = uninterrupted
    b = tmp_path / 'b'

    def make_bar(label):
        def bar(done, total, message=''):
            return 'fine-tune' in label and done >= 2  # cancels in the middle of the fine-tune
        bar.finish = lambda: None
        return bar

    with pytest.raises(E2EError, match='cancelled'):
        run_micro(start, b, make_bar=make_bar)
    assert (b / 'cnn' / 'round_1' / 'set' / 'set.json').exists()
    assert not (b / 'cnn' / 'round_1' / 'round.json').exists()
    report_b = run_micro(start, b)
    a_ckpt = (a / 'cnn' / 'round_1' / 'run' / 'best.e2e').read_bytes()
    assert (b / 'cnn' / 'round_1' / 'run' / 'best.e2e').read_bytes() == a_ckpt
    for ra, rb in zip(report_a['rounds'], report_b['rounds']):
        assert ra['cnn'] == rb['cnn'] and ra['observations'] == rb['observations']
    # Another configuration into the same folder is refused.
    with pytest.raises(ValueError, match='other settings'):
        run_micro(start, b, epochs=2)


def test_freeze_features_fine_tunes_the_head_only(start, uninterrupted, tmp_path):
    out = tmp_path / 'frozen'
    run_micro(start, out, freeze_features=True)
    run = json.loads((out / 'cnn' / 'round_1' / 'run' / 'train.json').read_text())
    assert run['identity']['freeze_features'] == '1' and run['identity']['init_all'] == '1'
    import numpy as np
    from e2edrive.model import Model
    weights = []
    for i, path in enumerate((start / 'run' / 'best.e2e', out / 'cnn' / 'round_1' / 'run' /
                              'best.e2e')):
        with Model.load(str(path)) as m:
            m.export_npz(str(tmp_path / ('w%d.npz' % i)))
        weights.append(dict(np.load(str(tmp_path / ('w%d.npz' % i)))))
    w0, w1 = weights
    convs = [k for k in w0 if k.startswith('conv')]
    assert convs and all((w0[k] == w1[k]).all() for k in convs)
    assert any((w0[k] != w1[k]).any() for k in w0 if k not in convs)
    # A run made before the setting existed resumes as a run without it.
    a, _ = uninterrupted
    stored = json.loads((a / 'dagger.json').read_text())
    del stored['config']['freeze_features']
    legacy = tmp_path / 'legacy'
    legacy.mkdir()
    (legacy / 'dagger.json').write_text(json.dumps(stored))
    from e2edrive.dagger import _check_out
    _check_out(str(legacy), json.loads((a / 'dagger.json').read_text())['config'])


def test_extra_towns_are_driven_each_round_and_aggregated(start, tmp_path):
    """--extra-towns: the learner drives and is corrected in every town of the list too, each
    town's frames on their own, all of them in the round's aggregate and its figures."""
    out = tmp_path / 'towns'
    report = run_micro(start, out, runs=1, extra_towns=['gen:1'], extra_observations=20)
    r1 = report['rounds'][1]
    assert r1['models']['cnn']['recorded'] == 40 + 20
    assert r1['observations']['cnn'] == 80 + 40 + 20
    round_dir = out / 'cnn' / 'round_1'
    assert (round_dir / 'recording_1_gen_1').is_dir()
    names = sorted(os.listdir(round_dir / 'aggregate'))
    assert [n for n in names if n.startswith('r1_1_gen_1_')] == ['r1_1_gen_1_ep00000']
    towns = {json.loads((round_dir / 'aggregate' / n / 'meta.json').read_text())['town']
             for n in names if n.startswith('r1')}
    assert towns == {'town1', 'gen:1'}
    assert 'and 20 in each of gen:1' in (out / 'report.md').read_text()
    with pytest.raises(ValueError, match='extra_observations'):
        run_micro(start, tmp_path / 'z', extra_towns=['gen:1'])
    with pytest.raises(ValueError, match='named twice'):
        run_micro(start, tmp_path / 'z', extra_towns=['town1'], extra_observations=5)


def test_bad_input_is_named(start, tmp_path):
    with pytest.raises(DaggerError, match='no such checkpoint'):
        dagger([str(tmp_path / 'missing.e2e')], out=str(tmp_path / 'x'))
    with pytest.raises(ValueError, match='expert_share'):
        run_micro(start, tmp_path / 'y', expert_share=1.5)
    lonely = tmp_path / 'lonely'
    lonely.mkdir()
    (lonely / 'best.e2e').write_bytes((start / 'run' / 'best.e2e').read_bytes())
    with pytest.raises(DaggerError, match='train.json'):
        dagger([str(lonely / 'best.e2e')], out=str(tmp_path / 'z'))
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'dagger', '--init',
                        str(tmp_path / 'missing.e2e'), '--rounds', '1', '--out',
                        str(tmp_path / 'w')], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and 'missing.e2e' in r.stderr and r.stderr.count('\n') == 1


def test_a_set_moved_with_its_recording_is_found_beside_it(start, tmp_path):
    """As the engine does: the recording relative to the set first, then the absolute path."""
    import shutil
    from e2edrive.dagger import training_set_of
    moved = tmp_path / 'moved'
    shutil.copytree(start / 'rec', moved / 'rec', symlinks=True)
    shutil.copytree(start / 'set', moved / 'set')
    _, _, recording = training_set_of(str(start / 'run' / 'best.e2e'), data=str(moved / 'set'))
    assert os.path.samefile(recording, moved / 'rec')


def test_aggregate_is_whole_or_absent(tmp_path):
    src = tmp_path / 'rec'
    for name in ('ep00000', 'ep00001'):
        (src / name).mkdir(parents=True)
        (src / name / 'meta.json').write_text('{}')
    (src / 'ep00002').mkdir()  # no meta.json: not an episode
    assert aggregate([('base', str(src))], str(tmp_path / 'agg')) == 2
    assert sorted(os.listdir(tmp_path / 'agg')) == ['base_ep00000', 'base_ep00001']
    assert not [n for n in os.listdir(tmp_path) if '.tmp.' in n]
    # What a killed run left is cleared before a new aggregate is built.
    (tmp_path / 'agg2.tmp.123').mkdir()
    assert aggregate([('base', str(src))], str(tmp_path / 'agg2')) == 2
    assert not [n for n in os.listdir(tmp_path) if '.tmp.' in n]


def test_the_schedule_example_runs(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    r = subprocess.run([sys.executable, os.path.join(ROOT, 'examples', 'python',
                                                     'dagger_schedule.py'), str(tmp_path)],
                       env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    lines = r.stdout.strip().splitlines()
    assert lines[0].startswith('round 0: beta -, 80 observations')
    assert lines[1].startswith('round 1: beta 0.6, 120 observations')
    assert lines[2].startswith('round 2: beta 0.3') and '160 observations' in lines[2]
