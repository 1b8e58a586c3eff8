"""e2edrive.Model over the real library: numpy in and out, errors, files, and weights that a
PyTorch model of the same layers reproduces exactly."""
import sys

import numpy as np
import pytest

from e2edrive import Model
from e2edrive.errors import E2EError

TINY = """image 12x16x3
input measurements 3
input hlc 4
crop top=2
normalise
conv 4 3x3 stride=2 relu
conv 6 3x3 relu
flatten
concat measurements hlc
dense 8 relu
dense 3
"""

TINY_LSTM = """image 12x16x3
input measurements 3
input hlc 4
sequence 3
crop top=2
normalise
conv 4 3x3 stride=2 relu
flatten
concat measurements hlc
dense 8
lstm 5
dense 3
"""


def batch(model, n, seed=0):
    rng = np.random.RandomState(seed)
    steps = (model.sequence_length,) if model.sequence_length > 1 else ()
    images = rng.randint(0, 256, (n,) + steps + model.image_shape).astype(np.uint8)
    meas = rng.uniform(0, 1, (n,) + steps + (3,)).astype(np.float32)
    hlc = np.eye(4, dtype=np.float32)[rng.randint(0, 4, (n,) + steps)]
    targets = rng.uniform(-1, 1, (n, model.outputs)).astype(np.float32)
    return images, (meas, hlc), targets


def test_builtin_models_describe_themselves():
    with Model('cnn', threads=2) as m:
        assert m.image_shape == (180, 300, 3)
        assert m.features_per_step == 7 and m.outputs == 3 and m.sequence_length == 1
        assert 'conv 24 5x5 stride=2 relu' in m.spec
    with Model('cnn_lstm', threads=2) as m:
        assert m.sequence_length == 5 and 'lstm 10' in m.spec


def test_predict_and_train_on_numpy():
    with Model(TINY, threads=2, seed=3) as m:
        images, features, targets = batch(m, 8)
        out = m.predict(images, features)
        assert out.shape == (8, 3) and out.dtype == np.float32
        first = m.train_step(images, features, targets)
        for _ in range(40):
            last = m.train_step(images, features, targets)
        assert last < first
        assert m.evaluate_loss(images, features, targets) < first
        assert m.optimizer_steps == 41
        # One sample may leave out the batch axis.
        assert m.predict(images[0], np.concatenate(features, -1)[0]).shape == (1, 3)


def test_layer_profile_counts_flops_while_on():
    with Model(TINY, threads=2, seed=3) as m:
        images, features, targets = batch(m, 4)
        m.set_profiling(True)
        m.train_step(images, features, targets)
        m.set_profiling(False)
        m.train_step(images, features, targets)  # not gathered
        profile = {e['name']: e for e in m.layer_profile()}
        assert list(profile)[:2] == ['crop1', 'conv1']  # the normalisation is folded into the crop
        # 4 images, 4 x 7 pixels of 4 filters over a 27-value patch; no input gradient.
        assert profile['conv1']['forward_flops'] == 2 * 4 * 28 * 4 * 27
        assert profile['conv1']['backward_flops'] == profile['conv1']['forward_flops']
        assert profile['conv2']['backward_flops'] == 2 * profile['conv2']['forward_flops']
        assert profile['conv1']['forward_s'] > 0 and profile['crop1']['forward_flops'] == 0


def test_shared_frames_step_equals_the_step_on_copied_out_frames():
    rng = np.random.RandomState(4)
    frames = rng.randint(0, 256, (6,) + (12, 16, 3)).astype(np.uint8)
    frame_features = rng.uniform(0, 1, (6, 7)).astype(np.float32)
    frame_of = np.array([[i, i + 1, i + 2] for i in range(4)], dtype=np.int32)
    targets = rng.uniform(-1, 1, (4, 3)).astype(np.float32)
    with Model(TINY_LSTM, threads=2, seed=5) as a, Model(TINY_LSTM, threads=2, seed=5) as b:
        for _ in range(3):
            la = a.train_step_shared(frames, frame_features, frame_of, targets)
            lb = b.train_step(frames[frame_of], frame_features[frame_of], targets)
            assert la == pytest.approx(lb, rel=1e-5, abs=1e-7)
        assert np.allclose(a.predict(frames[frame_of], frame_features[frame_of]),
                           b.predict(frames[frame_of], frame_features[frame_of]), atol=1e-5)
        with pytest.raises(E2EError, match='frame_of'):
            a.train_step_shared(frames, frame_features, frame_of + 3, targets)
    with Model(TINY, threads=2) as cnn, pytest.raises(E2EError, match='no sequence layer'):
        cnn.train_step_shared(frames, frame_features, frame_of, targets[:, :3])


