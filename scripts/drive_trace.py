#!/usr/bin/env python3
"""scripts/drive_trace.py CHECKPOINT SEED WEATHER [STEPS] [OUT.json] [perstep|current]: drives a
checkpoint in town2 on the default route with 15 vehicles like the evaluation's model driver (the
centre camera, the paper's inputs, the red-light input within the model's own horizon, a
sequence model's steps 6 simulation steps apart, brake above 0.4) and writes, for every step,
what it saw (speed, limit, light and its distance, the red-light input, HLC, distance to the
junction), what it predicted and the expert's label for the same state. `current` gives every
step of a sequence the current HLC instead of its own. An evaluation run's SEED and WEATHER are
in its evaluation.json. Prints the end of the episode."""
import json
import sys

import numpy as np

from e2edrive import Model
from e2edrive.env import Env

ckpt, seed, weather = sys.argv[1], int(sys.argv[2]), sys.argv[3]
steps_max = int(sys.argv[4]) if len(sys.argv) > 4 else 3600
out_path = sys.argv[5] if len(sys.argv) > 5 else 'drive_trace.json'
all_current = len(sys.argv) > 6 and sys.argv[6] == 'current'
interval = 6
m = Model.load(ckpt, threads=2)
steps = m.sequence_length
# The red-light input's horizon the model was trained with (its spec; absent: 60 m, sets of old).
horizon = next((float(line.split()[1]) for line in m.spec.splitlines()
                if line.startswith('red_light_horizon ')), 60.0)
# The lights it marks: red (3), and yellow (2) too for a spec saying `light_input not_green`.
marked = (2, 3) if 'light_input not_green' in m.spec.splitlines() else (3,)
env = Env(town='town2', seed=seed, cameras=1, vehicles=15, weather=weather, route='default')
obs, info = env.reset()
w = env.world
frames, feats, log = [], [], []
for t in range(steps_max):
    me = w.measurements()
    red = 1.0 if (me['light_state'] in marked and 0 <= me['light_distance_m'] <= horizon) else 0.0
    f = np.zeros(7, np.float32)
    f[0], f[1], f[2] = me['speed_kmh'] / 100, me['speed_limit_kmh'] / 100, red
    f[3 + int(me['command'])] = 1
    frames.append(obs['center'].copy())
    feats.append(f)
    if steps > 1:
        idx = [max(0, t - (steps - 1 - j) * interval) for j in range(steps)]
        fs = np.stack([feats[i] for i in idx])
        if all_current:
            fs[:, 3:] = f[3:]
        p = m.predict(np.stack([frames[i] for i in idx])[None], fs[None])[0]
    else:
        p = m.predict(frames[-1][None], f[None])[0]
    if len(frames) > steps * interval + 2:
        frames[t - steps * interval - 2] = None  # only the ring the driver keeps
    steer = float(np.clip(p[0], -1, 1))
    throttle, brake = (0.0, float(min(p[2], 1))) if p[2] > 0.4 else (float(np.clip(p[1], 0, 1)), 0.0)
    label = env.expert_label()
    log.append(dict(t=t, x=me['x'], y=me['y'], v=me['speed_kmh'], lim=me['speed_limit_kmh'],
                    light=me['light_state'], ld=me['light_distance_m'], red=red,
                    hlc=int(me['command']), jd=me['distance_to_junction_m'],
                    ps=float(p[0]), pt=float(p[1]), pb=float(p[2]),
                    es=float(label[0]), et=float(label[1]), eb=float(label[2]),
                    prog=me['route_progress']))
    obs, r, term, trunc, info = env.step([steer, throttle, brake])
    if term or trunc:
        break
print(json.dumps(dict(status=info['status'], steps=t + 1, progress=log[-1]['prog'],
                      infractions=info.get('infractions'))))
with open(out_path, 'w') as fh:
    json.dump(log, fh)
