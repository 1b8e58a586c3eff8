"""Cameras of a World over the C ABI, ./e2e render and ./e2e bench render: frame shapes, the same
state rendering the same frame, weathers and poses changing it, the documented errors (no EGL
device, no cameras, a bad weather on the command line) and the bench JSON. Small images and few
frames keep the software rasteriser quick."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from e2edrive.errors import E2EError
from e2edrive.world import World

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
SMALL = dict(town='town2', vehicles=3, cameras=3, camera_width=64, camera_height=40)


def cli(*args, **env_extra):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'), **env_extra)
    return subprocess.run([sys.executable, '-m', 'e2edrive'] + list(args), env=env,
                          capture_output=True, text=True, timeout=300)


def frame(world):
    count, h, w = world.camera_layout()
    out = np.zeros((count, h, w, 3), dtype=np.uint8)
    world.render_begin()
    world.render_finish(out)
    return out


@pytest.fixture(scope='module')
def world():
    with World() as w:
        w.reset(seed=5, **SMALL)
        yield w


def test_layout_and_frame(world):
    assert world.camera_layout() == (3, 40, 64)
    f = frame(world)
    assert f.shape == (3, 40, 64, 3) and f.dtype == np.uint8
    assert f.std() > 5  # a picture, not a blank
    assert 'EGL' in world.render_device()


def test_same_state_same_frame_and_overlap(world):
    world.reset(seed=5, **SMALL)
    a = frame(world)
    assert np.array_equal(a, frame(world))
    world.render_begin()
    world.step_expert()  # while the frame renders
    assert world.frames_in_flight() == 1
    b = np.zeros_like(a)
    world.render_finish(b)
    assert np.array_equal(a, b)


def test_weathers_differ(world):
    frames = []
    for weather in ('ClearNoon', 'CloudyNoon', 'ClearSunset', 'CloudySunset', 'HardRainNoon'):
        world.reset(seed=5, weather=weather, **SMALL)
        frames.append(frame(world))
    for i in range(len(frames)):
        for j in range(i):
            assert not np.array_equal(frames[i], frames[j])


def test_render_pose_and_chase(world):
    world.reset(seed=5, **SMALL)
    base = frame(world)
    m = world.measurements()
    world.set_render_pose((m['x'], m['y'], m['yaw'] + np.pi))
    assert not np.array_equal(base, frame(world))
    world.set_render_pose(None)
    assert np.array_equal(base, frame(world))
    chase = np.zeros((48, 80, 3), dtype=np.uint8)
    world.render_chase(chase)
    assert chase.std() > 5


def test_finish_without_begin_is_bad_state(world):
    world.reset(seed=5, **SMALL)
    with pytest.raises(E2EError) as e:
        world.render_finish(np.zeros((3, 40, 64, 3), dtype=np.uint8))
    assert e.value.status_name == 'E2E_ERR_BAD_STATE' and 'no frame in flight' in str(e.value)


def test_no_cameras_is_bad_state():
    with World() as w:
        w.reset(town='town2', vehicles=0)
        assert w.camera_layout() == (0, 0, 0)
        with pytest.raises(E2EError) as e:
            w.render_begin()
        assert e.value.status_name == 'E2E_ERR_BAD_STATE' and 'params.cameras' in str(e.value)


def test_missing_egl_device_is_render_error():
    with World() as w:
        with pytest.raises(E2EError) as e:
            w.reset(egl_device=999, **SMALL)
        assert e.value.status_name == 'E2E_ERR_RENDER' and 'EGL device 999' in str(e.value)


def test_env_var_picks_a_missing_device():
    code = ('from e2edrive.world import World\n'
            'w = World()\n'
            "w.reset(town='town2', vehicles=0, cameras=1, camera_width=32, camera_height=20)\n")
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'), E2E_EGL_DEVICE='998')
    r = subprocess.run([sys.executable, '-c', code], env=env, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode != 0
    assert 'E2E_ERR_RENDER' in r.stderr and 'E2E_EGL_DEVICE' in r.stderr


def test_cli_render_writes_four_pngs(tmp_path):
    r = cli('render', '--town', 'town2', '--weather', 'CloudySunset', '--seed', '2',
            '--vehicles', '4', '--steps', '5', '--width', '96', '--height', '60',
            '--chase-size', '128x72', '--out', str(tmp_path), '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    import cv2
    for name in ('left', 'center', 'right', 'chase'):
        path = tmp_path / (name + '.png')
        assert str(path) in out['files']
        image = cv2.imread(str(path))
        assert image.shape == ((72, 128, 3) if name == 'chase' else (60, 96, 3))


def test_cli_render_at_a_pose(tmp_path):
    r = cli('render', '--town', 'town2', '--weather', 'ClearNoon', '--at', '10,20,1.57',
            '--vehicles', '0', '--steps', '0', '--width', '48', '--height', '30',
            '--chase-size', '64x36', '--out', str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(tmp_path)) == ['center.png', 'chase.png', 'left.png', 'right.png']


@pytest.mark.parametrize('args', [('--weather', 'Sunny'), ('--at', '1,2'),
                                  ('--chase-size', 'big')])
def test_cli_render_bad_input_is_one_line(tmp_path, args):
    r = cli('render', '--town', 'town2', '--out', str(tmp_path), *args)
    assert r.returncode != 0
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith('e2e render: '), r.stderr


def test_bench_render_json_keys():
    r = cli('bench', 'render', '--town', 'town2', '--vehicles', '3', '--frames', '6', '--width',
            '64', '--height', '40', '--json')
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out) >= {'obs_per_s', 'frames', 'seconds', 'cameras', 'width', 'height',
                        'overlapped', 'device'}
    assert out['frames'] == 6 and out['cameras'] == 3 and out['obs_per_s'] > 0
