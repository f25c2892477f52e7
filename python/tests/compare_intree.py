#!/usr/bin/env python3
"""The pip package against the in-tree cv2 in one process: the same API (signatures, constants,
fields) and bit-identical results on the same images and parameters.

    compare_intree.py OPENCV_SAMPLES_DATA_DIR      (the in-tree cv2 on sys.path, subpix installed)

Prints one line per case and the number of corners compared; exits 1 on the first difference.
"""
import re
import sys

import numpy as np
import cv2
import subpix

assert hasattr(cv2, 'cornerSubPixModel'), 'the in-tree cv2 (with the module) must come first on sys.path'
DATA = sys.argv[1]
CRIT = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 100, 1e-4)
compared = 0
failures = 0


def same(name, a, b, corners=0):
    """a and b equal bit for bit (arrays, tuples of them, numbers)."""
    global compared, failures
    ta, tb = (a if isinstance(a, tuple) else (a,)), (b if isinstance(b, tuple) else (b,))
    ok = len(ta) == len(tb)
    for x, y in zip(ta, tb):
        if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            x, y = np.asarray(x), np.asarray(y)
            ok = ok and x.shape == y.shape and x.dtype == y.dtype and x.tobytes() == y.tobytes()
        else:
            ok = ok and (x == y or (x != x and y != y))
    compared += corners
    print('%-62s %5d corners  %s' % (name, corners, 'identical' if ok else 'DIFFERENT'))
    if not ok:
        failures += 1


def both(name, fn, *args, corners=0, **kw):
    """fn(module, *args) for the in-tree cv2 and for subpix, inputs copied for each."""
    def run(mod):
        a = [x.copy() if isinstance(x, np.ndarray) else x for x in args]
        return fn(mod, *a, **kw)
    same(name, run(cv2), run(subpix), corners)


# ---- the API: signatures of the docstrings, constants, the fields of CornerModelParams
api = ['cornerSubPixModel', 'cornerSubPixModelEx', 'cornerSubPixQuad', 'cornerPositionCRLB', 'cornerWeights',
       'solvePnPWeighted', 'solvePnPWeightedEx', 'renderChessboard', 'renderPlanarTarget', 'projectChessboardCorners']
for name in api:
    sig_cv2 = getattr(cv2, name).__doc__.strip().splitlines()[0].strip()
    # (subpix's docstring: nanobind's typed signature, then cv2's)
    sig_sp = getattr(subpix, name).__doc__.strip().splitlines()[2].strip()
    if sig_cv2 != sig_sp:
        print('signature differs:\n  cv2:    %s\n  subpix: %s' % (sig_cv2, sig_sp))
        failures += 1
consts = sorted(n for n in dir(cv2) if n.startswith('CORNER_'))
missing = [n for n in consts if getattr(subpix, n, None) != getattr(cv2, n)]
extra = [n for n in dir(subpix) if n.startswith('CORNER_') and n not in consts]
fields = lambda p: sorted(n for n in dir(p) if not n.startswith('_'))
pf_cv2, pf_sp = fields(cv2.CornerModelParams()), fields(subpix.CornerModelParams())
print('API: %d functions, %d constants, %d CornerModelParams fields; missing or different: %s; extra: %s; fields %s'
      % (len(api), len(consts), len(pf_cv2), missing or 'none', extra or 'none',
         'equal' if pf_cv2 == pf_sp else 'DIFFERENT: %s vs %s' % (pf_cv2, pf_sp)))
failures += bool(missing) + bool(extra) + (pf_cv2 != pf_sp)
for f in pf_cv2:
    a, b = getattr(cv2.CornerModelParams(), f), getattr(subpix.CornerModelParams(), f)
    if not (a == b if not isinstance(a, np.ndarray) else np.array_equal(a, b)) and not (a is None or b is None):
        print('default of %s differs: %r vs %r' % (f, a, b))
        failures += 1


def params(mod, **fields):
    p = mod.CornerModelParams()
    for k, v in fields.items():
        setattr(p, k, v)
    return p


def ex(mod, img, init, win, prm=None, **fields):
    return mod.cornerSubPixModelEx(img, init, win, (-1, -1), CRIT, params=params(mod, **fields))


