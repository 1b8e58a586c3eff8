#!/usr/bin/env python3
"""Averages the weights of checkpoints of one model (stochastic weight averaging over epochs:
Izmailov et al., UAI 2018, "Averaging Weights Leads to Wider Optima and Better Generalization"):

    PYTHONPATH=python python3 scripts/average_checkpoints.py OUT.e2e RUN/epochs/epoch_003.e2e \
        RUN/epochs/epoch_004.e2e RUN/epochs/epoch_005.e2e

The first checkpoint gives the spec (its red-light horizon and light input included) and the
optimiser state; every tensor of OUT is the mean of the inputs' tensors, which must have the same
spec. OUT is written atomically. Closed-loop driving moves by tens of points between neighbouring
epochs (results/multitown/README.md); an average of them is one way to a model between them."""
import os
import sys
import tempfile

import numpy as np

from e2edrive.model import Model


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, inputs = argv[0], argv[1:]
    arrays, spec = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for i, path in enumerate(inputs):
            with Model.load(path) as m:
                if spec is None:
                    spec = m.spec
                elif m.spec != spec:
                    print('%s: another model spec than %s' % (path, inputs[0]), file=sys.stderr)
                    return 2
                npz = os.path.join(tmp, '%d.npz' % i)
                m.export_npz(npz)
                with np.load(npz) as z:
                    arrays.append({k: z[k].astype(np.float64) for k in z.files})
        mean = {k: (sum(a[k] for a in arrays) / len(arrays)).astype(np.float32)
                for k in arrays[0]}
        npz = os.path.join(tmp, 'mean.npz')
        np.savez(npz, **mean)
        with Model.load(inputs[0]) as m:
            m.import_npz(npz)
            m.save(out)  # Model.save writes atomically (temporary file, then rename)
    print('%s: the mean of %d checkpoints' % (out, len(inputs)))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