def test_wrong_shapes_dtypes_and_nan_raise():
    with Model(TINY, threads=1) as m:
        images, features, targets = batch(m, 2)
        with pytest.raises(E2EError, match=r'images has shape \(2, 12, 15, 3\)'):
            m.predict(images[:, :, :15], features)
        with pytest.raises(E2EError, match='images must be uint8'):
            m.predict(images.astype(np.float32), features)
        with pytest.raises(E2EError, match='features has shape'):
            m.predict(images, features[0])
        with pytest.raises(E2EError, match='targets has shape'):
            m.train_step(images, features, targets[:1])
        bad = np.concatenate(features, -1)
        bad[1, 2] = np.nan
        with pytest.raises(E2EError, match=r'features\[9\] is NaN \(sample 1'):
            m.predict(images, bad)
        with pytest.raises(E2EError, match='E2E_ERR_INVALID_ARG'):
            m.set_loss_weights([1, 1])


def test_bad_spec_names_the_line():
    with pytest.raises(E2EError, match='line 3'):
        Model('image 8x8x3\nnormalise\nconv 4 9x9\nflatten\ndense 2\n')
    with pytest.raises(E2EError, match="unknown model 'cnx'"):
        Model('cnx')


def test_closed_model_refuses_calls():
    m = Model(TINY)
    m.close()
    m.close()
    with pytest.raises(E2EError, match='closed|model is NULL'):
        m.spec


