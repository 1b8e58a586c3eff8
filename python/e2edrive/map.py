"""Map, Route and RouteFollower: towns (built-in or OpenDRIVE), localisation, routes and high-level
commands, over the e2e_map_* / e2e_route_* C functions."""
import ctypes as C
import math

from . import _capi
from ._handle import Handle
from .errors import check

HLC_NAMES = {0: 'follow_lane', 1: 'left', 2: 'right', 3: 'straight'}


def _struct(cls):
    v = cls()
    v.struct_size = C.sizeof(cls)
    return v


def _load_params(lib, strict):
    p = _struct(_capi.MapLoadParams)
    check(lib.e2e_map_load_default_params(C.byref(p)))
    p.strict = 1 if strict else 0
    return p


class Map(Handle):
    """A road network: Map('town1'), Map('town2'), Map('gen:42') or Map('path/to/Town01.xodr').

    Faults that real maps carry and other loaders read past (a lane link naming a lane that the
    linked section or road lacks, an id repeated among one road's signals or objects) are repaired
    and listed in `warnings`; with strict=True they raise E2EError (E2E_ERR_FORMAT) instead."""
    _destroy = 'e2e_map_destroy'

    def __init__(self, town='town1', strict=False):
        from ._lib import load
        lib = load()
        out = C.c_void_p()
        params = _load_params(lib, strict)
        check(lib.e2e_map_load_with_params(str(town).encode(), C.byref(params), C.byref(out)))
        super().__init__(out)
        self.name = str(town)

    @classmethod
    def from_xodr_string(cls, xml, source_name='<string>', strict=False):
        """A map from OpenDRIVE text (str or bytes)."""
        from ._lib import load
        lib = load()
        data = xml.encode() if isinstance(xml, str) else bytes(xml)
        out = C.c_void_p()
        params = _load_params(lib, strict)
        check(lib.e2e_map_load_xodr_string_with_params(data, len(data), source_name.encode(),
                                                       C.byref(params), C.byref(out)))
        self = cls.__new__(cls)
        Handle.__init__(self, out)
        self.name = source_name
        return self

    def _info(self):
        i = _struct(_capi.MapInfo)
        check(self._lib.e2e_map_get_info(self, C.byref(i)))
        return i

    def info(self):
        """{"roads", "junctions", "driving_lanes", "lane_length_m", "traffic_lights", "speed_signs",
        "bounds": [min_x, min_y, max_x, max_y], "warnings": [...]}"""
        i = self._info()
        return {'roads': i.roads, 'junctions': i.junctions, 'driving_lanes': i.driving_lanes,
                'lane_length_m': i.lane_length_m, 'traffic_lights': i.traffic_lights,
                'speed_signs': i.speed_signs, 'bounds': [i.min_x, i.min_y, i.max_x, i.max_y],
                'warnings': self.warnings}

    @property
    def warnings(self):
        """What the loader repaired, one str each: "<file>:<line>: <fault>; <what was done>"."""
        out = []
        needed = C.c_size_t()
        for k in range(self._info().warnings):
            check(self._lib.e2e_map_warning(self, k, None, 0, C.byref(needed)))
            buf = C.create_string_buffer(needed.value)
            check(self._lib.e2e_map_warning(self, k, buf, needed.value, C.byref(needed)))
            out.append(buf.value.decode('utf-8', 'replace'))
        return out

    def road_id(self, road_index):
        needed = C.c_size_t()
        check(self._lib.e2e_map_road_id(self, road_index, None, 0, C.byref(needed)))
        buf = C.create_string_buffer(needed.value)
        check(self._lib.e2e_map_road_id(self, road_index, buf, needed.value, C.byref(needed)))
        return buf.value.decode()

    def _location_dict(self, loc):
        if not loc.found:
            return None
        return {'road': self.road_id(loc.road_index), 'lane': loc.lane_id, 's': loc.s,
                'offset_m': loc.offset_m, 'heading_error': loc.heading_error,
                'in_junction': bool(loc.in_junction), 'speed_limit_kmh': loc.speed_limit_kmh,
                'lane_index': loc.lane_index}

    def locate(self, x, y, yaw=float('nan'), z=None):
        """The driving lane at (x, y): a dict with road, lane, s, offset_m, heading_error,
        in_junction, speed_limit_kmh; None when no lane is near. yaw (radians) picks among
        overlapping junction lanes; without it the nearest lane wins. With z (the height of the
        point, m) lanes at another height do not count (a bridge over a road), and the dict
        also holds 'z', the lane surface's height there."""
        loc = _struct(_capi.Location)
        if z is None:
            check(self._lib.e2e_map_locate(self, float(x), float(y), float(yaw), C.byref(loc)))
            return self._location_dict(loc)
        check(self._lib.e2e_map_locate_3d(self, float(x), float(y), float(z), float(yaw),
                                          C.byref(loc)))
        out = self._location_dict(loc)
        if out is not None:
            out['z'] = loc.z
        return out

    def locate_many(self, points):
        """Locates a sequence of (x, y) or (x, y, yaw) points in one call; a list of dicts/None."""
        pts = [tuple(p) for p in points]
        n = len(pts)
        flat = (C.c_double * (3 * n))()
        for i, p in enumerate(pts):
            flat[3 * i], flat[3 * i + 1] = float(p[0]), float(p[1])
            flat[3 * i + 2] = float(p[2]) if len(p) > 2 else float('nan')
        out = (_capi.Location * n)()
        for loc in out:
            loc.struct_size = C.sizeof(_capi.Location)
        check(self._lib.e2e_map_locate_many(self, flat, n, out))
        return [self._location_dict(loc) for loc in out]

    def export_xodr(self, path):
        """Writes the map as OpenDRIVE 1.4 (atomically)."""
        check(self._lib.e2e_map_export_xodr(self, str(path).encode()))

    def draw(self, path, route=None, pixels_per_m=None):
        """Draws the map top-down to a PNG, with an optional Route overlaid."""
        p = _struct(_capi.DrawParams)
        check(self._lib.e2e_map_draw_default_params(C.byref(p)))
        if pixels_per_m is not None:
            p.pixels_per_m = float(pixels_per_m)
        check(self._lib.e2e_map_draw_png(self, route, C.byref(p), str(path).encode()))

    def route(self, start, goal):
        """Shortest route from start (x, y[, yaw]) to goal (x, y)."""
        yaw = start[2] if len(start) > 2 else float('nan')
        out = C.c_void_p()
        check(self._lib.e2e_route_plan(self, float(start[0]), float(start[1]), float(yaw),
                                       float(goal[0]), float(goal[1]), C.byref(out)))
        return Route(out, self)

    def default_route(self):
        """The town's evaluation route (a loop or tour of at least 1 km with left, right and
        straight manoeuvres)."""
        out = C.c_void_p()
        check(self._lib.e2e_route_default(self, C.byref(out)))
        return Route(out, self)

    def random_route(self, seed, min_length_m=200.0):
        out = C.c_void_p()
        check(self._lib.e2e_route_random(self, int(seed), float(min_length_m), C.byref(out)))
        return Route(out, self)


