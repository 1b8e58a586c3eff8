"""World: one simulated episode at a time (town, traffic, lights, the ego), over the e2e_world_*
C functions. Use Env for the Gymnasium-style interface; World is the direct one:

    with World() as w:
        w.reset(town='town2', seed=3, vehicles=5)
        while not w.done:
            w.step_expert()          # or w.step(steer, throttle, brake)
        print(w.score(), w.counters())
"""
import ctypes as C

from . import _capi
from ._handle import Handle
from ._lib import load
from .errors import check

ROUTES = {'default': 0, 'random': 1}
RECOVERY = {'none': 0, 'off_centre': 1, 'heading_error': 2, 'across_centre_line': 3,
            'at_curb': 4, 'random': 5}
LIGHT_NAMES = ('none', 'green', 'yellow', 'red')
HLC_NAMES = ('follow_lane', 'left', 'right', 'straight')
SEVERITIES = ('minor', 'moderate', 'severe', 'catastrophic')
INFRACTION_KINDS = 12  # E2E_INFRACTION_KINDS
# The paper's training weathers (CARLA 0.8 ids 1, 2, 8, 9).
PAPER_WEATHERS = ('ClearNoon', 'CloudyNoon', 'ClearSunset', 'CloudySunset')

# Keyword -> (params field, conversion) for reset(); strings are kept alive by the World.
_PARAM_FIELDS = {
    'seed': int, 'random_route_length_m': float, 'vehicles': int, 'noise': bool,
    'noise_max_steer': float, 'noise_max_throttle': float, 'noise_min_gap_s': float,
    'noise_max_gap_s': float, 'noise_min_burst_s': float, 'noise_max_burst_s': float,
    'time_limit_s': float, 'stuck_after_s': float, 'end_on_collision': bool,
    'control_dt': float, 'physics_substeps': int, 'penalty_minor': float,
    'penalty_moderate': float, 'penalty_severe': float, 'penalty_catastrophic': float,
    'cameras': int, 'camera_width': int, 'camera_height': int, 'camera_fov_deg': float,
    'egl_device': int,
}
# Camera names of a frame by camera count (e2e_render.h).
CAMERA_NAMES = {1: ('center',), 3: ('left', 'center', 'right')}


def _struct(cls):
    v = cls()
    v.struct_size = C.sizeof(cls)
    return v


def infraction_names():
    """Stable names of the infraction kinds, in the engine's order."""
    lib = load()
    return [lib.e2e_infraction_name(k).decode() for k in range(INFRACTION_KINDS)]


def event_dict(lib, e):
    """An e2e_infraction_event_t as the dict World.events() and evaluation runs give."""
    return {'kind': lib.e2e_infraction_name(e.kind).decode(),
            'severity': lib.e2e_severity_name(e.severity).decode(), 'time_s': e.time_s,
            'step': e.step, 'x': e.x, 'y': e.y, 'ego_speed_kmh': e.ego_speed_kmh,
            'other': e.other, 'collision': e.collision, 'impulse': e.impulse,
            'mark_type': e.mark_type, 'lane': e.lane}


def next_seed(seed):
    """The seed a reset without one uses after `seed` (SplitMix64, as the engine's auto-reset)."""
    out = C.c_uint64()
    check(load().e2e_world_next_seed(int(seed) & 0xFFFFFFFFFFFFFFFF, C.byref(out)))
    return out.value


def make_params(town='town1', weather='ClearNoon', route='default', recovery='none', **kw):
    """An e2e_world_params_t from keywords (see docs/WORLD.md); unknown keywords are TypeError.
    Returns (params, keepalive) where keepalive holds the encoded strings."""
    lib = load()
    p = _struct(_capi.WorldParams)
    check(lib.e2e_world_default_params(C.byref(p)))
    town_b, weather_b = str(town).encode(), str(weather).encode()
    p.town, p.weather = town_b, weather_b
    if route not in ROUTES:
        raise ValueError('route must be one of %s, got %r' % (', '.join(ROUTES), route))
    p.route = ROUTES[route]
    if recovery not in RECOVERY:
        raise ValueError('recovery must be one of %s, got %r' % (', '.join(RECOVERY), recovery))
    p.recovery = RECOVERY[recovery]
    for key, value in kw.items():
        if key not in _PARAM_FIELDS:
            raise TypeError('unknown world parameter %r (known: %s)' %
                            (key, ', '.join(sorted(_PARAM_FIELDS))))
        if value is None:
            continue
        conv = _PARAM_FIELDS[key]
        setattr(p, key, int(bool(value)) if conv is bool else conv(value))
    return p, (town_b, weather_b)


