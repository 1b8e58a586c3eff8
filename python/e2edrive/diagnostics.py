"""What a researcher looks at after a closed-loop evaluation (the models-that-drive issue):

- junction_outcomes(evaluation, maneuvers): for every run, the outcome at each junction of the
  route: passed, or where the run ended there: wrong_turn (it left the route there), stuck,
  collision, time_limit (with _before when it ended on the road before the junction);
  not_reached after that. With junction_table() as a markdown table.
- failure_table(evaluation): every severe and catastrophic failure of the runs (the events
  evaluation.json keeps per run): run, weather, time, kind, speed and place, as markdown.
- offline_errors(checkpoint, set_dir): a trained model's offline error on a prepared set by
  high-level command and by bin of the expert's steering (mean squared and absolute steering
  error, mean predicted and expert steering, brake error), and by the red-light input and speed
  of the last frame (how often model and expert brake past the driver's threshold there: the
  catastrophic failure most of our runs end in is a red light run at speed). With
  offline_table().

    python3 -m e2edrive.diagnostics RUN/best.e2e SET      prints offline_errors as JSON
"""
import json
import os
import sys

HLCS = ('follow_lane', 'left', 'right', 'straight')
# Bins of the expert's steering (e2edrive units: 1 = 35 degrees at the inner wheel).
STEER_BINS = ((-1.01, -0.4), (-0.4, -0.1), (-0.1, 0.1), (0.1, 0.4), (0.4, 1.01))
# The driver applies the brake only above this (the paper's 0.4, `evaluate --brake-threshold`).
BRAKE_THRESHOLD = 0.4
# A frame at or above this speed counts as moving for the red-light groups.
MOVING_KMH = 5.0
LIGHT_GROUPS = ('red, moving', 'red, standing', 'no red, moving')
# A run that ends within this many metres before a junction's entry ended at that junction.
APPROACH_M = 30.0
# A junction counts as passed once the run is this far beyond its entry.
PASSED_AFTER_M = 25.0
_ENDINGS = {'off_route': 'wrong_turn', 'stuck': 'stuck', 'collision': 'collision',
            'time_limit': 'time_limit'}


def junction_outcomes(evaluation, maneuvers):
    """A list per run of {'junction', 'command', 'outcome'}; `maneuvers` as Route.maneuvers() or
    `map route --json`'s "maneuvers" (each with "command" and "distance_m" along the route)."""
    out = []
    for run in evaluation['runs']:
        reached = run['route_completion'] * run['route_length_m']
        ended = False
        outcomes = []
        for k, m in enumerate(maneuvers):
            entry = m['distance_m']
            if run['completed'] or reached > entry + PASSED_AFTER_M:
                outcome = 'passed'
            elif not ended:
                # It ended at this junction, or on the road before it (a run that left its lane
                # between junctions): the outcome says which.
                outcome = _ENDINGS.get(run['status'], run['status'])
                if reached < entry - APPROACH_M:
                    outcome += '_before'
                ended = True
            else:
                outcome = 'not_reached'
            outcomes.append({'junction': k + 1, 'command': m['command'], 'outcome': outcome})
        out.append(outcomes)
    return out


def junction_table(outcomes):
    """Markdown: one row per junction, how many runs passed it and how the others ended there."""
    if not outcomes or not outcomes[0]:
        return '(the route has no junctions)'
    lines = ['| Junction | Command | Passed | Ended there |', '| --- | --- | --- | --- |']
    for k, first in enumerate(outcomes[0]):
        passed = sum(run[k]['outcome'] == 'passed' for run in outcomes)
        ended = {}
        for run in outcomes:
            o = run[k]['outcome']
            if o not in ('passed', 'not_reached'):
                ended[o] = ended.get(o, 0) + 1
        reached = sum(run[k]['outcome'] != 'not_reached' for run in outcomes)
        lines.append('| %d | %s | %d of %d reached | %s |' % (
            k + 1, first['command'], passed, reached,
            ', '.join('%s %d' % kv for kv in sorted(ended.items())) or '-'))
    return '\n'.join(lines)


