# The pip package's own conventions (those of the cv2 bindings), beside whatever cv2 is installed:
# arrays shared or copied as cv2 does, outputs, errors, threads and the GIL, stubs, symbols.
# The module's behaviour itself: modules/subpix/misc/python/test/test_subpix.py (run on the package
# too), and the bit-identity with the in-tree cv2: python/tests/compare_intree.py.
import ast
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import subpix as sp

CRIT = (sp.TERM_CRITERIA_EPS + sp.TERM_CRITERIA_COUNT, 50, 1e-4)


def board(noise=2.0, seed=3, squares=(10, 7), size=(320, 240)):
    """A rendered 8-bit board, its true corners and starts 0.6 px off."""
    f = 300.0
    K = np.array([[f, 0, size[0] / 2], [0, f, size[1] / 2], [0, 0, 1]])
    rvec, tvec = np.array([0.1, -0.15, 0.05]), np.array([-squares[0] / 2, -squares[1] / 2, 14.0])
    img = sp.renderChessboard((0, 0) + size, K, None, rvec, tvec, squares, 1.0, 40, 210, 1.0, 4)
    truth = sp.projectChessboardCorners(K, None, rvec, tvec, squares, 1.0).reshape(-1, 2)
    rng = np.random.default_rng(seed)
    img = np.clip(np.round(img + rng.normal(0, noise, img.shape)), 0, 255).astype(np.uint8)
    init = (truth + rng.uniform(-0.6, 0.6, truth.shape)).astype(np.float32).reshape(-1, 1, 2)
    return img, truth, init


def rms(corners, truth):
    return float(np.sqrt(np.mean(np.sum((np.asarray(corners, np.float64).reshape(-1, 2) - truth) ** 2, axis=1))))


def test_float32_corners_are_refined_in_place():
    img, truth, init = board()
    c = init.copy()
    out = sp.cornerSubPixModel(img, c, (5, 5), (-1, -1), CRIT)
    assert out is c  # as cv2.cornerSubPix: the caller's array, written into
    assert rms(c, truth) < 0.05 < rms(init, truth)


def test_other_corner_arrays_are_copied_or_shared_as_cv2_does():
    img, truth, init = board()
    ref = sp.cornerSubPixModel(img, init.copy(), (5, 5), (-1, -1), CRIT)
    # a list: copied, the result a new array
    lst = init.reshape(-1, 2).tolist()
    out = sp.cornerSubPixModel(img, lst, (5, 5), (-1, -1), CRIT)
    assert isinstance(out, np.ndarray) and out.shape == (len(lst), 2)
    assert lst == init.reshape(-1, 2).tolist()
    junk = [np.full(len(lst) * 2, 7.0) for _ in range(100)]  # (the converted copy is gone: out owns its memory)
    np.testing.assert_allclose(out, ref.reshape(-1, 2), atol=1e-4)  # (refined in float64)
    del junk
    # a strided view: copied, the viewed array untouched
    big = np.zeros((init.shape[0], 1, 4), np.float32)
    big[:, :, ::2] = init
    view = big[:, :, ::2]
    out = sp.cornerSubPixModel(img, view, (5, 5), (-1, -1), CRIT)
    assert out is not view and np.array_equal(view, init)
    np.testing.assert_array_equal(out, ref)
    # read-only: copied
    ro = init.copy()
    ro.flags.writeable = False
    out = sp.cornerSubPixModel(img, ro, (5, 5), (-1, -1), CRIT)
    assert out is not ro and np.array_equal(ro, init)
    np.testing.assert_array_equal(out, ref)
    # an (N, 2) float32 array: shared (a 2-column matrix), refined in place
    flat = init.reshape(-1, 2).copy()
    assert sp.cornerSubPixModel(img, flat, (5, 5), (-1, -1), CRIT) is flat
    np.testing.assert_array_equal(flat, ref.reshape(-1, 2))


def test_image_types_and_channels():
    img, truth, init = board(noise=0.5)
    imgs = {
        'uint8': img,
        'uint16': img.astype(np.uint16) * 257,
        'float32': img.astype(np.float32),
        'float64': img.astype(np.float64),
        'bgr': np.dstack([img, img, img]),
        'bgra': np.dstack([img, img, img, np.full_like(img, 255)]),
        'roi': np.pad(img, 7)[7:-7, 7:-7],  # a view with a row step (shared, as cv2)
    }
    for name, im in imgs.items():
        c = sp.cornerSubPixModel(im, init.copy(), (5, 5), (-1, -1), CRIT)
        assert rms(c, truth) < 0.03, name
    # the gray BGR image is the same image: the same corners
    np.testing.assert_array_equal(sp.cornerSubPixModel(imgs['bgr'], init.copy(), (5, 5), (-1, -1), CRIT),
                                  sp.cornerSubPixModel(img, init.copy(), (5, 5), (-1, -1), CRIT))


