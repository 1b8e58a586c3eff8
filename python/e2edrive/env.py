"""Env: one world as a Gymnasium-style environment on measurement observations (docs/WORLD.md),
without depending on Gymnasium (e2edrive.gym_compat.make_gymnasium_env gives a gymnasium.Env).

    env = Env(town='town2', vehicles=15)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step([steer, throttle, brake])

Observations are float32 vectors of OBS_SIZE entries (OBS_NAMES), returned as the Env's own buffer
(zero-copy): the array is overwritten by the next step or reset, so copy() what you keep. The
action is [steer, throttle, brake]; NaN is E2EError naming the field, finite values outside the
action space are clamped. reward = route progress in metres in the step minus a penalty per new
infraction (minor 1, moderate 10, severe 25, catastrophic 50 by default). terminated: the route is
completed or a route-ending failure happened (off route, stuck, collision with end_on_collision);
truncated: the time limit.

With cameras (Env(..., cameras=True), docs/RENDER.md) observations are a dict {'left', 'center',
'right', 'measurements'}: H x W x 3 uint8 images of the cameras on the ego (views of one buffer
the Env owns, overwritten by the next step or reset, like the vector) and the vector above;
cameras=1 gives 'center' alone. camera_width, camera_height (300 x 180) and camera_fov_deg (90)
set the cameras. render() then gives a chase-camera picture (render_size, W x H) instead of the
top-down one.
"""
import ctypes as C

import numpy as np

from . import _capi, camera_obs
from .errors import check
from .spaces import Box
from .world import World, make_params, next_seed

OBS_SIZE = _capi.OBS_SIZE
# Entry names of the observation vector, in order (E2E_OBS_* in e2e_world.h).
OBS_NAMES = (
    'speed', 'speed_limit', 'light_none', 'light_green', 'light_yellow', 'light_red',
    'light_distance', 'cmd_follow_lane', 'cmd_left', 'cmd_right', 'cmd_straight',
    'junction_distance', 'lane_offset', 'heading_sin', 'heading_cos', 'route_lateral',
    'route_progress', 'on_lane', 'in_junction', 'yaw_rate', 'steer', 'throttle', 'brake',
    'lead_distance', 'lead_closing',
)
ACTION_LOW = np.array([-1.0, 0.0, 0.0], dtype=np.float32)
ACTION_HIGH = np.array([1.0, 1.0, 1.0], dtype=np.float32)


def observation_bounds():
    """(low, high) float32 arrays of the observation vector, from the engine."""
    from ._lib import load
    low = np.zeros(OBS_SIZE, dtype=np.float32)
    high = np.zeros(OBS_SIZE, dtype=np.float32)
    fp = C.POINTER(C.c_float)
    check(load().e2e_world_observation_bounds(low.ctypes.data_as(fp), high.ctypes.data_as(fp), OBS_SIZE,
                                        None))
    return low, high


def _action(action):
    a = np.asarray(action, dtype=np.float64).reshape(-1)
    if a.size != 3:
        raise ValueError('action must be [steer, throttle, brake], got %d values' % a.size)
    return a


