"""The data part of the C ABI over ctypes: parameter structs (defaults, struct_size checks), NULL
arguments, the size-query convention and caller buffers that are too small."""
import ctypes as C

import pytest

from e2edrive import _capi
from e2edrive._lib import load
from e2edrive.data import prepare
from e2edrive.errors import check, E2EError

from test_data_cli import cli


def _defaults(cls, fn):
    p = cls()
    p.struct_size = C.sizeof(cls)
    check(getattr(load(), fn)(C.byref(p)))
    return p


def test_defaults_are_the_documented_ones():
    c = _defaults(_capi.CollectParams, 'e2e_collect_default_params')
    assert c.town == b'town1' and c.observations == 1000 and c.episode_frames == 400
    assert c.png_compression == 1 and c.jobs == 0 and c.noise_share == 0.2
    assert c.smooth_stops == 0
    assert c.learner is None and c.expert_share == 0 and c.learner_sequence_interval == 3
    assert c.learner_brake_threshold == 0.4
    p = _defaults(_capi.PrepareParams, 'e2e_prepare_default_params')
    # The paper's numbers in our steering units (CARLA's full lock is twice ours).
    assert p.side_steer_shift == 0.2 and p.small_steer == 0.1 and p.large_steer == 0.4
    assert p.red_light_horizon_m == 12 and p.per_camera_balance == 0 and p.start_windows == 1
    assert p.light_input == 0  # red only, the paper's
    assert p.sequence_length == 5 and p.sequence_interval == 3
    assert p.train_share == 0.7 and p.augment == 1 and p.include_noisy == 0
    d = _defaults(_capi.DatasetParams, 'e2e_dataset_default_params')
    assert d.split == b'train' and d.batch_size == 32 and d.prefetch == 2 and d.skip_bad == 0


def test_newer_struct_is_an_abi_mismatch_and_nulls_are_invalid(tmp_path):
    lib = load()
    c = _defaults(_capi.CollectParams, 'e2e_collect_default_params')
    c.struct_size = C.sizeof(c) + 8
    r = _capi.CollectResult()
    r.struct_size = C.sizeof(r)
    assert lib.e2e_collect_run(C.byref(c), C.byref(r)) == -6  # E2E_ERR_ABI_MISMATCH
    c.struct_size = C.sizeof(c)
    assert lib.e2e_collect_run(C.byref(c), C.byref(r)) == -1  # out is NULL
    assert b'params.out is NULL' in lib.e2e_last_error()
    needed = C.c_size_t()
    assert lib.e2e_data_stats(None, None, None, 0, C.byref(needed)) == -1
    assert lib.e2e_dataset_destroy(None) == 0


def test_stats_size_query_then_short_buffer(tmp_path):
    rec = str(tmp_path / 'rec')
    assert cli('collect', '--town', 'town2', '--observations', '6', '--episode-frames', '6',
               '--jobs', '1', '--out', rec).returncode == 0
    lib = load()
    needed = C.c_size_t()
    check(lib.e2e_data_stats(rec.encode(), None, None, 0, C.byref(needed)))
    assert needed.value > 100
    small = C.create_string_buffer(10)
    assert lib.e2e_data_stats(rec.encode(), None, small, 10, C.byref(needed)) == -4
    # The wrapper runs a job once: a short first buffer reads the text from e2e_last_result.
    from e2edrive.data import _json_out
    calls = []

    def stats(*args):
        calls.append(1)
        return lib.e2e_data_stats(*args)
    whole = _json_out(stats, rec.encode(), None, first_cap=10)
    assert len(calls) == 1 and whole['observations'] == 6

    set_dir = str(tmp_path / 'set')
    prepare(rec, set_dir, sequence_length=1, train_share=1.0, small_steer_keep=1.0,
            stationary_keep=1.0)
    p = _defaults(_capi.DatasetParams, 'e2e_dataset_default_params')
    p.batch_size = 4
    ds = C.c_void_p()
    check(lib.e2e_dataset_create(set_dir.encode(), C.byref(p), C.byref(ds)))
    try:
        images = (C.c_uint8 * 10)()
        floats = (C.c_float * 100)()
        ints = (C.c_int32 * 100)()
        count, epoch = C.c_int32(), C.c_int32()
        assert lib.e2e_dataset_next(ds, images, 10, floats, 100, ints, 100, floats, 100,
                                    C.byref(count), C.byref(epoch)) == -4
        assert b'images (bytes)' in lib.e2e_last_error()
    finally:
        lib.e2e_dataset_destroy(ds)
    p.split = b'test'
    assert lib.e2e_dataset_create(set_dir.encode(), C.byref(p), C.byref(ds)) == -1
    p.split = b'val'
    with pytest.raises(E2EError) as e:
        check(lib.e2e_dataset_create(set_dir.encode(), C.byref(p), C.byref(ds)))
    assert 'val split has no samples' in str(e.value)


def test_a_learner_drives_and_the_expert_labels(tmp_path):
    import json
    from e2edrive import Model
    from e2edrive.data import collect
    learner = str(tmp_path / 'learner.e2e')
    with Model('cnn', threads=1, seed=2) as m:
        m.save(learner)
    r = collect(str(tmp_path / 'rec'), town='town2', observations=10, episode_frames=10,
                vehicles=(0,), weathers=('ClearNoon',), jobs=1, frame_stride=2, learner=learner,
                expert_share=0.25)
    assert r['observations'] == 10
    meta = json.loads((tmp_path / 'rec' / 'ep00000' / 'meta.json').read_text())
    assert 0.5 < meta['learner_share'] <= 1.0
    with pytest.raises(E2EError, match='no_such.e2e'):
        collect(str(tmp_path / 'rec2'), town='town2', observations=5, learner=str(tmp_path / 'no_such.e2e'))
    r = cli('collect', '--out', str(tmp_path / 'rec3'), '--expert-share', '0.5')
    assert r.returncode == 2 and '--learner' in r.stderr