def test_outputs_and_results():
    img, truth, init = board()
    c, res = sp.cornerSubPixModelEx(img, init.copy(), (5, 5), (-1, -1), CRIT)
    assert res.dtype == np.float64 and res.shape == (len(truth), sp.CORNER_RESULT_COLS)
    assert np.all(res[:, sp.CORNER_COL_STATUS] < sp.CORNER_FAILED)
    # a preallocated results array of the right shape and type is written into and returned
    pre = np.zeros_like(res)
    c2, res2 = sp.cornerSubPixModelEx(img, init.copy(), (5, 5), (-1, -1), CRIT, pre)
    assert res2 is pre
    np.testing.assert_array_equal(res2, res)
    # keywords of the cv2 bindings
    c3, res3 = sp.cornerSubPixModelEx(image=img, corners=init.copy(), winSize=(5, 5), zeroZone=(-1, -1),
                                      criteria=CRIT, params=sp.CornerModelParams())
    np.testing.assert_array_equal(res3, res)
    w = sp.cornerWeights(res)
    assert w.shape == (len(truth), 1) and w.dtype == np.float64
    b, cov = sp.cornerPositionCRLB((0.1, 0.2), 0.3, 1.9, 1.2, 80.0, 120.0, 2.0, (5, 5))
    assert isinstance(b, float) and cov.shape == (2, 2)
    obj = np.array([[i, j, 0] for j in range(6) for i in range(9)], np.float64)
    few = np.zeros(len(obj))
    few[:3] = 1  # 3 points of non-zero weight on a plane: no pose, nothing written (None, as cv2)
    ok, rvec, tvec = sp.solvePnPWeighted(obj, c[:54].reshape(-1, 2), np.eye(3), None, few)
    assert ok is False and rvec is None and tvec is None


def test_params_fields():
    p = sp.CornerModelParams()
    assert p.model == sp.CORNER_MODEL_EXACT and p.cornerType == sp.CORNER_TYPE_AUTO
    assert p.useThreads and p.gradientFallback and p.censorClipped and p.neighbourCells and not p.correlatedNoise
    assert p.cameraMatrix is None and p.distCoeffs is None
    K = np.array([[400.0, 0, 320], [0, 400, 240], [0, 0, 1]])
    p.cameraMatrix = K
    p.distCoeffs = [0.1, -0.02, 0, 0]
    np.testing.assert_array_equal(p.cameraMatrix, K)
    assert p.distCoeffs.shape == (4, 1)
    p.cameraMatrix = None
    assert p.cameraMatrix is None
    with pytest.raises(AttributeError):
        p.noSuchField = 1


def test_bad_input_raises_python_exceptions():
    img, truth, init = board()
    with pytest.raises(sp.error) as e:
        sp.cornerSubPixModel(img, init.copy(), (1, 1), (-1, -1), CRIT)
    assert 'winSize.width' in str(e.value)
    assert e.value.code < 0 and 'winSize.width' in e.value.msg and e.value.err  # cv2.error's attributes
    assert e.value.file.endswith('.cpp') and e.value.line > 0 and e.value.func
    with pytest.raises(sp.error):
        sp.cornerSubPixModel(img, np.zeros((3, 3), np.float32), (5, 5), (-1, -1), CRIT)
    with pytest.raises(TypeError, match='image'):
        sp.cornerSubPixModel('not an image', init.copy(), (5, 5), (-1, -1), CRIT)
    with pytest.raises(TypeError, match='image'):
        sp.cornerSubPixModel(img.astype(np.complex64), init.copy(), (5, 5), (-1, -1), CRIT)
    with pytest.raises(TypeError):
        sp.cornerSubPixModel(img, init.copy(), (5.5, 5), (-1, -1), CRIT)  # a Size of floats (as cv2)
    with pytest.raises(TypeError):
        sp.cornerSubPixModel(img, init.copy(), (5, 5), (-1, -1))  # a missing argument
    with pytest.raises(TypeError, match='image: more than 3 dimensions'):
        sp.cornerSubPixModel(np.zeros((4, 4, 4, 4), np.uint8), init.copy(), (5, 5), (-1, -1), CRIT)
    with pytest.raises(sp.error):
        sp.cornerSubPixModel(np.zeros((0, 0), np.uint8), init.copy(), (5, 5), (-1, -1), CRIT)
    nan = init.copy()
    nan[0] = np.nan  # a per-corner status, not an exception
    c, res = sp.cornerSubPixModelEx(img, nan, (5, 5), (-1, -1), CRIT)
    assert res[0, sp.CORNER_COL_STATUS] == sp.CORNER_OUTSIDE and np.isnan(c[0]).all()