# ---- rendered boards (the renderer itself compared first)
f = 260.0
K = np.array([[f, 0, 200.0], [0, f, 150.0], [0, 0, 1]])
rvec, tvec = np.array([0.15, -0.2, 0.08]), np.array([-5.0, -3.5, 12.0])
both('renderChessboard', lambda m: m.renderChessboard((0, 0, 400, 300), K, None, rvec, tvec, (10, 7), 1.0, 35, 215, 1.0, 4))
both('projectChessboardCorners', lambda m: m.projectChessboardCorners(K, None, rvec, tvec, (10, 7), 1.0))
ideal = cv2.renderChessboard((0, 0, 400, 300), K, None, rvec, tvec, (10, 7), 1.0, 35, 215, 1.0, 4)
truth = cv2.projectChessboardCorners(K, None, rvec, tvec, (10, 7), 1.0).reshape(-1, 2)
rng = np.random.default_rng(7)
n = len(truth)
init = (truth + rng.uniform(-0.8, 0.8, truth.shape)).astype(np.float32).reshape(-1, 1, 2)
for noise in (0.0, 2.0, 8.0):
    img8 = np.clip(np.round(ideal + rng.normal(0, noise, ideal.shape)), 0, 255).astype(np.uint8)
    for w in (2, 3, 5, 7, 11):
        both('cornerSubPixModel 8U noise %g winSize %d' % (noise, w),
             lambda m, i, c: m.cornerSubPixModel(i, c, (w, w), (-1, -1), CRIT), img8, init, corners=n)
        both('cornerSubPixModelEx 8U noise %g winSize %d' % (noise, w), ex, img8, init, (w, w), corners=n)
img8 = np.clip(np.round(ideal + rng.normal(0, 3, ideal.shape)), 0, 255).astype(np.uint8)
both('16U', ex, img8.astype(np.uint16) * 257, init, (5, 5), corners=n)
both('32F', ex, ideal.astype(np.float32) + rng.normal(0, 3, ideal.shape).astype(np.float32), init, (5, 5), corners=n)
both('64F', ex, img8.astype(np.float64), init, (5, 5), corners=n)
both('BGR 8U', ex, np.dstack([img8, np.roll(img8, 1, 0), img8]), init, (5, 5), corners=n)
both('BGRA 16U', ex, np.dstack([img8, img8, np.roll(img8, 1, 1), img8]).astype(np.uint16) * 250, init, (5, 5), corners=n)
both('zeroZone (1, 1)', lambda m, i, c: m.cornerSubPixModelEx(i, c, (5, 5), (1, 1), CRIT), img8, init, corners=n)
both('float64 corners', ex, img8, init.astype(np.float64), (5, 5), corners=n)
both('(N, 2) corners', ex, img8, init.reshape(-1, 2), (5, 5), corners=n)
both('criteria COUNT 3', lambda m, i, c: m.cornerSubPixModelEx(i, c, (5, 5), (-1, -1), (cv2.TERM_CRITERIA_COUNT, 3, 0)),
     img8, init, corners=n)
variants = {
    'tanh model': dict(model=cv2.CORNER_MODEL_TANH),
    'pixelQuadrature 3': dict(pixelQuadrature=3),
    'curvedEdges': dict(curvedEdges=True),
    'CORNER_TYPE_X': dict(cornerType=cv2.CORNER_TYPE_X),
    'CORNER_TYPE_L (no fallback)': dict(cornerType=cv2.CORNER_TYPE_L, gradientFallback=False),
    'CORNER_LIGHT_PLANES': dict(illumination=cv2.CORNER_LIGHT_PLANES),
    'censorClipped off': dict(censorClipped=False),
    'neighbourCells off': dict(neighbourCells=False),
    'useThreads off': dict(useThreads=False),
    'initialSigma 1': dict(initialSigma=1.0),
    'maxShift 1': dict(maxShift=1.0),
    'lens (cameraMatrix, distCoeffs)': dict(cameraMatrix=K, distCoeffs=np.array([-0.2, 0.05, 0.001, -0.002])),
}
for name, fields in variants.items():
    both('cornerSubPixModelEx %s' % name, ex, img8, init, (7, 7), corners=n, **fields)
# a bright ramp and clipping: the illumination planes and the censored likelihood
yy, xx = np.mgrid[0:300, 0:400].astype(np.float64)
lit = np.clip(np.round(ideal * (0.7 + 0.002 * xx) + 0.3 * yy + rng.normal(0, 2, ideal.shape)), 0, 255).astype(np.uint8)
both('ramp + clipping, winSize 11', ex, lit, init, (11, 11), corners=n)

# fisheye lens
D = np.array([0.02, -0.004, 0.0005, -0.00003])
Kf = np.array([[300.0, 0, 200], [0, 300, 150], [0, 0, 1]])
fe = cv2.renderChessboard((0, 0, 400, 300), Kf, D, rvec, tvec, (10, 7), 1.0, 35, 215, 1.0, 4, fisheye=True)
tf = cv2.projectChessboardCorners(Kf, D, rvec, tvec, (10, 7), 1.0, fisheye=True).reshape(-1, 2)
fe8 = np.clip(np.round(fe + rng.normal(0, 2, fe.shape)), 0, 255).astype(np.uint8)
fi = (tf + rng.uniform(-0.6, 0.6, tf.shape)).astype(np.float32).reshape(-1, 1, 2)
both('fisheye lens', ex, fe8, fi, (5, 5), corners=len(tf), cameraMatrix=Kf, distCoeffs=D, fisheye=True)

