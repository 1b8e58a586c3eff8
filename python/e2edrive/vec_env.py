"""VecEnv: n worlds stepped together in native threads by one e2e_world_step_many call.

    venv = VecEnv(8, town='town2', vehicles=10, threads=0)
    obs, infos = venv.reset(seed=0)           # obs: (n, OBS_SIZE) float32
    obs, rewards, terminated, truncated, infos = venv.step(actions)   # actions: (n, 3)

Auto-reset (same step): a world whose episode ends in a step is reset at once, inside the same
native call, with its parameters and the next seed (e2edrive.world.next_seed of its last seed);
the returned obs row is the new episode's first observation, terminated/truncated tell how the
old one ended, infos['final_observation'][i] holds its last observation and
infos['_final_observation'][i] is True for those rows. reset(seed=s) seeds world i with s + i.
The returned arrays are the VecEnv's own buffers (zero-copy), overwritten by the next call.

VecEnv(n, cameras=True) renders every world's cameras in the same native call, each world's
renderer on its own thread: obs is then {'left', 'center', 'right'} of (n, H, W, 3) uint8 plus
'measurements' (n, OBS_SIZE), and infos['final_observation'] a dict of the same form.
"""
import ctypes as C

import numpy as np

from . import _capi, camera_obs
from .env import ACTION_HIGH, ACTION_LOW, OBS_SIZE, observation_bounds
from .errors import check
from .spaces import Box
from .world import World, make_params

# e2e_control_t as a numpy record, so that a whole batch of actions is one vectorised copy.
CONTROL_DTYPE = np.dtype([('steer', '<f8'), ('throttle', '<f8'), ('brake', '<f8'),
                          ('reverse', '<i4'), ('hand_brake', '<i4')], align=True)
assert CONTROL_DTYPE.itemsize == C.sizeof(_capi.Control)


class VecEnv:
    def __init__(self, n, town='town2', seed=0, threads=0, cameras=False, **world_params):
        if int(n) < 1:
            raise ValueError('n must be at least 1, got %r' % (n,))
        self.num_envs = int(n)
        self._threads = int(threads)
        count = camera_obs.camera_count(cameras)
        self._kwargs = dict(world_params, town=town)
        if count:
            self._kwargs['cameras'] = count
        make_params(**self._kwargs)
        self._seed = int(seed)
        self._worlds = [World() for _ in range(self.num_envs)]
        self._ptrs = (C.c_void_p * self.num_envs)()
        for i, w in enumerate(self._worlds):
            self._ptrs[i] = w._ptr.value
        low, high = observation_bounds()
        self.single_observation_space = Box(low, high, dtype=np.float32)
        self.single_action_space = Box(ACTION_LOW, ACTION_HIGH, dtype=np.float32)
        self.observation_space = Box(np.tile(low, (n, 1)), np.tile(high, (n, 1)))
        self.action_space = Box(np.tile(ACTION_LOW, (n, 1)), np.tile(ACTION_HIGH, (n, 1)))
        self._obs = np.zeros((n, OBS_SIZE), dtype=np.float32)
        self._final = np.zeros((n, OBS_SIZE), dtype=np.float32)
        self._rewards = np.zeros(n, dtype=np.float64)
        self._term = np.zeros(n, dtype=np.uint8)
        self._trunc = np.zeros(n, dtype=np.uint8)
        self._ended = np.zeros(n, dtype=np.uint8)
        self._controls = np.zeros(n, dtype=CONTROL_DTYPE)
        p = _capi.StepManyParams()
        p.struct_size = C.sizeof(_capi.StepManyParams)
        check(self._worlds[0]._lib.e2e_step_many_default_params(C.byref(p)))
        p.threads = self._threads
        p.auto_reset = 1
        ptr = lambda a, t: a.ctypes.data_as(C.POINTER(t))  # noqa: E731
        p.observations = ptr(self._obs, C.c_float)
        p.final_observations = ptr(self._final, C.c_float)
        p.rewards = ptr(self._rewards, C.c_double)
        p.terminated = ptr(self._term, C.c_uint8)
        p.truncated = ptr(self._trunc, C.c_uint8)
        p.ended = ptr(self._ended, C.c_uint8)
        self._images = None
        if count:
            shape = camera_obs.frame_shape(count, self._kwargs)
            self._images = np.zeros((self.num_envs,) + shape, dtype=np.uint8)
            self._final_images = np.zeros_like(self._images)
            p.images = ptr(self._images, C.c_uint8)
            p.final_images = ptr(self._final_images, C.c_uint8)
            p.image_bytes = self._images[0].nbytes
            self.single_observation_space = camera_obs.observation_space(
                count, shape[1], shape[2], self.single_observation_space)
            self.observation_space = camera_obs.batched_space(self.single_observation_space, n)
            self._camera_obs = camera_obs.observation(self._images, self._obs, batched=True)
            self._final_obs = camera_obs.observation(self._final_images, self._final,
                                                     batched=True)
        self._params = p
        self._closed = False

    def reset(self, seed=None, options=None):
        """Resets every world (world i with seed + i). Returns (obs, infos)."""
        self._require_open()
        if seed is not None:
            self._seed = int(seed)
        kwargs = dict(self._kwargs)
        if options:
            camera_obs.check_options(options)
            kwargs.update(options)
        fp = C.POINTER(C.c_float)
        for i, w in enumerate(self._worlds):
            w.reset(seed=self._seed + i, **kwargs)
            check(w._lib.e2e_world_observation(w, self._obs[i].ctypes.data_as(fp), OBS_SIZE, None))
            if self._images is not None:
                camera_obs.check_layout(w, self._images[i])
                w.render_begin()
        if self._images is not None:
            for i, w in enumerate(self._worlds):
                w.render_finish(self._images[i])
        return self._observation(), {'seed': [self._seed + i for i in range(self.num_envs)]}

    def _observation(self):
        return self._obs if self._images is None else self._camera_obs

    def step(self, actions):
        """actions: (n, 3) of [steer, throttle, brake]; NaN is E2EError naming the world and
        field, out-of-range values are clamped."""
        self._require_open()
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.num_envs, 3):
            raise ValueError('actions must have shape (%d, 3), got %s' % (self.num_envs, a.shape))
        c = self._controls
        c['steer'], c['throttle'], c['brake'] = a[:, 0], a[:, 1], a[:, 2]
        return self._step(c.ctypes.data)

    def step_expert(self):
        """Every world one step with the expert driving."""
        self._require_open()
        return self._step(None)

    def _step(self, controls):
        lib = self._worlds[0]._lib
        check(lib.e2e_world_step_many(self._ptrs, controls, self.num_envs, C.byref(self._params)))
        ended = self._ended.astype(bool)
        final = self._final if self._images is None else self._final_obs
        infos = {'final_observation': final, '_final_observation': ended}
        return (self._observation(), self._rewards, self._term.astype(bool),
                self._trunc.astype(bool), infos)

    @property
    def worlds(self):
        return list(self._worlds)

    def _require_open(self):
        if self._closed:
            raise ValueError('the VecEnv is closed')

    def close(self):
        """Releases every world; safe to call twice."""
        self._closed = True
        for w in self._worlds:
            w.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
