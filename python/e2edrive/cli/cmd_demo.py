"""./e2e demo: the main job on the built-in default. Until the learning half of the experiment is
wired in (collect in town1, train, evaluate in town2), it runs the largest job that exists: both
built-in towns' figures, and the expert autopilot's closed-loop benchmark on town2's default route
with regular traffic, runs cycling the paper's four weathers, printed as the paper's Tables 3 and 4
beside the paper's rows. Writes DIR/report.md and DIR/report.json."""
import json
import os

from ..atomic import write_text_atomic
from ..evaluate import evaluate
from ..map import Map
from ..paper_tables import completion_table, failures_table
from .progress_bar import ProgressBar
from .usage import UsageError


def register(sub):
    p = sub.add_parser('demo', help='the main job on the built-in default', description=__doc__)
    p.add_argument('--out', default='demo', metavar='DIR', help='report folder (default: demo)')
    p.add_argument('--runs', type=int, default=4, help='evaluation runs (default 4: one per weather)')
    p.set_defaults(func=run)


def run(args):
    if args.runs < 1:
        raise UsageError('--runs must be at least 1, got %d' % args.runs)
    os.makedirs(args.out, exist_ok=True)
    towns = {}
    for name in ('town1', 'town2'):
        with Map(name) as m:
            towns[name] = m.info()
            m.draw(os.path.join(args.out, '%s.png' % name), route=m.default_route(),
                   pixels_per_m=2.0)
    bar = ProgressBar('autopilot on town2')
    try:
        autopilot = evaluate(agent='autopilot', town='town2', route='default', runs=args.runs,
                             vehicles=15, seed=0, progress=bar)
    finally:
        bar.finish()
    ours = {'Autopilot (ours, town2)': autopilot}
    town_rows = ['| Town | Roads | Junctions | Driving lanes | Lane length | Lights | Speed signs |',
                 '| --- | --- | --- | --- | --- | --- | --- |']
    for name, i in towns.items():
        town_rows.append('| %s | %d | %d | %d | %.0f m | %d | %d |' % (
            name, i['roads'], i['junctions'], i['driving_lanes'], i['lane_length_m'],
            i['traffic_lights'], i['speed_signs']))
    report = '\n\n'.join([
        '# e2edrive demo', '## Towns', '\n'.join(town_rows),
        '## Route completion (paper Table 3)', completion_table(ours),
        '## Failures per run (paper Table 4)', failures_table(ours),
        'Our row is the expert autopilot on town2\'s default route (%.0f m) with 15 vehicles, '
        'runs cycling ClearNoon, CloudyNoon, ClearSunset, CloudySunset.' %
        autopilot['runs'][0]['route_length_m']]) + '\n'
    write_text_atomic(os.path.join(args.out, 'report.md'), report)
    write_text_atomic(os.path.join(args.out, 'report.json'),
                      json.dumps({'towns': towns, 'autopilot': autopilot}, indent=1))
    print(report)
    print('report: %s' % os.path.join(args.out, 'report.md'))
