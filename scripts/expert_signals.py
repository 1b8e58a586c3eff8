"""What a recording's labels say about red lights and braking (docs/DATA.md, results READMEs).

    python3 scripts/expert_signals.py RECORDING [--horizon 12] [--threshold 0.4]

Prints JSON:
- red frames (traffic_light red), those within the horizon of the stop line (the red-light input
  of a set prepared with that horizon, when the log has light_distance_m), and of each the share
  the expert drives through at more than 5 km/h; within the horizon, for red and for yellow
  lights (what `prepare --light-input not_green` marks too), the frames and the shares moving,
  braking above the threshold and under throttle (> 0.1);
- braking frames (brake > 0) and the share above the model driver's threshold;
- stopping frames: the braking frames of every run of braking that ends at a standstill
  (< 1 km/h), and the standstill frames held with the brake, with the share above the threshold;
- comfort: the largest and the 95th percentile deceleration (m/s^2) and jerk (m/s^3) over moving
  frames, from the logged speeds and times;
- per high-level command, the frames and the share of them steering beyond +/-0.4 (how many hard
  turns the recording holds: left commands beyond -0.4, right beyond +0.4).
"""
import argparse
import csv
import glob
import json
import os


def _episodes(recording):
    # Every episode folder, also the prefixed links of an aggregated recording (town1_ep00000).
    for log in sorted(glob.glob(os.path.join(recording, '*', 'log.csv'))):
        with open(log, newline='') as f:
            yield list(csv.DictReader(f))


def _percentile(values, q):
    if not values:
        return 0.0
    values = sorted(values)
    return values[min(len(values) - 1, int(q * (len(values) - 1) + 0.5))]


def expert_signals(recording, horizon=12.0, threshold=0.4):
    frames = red = red_moving = 0
    braking = braking_over = stopping = stopping_over = 0
    decels, jerks = [], []
    per_hlc = {h: [0, 0] for h in ('1', '2', '3')}  # frames, hard turns
    within = {s: [0, 0, 0, 0] for s in ('2', '3')}  # yellow, red: frames, moving, brake, throttle
    has_distance = True
    for rows in _episodes(recording):
        frames += len(rows)
        has_distance = has_distance and bool(rows) and 'light_distance_m' in rows[0]
        speed = [float(r['speed_kmh']) / 3.6 for r in rows]
        time = [float(r['time_s']) for r in rows]
        brake = [float(r['brake']) for r in rows]
        for i, r in enumerate(rows):
            if r['hlc'] in per_hlc:
                steer = float(r['steer'])
                per_hlc[r['hlc']][0] += 1
                per_hlc[r['hlc']][1] += steer < -0.4 if r['hlc'] == '1' else steer > 0.4 \
                    if r['hlc'] == '2' else abs(steer) > 0.4
            if r['traffic_light'] in within and 0 <= float(r.get('light_distance_m', -1)) <= horizon:
                w = within[r['traffic_light']]
                w[0] += 1
                w[1] += speed[i] > 5 / 3.6
                w[2] += brake[i] > threshold
                w[3] += float(r['throttle']) > 0.1
            if r['traffic_light'] == '3':
                red += 1
                red_moving += speed[i] > 5 / 3.6
        i = 0
        while i < len(rows):
            if brake[i] <= 0:
                i += 1
                continue
            j = i
            while j < len(rows) and brake[j] > 0:
                j += 1
            run = brake[i:j]
            braking += len(run)
            braking_over += sum(b > threshold for b in run)
            if speed[j - 1] < 1 / 3.6:  # the run ends (or holds) at a standstill
                stopping += len(run)
                stopping_over += sum(b > threshold for b in run)
            i = j
        acc = []
        for k in range(1, len(rows)):
            dt = time[k] - time[k - 1]
            if dt > 0 and speed[k - 1] > 0.5:
                acc.append(((speed[k] - speed[k - 1]) / dt, time[k]))
                decels.append(-acc[-1][0])
        for k in range(1, len(acc)):
            dt = acc[k][1] - acc[k - 1][1]
            if dt > 0:
                jerks.append(abs(acc[k][0] - acc[k - 1][0]) / dt)
    share = (lambda a, b: a / b if b else 0.0)
    return {
        'frames': frames, 'red_frames': red, 'red_frames_moving_share': share(red_moving, red),
        'light_distance_logged': has_distance, 'horizon_m': horizon,
        'red_within_horizon_frames': within['3'][0],
        'red_within_horizon_moving_share': share(within['3'][1], within['3'][0]),
        'within_horizon': {name: {'frames': within[s][0],
                                  'moving_share': share(within[s][1], within[s][0]),
                                  'brake_over_threshold_share': share(within[s][2], within[s][0]),
                                  'throttle_share': share(within[s][3], within[s][0])}
                           for s, name in (('2', 'yellow'), ('3', 'red'))},
        'braking_frames': braking, 'braking_over_threshold_share': share(braking_over, braking),
        'stopping_frames': stopping,
        'stopping_over_threshold_share': share(stopping_over, stopping),
        'threshold': threshold,
        'max_decel_ms2': max(decels, default=0.0), 'p95_decel_ms2': _percentile(decels, 0.95),
        'p99_jerk_ms3': _percentile(jerks, 0.99),
        'hard_turn_share_by_hlc': {name: share(per_hlc[h][1], per_hlc[h][0])
                                   for h, name in (('1', 'left'), ('2', 'right'),
                                                   ('3', 'straight'))},
        'frames_by_hlc': {name: per_hlc[h][0] for h, name in (('1', 'left'), ('2', 'right'),
                                                              ('3', 'straight'))},
    }


if __name__ == '__main__':
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('recording')
    ap.add_argument('--horizon', type=float, default=12.0)
    ap.add_argument('--threshold', type=float, default=0.4)
    a = ap.parse_args()
    print(json.dumps(expert_signals(a.recording, a.horizon, a.threshold), indent=1))