# a marker outline: cornerSubPixQuad
pattern = np.full((8, 8), 255, np.uint8)
pattern[1:7, 1:7] = 0
pattern[3:5, 3:5] = 255
Km = np.array([[120.0, 0, 50.3], [0, 120, 20.6], [0, 0, 1]])
mk = cv2.renderPlanarTarget((0, 0, 190, 190), Km, None, np.array([0, 0, 0.3]), np.array([0, 0, 1.0]), pattern, 1 / 8.0, 40, 210, 1.5, 8)
same('renderPlanarTarget', mk, subpix.renderPlanarTarget((0, 0, 190, 190), Km, None, np.array([0, 0, 0.3]),
                                                          np.array([0, 0, 1.0]), pattern, 1 / 8.0, 40, 210, 1.5, 8))
rot = np.array([[np.cos(0.3), -np.sin(0.3)], [np.sin(0.3), np.cos(0.3)]])
qt = np.array([120.0 * rot @ np.array(p) / 8 + [50.3, 20.6] for p in [(1, 1), (7, 1), (7, 7), (1, 7)]])
mk8 = np.clip(np.round(mk + rng.normal(0, 2, mk.shape)), 0, 255).astype(np.uint8)
qi = (qt + rng.uniform(-0.7, 0.7, qt.shape)).astype(np.float32).reshape(1, 4, 2)
both('cornerSubPixQuad', lambda m, i, c: m.cornerSubPixQuad(i, c, 5, CRIT), mk8, qi, corners=4)
both('cornerSubPixModelEx on the marker (L-corners)', ex, mk8, qi.reshape(-1, 1, 2), (6, 6), corners=4)

# weights, the bound, the weighted pose
c_ref, res = cv2.cornerSubPixModelEx(img8, init.copy(), (5, 5), (-1, -1), CRIT)
both('cornerWeights BOXPLOT', lambda m, r: m.cornerWeights(r), res, corners=n)
both('cornerWeights INFORMATION', lambda m, r: m.cornerWeights(r, method=cv2.CORNER_WEIGHTS_INFORMATION), res, corners=n)
both('cornerPositionCRLB', lambda m: m.cornerPositionCRLB((0.2, -0.1), 0.4, 2.0, 1.5, 90.0, 120.0, 5.0, (7, 7)))
both('cornerPositionCRLB L, clipped', lambda m: m.cornerPositionCRLB((0.2, -0.1), 0.4, 2.0, 1.5, 90.0, 200.0, 5.0, (7, 7),
                                                                     params(m, cornerType=cv2.CORNER_TYPE_L, clipLow=0.5, clipHigh=254.5)))
obj = np.array([[i % 9, i // 9, 0] for i in range(n)], np.float64)
obj = np.array([[i, j, 0] for j in range(6) for i in range(9)], np.float64)
cov = res[:, [cv2.CORNER_COL_COV_XX, cv2.CORNER_COL_COV_XY, cv2.CORNER_COL_COV_XY, cv2.CORNER_COL_COV_YY]].copy()
both('solvePnPWeighted (covariances)', lambda m, o, c, w: m.solvePnPWeighted(o, c, K, None, w), obj, c_ref, cov, corners=n)
both('solvePnPWeightedEx (covariances)', lambda m, o, c, w: m.solvePnPWeightedEx(o, c, K, None, w), obj, c_ref, cov, corners=n)
both('solvePnPWeighted (weights)', lambda m, o, c, w: m.solvePnPWeighted(o, c, K, None, m.cornerWeights(w)), obj, c_ref, res, corners=n)

# ---- OpenCV's photos: the chessboards' corners, and goodFeaturesToTrack's on other photos
import glob
import os
for fn in sorted(glob.glob(os.path.join(DATA, 'left[0-9]*.jpg'))):
    g = cv2.imread(fn, cv2.IMREAD_GRAYSCALE)
    ok, c = cv2.findChessboardCorners(g, (9, 6))
    if not ok:
        continue
    for w in (5, 11):
        both('%s winSize %d' % (os.path.basename(fn), w), ex, g, c, (w, w), corners=len(c))
for name in ('pic3.png', 'home.jpg', 'lena.jpg', 'building.jpg'):
    fn = os.path.join(DATA, name)
    if not os.path.exists(fn):
        continue
    g = cv2.imread(fn, cv2.IMREAD_GRAYSCALE)
    c = cv2.goodFeaturesToTrack(g, 300, 0.01, 10)
    for w in (5, 10):
        both('%s goodFeaturesToTrack winSize %d' % (name, w), ex, g, c, (w, w), corners=len(c))

print('%d corners compared, %d differences' % (compared, failures))
sys.exit(1 if failures else 0)
