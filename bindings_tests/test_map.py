"""The Map / Route / RouteFollower wrappers and the `map` CLI over the real library."""
import json
import math
import os
import subprocess
import sys

import pytest

from conftest import SHARED_MAPS
from e2edrive import E2EError
from e2edrive.map import Map

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
TOWN01 = os.path.join(SHARED_MAPS, 'Town01.xodr')
MAP_DATA = os.path.join(ROOT, 'tests', 'data', 'map')
needs_carla = pytest.mark.skipif(not os.path.exists(TOWN01), reason='CARLA maps not beside repo')


def cli(*args):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    return subprocess.run([sys.executable, '-m', 'e2edrive'] + list(args), env=env,
                          capture_output=True, text=True)


@pytest.fixture(scope='module')
def town2():
    with Map('town2') as m:
        yield m


def test_info_keys_and_sizes(town2):
    info = town2.info()
    assert set(info) == {'roads', 'junctions', 'driving_lanes', 'lane_length_m', 'traffic_lights',
                         'speed_signs', 'bounds', 'warnings'}
    assert info['warnings'] == [] and town2.warnings == []
    assert info['junctions'] >= 8
    w = info['bounds'][2] - info['bounds'][0]
    h = info['bounds'][3] - info['bounds'][1]
    assert 150 < w < 260 and 150 < h < 260


@needs_carla
def test_carla_town01_counts():
    with Map(TOWN01) as m:
        info = m.info()
    assert (info['junctions'], info['traffic_lights'], info['speed_signs']) == (12, 36, 22)


def test_locate_on_route_start(town2):
    with town2.default_route() as r:
        x, y, yaw = r.start_pose()
    loc = town2.locate(x, y, yaw)
    assert loc is not None
    assert abs(loc['offset_m']) < 0.05
    assert abs(loc['heading_error']) < 0.05
    assert loc['speed_limit_kmh'] > 0
    many = town2.locate_many([(x, y, yaw), (x, y), (1e6, 1e6)])
    assert many[0]['lane'] == loc['lane'] and many[0]['road'] == loc['road']
    assert many[2] is None


def test_default_route_has_all_manoeuvres(town2):
    r = town2.default_route()
    assert r.length_m >= 1000
    cmds = r.commands
    assert len(cmds) >= 6 and {'left', 'right', 'straight'} <= set(cmds)
    for m in r.maneuvers():
        if m['command'] == 'left':
            assert m['turn_deg'] > 0
        if m['command'] == 'right':
            assert m['turn_deg'] < 0


def test_follower_progresses_along_route(town2):
    r = town2.default_route()
    pts = r.polyline(2.0)
    f = r.follower()
    last = -1.0
    commands = set()
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        st = f.update(x0, y0, math.atan2(y1 - y0, x1 - x0))
        assert not st['off_route']
        assert st['progress_m'] >= last - 1e-6
        last = st['progress_m']
        commands.add(st['command'])
    assert last > 0.95 * r.length_m
    assert {'follow_lane', 'left', 'right', 'straight'} <= commands


def test_export_round_trip(tmp_path, town2):
    path = tmp_path / 'town2.xodr'
    town2.export_xodr(path)
    with Map(str(path)) as back:
        a, b = town2.info(), back.info()
    assert a['roads'] == b['roads'] and a['traffic_lights'] == b['traffic_lights']
    assert abs(a['lane_length_m'] - b['lane_length_m']) < 1e-3


def test_bad_inputs_raise_clear_errors(tmp_path):
    with pytest.raises(E2EError) as e:
        Map('town9')
    assert e.value.status_name == 'E2E_ERR_INVALID_ARG' and 'town9' in str(e.value)
    with pytest.raises(E2EError) as e:
        Map(str(tmp_path / 'nope.xodr'))
    assert e.value.status_name == 'E2E_ERR_IO' and 'nope.xodr' in str(e.value)
    with pytest.raises(E2EError) as e:
        Map.from_xodr_string('<OpenDRIVE><road id="1" length="abc"', 'bad.xodr')
    assert e.value.status_name == 'E2E_ERR_FORMAT' and 'bad.xodr' in str(e.value)


def test_closed_map_is_an_error_not_a_crash():
    m = Map('town2')
    m.close()
    m.close()
    with pytest.raises(E2EError):
        m.info()


def test_cli_contract_keys():
    r = cli('map', 'info', 'town1', '--json')
    assert r.returncode == 0, r.stderr
    assert set(json.loads(r.stdout)) >= {'roads', 'junctions', 'driving_lanes', 'lane_length_m',
                                          'traffic_lights', 'speed_signs', 'bounds'}
    r = cli('map', 'route', 'town2', '--default', '--json')
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d['length_m'] >= 1000 and len(d['commands']) >= 6


def test_cli_locate_points_file(tmp_path, town2):
    x, y, yaw = town2.default_route().start_pose()
    f = tmp_path / 'pts.csv'
    f.write_text('x,y,yaw\n%f,%f,%f\n%f,%f\n' % (x, y, yaw, x, y))
    r = cli('map', 'locate', 'town2', '--points', str(f), '--json')
    assert r.returncode == 0, r.stderr
    locs = json.loads(r.stdout)
    assert len(locs) == 2 and locs[0]['lane'] == locs[1]['lane']


def test_cli_bad_input_is_one_line_and_nonzero(tmp_path):
    r = cli('map', 'info', 'nowhere-town')
    assert r.returncode != 0 and len(r.stderr.strip().splitlines()) == 1
    r = cli('map', 'locate', 'town2', '--at', '1,abc')
    assert r.returncode == 2 and '--at' in r.stderr
    bad = tmp_path / 'bad.xodr'
    bad.write_text('<OpenDRIVE><header/><road id="7" length="-3"></road></OpenDRIVE>')
    r = cli('map', 'info', str(bad))
    assert r.returncode == 1 and 'bad.xodr' in r.stderr and 'E2E_ERR_FORMAT' in r.stderr