class Env:
    """One world as an environment. Keyword arguments are the world's episode parameters (town,
    weather, route, vehicles, recovery, time_limit_s, end_on_collision, noise...); `seed` is the
    first episode's seed when reset() gets none; later resets without a seed continue with
    e2edrive.world.next_seed of the last one. cameras: False (measurement vectors), True or 3
    (left, centre, right camera images too) or 1 (the centre camera). render_mode 'rgb_array':
    render() returns the top-down picture at render_pixels_per_m, or with cameras a chase-camera
    picture of render_size (width, height)."""
    metadata = {'render_modes': ['rgb_array'], 'render_fps': 20}

    def __init__(self, town='town2', seed=0, render_mode=None, render_pixels_per_m=2.0,
                 cameras=False, render_size=(640, 360), **world_params):
        if render_mode not in (None, 'rgb_array'):
            raise ValueError("render_mode must be None or 'rgb_array', got %r" % (render_mode,))
        self.render_mode = render_mode
        self._render_ppm = float(render_pixels_per_m)
        count = camera_obs.camera_count(cameras)
        self._kwargs = dict(world_params, town=town)
        if count:
            self._kwargs['cameras'] = count
        make_params(**self._kwargs)  # bad keywords fail here, not at the first reset
        self._next_seed = int(seed)
        self._world = World()
        low, high = observation_bounds()
        self.observation_space = Box(low, high, dtype=np.float32)
        self.action_space = Box(ACTION_LOW, ACTION_HIGH, dtype=np.float32)
        self._obs = np.zeros(OBS_SIZE, dtype=np.float32)
        self._obs_ptr = self._obs.ctypes.data_as(C.POINTER(C.c_float))
        self._images = None
        if count:
            shape = camera_obs.frame_shape(count, self._kwargs)
            self._images = np.zeros(shape, dtype=np.uint8)
            self._camera_obs = camera_obs.observation(self._images, self._obs)
            self.observation_space = camera_obs.observation_space(count, shape[1], shape[2],
                                                                  self.observation_space)
        self._render_size = (int(render_size[0]), int(render_size[1]))
        self._frame = None
        self._events = 0
        self.seed_in_use = None

    @property
    def world(self):
        """The underlying World (measurements(), counters(), score(), events(), ...)."""
        return self._world

    @property
    def unwrapped(self):
        return self

    @property
    def cameras(self):
        """How many cameras the observations carry (0, 1 or 3)."""
        return 0 if self._images is None else self._images.shape[0]

    def _observe(self):
        check(self._world._lib.e2e_world_observation(self._world, self._obs_ptr, OBS_SIZE, None))
        if self._images is None:
            return self._obs
        self._world.render_begin()
        self._world.render_finish(self._images)
        return self._camera_obs

    def reset(self, seed=None, options=None):
        """Starts an episode. options: world parameters for this episode only (e.g. {'town':
        'town1', 'weather': 'CloudyNoon'}). Returns (observation, info)."""
        episode_seed = self._next_seed if seed is None else int(seed)
        kwargs = dict(self._kwargs)
        if options:
            camera_obs.check_options(options)
            kwargs.update(options)
        self._world.reset(seed=episode_seed, **kwargs)
        if self._images is not None:
            camera_obs.check_layout(self._world, self._images)
        self.seed_in_use = episode_seed
        self._next_seed = next_seed(episode_seed)
        self._events = 0
        s = self._world.status_struct()
        return self._observe(), {'seed': episode_seed, 'time_limit_s': s.time_limit_s}

    def step(self, action):
        a = _action(action)
        self._world.step(a[0], a[1], a[2])
        return self._after_step()

    def step_expert(self):
        """A step with the expert driving; info['expert_action'] is its clean command."""
        label, noisy = self._world.step_expert()
        out = self._after_step()
        out[4]['expert_action'] = label
        out[4]['noisy'] = noisy
        return out

    def expert_label(self):
        """The expert's clean command (steer, throttle, brake) for the state the car is in now,
        whoever drove there, without stepping (World.expert_label): DAgger's labels."""
        return self._world.expert_label()[0]

    def _after_step(self):
        obs = self._observe()
        s = self._world.status_struct()
        info = {'status': self._world._lib.e2e_episode_status_name(s.status).decode(),
                'route_completion': float(self._obs[OBS_NAMES.index('route_progress')])}
        if s.events > self._events:
            info['infractions'] = [e['kind'] for e in self._world.events(self._events)]
            self._events = s.events
        return obs, float(s.reward), bool(s.terminated), bool(s.truncated), info

    def render(self):
        """A top-down RGB picture (H x W x 3 uint8) of the town, the route, the vehicles and the
        lights, or with cameras a chase-camera picture of render_size; the Env's own buffer,
        overwritten by the next render()."""
        if self._images is not None:
            w, h = self._render_size
            if self._frame is None:
                self._frame = np.zeros((h, w, 3), dtype=np.uint8)
            self._world.render_chase(self._frame)
            return self._frame
        h, w = self._world.topdown_size(self._render_ppm)
        if self._frame is None or self._frame.shape != (h, w, 3):
            self._frame = np.zeros((h, w, 3), dtype=np.uint8)
        ptr = self._frame.ctypes.data_as(C.POINTER(C.c_uint8))
        self._world.draw_topdown((ptr, self._frame.nbytes), self._render_ppm)
        return self._frame

    def close(self):
        """Releases the world; safe to call twice. Other calls afterwards raise E2EError."""
        self._world.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
