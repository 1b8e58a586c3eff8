"""Gymnasium adapter: make_gymnasium_env(**kw) returns a real gymnasium.Env (with
gymnasium.spaces.Box spaces) around e2edrive.Env, for tools that require one, such as
gymnasium.utils.env_checker.check_env. Gymnasium is imported only here and only when asked for.

Unlike Env, the adapter returns a copy of each observation: Gymnasium wrappers and checkers keep
observations across steps, which a zero-copy buffer would overwrite. With cameras=True the
observation space is a gymnasium.spaces.Dict of Boxes (uint8 images and the float vector)."""
import numpy as np

from .env import Env
from .spaces import Dict

_class = None


def gymnasium_env_class():
    """The gymnasium.Env subclass (built once; ImportError when Gymnasium is not installed)."""
    global _class
    if _class is not None:
        return _class
    import gymnasium
    from gymnasium import spaces

    def convert(space):
        if isinstance(space, Dict):
            return spaces.Dict({name: convert(s) for name, s in space.items()})
        return spaces.Box(space.low, space.high, dtype=space.dtype)

    def copy(obs):
        return {k: v.copy() for k, v in obs.items()} if isinstance(obs, dict) else obs.copy()

    class GymnasiumEnv(gymnasium.Env):
        metadata = dict(Env.metadata)

        def __init__(self, render_mode=None, **kwargs):
            self._env = Env(render_mode=render_mode, **kwargs)
            self.render_mode = render_mode
            o, a = self._env.observation_space, self._env.action_space
            self.observation_space = convert(o)
            self.action_space = spaces.Box(a.low, a.high, dtype=np.float32)

        @property
        def e2e_env(self):
            return self._env

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            obs, info = self._env.reset(seed=seed, options=options)
            return copy(obs), info

        def step(self, action):
            obs, reward, terminated, truncated, info = self._env.step(action)
            return copy(obs), reward, terminated, truncated, info

        def render(self):
            return self._env.render().copy()

        def close(self):
            self._env.close()

    _class = GymnasiumEnv
    return _class


def make_gymnasium_env(**kwargs):
    """A gymnasium.Env over e2edrive.Env(**kwargs)."""
    return gymnasium_env_class()(**kwargs)


ENV_ID = 'e2edrive/Drive-v0'


def register():
    """Registers ENV_ID with Gymnasium, so that gymnasium.make(ENV_ID, town=..., ...) works."""
    import gymnasium
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point=make_gymnasium_env)
    return ENV_ID
