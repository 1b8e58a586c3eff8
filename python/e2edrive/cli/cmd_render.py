"""./e2e render --town TOWN --weather W [--at X,Y,YAW | --seed S] [--vehicles V] --out DIR:
the camera images of one moment to PNG: left.png, center.png and right.png from the ego's three
cameras, and chase.png from behind and above it. The ego starts at the start of the town's default
route (or, with --seed, of a random route drawn from the seed); the traffic drives --steps steps
first so that cars are about. With --at the pictures show the ego standing at that pose (yaw in
radians, 0 = east) instead."""
import json
import os

import numpy as np

from ..world import World
from .cmd_map import parse_floats
from .usage import UsageError


def register(sub):
    p = sub.add_parser('render', help='camera images to PNG', description=__doc__)
    p.add_argument('--town', default='town2')
    p.add_argument('--weather', default='ClearNoon', help="a CARLA 0.8 name, e.g. 'CloudySunset'")
    where = p.add_mutually_exclusive_group()
    where.add_argument('--at', metavar='X,Y,YAW', help='show the ego at this pose')
    where.add_argument('--seed', type=int, default=None,
                       help='start of a random route drawn from this seed (and the traffic)')
    p.add_argument('--vehicles', type=int, default=-1, help='traffic (-1: the town default)')
    p.add_argument('--steps', type=int, default=20,
                   help='expert steps before the pictures (default 20, one second)')
    p.add_argument('--width', type=int, default=300)
    p.add_argument('--height', type=int, default=180)
    p.add_argument('--chase-size', default='640x360', metavar='WxH')
    p.add_argument('--out', required=True, metavar='DIR')
    p.add_argument('--json', action='store_true', help='print what was written as JSON')
    p.set_defaults(func=run)


def _chase_size(text):
    try:
        w, h = (int(v) for v in text.lower().split('x'))
    except ValueError:
        raise UsageError('--chase-size must be WIDTHxHEIGHT, e.g. 640x360, got %r' % text)
    return w, h


def write_png(path, rgb):
    import cv2
    if not cv2.imwrite(path, np.ascontiguousarray(rgb[..., ::-1])):
        raise OSError('could not write %s' % path)


def run(args):
    if args.steps < 0:
        raise UsageError('--steps must be 0 or more, got %d' % args.steps)
    if args.vehicles < -1:
        raise UsageError('--vehicles must be -1 (town default) or more, got %d' % args.vehicles)
    pose = parse_floats(args.at, '--at', (3,)) if args.at else None
    chase_w, chase_h = _chase_size(args.chase_size)
    os.makedirs(args.out, exist_ok=True)
    with World() as w:
        w.reset(town=args.town, weather=args.weather, vehicles=args.vehicles,
                seed=args.seed or 0, route='random' if args.seed is not None else 'default',
                cameras=3, camera_width=args.width, camera_height=args.height)
        for _ in range(args.steps):
            if w.done:
                break
            w.step_expert()
        w.set_render_pose(pose)
        count, h, width = w.camera_layout()
        frame = np.zeros((count, h, width, 3), dtype=np.uint8)
        w.render_begin()
        w.render_finish(frame)
        chase = np.zeros((chase_h, chase_w, 3), dtype=np.uint8)
        w.render_chase(chase)
        device = w.render_device()
    files = []
    for name, image in zip(('left', 'center', 'right', 'chase'), list(frame) + [chase]):
        path = os.path.join(args.out, name + '.png')
        write_png(path, image)
        files.append(path)
    if args.json:
        print(json.dumps({'files': files, 'town': args.town, 'weather': args.weather,
                          'device': device}))
    else:
        print('wrote %s (%s)' % (', '.join(files), device))
