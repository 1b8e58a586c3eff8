"""./e2e bench locate --town TOWN --json: map localisation speed through the user-facing path, one
e2e_map_locate_many call over a ctypes array of poses on driving lanes (points of random routes,
shifted up to 1.5 m sideways, headings within 0.3 rad of the lane's); one thread."""
import ctypes as C
import json
import math
import random
import time

from .. import _capi
from ..errors import check
from ..map import Map
from .usage import UsageError


def register(bench_sub):
    p = bench_sub.add_parser('locate', help='map localisations per second', description=__doc__)
    p.add_argument('--town', default='town1')
    p.add_argument('--points', type=int, default=200000)
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--json', action='store_true', help='print JSON')
    p.set_defaults(func=run)


def _lane_poses(m, n, seed):
    rng = random.Random(seed)
    poses = []
    route_seed = seed
    while len(poses) < n:
        with m.random_route(route_seed, 500.0) as r:
            pts = r.polyline(1.0)
        route_seed += 1
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            heading = math.atan2(y1 - y0, x1 - x0)
            side = rng.uniform(-1.5, 1.5)
            poses.append((x0 - math.sin(heading) * side, y0 + math.cos(heading) * side,
                          heading + rng.uniform(-0.3, 0.3)))
    rng.shuffle(poses)
    return poses[:n]


def measure(town, n, seed=0):
    if n < 1:
        raise UsageError('--points must be at least 1, got %d' % n)
    with Map(town) as m:
        poses = _lane_poses(m, n, seed)
        flat = (C.c_double * (3 * n))(*[v for p in poses for v in p])
        out = (_capi.Location * n)()
        size = C.sizeof(_capi.Location)
        for loc in out:
            loc.struct_size = size
        t0 = time.perf_counter()
        check(m._lib.e2e_map_locate_many(m, flat, n, out))
        elapsed = time.perf_counter() - t0
        found = sum(1 for loc in out if loc.found)
    return {'locates_per_s': n / elapsed, 'points': n, 'seconds': elapsed,
            'found_share': found / n, 'town': town, 'threads': 1}


def run(args):
    r = measure(args.town, args.points, args.seed)
    if args.json:
        print(json.dumps(r))
    else:
        print('%.0f locates/s in %s (%d points, %.1f%% on a lane)' % (
            r['locates_per_s'], r['town'], r['points'], 100 * r['found_share']))
