#!/usr/bin/env python3
"""scripts/npz_io_time.py: the best of 5 x 20 rounds of Model.export_npz + import_npz of the
paper's CNN (1 MB), in ms per round (docs/BENCHMARKS.md, libraries instead of hand-written codecs)."""
import os, sys, tempfile, time
from e2edrive import Model
m = Model('cnn', threads=1)
d = tempfile.mkdtemp()
p = os.path.join(d, 'w.npz')
best = 1e9
for _ in range(5):
    t = time.perf_counter()
    for _ in range(20):
        m.export_npz(p)
        m.import_npz(p)
    best = min(best, (time.perf_counter() - t) / 20)
print('%.2f ms per export + import of %d bytes' % (best * 1e3, os.path.getsize(p)))
