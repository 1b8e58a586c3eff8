"""Every job of the C ABI keeps its whole result as JSON, the thread's last result (e2e_base.h):
collect, prepare, train, test_loss and evaluation. The JSON must carry the figures of the typed
out-parameters (result structs, the evaluation's getters), and a failed job must leave none."""
import ctypes as C
import json

import pytest

from e2edrive import _capi
from e2edrive._lib import load
from e2edrive._result import last_result
from e2edrive.data import collect, prepare
from e2edrive.errors import check
from e2edrive.train import train
from e2edrive.world import SEVERITIES, infraction_names
from test_train import TINY_SPEC


def _sized(cls):
    v = cls()
    v.struct_size = C.sizeof(cls)
    return v


def _params(cls, fn):
    p = _sized(cls)
    check(getattr(load(), fn)(C.byref(p)))
    return p


def test_collect_prepare_train_and_test_loss_results_are_their_structs(tmp_path):
    lib = load()
    p = _params(_capi.CollectParams, 'e2e_collect_default_params')
    rec = str(tmp_path / 'rec').encode()
    p.town, p.out, p.weathers, p.vehicles = b'town2', rec, b'ClearNoon', b'0'
    p.observations, p.episode_frames, p.jobs, p.seed = 40, 20, 2, 3
    r = _sized(_capi.CollectResult)
    check(lib.e2e_collect_run(C.byref(p), C.byref(r)))
    j = last_result()
    assert (j['episodes'], j['observations'], j['recorded_observations']) == \
        (r.episodes, r.observations, r.recorded_observations) == (2, 40, 40)
    assert j['obs_per_s'] == r.observations_per_s and j['elapsed_s'] == r.elapsed_s
    assert set(j) == {'episodes', 'observations', 'recorded_episodes', 'recorded_observations',
                      'kept_episodes', 'removed_temporaries', 'elapsed_s', 'obs_per_s'}
    assert collect(str(tmp_path / 'rec'), town='town2', observations=40, episode_frames=20,
                   jobs=2, seed=3, weathers=('ClearNoon',), vehicles=(0,))['kept_episodes'] == 2

    summary = prepare(str(tmp_path / 'rec'), str(tmp_path / 'set'), threads=2)
    assert last_result() == summary  # prepare's text is its last result too

    run = str(tmp_path / 'run')
    t = _params(_capi.TrainParams, 'e2e_train_default_params')
    keep = [str(tmp_path / 'set').encode(), TINY_SPEC.encode(), run.encode()]
    t.set_dir, t.model, t.out = keep
    t.epochs, t.max_batches, t.threads, t.batch_size = 1, 2, 2, 8
    tr = _sized(_capi.TrainResult)
    check(lib.e2e_train_run(C.byref(t), C.byref(tr)))
    j = last_result()
    assert (j['epochs_completed'], j['best_epoch'], j['train_items'], j['val_items']) == \
        (tr.epochs_completed, tr.best_epoch, tr.train_items, tr.val_items)
    assert j['best_val_loss'] == tr.best_val_loss and j['finished'] is bool(tr.finished)
    assert j['time_s']['forward'] == tr.forward_s
    # train() returns the same dict, with the checkpoint and the history added.
    again = train(str(tmp_path / 'set'), model=TINY_SPEC, out=run, epochs=1, batch=8, threads=2,
                  max_batches=2, resume=True)
    assert again['resumed'] and again['best'].endswith('best.e2e') and len(again['history']) == 1

    q = _params(_capi.TestLossParams, 'e2e_test_loss_default_params')
    q.split = b'val'
    qr = _sized(_capi.TestLossResult)
    check(lib.e2e_test_loss_run((run + '/best.e2e').encode(), str(tmp_path / 'set').encode(),
                                C.byref(q), C.byref(qr)))
    j = last_result()
    names = [qr.output_names[i].value.decode() for i in range(qr.outputs)]
    assert j == {'loss': qr.loss, 'items': qr.items, 'split': 'val',
                 'per_output': {n: qr.per_output[i] for i, n in enumerate(names)}}

    # A failed job leaves no result behind (not the one before it).
    status = lib.e2e_test_loss_run(str(tmp_path / 'missing.e2e').encode(),
                                   str(tmp_path / 'set').encode(), C.byref(q), C.byref(qr))
    assert status != 0
    with pytest.raises(RuntimeError, match='no job result'):
        last_result()


def test_evaluation_result_is_its_getters():
    lib = load()
    p = _params(_capi.EvalParams, 'e2e_eval_default_params')
    p.agent, p.town, p.weathers = b'autopilot', b'town2', b'ClearNoon,ClearSunset'
    p.runs, p.vehicles, p.time_limit_s = 2, 3, 8.0
    handle = C.c_void_p()
    check(lib.e2e_eval_run(C.byref(p), C.byref(handle)))
    try:
        j = last_result()
        names = infraction_names()
        s = _sized(_capi.EvalSummary)
        check(lib.e2e_eval_get_summary(handle, C.byref(s)))
        assert j['summary']['runs'] == s.runs == 2 and 'video_frames' not in j
        assert j['summary']['route_completion_mean'] == s.route_completion_mean
        assert j['summary']['failures_per_run'] == {k: getattr(s, k + '_mean') for k in SEVERITIES}
        assert j['summary']['infractions_per_run'] == {
            names[k]: s.infractions_per_run[k] for k in range(len(names))}
        assert j['summary']['driving_score_mean'] == s.driving_score_mean
        for i, run in enumerate(j['runs']):
            r = _sized(_capi.EvalRunResult)
            check(lib.e2e_eval_get_run(handle, i, C.byref(r)))
            assert (run['index'], run['seed'], run['weather'], run['steps']) == \
                (r.index, r.seed, r.weather.decode(), r.steps)
            assert run['status'] == lib.e2e_episode_status_name(r.status).decode()
            assert run['completed'] is bool(r.completed)
            assert run['route_completion'] == r.route_completion
            assert run['failures'] == {k: getattr(r, k) for k in SEVERITIES}
            assert run['infractions'] == {names[k]: r.infractions[k] for k in range(len(names))}
            n = C.c_size_t()
            check(lib.e2e_eval_get_trajectory(handle, i, None, 0, C.byref(n)))
            xy = (C.c_float * n.value)()
            check(lib.e2e_eval_get_trajectory(handle, i, xy, n.value, C.byref(n)))
            assert run['trajectory'] == [[round(xy[k], 2), round(xy[k + 1], 2)]
                                         for k in range(0, n.value, 2)]
            check(lib.e2e_eval_get_events(handle, i, 0, None, 0, C.byref(n)))
            assert len(run['events']) == n.value
    finally:
        lib.e2e_eval_destroy(handle)
    json.dumps(j)  # plain JSON types throughout
