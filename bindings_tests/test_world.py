"""World over the real library: episodes, measurements, counters, events, score, errors."""
import math

import pytest

from e2edrive import E2EError, World
from e2edrive.world import infraction_names, next_seed


@pytest.fixture
def world():
    with World() as w:
        yield w


def test_expert_drives_a_short_episode(world):
    world.reset(town='town2', vehicles=3, seed=4, time_limit_s=4.0)
    labels = [world.step_expert() for _ in range(80)]
    assert world.done
    st = world.status()
    assert st['status'] == 'time_limit' and st['truncated'] and not st['terminated']
    m = world.measurements()
    assert m['speed_kmh'] > 5 and 0 < m['route_progress'] < 1
    assert m['light'] in ('none', 'green', 'yellow', 'red')
    assert m['command_name'] in ('follow_lane', 'left', 'right', 'straight')
    assert all(not noisy for _, noisy in labels)
    assert math.isclose(st['episode_return'], m['route_progress_m'], rel_tol=1e-9)
    sc = world.score()
    assert sc['penalty'] == 1.0 and not sc['completed']
    c = world.counters()
    assert set(c['failures']) == {'minor', 'moderate', 'severe', 'catastrophic'}
    assert list(c['infractions']) == infraction_names()
    assert len(world.vehicles()) == 4 and world.vehicles()[0]['ego']
    assert all(s in ('green', 'yellow', 'red') for s, _, _ in world.lights())


def test_the_expert_labels_where_the_caller_drives(world):
    """World.expert_label (DAgger's labeller): the label after the caller's own steps is the one
    the expert gives where it drove itself; once the episode is over it is an error."""
    world.reset(town='town2', vehicles=3, seed=4, time_limit_s=3.0)
    labels = [world.step_expert()[0] for _ in range(30)]
    world.reset(town='town2', vehicles=3, seed=4, time_limit_s=3.0)
    for t, (steer, throttle, brake) in enumerate(labels):
        if t % 7 == 0:
            label, applied, noisy = world.expert_label()
            assert label == pytest.approx(labels[t], abs=0) and applied == label and not noisy
        world.step(steer, throttle, brake)
    while not world.done:
        world.step(0.0, 0.0, 1.0)
    with pytest.raises(E2EError, match='episode is over'):
        world.expert_label()


def test_errors_name_what_is_wrong(world):
    with pytest.raises(E2EError, match='e2e_world_reset first'):
        world.step()
    with pytest.raises(E2EError, match='town1, town2'):
        world.reset(town='nowhere')
    with pytest.raises(E2EError, match='ClearNoon'):
        world.reset(town='town2', weather='Foggy')
    with pytest.raises(TypeError, match='unknown world parameter'):
        world.reset(town='town2', speed=3)
    world.reset(town='town2', vehicles=0, time_limit_s=1.0)
    with pytest.raises(E2EError, match='control.brake'):
        world.step(0, 0, float('inf'))
    world.step(7, -2, 0.5)
    ctl = world.measurements()['control']
    assert (ctl['steer'], ctl['throttle'], ctl['brake']) == (1.0, 0.0, 0.5)
    while not world.done:
        world.step(0, 0.3, 0)
    with pytest.raises(E2EError, match=r'episode is over \(time_limit\)') as e:
        world.step()
    assert e.value.status_name == 'E2E_ERR_BAD_STATE'


def test_collision_is_counted_and_can_end_the_episode(world):
    # Full throttle with the wheel locked left leaves the road: it must end in a failure, an
    # off-route status, or the time limit, never in a crash of the process.
    world.reset(town='town2', vehicles=0, seed=1, time_limit_s=20.0, end_on_collision=True)
    while not world.done:
        world.step(-1.0, 1.0, 0.0)
    st = world.status()
    assert st['status'] in ('collision', 'off_route', 'stuck', 'time_limit')
    events = world.events()
    assert len(events) == st['events']
    assert all(e['severity'] in ('none', 'minor', 'moderate', 'severe', 'catastrophic')
               for e in events)
    if st['status'] == 'collision':
        assert any(e['kind'] in ('static_collision', 'vehicle_collision') for e in events)
        assert world.score()['penalty'] < 1.0


def test_closed_world_is_safe():
    w = World()
    w.close()
    w.close()
    with pytest.raises(E2EError, match='world is NULL'):
        w.reset(town='town2')


def test_next_seed_is_splitmix_and_differs():
    assert next_seed(0) != 0 and next_seed(0) == next_seed(0) and next_seed(1) != next_seed(0)
