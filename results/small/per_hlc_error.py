"""Offline error of a trained model by high-level command on a prepared set (both splits): the
mean squared steering error and the mean absolute one, and the mean predicted and expert steering,
for follow lane, left, right and straight, over all samples and over the turning ones (the expert's
|steer| above 0.15: inside the junctions). Shows whether the junction manoeuvres were learned.
    python3 results/small/per_hlc_error.py RUN/best.e2e SET"""
import json
import sys

import numpy as np

from e2edrive import Model
from e2edrive.data import Dataset

HLCS = ('follow_lane', 'left', 'right', 'straight')


def per_hlc(checkpoint, set_dir, threads=2):
    model = Model.load(checkpoint, threads=threads)
    sequences = model.sequence_length > 1
    keys = [h + t for h in HLCS for t in ('', ' turning')]
    sums = {k: [0, 0.0, 0.0, 0.0, 0.0] for k in keys}  # n, se, ae, pred, target
    for split in ('train', 'val'):
        data = Dataset(set_dir, split=split, sequences=sequences, batch_size=64, shuffle=False)
        seen = 0
        while seen < len(data):
            images, meas, hlc, targets, _ = data.next()
            n = len(targets)
            seen += n
            onehot = np.eye(4, dtype=np.float32)[hlc]
            features = np.concatenate([meas, onehot], axis=2)
            pred = model.predict(images if sequences else images[:, 0],
                                 features if sequences else features[:, 0])
            last = hlc[:, -1]
            turning = np.abs(targets[:, 0]) > 0.15
            for k, h in enumerate(HLCS):
                for key, m in ((h, last == k), (h + ' turning', (last == k) & turning)):
                    if m.any():
                        d = pred[m, 0] - targets[m, 0]
                        s = sums[key]
                        s[0] += int(m.sum())
                        s[1] += float((d * d).sum())
                        s[2] += float(abs(d).sum())
                        s[3] += float(pred[m, 0].sum())
                        s[4] += float(targets[m, 0].sum())
    return {h: {'items': s[0], 'steer_mse': s[1] / s[0], 'steer_mae': s[2] / s[0],
                'mean_predicted_steer': s[3] / s[0], 'mean_expert_steer': s[4] / s[0]}
            for h, s in sums.items() if s[0]}


if __name__ == '__main__':
    print(json.dumps(per_hlc(sys.argv[1], sys.argv[2]), indent=1))