def failure_table(evaluation, severities=('severe', 'catastrophic')):
    """Markdown: one row per event of the given severities in the runs' "events", in run order;
    (none) when there is none. A red light run says how long the light had been red when the car
    crossed its line ("light_red_s"; "start": red since the run began; "-": another kind, or an
    evaluation made before the field): a car that enters on yellow crosses a fraction of a second
    after red, one that ignores the light seconds after."""
    lines = ['| Run | Weather | Time s | Failure | Severity | Speed km/h | Light red for s | x, y m |',
             '| --- | --- | --- | --- | --- | --- | --- | --- |']
    for run in evaluation['runs']:
        for e in run.get('events', []):
            if e['severity'] in severities:
                red = e.get('light_red_s')
                red = '-' if red is None else 'start' if red < 0 else '%.2f' % red
                lines.append('| %d | %s | %.1f | %s | %s | %.1f | %s | %.1f, %.1f |' % (
                    run['index'] + 1, run['weather'], e['time_s'], e['kind'], e['severity'],
                    e['ego_speed_kmh'], red, e['x'], e['y']))
    return '\n'.join(lines) if len(lines) > 2 else '(none)'


def _bin_name(lo, hi):
    return 'steer %+.1f..%+.1f' % (max(lo, -1.0), min(hi, 1.0))


def add_light_counts(counts, meas, pred, targets):
    """Adds one batch to `counts` (a dict, LIGHT_GROUPS -> running counts): meas [B, S, 3]
    (speed / 100 in km/h, speed limit / 100, red-light input; the last frame counts), pred and
    targets [B, 3] (steer, throttle, brake)."""
    red = meas[:, -1, 2] > 0.5
    moving = meas[:, -1, 0] * 100.0 >= MOVING_KMH
    for name, mask in zip(LIGHT_GROUPS, (red & moving, red & ~moving, ~red & moving)):
        if not mask.any():
            continue
        p, e = pred[mask, 2], targets[mask, 2]
        pb, eb = p > BRAKE_THRESHOLD, e > BRAKE_THRESHOLD
        c = counts.setdefault(name, [0, 0.0, 0.0, 0, 0, 0, 0])
        c[0] += int(mask.sum())
        c[1] += float(p.sum())
        c[2] += float(e.sum())
        c[3] += int(eb.sum())
        c[4] += int(pb.sum())
        c[5] += int((pb == eb).sum())
        c[6] += int((eb & ~pb).sum())


def light_brake_stats(counts):
    """The 'by_light' figures of add_light_counts' counts, in LIGHT_GROUPS order."""
    out = {}
    for name in LIGHT_GROUPS:
        if name in counts:
            n, p, e, eb, pb, agree, missed = counts[name]
            out[name] = {'items': n, 'mean_predicted_brake': p / n, 'mean_expert_brake': e / n,
                         'expert_brakes': eb / n, 'model_brakes': pb / n,
                         'brake_agreement': agree / n, 'missed_brakes': missed / eb if eb else 0.0}
    return out


