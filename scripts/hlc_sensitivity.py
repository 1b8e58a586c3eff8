#!/usr/bin/env python3
"""scripts/hlc_sensitivity.py RUN/best.e2e SET [SPLIT]: how much a trained CNN's steering depends on
its HLC input: on up to 6,000 frames of the split (default both, 6,000 frames in all) under a junction
command, the mean predicted steer with the true command and with the others."""
import sys
import numpy as np
from e2edrive import Model
from e2edrive.data import Dataset
ckpt, set_dir = sys.argv[1], sys.argv[2]
m = Model.load(ckpt, threads=2)
names = ['follow', 'left', 'right', 'straight']
rows = {1: [], 2: []}
splits = sys.argv[3:] or ['train', 'val']
for split in splits:
  with Dataset(set_dir, split=split, batch_size=64, shuffle=False) as ds:
    seen = 0
    while seen < 6000 // len(splits):
        images, meas, hlc, targets, epoch = ds.next()
        if epoch > 0: break
        seen += len(targets)
        img = images[:, 0]; me = meas[:, 0]; h = hlc[:, 0]
        keep = (h == 1) | (h == 2)
        keep &= np.abs(targets[:, 0]) > 0.2   # in the turn
        if not keep.any(): continue
        img, me, h, t = img[keep], me[keep], h[keep], targets[keep]
        preds = []
        for cmd in range(4):
            onehot = np.eye(4, dtype=np.float32)[np.full(len(h), cmd)]
            preds.append(m.predict(img, (me, onehot))[:, 0])
        for i in range(len(h)):
            rows[int(h[i])].append([t[i, 0]] + [p[i] for p in preds])
for cmd, r in rows.items():
    a = np.array(r)
    if not len(a): continue
    print('%s turns (%d frames, expert steer %+.2f): predicted with HLC ' % (names[cmd], len(a), a[:, 0].mean()) +
          ', '.join('%s %+.3f' % (names[k], a[:, 1 + k].mean()) for k in range(4)))