def test_cli_draw_writes_png(tmp_path):
    out = tmp_path / 'town2.png'
    r = cli('map', 'draw', 'town2', '--out', str(out), '--route', 'default')
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


# The hand-made maps with the faults that other loaders read past (tests/data/map): the file, how
# many warnings it loads with, and what each warning and the strict refusal name.
FAULTY_MAPS = [
    ('dangling_lane_links.xodr', 3, '<lane> -2 of road "b"', 'the link is dropped'),
    ('repeated_signal_ids.xodr', 2, '<signal> of road "a"', 'this signal is dropped'),
    ('repeated_object_ids.xodr', 1, '<object> of road "b"', 'this object is dropped'),
]


@pytest.mark.parametrize('name,count,names,action', FAULTY_MAPS)
def test_faulty_maps_load_with_warnings_locate_and_route(name, count, names, action):
    path = os.path.join(MAP_DATA, name)
    with Map(path) as m:
        warnings = m.warnings
        assert len(warnings) == count
        assert all(w.startswith(name + ':') and action in w for w in warnings), warnings
        assert names in warnings[0]
        assert m.info()['warnings'] == warnings
        loc = m.locate(150, -1.75, 0.0)
        assert (loc['road'], loc['lane']) == ('e', 1)
        with m.route((5, -1.75, 0.0), (150, -1.75)) as r:
            assert abs(r.length_m - 145) < 1e-6 and r.commands == ['straight']
    with open(path) as f:
        xml = f.read()
    with Map.from_xodr_string(xml, name) as m:
        assert m.warnings == warnings


@pytest.mark.parametrize('name,count,names,action', FAULTY_MAPS)
def test_strict_refuses_faulty_maps_naming_the_fault(name, count, names, action):
    path = os.path.join(MAP_DATA, name)
    with Map(path) as m:
        first = m.warnings[0]
    refusal = first[:first.rindex('; ')]
    with pytest.raises(E2EError) as e:
        Map(path, strict=True)
    assert e.value.status_name == 'E2E_ERR_FORMAT' and refusal in str(e.value)
    with pytest.raises(E2EError) as e:
        with open(path) as f:
            Map.from_xodr_string(f.read(), name, strict=True)
    assert refusal in str(e.value)


@pytest.mark.parametrize('name,count,names,action', FAULTY_MAPS)
def test_cli_map_info_lists_warnings_and_strict_refuses(name, count, names, action):
    path = os.path.join(MAP_DATA, name)
    r = cli('map', 'info', path, '--json')
    assert r.returncode == 0, r.stderr
    warnings = json.loads(r.stdout)['warnings']
    assert len(warnings) == count and names in warnings[0]
    # Each warning is also one line on stderr.
    assert r.stderr.splitlines() == ['e2e map: warning: ' + w for w in warnings]
    r = cli('map', 'info', path, '--json', '--strict')
    assert r.returncode == 1 and r.stdout == ''
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and 'E2E_ERR_FORMAT' in lines[0] and names in lines[0], r.stderr
    # Every map command loads the same way.
    r = cli('map', 'route', path, '--from', '5,-1.75,0', '--to', '150,-1.75', '--json')
    assert r.returncode == 0 and len(r.stderr.splitlines()) == count, r.stderr
    assert abs(json.loads(r.stdout)['length_m'] - 145) < 1e-6
    r = cli('map', 'locate', path, '--at', '150,-1.75', '--json', '--strict')
    assert r.returncode == 1 and names in r.stderr


def test_cli_map_info_of_a_clean_map_has_no_warnings():
    r = cli('map', 'info', 'town2', '--json', '--strict')
    assert r.returncode == 0 and r.stderr == '', r.stderr
    assert json.loads(r.stdout)['warnings'] == []


def test_locate_with_height_picks_the_bridge_or_the_road_below():
    # tests/data/map/bridge.xodr: road "bridge" crosses 6.5 m over road "ground" at the origin.
    with Map(os.path.join(MAP_DATA, 'bridge.xodr')) as m:
        below = m.locate(0.5, -1.0, -math.pi / 4, z=0.0)
        above = m.locate(0.5, -1.0, -math.pi / 4, z=6.6)
        assert below['road'] == 'ground' and abs(below['z']) < 1e-9
        assert above['road'] == 'bridge' and abs(above['z'] - 6.5) < 1e-6
        # Without z: the planar answer (by heading), and the dict keeps its keys.
        flat = m.locate(0.5, -1.0, -math.pi / 4)
        assert flat['road'] == 'bridge' and 'z' not in flat


def test_cli_locate_with_height_and_its_bad_input():
    path = os.path.join(MAP_DATA, 'bridge.xodr')
    up = cli('map', 'locate', path, '--at', '0,0', '--z', '6.5', '--json')
    down = cli('map', 'locate', path, '--at', '0,0', '--z', '0', '--json')
    assert up.returncode == 0 and down.returncode == 0, up.stderr + down.stderr
    assert json.loads(up.stdout)['road'] == 'bridge' and json.loads(up.stdout)['z'] > 5
    assert json.loads(down.stdout)['road'] == 'ground' and json.loads(down.stdout)['z'] == 0
    r = cli('map', 'locate', path, '--at', '0,0', '--z', 'nan')
    assert r.returncode == 2 and '--z' in r.stderr