def offline_errors(checkpoint, set_dir, threads=2, batch_size=64):
    """{'by_hlc': {name: stats}, 'by_steer': {bin: stats}} over both splits of the set, each
    stats {'items', 'steer_mse', 'steer_mae', 'mean_predicted_steer', 'mean_expert_steer',
    'brake_mae'}, and 'by_light': {group: brake stats} for the last frame's red-light input and
    speed (LIGHT_GROUPS), each {'items', 'mean_predicted_brake', 'mean_expert_brake',
    'expert_brakes', 'model_brakes', 'brake_agreement', 'missed_brakes'}: the shares of items
    whose expert or predicted brake is above BRAKE_THRESHOLD, where the two agree, and the share
    of the expert's braking items where the model does not brake. The model sees the set as the
    trainer gave it (the set's red-light horizon and light input)."""
    import numpy as np

    from .data import Dataset
    from .model import Model
    model = Model.load(checkpoint, threads=threads)
    sequences = model.sequence_length > 1
    groups = {}
    lights = {}

    def add(key, mask, pred, targets):
        if not mask.any():
            return
        d = pred[mask, 0] - targets[mask, 0]
        s = groups.setdefault(key, [0, 0.0, 0.0, 0.0, 0.0, 0.0])
        s[0] += int(mask.sum())
        s[1] += float((d * d).sum())
        s[2] += float(np.abs(d).sum())
        s[3] += float(pred[mask, 0].sum())
        s[4] += float(targets[mask, 0].sum())
        s[5] += float(np.abs(pred[mask, 2] - targets[mask, 2]).sum())

    with open(os.path.join(set_dir, 'set.json')) as f:
        summary = json.load(f)['summary']
    for split in ('train', 'val'):
        if not summary['%s_%s' % (split, 'sequences' if sequences else 'samples')]:
            continue  # a test set may be all one split
        data = Dataset(set_dir, split=split, sequences=sequences, batch_size=batch_size,
                       shuffle=False)
        try:
            seen = 0
            while seen < len(data):
                images, meas, hlc, targets, _ = data.next()
                seen += len(targets)
                features = np.concatenate([meas, np.eye(4, dtype=np.float32)[hlc]], axis=2)
                pred = model.predict(images if sequences else images[:, 0],
                                     features if sequences else features[:, 0])
                last = hlc[:, -1]
                for k, name in enumerate(HLCS):
                    add(('by_hlc', name), last == k, pred, targets)
                for lo, hi in STEER_BINS:
                    add(('by_steer', _bin_name(lo, hi)),
                        (targets[:, 0] >= lo) & (targets[:, 0] < hi), pred, targets)
                add_light_counts(lights, meas, pred, targets)
        finally:
            data.close()
    model.close()
    out = {'by_hlc': {}, 'by_steer': {}}
    for (kind, key), s in groups.items():
        out[kind][key] = {'items': s[0], 'steer_mse': s[1] / s[0], 'steer_mae': s[2] / s[0],
                          'mean_predicted_steer': s[3] / s[0], 'mean_expert_steer': s[4] / s[0],
                          'brake_mae': s[5] / s[0]}
    out['by_steer'] = {_bin_name(lo, hi): out['by_steer'][_bin_name(lo, hi)]
                       for lo, hi in STEER_BINS if _bin_name(lo, hi) in out['by_steer']}
    out['by_light'] = light_brake_stats(lights)
    return out


def offline_table(errors):
    """Markdown: the offline errors by HLC, then by steering bin."""
    lines = ['| Group | Items | Steer MSE | Steer MAE | Mean predicted steer | Mean expert steer '
             '| Brake MAE |', '| --- | --- | --- | --- | --- | --- | --- |']
    for kind in ('by_hlc', 'by_steer'):
        for key, s in errors.get(kind, {}).items():
            lines.append('| %s | %d | %.4f | %.3f | %+.3f | %+.3f | %.3f |' % (
                key, s['items'], s['steer_mse'], s['steer_mae'], s['mean_predicted_steer'],
                s['mean_expert_steer'], s['brake_mae']))
    if errors.get('by_light'):
        lines += ['', '| Last frame | Items | Mean predicted brake | Mean expert brake | Expert brakes '
                  '| Model brakes | Agree | Expert brakes, model not |',
                  '| --- | --- | --- | --- | --- | --- | --- | --- |']
        for key, s in errors['by_light'].items():
            lines.append('| %s | %d | %.3f | %.3f | %.0f%% | %.0f%% | %.0f%% | %.0f%% |' % (
                key, s['items'], s['mean_predicted_brake'], s['mean_expert_brake'],
                100 * s['expert_brakes'], 100 * s['model_brakes'], 100 * s['brake_agreement'],
                100 * s['missed_brakes']))
    return '\n'.join(lines)


if __name__ == '__main__':
    if len(sys.argv) != 3:
        sys.exit('usage: python3 -m e2edrive.diagnostics RUN/best.e2e SET')
    print(json.dumps(offline_errors(sys.argv[1], sys.argv[2]), indent=1))