class Route(Handle):
    """A route over a map's driving lanes; made by Map.route/default_route/random_route."""
    _destroy = 'e2e_route_destroy'

    def __init__(self, ptr, map_):
        super().__init__(ptr, keepalive=[map_])

    @property
    def length_m(self):
        v = C.c_double()
        check(self._lib.e2e_route_length(self, C.byref(v)))
        return v.value

    def maneuvers(self):
        """[{"command": "left"|"right"|"straight", "distance_m", "x", "y", "turn_deg"}]"""
        n = C.c_size_t()
        check(self._lib.e2e_route_maneuvers(self, None, 0, C.byref(n)))
        buf = (_capi.Maneuver * max(n.value, 1))()
        check(self._lib.e2e_route_maneuvers(self, buf, n.value, C.byref(n)))
        return [{'command': HLC_NAMES[m.command], 'distance_m': m.distance_m, 'x': m.x, 'y': m.y,
                 'turn_deg': math.degrees(m.turn_rad)} for m in buf[:n.value]]

    @property
    def commands(self):
        return [m['command'] for m in self.maneuvers()]

    def start_pose(self):
        x, y, yaw = C.c_double(), C.c_double(), C.c_double()
        check(self._lib.e2e_route_start(self, C.byref(x), C.byref(y), C.byref(yaw)))
        return x.value, y.value, yaw.value

    def polyline(self, step_m=1.0):
        """The route's centre line as a list of (x, y), every step_m metres."""
        n = C.c_size_t()
        check(self._lib.e2e_route_polyline(self, float(step_m), None, 0, C.byref(n)))
        buf = (C.c_double * (2 * max(n.value, 1)))()
        check(self._lib.e2e_route_polyline(self, float(step_m), buf, n.value, C.byref(n)))
        return [(buf[2 * i], buf[2 * i + 1]) for i in range(n.value)]

    def follower(self, command_distance_m=None, max_deviation_m=None):
        return RouteFollower(self, command_distance_m, max_deviation_m)


class RouteFollower(Handle):
    """Tracks a vehicle along a route: update(x, y, yaw) -> dict with progress_m, progress,
    command, distance_to_junction_m, off_route, wrong_turn, completed."""
    _destroy = 'e2e_route_follower_destroy'

    def __init__(self, route, command_distance_m=None, max_deviation_m=None):
        from ._lib import load
        lib = load()
        p = _struct(_capi.FollowerParams)
        check(lib.e2e_route_follower_default_params(C.byref(p)))
        if command_distance_m is not None:
            p.command_distance_m = float(command_distance_m)
        if max_deviation_m is not None:
            p.max_deviation_m = float(max_deviation_m)
        out = C.c_void_p()
        check(lib.e2e_route_follower_create(route, C.byref(p), C.byref(out)))
        super().__init__(out, keepalive=[route])
        self._state = _struct(_capi.RouteState)

    def update(self, x, y, yaw):
        s = self._state
        check(self._lib.e2e_route_follower_update(self, float(x), float(y), float(yaw),
                                                  C.byref(s)))
        return {'progress_m': s.progress_m, 'progress': s.progress,
                'command': HLC_NAMES[s.command], 'distance_to_junction_m': s.distance_to_junction_m,
                'off_route': bool(s.off_route), 'wrong_turn': bool(s.wrong_turn),
                'completed': bool(s.completed)}