class World(Handle):
    """A simulated world. reset(**params) starts an episode; step()/step_expert() advance it."""
    _destroy = 'e2e_world_destroy'

    def __init__(self):
        lib = load()
        out = C.c_void_p()
        check(lib.e2e_world_create(C.byref(out)))
        super().__init__(out)
        self._control = _capi.Control()
        self._label = _capi.Control()
        self._noisy = C.c_int32()
        self._status = _struct(_capi.WorldStatus)
        self._params = None

    def reset(self, **params):
        """Starts an episode: town, weather, route ('default' | 'random'), recovery, seed,
        vehicles (-1: the town's default), noise..., time_limit_s, ... (docs/WORLD.md)."""
        p, keep = make_params(**params)
        check(self._lib.e2e_world_reset(self, C.byref(p)))
        self._params = (p, keep)

    def reset_params(self, params):
        """Starts an episode from a ready WorldParams struct (its strings kept alive by caller)."""
        check(self._lib.e2e_world_reset(self, C.byref(params)))

    def step(self, steer=0.0, throttle=0.0, brake=0.0, reverse=False, hand_brake=False):
        """One step with this command. NaN/inf is E2EError naming the field; finite values out of
        range are clamped (steer [-1, 1], throttle and brake [0, 1])."""
        c = self._control
        c.steer, c.throttle, c.brake = float(steer), float(throttle), float(brake)
        c.reverse, c.hand_brake = int(bool(reverse)), int(bool(hand_brake))
        check(self._lib.e2e_world_step(self, C.byref(c)))

    def step_expert(self):
        """One step with the expert driving (plus noise when enabled). Returns (label, noisy):
        the expert's clean command as (steer, throttle, brake) and whether noise was applied."""
        check(self._lib.e2e_world_step_expert(self, C.byref(self._label), C.byref(self._noisy)))
        lab = self._label
        return (lab.steer, lab.throttle, lab.brake), bool(self._noisy.value)

    def expert_label(self):
        """The expert as a labeller (DAgger): (label, applied, noisy) for the state the car is in
        now, whoever drove it there, without stepping: its clean command as (steer, throttle,
        brake), what it would apply there with its noise, and whether noise changes it. E2EError
        (BAD_STATE) once the episode is over: the expert cannot say how to rejoin the route."""
        applied = _capi.Control()
        check(self._lib.e2e_world_expert_label(self, C.byref(self._label), C.byref(applied),
                                               C.byref(self._noisy)))
        lab = self._label
        return ((lab.steer, lab.throttle, lab.brake), (applied.steer, applied.throttle,
                                                       applied.brake), bool(self._noisy.value))

    def observation(self, out):
        """Writes the observation vector into `out`, a ctypes float array of OBS_SIZE."""
        check(self._lib.e2e_world_observation(self, out, len(out), None))

    def measurements(self):
        m = _struct(_capi.Measurements)
        check(self._lib.e2e_world_get_measurements(self, C.byref(m)))
        d = {name: getattr(m, name) for name, _ in _capi.Measurements._fields_
             if name not in ('struct_size', 'control')}
        d['on_lane'], d['in_junction'] = bool(m.on_lane), bool(m.in_junction)
        d['light'] = LIGHT_NAMES[m.light_state]
        d['command_name'] = HLC_NAMES[m.command]
        d['control'] = {'steer': m.control.steer, 'throttle': m.control.throttle,
                        'brake': m.control.brake, 'reverse': bool(m.control.reverse),
                        'hand_brake': bool(m.control.hand_brake)}
        return d

    def status_struct(self):
        check(self._lib.e2e_world_get_status(self, C.byref(self._status)))
        return self._status

    def status(self):
        """{"status": "running"|"completed"|..., "done", "terminated", "truncated", "reward",
        "episode_return", "time_limit_s", "events"}"""
        s = self.status_struct()
        return {'status': self._lib.e2e_episode_status_name(s.status).decode(),
                'done': bool(s.done), 'terminated': bool(s.terminated),
                'truncated': bool(s.truncated), 'reward': s.reward,
                'episode_return': s.episode_return, 'time_limit_s': s.time_limit_s,
                'events': s.events}

    @property
    def done(self):
        return bool(self.status_struct().done)

    def counters(self):
        """{"infractions": {name: count}, "failures": {"minor", "moderate", "severe",
        "catastrophic"}}"""
        c = _struct(_capi.WorldCounters)
        check(self._lib.e2e_world_get_counters(self, C.byref(c)))
        names = infraction_names()
        return {'infractions': {names[k]: c.by_kind[k] for k in range(INFRACTION_KINDS)},
                'failures': {s: getattr(c, s) for s in SEVERITIES}}

    def events(self, first=0):
        """Infraction events from index `first` on, as dicts."""
        n = C.c_size_t()
        check(self._lib.e2e_world_events(self, first, None, 0, C.byref(n)))
        if n.value == 0:
            return []
        buf = (_capi.InfractionEvent * n.value)()
        check(self._lib.e2e_world_events(self, first, buf, n.value, C.byref(n)))
        return [event_dict(self._lib, e) for e in buf]

    def score(self):
        """{"completed", "route_completion", "penalty", "route_score"} (CARLA leaderboard)."""
        s = _struct(_capi.WorldScore)
        check(self._lib.e2e_world_get_score(self, C.byref(s)))
        return {'completed': bool(s.completed), 'route_completion': s.route_completion,
                'penalty': s.penalty, 'route_score': s.route_score}

    def state_hash(self):
        h = C.c_uint64()
        check(self._lib.e2e_world_state_hash(self, C.byref(h)))
        return h.value

    def vehicles(self):
        """Every vehicle (the ego first) as dicts with id, ego, x, y, z, yaw, length, width,
        height, speed_mps, braking, color (r, g, b)."""
        n = C.c_size_t()
        check(self._lib.e2e_world_vehicles(self, None, 0, C.byref(n)))
        buf = (_capi.VehiclePose * max(n.value, 1))()
        check(self._lib.e2e_world_vehicles(self, buf, n.value, C.byref(n)))
        return [{'id': v.id, 'ego': bool(v.ego), 'x': v.x, 'y': v.y, 'z': v.z, 'yaw': v.yaw,
                 'length': v.length, 'width': v.width, 'height': v.height,
                 'speed_mps': v.speed_mps, 'braking': bool(v.braking),
                 'color': (v.r, v.g, v.b)} for v in buf[:n.value]]

    def lights(self):
        """Every traffic light as (state name, x, y)."""
        n = C.c_size_t()
        check(self._lib.e2e_world_lights(self, None, 0, C.byref(n)))
        buf = (_capi.Light * max(n.value, 1))()
        check(self._lib.e2e_world_lights(self, buf, n.value, C.byref(n)))
        return [(LIGHT_NAMES[l.state], l.x, l.y) for l in buf[:n.value]]

    def topdown_size(self, pixels_per_m=2.0):
        """(height, width) of draw_topdown's picture at this scale."""
        w, h = C.c_int32(), C.c_int32()
        check(self._lib.e2e_world_draw_topdown(self, float(pixels_per_m), None, 0, None,
                                                C.byref(w), C.byref(h)))
        return h.value, w.value

    def draw_topdown(self, buf, pixels_per_m=2.0):
        """Draws the top-down RGB picture into `buf` (ctypes uint8 array or pointer with its byte
        capacity as len(), e.g. from numpy: arr.ctypes.data_as(POINTER(c_uint8)), cap)."""
        ptr, cap = buf
        check(self._lib.e2e_world_draw_topdown(self, float(pixels_per_m), ptr, cap, None, None,
                                                None))

    # ---- cameras (e2e_render.h): worlds reset with cameras=1 or 3 ----

    def camera_layout(self):
        """(count, height, width) of the world's cameras; count 0 without cameras."""
        n, h, w = C.c_int32(), C.c_int32(), C.c_int32()
        check(self._lib.e2e_world_camera_layout(self, C.byref(n), C.byref(h), C.byref(w), None))
        return n.value, h.value, w.value

    def render_begin(self):
        """Begins a frame of the state now (at most MAX_FRAMES_IN_FLIGHT begun, unfinished)."""
        check(self._lib.e2e_world_render_begin(self))

    def render_finish(self, out):
        """Waits for the oldest begun frame and writes it into `out`, a C-contiguous uint8 numpy
        array of count x height x width x 3."""
        check(self._lib.e2e_world_render_finish(self, out.ctypes.data_as(C.POINTER(C.c_uint8)),
                                                 out.nbytes, None))

    def frames_in_flight(self):
        n = C.c_int32()
        check(self._lib.e2e_world_render_frames_in_flight(self, C.byref(n)))
        return n.value

    def render_chase(self, out):
        """A chase-camera picture into `out`, a C-contiguous (height, width, 3) uint8 array."""
        h, w = out.shape[0], out.shape[1]
        check(self._lib.e2e_world_render_chase(self, w, h,
                                                out.ctypes.data_as(C.POINTER(C.c_uint8)),
                                                out.nbytes, None))

    def set_render_pose(self, pose):
        """Pictures show the ego at pose (x, y, yaw) while it stays where it is; None: off."""
        if pose is None:
            check(self._lib.e2e_world_set_render_pose(self, 0, 0.0, 0.0, 0.0))
        else:
            x, y, yaw = (float(v) for v in pose)
            check(self._lib.e2e_world_set_render_pose(self, 1, x, y, yaw))

    def render_device(self):
        """The EGL device and OpenGL renderer the cameras use."""
        n = C.c_size_t()
        check(self._lib.e2e_world_render_device(self, None, 0, C.byref(n)))
        buf = C.create_string_buffer(n.value)
        check(self._lib.e2e_world_render_device(self, buf, n.value, C.byref(n)))
        return buf.value.decode()
