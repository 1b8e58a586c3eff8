"""Env and VecEnv with cameras: dict observations of uint8 images (views of buffers the Env owns)
plus the measurement vector, Dict spaces, the chase-camera render(), determinism, VecEnv's
per-world frames and auto-reset final observations, and Gymnasium's checker on the camera Env.
Small images, town2 and few vehicles keep llvmpipe quick."""
import os
import subprocess

import numpy as np
import pytest

from e2edrive.env import OBS_SIZE, Env
from e2edrive.spaces import Box, Dict
from e2edrive.vec_env import VecEnv

SMALL = dict(town='town2', vehicles=3, camera_width=64, camera_height=40)
KEYS = {'left', 'center', 'right', 'measurements'}


def test_observation_dict_shapes_and_space():
    with Env(cameras=True, **SMALL) as env:
        obs, info = env.reset(seed=4)
        assert set(obs) == KEYS and env.cameras == 3
        for name in ('left', 'center', 'right'):
            assert obs[name].shape == (40, 64, 3) and obs[name].dtype == np.uint8
        assert obs['measurements'].shape == (OBS_SIZE,)
        assert obs['measurements'].dtype == np.float32
        space = env.observation_space
        assert isinstance(space, Dict) and set(space.keys()) == KEYS
        assert space['center'].shape == (40, 64, 3) and space['center'].dtype == np.uint8
        assert space.contains(obs) and space.contains(space.sample())
        assert not np.array_equal(obs['left'], obs['right'])  # 2 m apart
        first = obs['center'].copy()
        obs2, reward, terminated, truncated, info = env.step([0.0, 0.5, 0.0])
        assert obs2['center'] is obs['center'] or np.shares_memory(obs2['center'], obs['center'])
        assert obs2['center'].shape == first.shape


def test_one_camera_is_center_only():
    with Env(cameras=1, **SMALL) as env:
        obs, _ = env.reset(seed=1)
        assert set(obs) == {'center', 'measurements'}


def test_same_seed_same_images():
    frames = []
    for _ in range(2):
        with Env(cameras=True, **SMALL) as env:
            env.reset(seed=9)
            for _ in range(3):
                obs, *_ = env.step_expert()
            frames.append({k: v.copy() for k, v in obs.items()})
    for k in KEYS:
        assert np.array_equal(frames[0][k], frames[1][k]), k


def test_render_is_the_chase_camera_and_top_down_without_cameras():
    with Env(cameras=True, render_mode='rgb_array', render_size=(96, 54), **SMALL) as env:
        env.reset(seed=2)
        picture = env.render()
        assert picture.shape == (54, 96, 3) and picture.dtype == np.uint8 and picture.std() > 5
    with Env(town='town2', vehicles=3, render_mode='rgb_array') as env:
        obs, _ = env.reset(seed=2)
        assert isinstance(obs, np.ndarray) and obs.shape == (OBS_SIZE,)
        assert isinstance(env.observation_space, Box)
        h, w, _ = env.render().shape
        assert (h, w) == env.world.topdown_size(2.0)


def test_reset_options_cannot_change_the_layout():
    with Env(cameras=True, **SMALL) as env:
        with pytest.raises(ValueError, match='camera layout'):
            env.reset(options={'camera_width': 32})
        obs, _ = env.reset(options={'weather': 'ClearSunset'})
        assert obs['center'].shape == (40, 64, 3)


def test_bad_cameras_argument():
    with pytest.raises(ValueError, match='cameras must be'):
        Env(cameras=2, **SMALL)


def test_vecenv_frames_match_single_envs_and_auto_reset():
    n = 2
    kw = dict(SMALL, time_limit_s=0.2)  # four steps: an episode ends inside the test
    with VecEnv(n, cameras=True, threads=2, **kw) as venv:
        obs, _ = venv.reset(seed=20)
        assert set(obs) == KEYS
        assert obs['left'].shape == (n, 40, 64, 3) and obs['measurements'].shape == (n, OBS_SIZE)
        assert venv.observation_space['left'].shape == (n, 40, 64, 3)
        assert venv.single_observation_space['left'].shape == (40, 64, 3)
        for i in range(n):
            with Env(cameras=True, **kw) as env:
                single, _ = env.reset(seed=20 + i)
                assert np.array_equal(single['center'], obs['center'][i])
        ended = np.zeros(n, dtype=bool)
        for _ in range(6):
            obs, rewards, terminated, truncated, infos = venv.step_expert()
            if infos['_final_observation'].any():
                ended |= infos['_final_observation']
                final = infos['final_observation']
                assert set(final) == KEYS and final['center'].shape == (n, 40, 64, 3)
                i = int(np.argmax(infos['_final_observation']))
                assert final['center'][i].std() > 5
        assert ended.all()


def test_gymnasium_dict_space_and_check_env():
    from test_gymnasium_check import _gymnasium_venv
    py = _gymnasium_venv()
    code = '''
import numpy as np
from gymnasium import spaces
from gymnasium.utils.env_checker import check_env
from e2edrive.gym_compat import make_gymnasium_env
env = make_gymnasium_env(town='town2', vehicles=2, cameras=True, camera_width=48,
                         camera_height=30, time_limit_s=2.0, render_mode='rgb_array',
                         render_size=(64, 36))
assert isinstance(env.observation_space, spaces.Dict)
assert env.observation_space['left'].dtype == np.uint8
check_env(env)
env.close()
print('CHECKED')
'''
    root = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
    env = dict(os.environ, PYTHONPATH=os.path.join(root, 'python'))
    r = subprocess.run([py, '-c', code], env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and 'CHECKED' in r.stdout, r.stdout + r.stderr
