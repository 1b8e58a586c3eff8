"""e2edrive.diagnostics: the offline brake figures by red-light input and speed, on batches made
by hand (the whole offline_errors on a trained model runs in test_reproduce)."""
import numpy as np

from e2edrive.diagnostics import (LIGHT_GROUPS, add_light_counts, light_brake_stats,
                                  offline_table)


def _batch(rows):
    """rows: (speed km/h, red 0/1, predicted brake, expert brake) per item of a 2-frame window;
    the first frame says the opposite, so that only the last frame may count."""
    meas = np.zeros((len(rows), 2, 3), np.float32)
    pred = np.zeros((len(rows), 3), np.float32)
    targets = np.zeros((len(rows), 3), np.float32)
    for i, (speed, red, p, e) in enumerate(rows):
        meas[i, 0] = (0.3 - speed / 100.0, 0.4, 1 - red)
        meas[i, 1] = (speed / 100.0, 0.4, red)
        pred[i, 2], targets[i, 2] = p, e
    return meas, pred, targets


def test_red_at_speed_counts_the_expert_brakes_the_model_misses():
    counts = {}
    # Red and moving: the expert brakes in three, the model in one of them and in one other.
    add_light_counts(counts, *_batch([(30, 1, 0.1, 1.0), (25, 1, 0.9, 1.0), (20, 1, 0.3, 0.5),
                                      (28, 1, 0.6, 0.0)]))
    # A second batch adds to the same groups: standing at a red light, and moving on green.
    add_light_counts(counts, *_batch([(0, 1, 0.8, 1.0), (30, 0, 0.0, 0.0), (12, 0, 0.5, 0.0)]))
    stats = light_brake_stats(counts)
    assert list(stats) == list(LIGHT_GROUPS)
    red = stats['red, moving']
    assert red['items'] == 4
    assert red['expert_brakes'] == 0.75 and red['model_brakes'] == 0.5
    assert red['brake_agreement'] == 0.25  # only (25 km/h, 0.9, 1.0) agrees
    assert abs(red['missed_brakes'] - 2 / 3) < 1e-9
    assert abs(red['mean_predicted_brake'] - 0.475) < 1e-6
    assert abs(red['mean_expert_brake'] - 0.625) < 1e-6
    assert stats['red, standing']['items'] == 1 and stats['red, standing']['missed_brakes'] == 0
    green = stats['no red, moving']
    assert green['items'] == 2 and green['expert_brakes'] == 0 and green['missed_brakes'] == 0
    assert green['model_brakes'] == 0.5


def test_a_group_without_items_is_left_out_and_the_table_shows_the_others():
    counts = {}
    add_light_counts(counts, *_batch([(30, 0, 0.0, 0.0)]))
    stats = light_brake_stats(counts)
    assert list(stats) == ['no red, moving']
    table = offline_table({'by_hlc': {}, 'by_steer': {}, 'by_light': stats})
    assert '| no red, moving | 1 |' in table and 'red, moving' not in table.replace('no red', '')