def test_results_do_not_depend_on_threads():
    img, truth, init = board(squares=(16, 12), size=(480, 360))
    n0 = sp.getNumThreads()
    try:
        outs = []
        for n in (1, 2, 0, -1):
            sp.setNumThreads(n)
            outs.append(sp.cornerSubPixModelEx(img, init.copy(), (5, 5), (-1, -1), CRIT))
        p = sp.CornerModelParams()
        p.useThreads = False
        outs.append(sp.cornerSubPixModelEx(img, init.copy(), (5, 5), (-1, -1), CRIT, params=p))
    finally:
        sp.setNumThreads(n0)
    for c, r in outs[1:]:
        np.testing.assert_array_equal(c, outs[0][0])
        np.testing.assert_array_equal(r, outs[0][1])


def test_the_gil_is_released_during_the_fit():
    # the main thread counts while another thread is inside one long call: with the GIL released it
    # keeps its pace through the call; with the GIL held it could not run inside the call at all
    # (but for one switch interval, 5 ms, at each end)
    img, truth, init = board(squares=(40, 30), size=(1600, 1200))
    p = sp.CornerModelParams()
    p.useThreads = False
    p.pixelQuadrature = 4  # a slower fit: a longer call
    inside = [False]
    span = []

    def work():
        c = init.copy()
        inside[0] = True
        t0 = time.perf_counter()
        sp.cornerSubPixModelEx(img, c, (11, 11), (-1, -1), CRIT, params=p)
        span.append(time.perf_counter() - t0)
        inside[0] = False

    def pace(seconds):
        n, end = 0, time.perf_counter() + seconds
        while time.perf_counter() < end:
            n += 1
        return n / seconds

    rate = pace(0.05)  # counts per second, alone
    t = threading.Thread(target=work)
    t.start()
    counted = 0
    while t.is_alive():
        time.perf_counter()  # (the same loop body as pace's)
        if inside[0]:
            counted += 1
    t.join()
    held = rate * 2 * sys.getswitchinterval()  # the most it could count with the GIL held
    assert span[0] > 10 * 2 * sys.getswitchinterval(), span  # a call long enough to tell
    assert counted > 2 * held, (counted, held, span)


def test_docstrings_and_stubs():
    # (nanobind's typed signature, then cv2's, then the text)
    assert 'cornerSubPixModel(image, corners, winSize, zeroZone, criteria) -> corners' in sp.cornerSubPixModel.__doc__.splitlines()
    assert 'cornerSubPix' in sp.cornerSubPixModel.__doc__
    pkg = os.path.dirname(sp.__file__)
    for f in ('_subpix.pyi', '__init__.pyi', 'py.typed'):
        assert os.path.isfile(os.path.join(pkg, f)), f
    tree = ast.parse(open(os.path.join(pkg, '_subpix.pyi')).read())
    funcs = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
    classes = {n.name for n in ast.walk(tree) if isinstance(n, ast.ClassDef)}
    for name in ('cornerSubPixModel', 'cornerSubPixModelEx', 'cornerSubPixQuad', 'cornerWeights',
                 'solvePnPWeighted', 'solvePnPWeightedEx', 'cornerPositionCRLB', 'renderChessboard', 'renderPlanarTarget',
                 'projectChessboardCorners', 'setNumThreads', 'getNumThreads'):
        assert name in funcs, name
    assert 'CornerModelParams' in classes


def test_the_extension_exports_only_its_init_function():
    so = sp._subpix.__file__
    out = subprocess.run(['nm', '-D', '--defined-only', so], capture_output=True, text=True, check=True).stdout
    syms = [line.split()[-1] for line in out.splitlines() if line.strip()]
    assert syms == ['PyInit__subpix'], syms


SCRIPT = r'''
import sys, numpy as np
order = sys.argv[1]
mods = {}
for name in order.split(','):
    mods[name] = __import__(name)
cv2, sp = mods['cv2'], mods['subpix']
img = np.zeros((64, 64), np.uint8); img[:32, :32] = 200; img[32:, 32:] = 200
img = cv2.GaussianBlur(img, (0, 0), 1.2)
c = np.array([[[32.6, 31.4]]], np.float32)
crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 50, 1e-4)
a = sp.cornerSubPixModel(img, c.copy(), (5, 5), (-1, -1), crit)
b = cv2.cornerSubPix(img, c.copy(), (5, 5), (-1, -1), crit)
assert np.abs(a - 31.5).max() < 0.02 and np.abs(b - 31.5).max() < 0.05, (a, b)
cv2.setNumThreads(1)
assert sp.getNumThreads() != 1 or cv2.getNumThreads() == 1
try:
    cv2.cornerSubPix(img, c.copy(), (0, 0), (-1, -1), crit)
except cv2.error:
    pass
try:
    sp.cornerSubPixModel(img, c.copy(), (0, 0), (-1, -1), crit)
    raise SystemExit('no error')
except sp.error as e:
    assert not isinstance(e, cv2.error)
print(order, 'ok', cv2.__version__, sp.opencv_version)
'''


@pytest.mark.parametrize('order', ['cv2,subpix', 'subpix,cv2'])
def test_imports_beside_cv2_in_either_order(order):
    out = subprocess.run([sys.executable, '-c', SCRIPT, order], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith(order + ' ok')
