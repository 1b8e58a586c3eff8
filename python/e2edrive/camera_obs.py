"""Camera observations shared by Env and VecEnv: the camera count from the `cameras` argument,
the observation space of a camera Env ({'left', 'center', 'right'} images plus 'measurements'),
and dict views of the frame buffers."""
import numpy as np

from .spaces import Box, Dict
from .world import CAMERA_NAMES

# Keyword arguments that fix the frame layout: they may not change in reset(options=...).
LAYOUT_KEYS = ('cameras', 'camera_width', 'camera_height')
DEFAULT_SIZE = (180, 300)  # height, width: the paper's cameras


def camera_count(cameras):
    """False/None/0: no cameras; True or 3: left, centre and right; 1: the centre one."""
    if cameras is None or cameras is False:
        return 0
    if cameras is True:
        return 3
    if cameras in (0, 1, 3):
        return int(cameras)
    raise ValueError('cameras must be True, False, 1 or 3, got %r' % (cameras,))


def frame_shape(count, world_params):
    """(count, height, width, 3) of a frame with these world keyword arguments."""
    h = int(world_params.get('camera_height') or DEFAULT_SIZE[0])
    w = int(world_params.get('camera_width') or DEFAULT_SIZE[1])
    return count, h, w, 3


def observation_space(count, height, width, measurements_space):
    spaces = {name: Box(np.zeros((height, width, 3), np.uint8),
                        np.full((height, width, 3), 255, np.uint8), dtype=np.uint8)
              for name in CAMERA_NAMES[count]}
    spaces['measurements'] = measurements_space
    return Dict(spaces)


def batched_space(space, n):
    """The Dict space of n stacked observations of `space`."""
    tile = lambda a: np.broadcast_to(a, (n,) + a.shape)  # noqa: E731
    return Dict({name: Box(tile(s.low), tile(s.high), dtype=s.dtype)
                 for name, s in space.items()})


def observation(frames, measurements, batched=False):
    """{'left', 'center', 'right', 'measurements'} as views (no copy) of `frames`, (count, H, W, 3)
    or with batched (n, count, H, W, 3), and of the measurement vector."""
    count = frames.shape[1 if batched else 0]
    obs = {name: frames[:, k] if batched else frames[k]
           for k, name in enumerate(CAMERA_NAMES[count])}
    obs['measurements'] = measurements
    return obs


def check_layout(world, frames):
    """After a reset: the engine's frame layout must be the buffer's (count, height, width)."""
    layout = world.camera_layout()
    if layout != frames.shape[:3]:
        raise RuntimeError('the world renders %s frames, the buffer holds %s' %
                           (layout, frames.shape[:3]))


def check_options(options):
    bad = [k for k in LAYOUT_KEYS if k in (options or {})]
    if bad:
        raise ValueError('reset options may not change the camera layout (%s); make a new Env'
                         % ', '.join(bad))
