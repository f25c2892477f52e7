#!/usr/bin/env python3
"""The Python call's overhead: subpix.cornerSubPixModel from Python against the same C++ call
timed inside the extension, on rendered boards of 54 (9x6) and 300 (20x15) corners, in
interleaved blocks (the median block of each side). Prints a Markdown table.

    bench_overhead.py [--blocks 15] [--calls 20]
"""
import argparse
import time

import numpy as np
import subpix as sp

ap = argparse.ArgumentParser()
ap.add_argument('--blocks', type=int, default=15)
ap.add_argument('--calls', type=int, default=20)
args = ap.parse_args()
crit = (sp.TERM_CRITERIA_EPS + sp.TERM_CRITERIA_COUNT, 100, 1e-4)
print('| board | corners | winSize | C++ call (ms) | Python call (ms) | Python / C++ |')
print('|---|---:|---:|---:|---:|---:|')
for (bw, bh), size in (((10, 7), (640, 480)), ((21, 16), (1280, 960))):
    f = 1.2 * size[0]
    K = np.array([[f, 0, size[0] / 2], [0, f, size[1] / 2], [0, 0, 1]])
    rvec, tvec = np.array([0.12, -0.1, 0.05]), np.array([-bw / 2, -bh / 2, 1.5 * bw])
    img = sp.renderChessboard((0, 0) + size, K, None, rvec, tvec, (bw, bh), 1.0, 40, 210, 1.0, 4)
    truth = sp.projectChessboardCorners(K, None, rvec, tvec, (bw, bh), 1.0).reshape(-1, 2)
    rng = np.random.default_rng(1)
    img = np.clip(np.round(img + rng.normal(0, 2, img.shape)), 0, 255).astype(np.uint8)
    init = (truth + rng.uniform(-0.6, 0.6, truth.shape)).astype(np.float32).reshape(-1, 1, 2)
    for w in (5,):
        cpp, py = [], []
        sp.cornerSubPixModel(img, init.copy(), (w, w), (-1, -1), crit)  # (warm-up)
        for _ in range(args.blocks):
            cpp.append(sp._subpix._time_cornerSubPixModel(img, init, (w, w), (-1, -1), crit, args.calls))
            t = 0.0
            for _ in range(args.calls):
                c = init.copy()
                t0 = time.perf_counter()
                sp.cornerSubPixModel(img, c, (w, w), (-1, -1), crit)
                t += time.perf_counter() - t0
            py.append(t / args.calls)
        a, b = np.median(cpp), np.median(py)
        print('| %dx%d | %d | %d | %.3f | %.3f | %.3f |' % (bw - 1, bh - 1, len(truth), w, 1e3 * a, 1e3 * b, b / a))
