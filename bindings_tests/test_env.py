"""Env semantics: shapes, dtypes, zero-copy observations, determinism, errors, clamping, render."""
import numpy as np
import pytest

from e2edrive import E2EError, Env
from e2edrive.env import OBS_NAMES, OBS_SIZE

KW = dict(town='town2', vehicles=4, time_limit_s=3.0)


@pytest.fixture
def env():
    with Env(**KW) as e:
        yield e


def rollout(env, seed, steps=30):
    obs, _ = env.reset(seed=seed)
    seq = [obs.copy()]
    for i in range(steps):
        obs, *_ = env.step([0.1 * np.sin(i / 5), 0.6, 0.0])
        seq.append(obs.copy())
    return np.array(seq)


def test_reset_and_step_shapes_dtypes(env):
    assert len(OBS_NAMES) == OBS_SIZE
    assert env.observation_space.shape == (OBS_SIZE,) and env.action_space.shape == (3,)
    obs, info = env.reset(seed=1)
    assert obs.dtype == np.float32 and obs.shape == (OBS_SIZE,)
    assert obs in env.observation_space and info['seed'] == 1
    obs2, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert obs2 is obs  # zero-copy: the Env's own buffer
    assert isinstance(reward, float) and isinstance(terminated, bool)
    assert isinstance(truncated, bool) and info['status'] == 'running'
    assert obs in env.observation_space


def test_episode_truncates_on_time_limit(env):
    env.reset(seed=2)
    total, steps = 0.0, 0
    while True:
        _, r, term, trunc, info = env.step_expert()
        total += r
        steps += 1
        if term or trunc:
            break
    assert trunc and not term and steps == 60 and info['status'] == 'time_limit'
    assert total > 5.0  # metres of progress
    with pytest.raises(E2EError, match='episode is over'):
        env.step([0, 0, 0])


def test_same_seed_same_sequence_other_seed_differs():
    # A recovery start drawn from the seed makes the ego's own observations depend on it.
    kw = dict(KW, recovery='random')
    with Env(**kw) as env, Env(**kw) as other:
        a = rollout(env, 11)
        assert np.array_equal(a, rollout(env, 11))
        assert np.array_equal(a, rollout(other, 11))
        assert not np.array_equal(a, rollout(other, 12))
        hash_11 = (rollout(env, 11), env.world.state_hash())[1]
        assert hash_11 == (rollout(other, 11), other.world.state_hash())[1]


def test_reset_without_seed_continues_deterministically():
    with Env(seed=5, **KW) as a, Env(seed=5, **KW) as b:
        seeds_a = [a.reset()[1]['seed'] for _ in range(3)]
        seeds_b = [b.reset()[1]['seed'] for _ in range(3)]
    assert seeds_a == seeds_b and seeds_a[0] == 5 and len(set(seeds_a)) == 3


def test_nan_action_names_the_field_and_range_is_clamped(env):
    env.reset(seed=0)
    with pytest.raises(E2EError, match='control.steer'):
        env.step([np.nan, 0, 0])
    with pytest.raises(E2EError, match='control.throttle'):
        env.step([0, np.inf, 0])
    with pytest.raises(ValueError, match='steer, throttle, brake'):
        env.step([0, 1])
    obs, *_ = env.step([4.0, 3.0, -2.0])
    c = env.world.measurements()['control']
    assert (c['steer'], c['throttle'], c['brake']) == (1.0, 1.0, 0.0)
    i = OBS_NAMES.index('steer')
    assert obs[i] == 1.0 and obs[i + 1] == 1.0 and obs[i + 2] == 0.0


def test_options_and_render(env):
    obs, _ = env.reset(seed=0, options={'weather': 'CloudySunset', 'vehicles': 0})
    assert len(env.world.vehicles()) == 1
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.std() > 10  # a picture, not a blank


def test_closed_env_is_safe():
    e = Env(**KW)
    e.reset(seed=0)
    e.close()
    e.close()
    with pytest.raises(E2EError):
        e.step([0, 0, 0])
    with pytest.raises(E2EError):
        e.reset()


def test_bad_keyword_fails_at_construction():
    with pytest.raises(TypeError):
        Env(town='town2', colour='red')


def test_bench_soak_samples_memory_over_a_run():
    import json
    import os
    import subprocess
    import sys
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(__file__), '..', 'python'))
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'bench', 'soak', '--steps', '400',
                        '--observations', '20', '--samples', '4', '--town', 'town2',
                        '--vehicles', '2', '--json'], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    for part, steps, cameras in (('world', 400, 0), ('cameras', 20, 3)):
        p = out[part]
        assert p['steps'] == steps and p['cameras'] == cameras
        assert [s for s, _ in p['rss_mb']] == sorted(s for s, _ in p['rss_mb'])
        assert p['rss_mb'][0][0] == 0 and p['rss_mb'][-1][0] == steps
        assert all(mb > 10 for _, mb in p['rss_mb']) and p['rss_max_mb'] >= p['rss_mb'][-1][1]
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'bench', 'soak', '--steps', '0',
                        '--observations', '0'], env=env, capture_output=True, text=True)
    assert r.returncode == 2 and 'one above 0' in r.stderr
