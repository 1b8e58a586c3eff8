"""VecEnv: n worlds in one native call, same-step auto-reset, equality with single Envs."""
import numpy as np
import pytest

from e2edrive import E2EError, Env, VecEnv
from e2edrive.env import OBS_SIZE

KW = dict(town='town2', vehicles=3, time_limit_s=1.0)  # 20 steps per episode


def test_shapes_and_auto_reset():
    with VecEnv(3, threads=2, **KW) as v:
        obs, info = v.reset(seed=10)
        assert obs.shape == (3, OBS_SIZE) and obs.dtype == np.float32
        assert info['seed'] == [10, 11, 12]
        for step in range(1, 21):
            obs, rew, term, trunc, info = v.step(np.tile([0.0, 0.5, 0.0], (3, 1)))
            assert rew.shape == (3,) and term.dtype == bool
            ended = info['_final_observation']
            assert ended.all() == (step == 20) and ended.any() == (step == 20)
        assert trunc.all() and not term.any()
        # The rows are the new episodes' first observations; the last ones are in the info.
        assert np.all(obs[:, 0] == 0.0)
        assert np.all(info['final_observation'][:, 0] > 0.0)
        for w in v.worlds:
            assert w.measurements()['step'] == 0


def test_matches_single_envs_with_the_same_seeds():
    actions = [np.array([[0.05 * k, 0.7, 0.0], [-0.05 * k, 0.4, 0.1]]) for k in range(15)]
    with VecEnv(2, threads=2, **KW) as v:
        v.reset(seed=3)
        batched = [v.step(a)[0].copy() for a in actions]
    for i in range(2):
        with Env(**KW) as e:
            e.reset(seed=3 + i)
            single = [e.step(a[i])[0].copy() for a in actions]
        assert np.array_equal(np.array(single), np.array([b[i] for b in batched]))


def test_expert_steps_and_errors():
    with VecEnv(2, threads=0, **KW) as v:
        v.reset(seed=0)
        obs, rew, *_ = v.step_expert()
        assert rew.shape == (2,)
        with pytest.raises(E2EError, match=r'worlds\[1\]: control.brake'):
            v.step(np.array([[0, 0, 0], [0, 0, np.nan]]))
        with pytest.raises(ValueError, match='shape'):
            v.step(np.zeros((3, 3)))
    v.close()
    with pytest.raises(ValueError, match='closed'):
        v.step_expert()


def test_cli_bench_vecenv_beside_a_busy_process():
    import json
    import os
    import subprocess
    import sys
    root = os.path.join(os.path.dirname(__file__), '..')
    env = dict(os.environ, PYTHONPATH=os.path.join(root, 'python'))
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'bench', 'vecenv', '--envs', '2',
                        '--town', 'town2', '--vehicles', '2', '--seconds', '0.05', '--rounds', '1',
                        '--load', '1', '--json'], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert {'vecenv_steps_per_s', 'single_steps_per_s', 'speedup', 'envs', 'load'} <= set(out)
    assert out['load'] == 1 and out['envs'] == 2 and out['vecenv_steps_per_s'] > 0
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'bench', 'sim', '--load', '-1'],
                       env=env, capture_output=True, text=True)
    assert r.returncode == 2 and '--load' in r.stderr
