"""evaluate(): the closed-loop route benchmark (e2e_eval_run) as the dict that `./e2e evaluate
--json` prints: {"runs": [...], "summary": {...}} with the paper's failure counts by severity and
CARLA's driving score."""
import ctypes as C

from . import _capi
from ._lib import load
from .errors import check
from .world import INFRACTION_KINDS, ROUTES, SEVERITIES, infraction_names


def _run_dict(r, names, lib):
    return {
        'index': r.index, 'seed': r.seed, 'weather': r.weather.decode(),
        'status': lib.e2e_episode_status_name(r.status).decode(),
        'completed': bool(r.completed), 'route_completion': r.route_completion,
        'route_length_m': r.route_length_m, 'duration_s': r.duration_s, 'steps': r.steps,
        'failures': {s: getattr(r, s) for s in SEVERITIES},
        'infractions': {names[k]: r.infractions[k] for k in range(INFRACTION_KINDS)},
        'penalty': r.penalty, 'driving_score': r.driving_score,
    }


def _summary_dict(s, names):
    return {
        'runs': s.runs, 'completions': s.completions,
        'route_completion_mean': s.route_completion_mean,
        'route_completion_std': s.route_completion_std,
        'failures_per_run': {k: getattr(s, k + '_mean') for k in SEVERITIES},
        'failures_per_run_std': {k: getattr(s, k + '_std') for k in SEVERITIES},
        'infractions_per_run': {names[k]: s.infractions_per_run[k]
                                for k in range(INFRACTION_KINDS)},
        'driving_score_mean': s.driving_score_mean,
    }


def evaluate(agent='autopilot', town='town2', route='default', runs=10, vehicles=-1, seed=0,
             weathers=None, time_limit_s=0.0, end_on_collision=False, video=None,
             video_pixels_per_m=None, progress=None, random_route_length_m=None):
    """Runs the benchmark. progress(done, total, message) -> truthy to cancel, optional.
    Returns {"runs": [...], "summary": {...}} (plus "video_frames" with a video)."""
    lib = load()
    p = _capi.EvalParams()
    p.struct_size = C.sizeof(_capi.EvalParams)
    check(lib.e2e_eval_default_params(C.byref(p)))
    if route not in ROUTES:
        raise ValueError('route must be one of %s, got %r' % (', '.join(ROUTES), route))
    keep = [str(agent).encode(), str(town).encode()]
    p.agent, p.town = keep[0], keep[1]
    p.route = ROUTES[route]
    p.runs, p.vehicles, p.seed = int(runs), int(vehicles), int(seed)
    if weathers:
        keep.append(','.join(weathers).encode())
        p.weathers = keep[-1]
    p.time_limit_s = float(time_limit_s)
    p.end_on_collision = int(bool(end_on_collision))
    if random_route_length_m is not None:
        p.random_route_length_m = float(random_route_length_m)
    if video:
        keep.append(str(video).encode())
        p.video_path = keep[-1]
        if video_pixels_per_m is not None:
            p.video_pixels_per_m = float(video_pixels_per_m)
    callback = None
    if progress is not None:
        def callback_fn(_user, pr):
            v = pr.contents
            return 1 if progress(v.done, v.total, v.message.decode()) else 0
        callback = _capi.PROGRESS_FN(callback_fn)
        p.progress = callback
    out = C.c_void_p()
    check(lib.e2e_eval_run(C.byref(p), C.byref(out)))
    try:
        names = infraction_names()
        s = _capi.EvalSummary()
        s.struct_size = C.sizeof(_capi.EvalSummary)
        check(lib.e2e_eval_get_summary(out, C.byref(s)))
        result = {'runs': [], 'summary': _summary_dict(s, names)}
        for i in range(s.runs):
            r = _capi.EvalRunResult()
            r.struct_size = C.sizeof(_capi.EvalRunResult)
            check(lib.e2e_eval_get_run(out, i, C.byref(r)))
            result['runs'].append(_run_dict(r, names, lib))
        if video:
            result['video_frames'] = s.video_frames
        return result
    finally:
        lib.e2e_eval_destroy(out)
