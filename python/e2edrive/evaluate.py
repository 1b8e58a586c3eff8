"""evaluate(): the closed-loop route benchmark (e2e_eval_run) as the dict that `./e2e evaluate
--json` prints: {"runs": [...], "summary": {...}} with the paper's failure counts by severity and
CARLA's driving score, for the autopilot or a trained model checkpoint (RUN/best.e2e, driven from
the centre camera). With out=DIR it also writes DIR/evaluation.json, DIR/report.md (the runs, the
summary and the paper's Tables 3 and 4 beside ours), DIR/trajectories.png (every run on the map)
and DIR/run1.mp4 (the first run; a model's camera view beside the top-down view), each atomically."""
import ctypes as C
import json
import os

from . import _capi
from ._lib import load
from .atomic import remove_stale_temporaries, write_text_atomic
from ._result import last_result
from .errors import check
from .paper_tables import completion_table, failures_table
from .world import ROUTES

OUT_FILES = ('evaluation.json', 'report.md', 'trajectories.png', 'run1.mp4')


def agent_label(agent):
    """How a report names the agent: 'autopilot', or the checkpoint as RUN/best.e2e."""
    agent = os.fspath(agent)
    if agent == 'autopilot':
        return agent
    parent = os.path.basename(os.path.dirname(os.path.abspath(agent)))
    return '%s/%s' % (parent, os.path.basename(agent)) if parent else os.path.basename(agent)


def report_markdown(result, agent, settings, video='run1.mp4', maneuvers=None):
    """The report of one evaluation: settings, the runs, the summary, the outcome at each
    junction (with `maneuvers`, the route's as Route.maneuvers() gives them), the paper's
    tables."""
    s = result['summary']
    label = agent_label(agent)
    lines = ['# Evaluation: %s' % label, '',
             ', '.join('%s %s' % (k, v) for k, v in settings.items()), '', '## Runs', '',
             '| Run | Weather | Status | Route | Minor | Moderate | Severe | Catastrophic | '
             'Score |', '| --- | --- | --- | --- | --- | --- | --- | --- | --- |']
    for r in result['runs']:
        f = r['failures']
        lines.append('| %d | %s | %s | %.1f%% | %d | %d | %d | %d | %.3f |' % (
            r['index'] + 1, r['weather'], r['status'], 100 * r['route_completion'], f['minor'],
            f['moderate'], f['severe'], f['catastrophic'], r['driving_score']))
    fp = s['failures_per_run']
    lines += ['', '## Summary', '',
              'Completed %d/%d routes; route completion %.1f%% +/- %.1f; failures per run: minor '
              '%.2f, moderate %.2f, severe %.2f, catastrophic %.2f; driving score %.3f.' % (
                  s['completions'], s['runs'], 100 * s['route_completion_mean'],
                  100 * s['route_completion_std'], fp['minor'], fp['moderate'], fp['severe'],
                  fp['catastrophic'], s['driving_score_mean']),
              ]
    if maneuvers is not None:
        from .diagnostics import junction_outcomes, junction_table
        lines += ['', '## At each junction', '',
                  'How many runs passed each junction of the route and how the others ended there '
                  '(wrong_turn: it left the route there; _before: on the road before it):', '',
                  junction_table(junction_outcomes(result, maneuvers))]
    from .diagnostics import failure_table
    lines += ['', '## Severe and catastrophic failures', '',
              'Each one, where and at what speed it happened (every event of a run, minor and '
              'moderate too, is in evaluation.json):', '', failure_table(result)]
    lines += ['', '## Beside the paper', '',
              'Table 3 (route completion):', '', completion_table({label + ' (ours)': result}),
              '', 'Table 4 (failures per run):', '', failures_table({label + ' (ours)': result}),
              '', 'Files: evaluation.json, trajectories.png (every run on the map), %s '
              '(the first run%s).' % (video, '' if label == 'autopilot' else
                                      ', camera view beside the top-down view'), '']
    return '\n'.join(lines)


def evaluate(agent='autopilot', town='town2', route='default', runs=10, vehicles=-1, seed=0,
             weathers=None, time_limit_s=0.0, end_on_collision=False, video=None,
             video_pixels_per_m=None, progress=None, random_route_length_m=None,
             brake_threshold=0.4, sequence_interval=3, model_threads=0, out=None):
    """Runs the benchmark with agent 'autopilot' or a checkpoint path (.e2e). progress(done,
    total, message) -> truthy to cancel, optional. brake_threshold, sequence_interval and
    model_threads set a model's driver (docs/EVALUATE.md). Returns {"runs": [...], "summary":
    {...}} (plus "video_frames" with a video); each run has its "trajectory" ([x, y] every
    0.5 s) and its "events" (every infraction: kind, severity, time_s, x, y, ego_speed_kmh,
    ...). out=DIR also writes the files of OUT_FILES there (the video as run1.mp4 unless `video`
    names another path)."""
    lib = load()
    p = _capi.EvalParams()
    p.struct_size = C.sizeof(_capi.EvalParams)
    check(lib.e2e_eval_default_params(C.byref(p)))
    if route not in ROUTES:
        raise ValueError('route must be one of %s, got %r' % (', '.join(ROUTES), route))
    agent = os.fspath(agent)
    keep = [agent.encode(), str(town).encode()]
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
    p.brake_threshold = float(brake_threshold)
    p.sequence_interval = int(sequence_interval)
    p.model_threads = int(model_threads)
    video_tmp = None
    if out is not None:
        os.makedirs(out, exist_ok=True)
        if not video:
            video = os.path.join(out, 'run1.mp4')
    if video:
        video = os.fspath(video)
        # OpenCV picks the container by the extension: the temporary name keeps .mp4.
        stem = video[:-4] if video.endswith('.mp4') else video
        remove_stale_temporaries(stem)  # what an evaluation killed mid-video left
        video_tmp = '%s.tmp.%d.mp4' % (stem, os.getpid())
        keep.append(video_tmp.encode())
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
    out_handle = C.c_void_p()
    try:
        check(lib.e2e_eval_run(C.byref(p), C.byref(out_handle)))
        if video_tmp:
            os.replace(video_tmp, video)
    finally:
        if video_tmp and os.path.exists(video_tmp):
            os.unlink(video_tmp)
    try:
        # The whole result as the engine wrote it (core/eval/benchmark_json.cpp): the runs with
        # their trajectories and events, the summary, and video_frames with a video.
        result = last_result()
        if out is not None:
            check(lib.e2e_eval_draw_trajectories(
                out_handle, os.path.join(out, 'trajectories.png').encode(), 0.0))
    finally:
        lib.e2e_eval_destroy(out_handle)
    if out is not None:
        settings = {'town': town, 'route': route, 'runs': runs, 'vehicles': vehicles,
                    'seed': seed}
        if agent != 'autopilot':
            settings.update(brake_threshold=brake_threshold,
                            sequence_interval=sequence_interval)
        # evaluation.json last: its presence says that the whole evaluation is there.
        shown = os.path.relpath(video, out)
        maneuvers = None
        if route == 'default':  # a random route is another one in every run
            from .map import Map
            with Map(str(town)) as m:
                maneuvers = m.default_route().maneuvers()
        write_text_atomic(os.path.join(out, 'report.md'),
                          report_markdown(result, agent, settings, shown, maneuvers))
        write_text_atomic(os.path.join(out, 'evaluation.json'), json.dumps(result, indent=1))
    return result
