"""./e2e bench render --town TOWN --vehicles V --frames N --json: camera observations per second,
the paper's three cameras (300 x 180 by default) on the ego while the expert drives it with V
traffic vehicles, one world on one thread. Readback overlaps the simulation: frame t is begun,
the world steps to t + 1 while the rasteriser draws, frame t + 1 is begun, then frame t is
finished (--sync: each frame is begun and finished right after its step instead). The clock runs
over the frames only; an episode that ends is reset outside it. Per frame, begin_ms and finish_ms
are the wall time of the two calls, caller_cpu_ms the calling thread's CPU time in them (on
llvmpipe: transforming and binning the triangles, then copying the pixels out) and cpu_ms the
whole process's (the rasteriser threads too)."""
import json
import time

import numpy as np

from ..world import World
from .usage import UsageError


def register(bench_sub):
    p = bench_sub.add_parser('render', help='camera observations per second (expert driving)',
                             description=__doc__)
    p.add_argument('--town', default='town2')
    p.add_argument('--vehicles', type=int, default=15)
    p.add_argument('--frames', type=int, default=400)
    p.add_argument('--width', type=int, default=300)
    p.add_argument('--height', type=int, default=180)
    p.add_argument('--weather', default='ClearNoon')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--sync', action='store_true', help='no overlap of rendering and stepping')
    p.add_argument('--json', action='store_true', help='print JSON')
    p.set_defaults(func=run)


def measure(town='town2', vehicles=15, frames=400, width=300, height=180, weather='ClearNoon',
            seed=0, sync=False):
    if frames < 1:
        raise UsageError('--frames must be at least 1, got %d' % frames)
    if vehicles < -1:
        raise UsageError('--vehicles must be -1 (town default) or more, got %d' % vehicles)
    params = dict(town=town, vehicles=vehicles, weather=weather, cameras=3, camera_width=width,
                  camera_height=height)
    with World() as w:
        t0 = time.perf_counter()
        w.reset(seed=seed, **params)
        setup_s = time.perf_counter() - t0
        count, h, wd = w.camera_layout()
        frame = np.zeros((count, h, wd, 3), dtype=np.uint8)
        device = w.render_device()
        elapsed, cpu, done, resets = 0.0, 0.0, 0, 0
        calls = {'begin': [0.0, 0.0], 'finish': [0.0, 0.0]}  # wall, caller CPU

        def timed(name, fn, *a):
            w0, c0 = time.perf_counter(), time.thread_time()
            fn(*a)
            calls[name][0] += time.perf_counter() - w0
            calls[name][1] += time.thread_time() - c0

        while done < frames:
            t0, p0 = time.perf_counter(), time.process_time()
            n = 0
            if sync:
                while n < frames - done and not w.done:
                    w.step_expert()
                    timed('begin', w.render_begin)
                    timed('finish', w.render_finish, frame)
                    n += 1
            else:
                timed('begin', w.render_begin)
                while n + 1 < frames - done and not w.done:
                    w.step_expert()
                    timed('begin', w.render_begin)
                    timed('finish', w.render_finish, frame)
                    n += 1
                timed('finish', w.render_finish, frame)  # the last begun frame, an observation too
                n += 1
            elapsed += time.perf_counter() - t0
            cpu += time.process_time() - p0
            done += n
            if done < frames:
                resets += 1
                w.reset(seed=seed + resets, **params)
    return {'obs_per_s': done / elapsed, 'frames': done, 'seconds': elapsed,
            'images_per_s': done * count / elapsed, 'cameras': count, 'width': wd, 'height': h,
            'overlapped': not sync, 'town': town, 'vehicles': vehicles, 'weather': weather,
            'threads': 1, 'first_reset_s': setup_s, 'episode_resets': resets, 'device': device,
            'begin_ms': 1e3 * calls['begin'][0] / done, 'finish_ms': 1e3 * calls['finish'][0] / done,
            'caller_cpu_ms': 1e3 * (calls['begin'][1] + calls['finish'][1]) / done,
            'cpu_ms': 1e3 * cpu / done}


def run(args):
    r = measure(args.town, args.vehicles, args.frames, args.width, args.height, args.weather,
                args.seed, args.sync)
    if args.json:
        print(json.dumps(r))
    else:
        print('%.1f observations/s (%d cameras %dx%d, %s) in %s with %d vehicles, %d frames on %s'
              % (r['obs_per_s'], r['cameras'], r['width'], r['height'],
                 'overlapped' if r['overlapped'] else 'synchronous', r['town'], r['vehicles'],
                 r['frames'], r['device']))
