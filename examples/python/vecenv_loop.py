"""A Gymnasium-style loop over e2edrive.VecEnv: N worlds stepped together in one native call.

A proportional controller stands for a user's policy: it keeps every world's car on its lane from
the measurement observation (lane offset and heading) at about 20 km/h, and so leaves the route
where it turns at a junction (it reads no command); episodes that end are reset automatically in
the same call (infos['_final_observation'] marks them). Prints the steps per second and the
episodes ended.

    /usr/bin/python3 examples/python/vecenv_loop.py [ENVS] [STEPS]
"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
import numpy as np  # noqa: E402

from e2edrive import VecEnv  # noqa: E402
from e2edrive.env import OBS_NAMES  # noqa: E402

OFFSET, HEADING_SIN, SPEED = (OBS_NAMES.index(n) for n in ('lane_offset', 'heading_sin', 'speed'))


def policy(obs):
    """Steer back to the lane centre (the offset and heading are + to the left, steer + turns
    right), hold about 20 km/h (speed is km/h / 100)."""
    steer = np.clip(0.5 * obs[:, OFFSET] + 1.5 * obs[:, HEADING_SIN], -1, 1)
    throttle = np.where(obs[:, SPEED] < 0.2, 0.5, 0.0)
    return np.stack([steer, throttle, np.zeros_like(steer)], axis=1)


def main(envs=4, steps=400):
    with VecEnv(envs, town='town2', vehicles=5, time_limit_s=10.0) as venv:
        obs, _ = venv.reset(seed=0)
        ended, returns = 0, np.zeros(envs)
        start = time.monotonic()
        for _ in range(steps):
            obs, rewards, terminated, truncated, infos = venv.step(policy(obs))
            returns += rewards
            ended += int(infos['_final_observation'].sum())
        rate = envs * steps / (time.monotonic() - start)
    print('%d envs x %d steps: %.0f env-steps/s, %d episodes ended, mean return %.1f'
          % (envs, steps, rate, ended, returns.mean()))


if __name__ == '__main__':
    main(*(int(a) for a in sys.argv[1:3]))
