"""./e2e map info|locate|route|export|draw TOWN: the road network from the command line.
TOWN is town1, town2, gen:<seed> or a path to an OpenDRIVE (.xodr) file. Faults in a file that
other loaders read past (a lane link to a lane that does not exist, an id repeated among one
road's signals or objects) are repaired, each with a warning on stderr; --strict refuses them."""
import csv
import json
import math
import sys

from ..map import Map
from .usage import UsageError


def register(sub):
    p = sub.add_parser('map', help='inspect a town: info, locate, route, export, draw',
                       description=__doc__)
    msub = p.add_subparsers(dest='map_command', metavar='SUBCOMMAND')
    msub.required = True

    q = msub.add_parser('info', help='counts of roads, junctions, lanes, lights and signs')
    q.add_argument('town', metavar='TOWN')
    q.add_argument('--json', action='store_true', help='print JSON')
    q.set_defaults(func=run_info)

    q = msub.add_parser('locate', help='the lane at a pose (or at every pose of a CSV file)')
    q.add_argument('town', metavar='TOWN')
    g = q.add_mutually_exclusive_group(required=True)
    g.add_argument('--at', metavar='X,Y[,YAW]', help='pose in metres (yaw in radians)')
    g.add_argument('--points', metavar='F.csv', help='CSV with x,y[,yaw] per line')
    q.add_argument('--z', type=float, default=None, metavar='Z',
                   help='with --at: the height of the point (m); lanes at another height (a '
                        'bridge over the road, or the road under it) do not count')
    q.add_argument('--json', action='store_true', help='print JSON')
    q.set_defaults(func=run_locate)

    q = msub.add_parser('route', help='shortest route between two points, or the default route')
    q.add_argument('town', metavar='TOWN')
    q.add_argument('--from', dest='start', metavar='X,Y[,YAW]')
    q.add_argument('--to', dest='goal', metavar='X,Y')
    q.add_argument('--default', action='store_true', help="the town's evaluation route")
    q.add_argument('--json', action='store_true', help='print JSON')
    q.set_defaults(func=run_route)

    q = msub.add_parser('export', help='write the town as OpenDRIVE')
    q.add_argument('town', metavar='TOWN')
    q.add_argument('--out', required=True, metavar='F.xodr')
    q.set_defaults(func=run_export)

    q = msub.add_parser('draw', help='draw the town top-down to a PNG')
    q.add_argument('town', metavar='TOWN')
    q.add_argument('--out', required=True, metavar='F.png')
    q.add_argument('--route', metavar='default', help="overlay a route: 'default' or 'X,Y:X,Y'")
    q.add_argument('--scale', type=float, default=None, metavar='PX_PER_M',
                   help='pixels per metre (default 4)')
    q.set_defaults(func=run_draw)

    for q in msub.choices.values():
        q.add_argument('--strict', action='store_true',
                       help='refuse a file with faults that are otherwise repaired with a '
                            'warning (dangling lane links, ids repeated on a road)')


def parse_floats(text, what, counts):
    try:
        vals = [float(v) for v in text.split(',')]
    except ValueError:
        raise UsageError('%s must be numbers separated by commas, got %r' % (what, text))
    if len(vals) not in counts or not all(math.isfinite(v) for v in vals):
        raise UsageError('%s must be %s finite numbers, got %r' %
                         (what, ' or '.join(str(c) for c in counts), text))
    return vals


def _dump(obj, as_json):
    if as_json:
        print(json.dumps(obj))
    elif isinstance(obj, dict):
        for k, v in obj.items():
            print('%-18s %s' % (k, v))
    else:
        for item in obj:
            print(item)


def _open(args):
    """The map of args.town, its warnings on stderr, one line each."""
    m = Map(args.town, strict=args.strict)
    for w in m.warnings:
        print('e2e map: warning: %s' % w, file=sys.stderr)
    return m


def run_info(args):
    with _open(args) as m:
        info = m.info()
        if not args.json:
            info['warnings'] = len(info['warnings'])  # the lines themselves went to stderr
        _dump(info, args.json)


def _read_points(path):
    points = []
    with open(path, newline='') as f:
        for lineno, row in enumerate(csv.reader(f), 1):
            if not row or row[0].strip().startswith('#'):
                continue
            if lineno == 1 and row[0].strip().lower() == 'x':
                continue  # header
            points.append(parse_floats(','.join(row), '%s:%d' % (path, lineno), (2, 3)))
    return points


def run_locate(args):
    with _open(args) as m:
        if args.points:
            if args.z is not None:
                raise UsageError('--z goes with --at (a CSV of points is located in the plane)')
            _dump(m.locate_many(_read_points(args.points)), args.json)
            return 0
        p = parse_floats(args.at, '--at', (2, 3))
        if args.z is not None and not math.isfinite(args.z):
            raise UsageError('--z must be a finite height in metres, got %s' % args.z)
        loc = m.locate(*p, z=args.z)
        if loc is None:
            raise UsageError('no driving lane near %s' % args.at)
        loc.pop('lane_index')
        _dump(loc, args.json)


def _route(m, args):
    if args.default:
        if args.start or args.goal:
            raise UsageError('--default excludes --from/--to')
        return m.default_route()
    if not (args.start and args.goal):
        raise UsageError('give --from X,Y and --to X,Y, or --default')
    return m.route(parse_floats(args.start, '--from', (2, 3)), parse_floats(args.goal, '--to', (2,)))


def run_route(args):
    with _open(args) as m:
        r = _route(m, args)
        out = {'length_m': r.length_m, 'commands': r.commands, 'maneuvers': r.maneuvers()}
        if args.json:
            print(json.dumps(out))
        else:
            print('length_m  %.1f' % out['length_m'])
            for mv in out['maneuvers']:
                print('%8.1f m  %-8s at (%.1f, %.1f), turn %+.0f deg' %
                      (mv['distance_m'], mv['command'], mv['x'], mv['y'], mv['turn_deg']))


def run_export(args):
    with _open(args) as m:
        m.export_xodr(args.out)
    print(args.out)


def run_draw(args):
    with _open(args) as m:
        route = None
        if args.route == 'default':
            route = m.default_route()
        elif args.route:
            if ':' not in args.route:
                raise UsageError("--route must be 'default' or 'X,Y:X,Y', got %r" % args.route)
            a, b = args.route.split(':', 1)
            route = m.route(parse_floats(a, '--route start', (2, 3)),
                            parse_floats(b, '--route goal', (2,)))
        m.draw(args.out, route=route, pixels_per_m=args.scale)
    print(args.out)