def test_checkpoint_round_trip_and_bad_files(tmp_path):
    with Model(TINY, threads=2) as m:
        images, features, targets = batch(m, 4)
        m.train_step(images, features, targets)
        m.save(tmp_path / 'm.e2e')
        with Model.load(tmp_path / 'm.e2e', threads=2) as loaded:
            np.testing.assert_array_equal(loaded.predict(images, features),
                                          m.predict(images, features))
            assert loaded.optimizer_steps == 1
    data = (tmp_path / 'm.e2e').read_bytes()
    (tmp_path / 'cut.e2e').write_bytes(data[:len(data) // 2])
    with pytest.raises(E2EError, match='truncated'):
        Model.load(tmp_path / 'cut.e2e')
    flipped = bytearray(data)
    flipped[len(data) - 50] ^= 0xFF
    (tmp_path / 'bad.e2e').write_bytes(bytes(flipped))
    with pytest.raises(E2EError, match='corrupt'):
        Model.load(tmp_path / 'bad.e2e')
    with pytest.raises(E2EError, match='E2E_ERR_IO'):
        Model.load(tmp_path / 'missing.e2e')
    with Model(TINY_LSTM) as other:
        with pytest.raises(E2EError, match='mismatched'):
            other.load_weights(tmp_path / 'm.e2e')


def test_same_seed_same_weights(tmp_path):
    def trained(seed, name):
        with Model(TINY, threads=2, seed=seed) as m:
            images, features, targets = batch(m, 4)
            for _ in range(3):
                m.train_step(images, features, targets)
            m.export_npz(tmp_path / name)
        return dict(np.load(tmp_path / name))

    a, b, c = trained(1, 'a.npz'), trained(1, 'b.npz'), trained(2, 'c.npz')
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert not all(np.array_equal(a[k], c[k]) for k in a)


def test_npz_round_trip_through_numpy(tmp_path):
    with Model(TINY, seed=1) as src, Model(TINY, seed=2) as dst:
        src.export_npz(tmp_path / 'w.npz')
        weights = dict(np.load(tmp_path / 'w.npz'))
        assert weights['conv1.weight'].shape == (4, 3, 3, 3)
        assert weights['dense1.weight'].shape == (8, 67)
        np.savez(tmp_path / 'again.npz', **{k: v.astype(np.float64) for k, v in weights.items()})
        dst.import_npz(tmp_path / 'again.npz')
        images, features, _ = batch(src, 3)
        expected = src.predict(images, features)
        np.testing.assert_array_equal(dst.predict(images, features), expected)
    with Model(TINY, seed=3) as packed:  # numpy.savez_compressed: deflated entries
        np.savez_compressed(tmp_path / 'packed.npz', **weights)
        packed.import_npz(tmp_path / 'packed.npz')
        np.testing.assert_array_equal(packed.predict(images, features), expected)
    with Model(TINY, seed=2) as dst:
        del weights['dense2.bias']
        np.savez(tmp_path / 'short.npz', **weights)
        with pytest.raises(E2EError, match="no 'dense2.bias'"):
            dst.import_npz(tmp_path / 'short.npz')


def torch_tiny(weights, lstm):
    """The tiny models in plain PyTorch, loaded from our .npz: the layout documented in NN.md."""
    torch = pytest.importorskip('torch')
    F = torch.nn.functional
    w = {k: torch.from_numpy(v) for k, v in weights.items()}

    def forward(images, features):
        x = torch.from_numpy(images).float()
        x = x.reshape((-1,) + x.shape[-3:])[:, 2:] / 255.0 - 0.5
        x = F.relu(F.conv2d(x.permute(0, 3, 1, 2), w['conv1.weight'], w['conv1.bias'], stride=2))
        if not lstm:
            x = F.relu(F.conv2d(x, w['conv2.weight'], w['conv2.bias']))
        f = x.permute(0, 2, 3, 1).flatten(1)
        z = torch.cat([f, torch.from_numpy(np.concatenate(features, -1)).reshape(f.shape[0], 7)], 1)
        if not lstm:
            z = F.relu(F.linear(z, w['dense1.weight'], w['dense1.bias']))
            return F.linear(z, w['dense2.weight'], w['dense2.bias'])
        z = F.linear(z, w['dense1.weight'], w['dense1.bias']).reshape(images.shape[0], 3, 8)
        net = torch.nn.LSTM(8, 5, batch_first=True)
        net.load_state_dict({'weight_ih_l0': w['lstm1.weight_ih'], 'weight_hh_l0': w['lstm1.weight_hh'],
                             'bias_ih_l0': w['lstm1.bias_ih'], 'bias_hh_l0': w['lstm1.bias_hh']})
        h = net(z)[0][:, -1]
        return F.linear(h, w['dense2.weight'], w['dense2.bias'])

    return forward


@pytest.mark.parametrize('spec,lstm', [(TINY, False), (TINY_LSTM, True)])
def test_pytorch_reproduces_exported_weights(tmp_path, spec, lstm):
    with Model(spec, seed=4) as m:
        images, features, targets = batch(m, 3)
        for _ in range(5):
            m.train_step(images, features, targets)
        m.export_npz(tmp_path / 'w.npz')
        forward = torch_tiny(dict(np.load(tmp_path / 'w.npz')), lstm)
        with __import__('torch').no_grad():
            theirs = forward(images, features).numpy()
        np.testing.assert_allclose(m.predict(images, features), theirs, rtol=1e-4, atol=1e-5)


def _cli(*args):
    import json
    import os
    import subprocess
    import sys
    root = os.path.join(os.path.dirname(__file__), '..')
    env = dict(os.environ, PYTHONPATH=os.path.join(root, 'python'))
    r = subprocess.run([sys.executable, '-m', 'e2edrive'] + list(args), env=env,
                       capture_output=True, text=True)
    return r.returncode, (json.loads(r.stdout) if r.returncode == 0 else None), r.stderr


def test_cli_bench_reports_the_contract_keys():
    rc, out, err = _cli('bench', 'train', '--model', 'cnn', '--batch', '2', '--rounds', '1',
                        '--seconds', '0.01', '--vs-torch', '--torch-peer', '/nonexistent/python',
                        '--json')
    assert rc == 0, err
    assert set(out) == {'samples_per_s', 'torch_samples_per_s', 'speedup', 'torch_version',
                        'torch2_skipped', 'threads', 'cpu', 'isa'}
    assert out['samples_per_s'] > 0 and out['speedup'] > 0
    assert 'install-torch-peer' in out['torch2_skipped'] and 'skipped' in err
    assert out['isa'] in ('avx512', 'avx2', 'portable')
    rc, out, err = _cli('bench', 'train', '--model', 'cnn', '--batch', '2', '--rounds', '1',
                        '--seconds', '0.01', '--profile', '--clock-ghz', '2.0', '--json')
    assert rc == 0, err
    p = out['profile']
    assert [l['layer'] for l in p['layers']][:2] == ['crop1', 'conv1']
    assert p['clock_ghz'] == 2.0 and p['peak_gflops_per_s'] > 0 and 0 < p['peak_share']
    assert abs(sum(l['mflop_per_step'] for l in p['layers']) / 1e3 - p['gflop_per_step']) < 1e-9
    rc, out, err = _cli('bench', 'infer', '--model', 'cnn_lstm', '--rounds', '1', '--seconds',
                        '0.01', '--json')
    assert rc == 0, err
    assert set(out) == {'latency_ms', 'threads', 'cpu', 'isa'} and out['latency_ms'] > 0
    rc, out, err = _cli('bench', 'train', '--model', 'cnn_lstm', '--shared-frames', '--batch',
                        '8', '--rounds', '1', '--seconds', '0.01', '--json')
    assert rc == 0, err
    assert set(out) == {'samples_per_s', 'threads', 'cpu', 'isa'} and out['samples_per_s'] > 0


def test_cli_bench_times_a_pytorch_peer_in_its_own_process():
    # This Python's PyTorch as the peer: the protocol is the same for a PyTorch in a virtualenv.
    rc, out, err = _cli('bench', 'infer', '--model', 'cnn', '--rounds', '2', '--seconds', '0.01',
                        '--vs-torch', '--torch-peer', sys.executable, '--json')
    assert rc == 0, err
    assert out['torch2_latency_ms'] > 0 and out['speedup_torch2'] > 0
    assert out['torch2_version'] == out['torch_version']


def test_cli_bench_refuses_bad_arguments():
    rc, _, err = _cli('bench', 'train', '--batch', '0', '--json')
    assert rc == 2 and '--batch' in err
    rc, _, err = _cli('bench', 'train', '--model', 'resnet')
    assert rc == 2 and 'invalid choice' in err
