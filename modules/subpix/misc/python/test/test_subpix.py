#!/usr/bin/env python
# Python bindings of the subpix module: the in-tree cv2's (run by OpenCV's modules/python/test/test.py)
# or, beside a cv2 without the module (opencv-python from PyPI), the pip package subpix's (pytest).
import os
import numpy as np
import cv2 as cv

if hasattr(cv, 'cornerSubPixModel'):
    sp = cv  # the in-tree cv2
else:
    import subpix as sp  # the pip package beside any cv2
try:
    from tests_common import NewOpenCVTests
except ImportError:  # outside OpenCV's test runner
    import unittest
    NewOpenCVTests = unittest.TestCase


def scene(shift=(0.8, -0.6), noise=0.0, seed=1):
    # board corner (2, 2) at (31.3, 32.6), rotated by 0.3 rad about the optical axis (edges not
    # aligned with the pixel grid, see renderChessboard's note on supersampling)
    f, r = 40.0, 0.3
    x, y = 2 * np.cos(r) - 2 * np.sin(r), 2 * np.sin(r) + 2 * np.cos(r)
    K = np.array([[f, 0, 31.3 - f * x], [0, f, 32.6 - f * y], [0, 0, 1]])
    img = sp.renderChessboard((0, 0, 64, 64), K, None, np.array([0, 0, r]), np.array([0, 0, 1.0]),
                              (4, 4), 1.0, 40, 210, 1.0, 8)
    rng = np.random.default_rng(seed)
    img = np.clip(np.round(img + rng.normal(0, noise, img.shape)), 0, 255).astype(np.uint8)
    truth = np.array([31.3, 32.6])
    init = np.array([[truth + np.array(shift)]], np.float32)
    return img, truth, init


def opencv_sample(test, name):
    # OpenCV's samples/data: the test runner's --repo, or OPENCV_SAMPLES_DATA (the pip package's tests)
    if os.environ.get('OPENCV_SAMPLES_DATA'):
        path = os.path.join(os.environ['OPENCV_SAMPLES_DATA'], name)
    else:
        path = test.find_file('samples/data/' + name)
    img = cv.imread(path, cv.IMREAD_GRAYSCALE)
    test.assertIsNotNone(img, 'cannot read ' + path)
    return img


class subpix_test(NewOpenCVTests):

    def test_drop_in_signature(self):
        img, truth, init = scene()
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 50, 1e-4)
        out = sp.cornerSubPixModel(img, init.copy(), (10, 10), (-1, -1), crit)
        self.assertEqual(out.shape, init.shape)
        self.assertLess(np.linalg.norm(out.reshape(2) - truth), 0.01)

    def test_extended_results(self):
        img, truth, init = scene(noise=3.0)
        prm = sp.CornerModelParams()
        self.assertEqual(prm.model, sp.CORNER_MODEL_EXACT)
        prm.model = sp.CORNER_MODEL_TANH
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 50, 1e-4)
        corners, res = sp.cornerSubPixModelEx(img, init.copy(), (10, 10), (-1, -1), crit, params=prm)
        self.assertEqual(res.shape, (1, sp.CORNER_RESULT_COLS))
        self.assertLess(res[0, sp.CORNER_COL_STATUS], sp.CORNER_FAILED)
        self.assertGreater(res[0, sp.CORNER_COL_GAIN], 60)
        self.assertLess(np.linalg.norm(corners.reshape(2) - truth), 0.1)

    def test_corner_types_and_fallback(self):
        # one dark square (a 1x1 board): its corner (0, 0) at (30.4, 31.7) is an L-corner
        f, r = 40.0, 0.4
        K = np.array([[f, 0, 30.4], [0, f, 31.7], [0, 0, 1]])
        img = sp.renderChessboard((0, 0, 64, 64), K, None, np.array([0, 0, r]), np.array([0, 0, 1.0]),
                                  (1, 1), 1.0, 40, 210, 1.0, 8)
        img = np.clip(np.round(img), 0, 255).astype(np.uint8)
        init = np.array([[[30.9, 31.3]]], np.float32)
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 50, 1e-4)
        prm = sp.CornerModelParams()
        self.assertEqual(prm.cornerType, sp.CORNER_TYPE_AUTO)
        self.assertTrue(prm.gradientFallback)
        corners, res = sp.cornerSubPixModelEx(img, init.copy(), (8, 8), (-1, -1), crit, params=prm)
        self.assertEqual(res[0, sp.CORNER_COL_TYPE], sp.CORNER_TYPE_L)
        self.assertLess(res[0, sp.CORNER_COL_GAIN], 0)  # a dark wedge
        self.assertLess(np.linalg.norm(corners.reshape(2) - [30.4, 31.7]), 0.02)
        # forced to the X model, it does not explain the window: the gradient method, or kept
        prm.cornerType = sp.CORNER_TYPE_X
        prm.gradientFallback = False
        corners, res = sp.cornerSubPixModelEx(img, init.copy(), (8, 8), (-1, -1), crit, params=prm)
        self.assertEqual(res[0, sp.CORNER_COL_STATUS], sp.CORNER_MODEL_MISMATCH)
        np.testing.assert_array_equal(corners, init)
        prm.gradientFallback = True
        corners, res = sp.cornerSubPixModelEx(img, init.copy(), (8, 8), (-1, -1), crit, params=prm)
        self.assertEqual(res[0, sp.CORNER_COL_STATUS], sp.CORNER_GRADIENT)
        np.testing.assert_array_equal(corners, cv.cornerSubPix(img, init.copy(), (8, 8), (-1, -1), crit))

    def test_drop_in_never_moves_a_point_beyond_its_window(self):
        # goodFeaturesToTrack on OpenCV's photos: cv::cornerSubPix drifts some points farther than
        # winSize (it resets only beyond winSize on an axis); the drop-in keeps their input
        # (CORNER_DIVERGED) and moves no point farther than its window
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 100, 1e-4)
        far_csp = 0
        for name in ('building.jpg', 'blox.jpg', 'pic3.png', 'home.jpg'):
            gray = opencv_sample(self, name)
            c0 = cv.goodFeaturesToTrack(gray, 200, 0.01, 10)
            for win in (5, 10):
                g = cv.cornerSubPix(gray, c0.copy(), (win, win), (-1, -1), crit)
                m, res = sp.cornerSubPixModelEx(gray, c0.copy(), (win, win), (-1, -1), crit)
                dg = np.linalg.norm((g - c0).reshape(-1, 2), axis=1)
                dm = np.linalg.norm((m - c0).reshape(-1, 2), axis=1)
                far_csp += int(np.sum(dg > win))
                self.assertEqual(int(np.sum(dm > win)), 0, '%s, win %d' % (name, win))
                failed = res[:, sp.CORNER_COL_STATUS] >= sp.CORNER_FAILED
                np.testing.assert_array_equal(m.reshape(-1, 2)[failed], c0.reshape(-1, 2)[failed])
                # every point cv::cornerSubPix moved beyond the window and the fallback would return: kept
                grad_far = (dg > win) & (res[:, sp.CORNER_COL_TYPE] == sp.CORNER_TYPE_GRADIENT)
                self.assertTrue(np.all(res[grad_far, sp.CORNER_COL_STATUS] == sp.CORNER_DIVERGED))
        self.assertGreater(far_csp, 10)  # (the photos hold such points: the test can fail)

    def test_planar_target_renderer(self):
        # a chessboard pattern of cells renders exactly as renderChessboard
        f, r = 40.0, 0.3
        K = np.array([[f, 0, 12.0], [0, f, 9.0], [0, 0, 1]])
        pattern = np.array([[0 if (i + j) % 2 == 0 else 255 for i in range(4)] for j in range(4)], np.uint8)
        a = sp.renderChessboard((0, 0, 64, 64), K, None, np.array([0, 0, r]), np.array([0, 0, 1.0]), (4, 4), 1.0, 40, 210, 1.0, 4)
        b = sp.renderPlanarTarget((0, 0, 64, 64), K, None, np.array([0, 0, r]), np.array([0, 0, 1.0]), pattern, 1.0, 40, 210, 1.0, 4)
        np.testing.assert_array_equal(a, b)

    def test_quad_corners(self):
        # a dark 6x6-cell square (a marker's outline) on a bright 8x8-cell ground, 15 px cells,
        # rotated: its four corners from the whole edges, from starts 0.8 px off
        f, r = 120.0, 0.3
        K = np.array([[f, 0, 50.3], [0, f, 20.6], [0, 0, 1]])
        pattern = np.full((8, 8), 255, np.uint8)
        pattern[1:7, 1:7] = 0
        img = sp.renderPlanarTarget((0, 0, 190, 190), K, None, np.array([0, 0, r]), np.array([0, 0, 1.0]),
                                    pattern, 1 / 8.0, 40, 210, 1.5, 8)
        rot = np.array([[np.cos(r), -np.sin(r)], [np.sin(r), np.cos(r)]])
        truth = np.array([f * rot @ np.array(p) / 8 + [50.3, 20.6] for p in [(1, 1), (7, 1), (7, 7), (1, 7)]])
        init = (truth + [[0.8, -0.6], [-0.7, 0.5], [0.6, 0.8], [-0.5, -0.8]]).astype(np.float32).reshape(1, 4, 2)
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 100, 1e-6)
        corners, res = sp.cornerSubPixQuad(img, init.copy(), 5, crit)
        self.assertEqual(corners.shape, init.shape)
        self.assertEqual(res.shape, (4, sp.CORNER_RESULT_COLS))
        self.assertTrue(np.all(res[:, sp.CORNER_COL_STATUS] == sp.CORNER_CONVERGED))
        self.assertLess(np.abs(corners.reshape(4, 2) - truth).max(), 0.01)
        with self.assertRaises(sp.error):
            sp.cornerSubPixQuad(img, init[:, :3].copy(), 5, crit)

    def test_neighbouring_corners(self):
        # 12 px squares, winSize 11: the neighbours' edges are inside every window; passed in one
        # call, the corners bound each other's cells (CornerModelParams.neighbourCells, default on)
        f, z = 12.0 * 14, 14.0
        K = np.array([[f, 0, 96.0], [0, f, 84.0], [0, 0, 1]])
        rvec, tvec = np.array([0.05, -0.08, 0.1]), np.array([-6.0, -5.0, z])
        img = sp.renderChessboard((0, 0, 192, 168), K, None, rvec, tvec, (12, 10), 1.0, 30, 220, 1.0, 4)
        truth = sp.projectChessboardCorners(K, None, rvec, tvec, (12, 10), 1.0).reshape(-1, 2)
        rng = np.random.default_rng(12)
        img = np.clip(np.round(img + rng.normal(0, 3, img.shape)), 0, 255).astype(np.uint8)
        init = (truth + rng.uniform(-1, 1, truth.shape)).astype(np.float32).reshape(-1, 1, 2)
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 100, 1e-4)
        prm = sp.CornerModelParams()
        self.assertTrue(prm.neighbourCells)
        self.assertFalse(prm.correlatedNoise)  # (the covariance's correlated-noise term is asked for)
        rms = []
        for cells in (True, False):
            prm.neighbourCells = cells
            corners, res = sp.cornerSubPixModelEx(img, init.copy(), (11, 11), (-1, -1), crit, params=prm)
            rms.append(np.sqrt(np.mean(np.sum((corners.reshape(-1, 2) - truth) ** 2, axis=1))))
        self.assertLess(rms[0], 0.02)
        self.assertLess(rms[0], 0.6 * rms[1])

    def test_uneven_light_and_clipping(self):
        # an additive ramp of (1.2, -0.9) gray levels per px through the corner: the default call
        # frees the offset plane (result columns CORNER_COL_OFFSET_U/V), the paper's model is biased
        img, truth, init = scene(noise=0.0)
        yy, xx = np.mgrid[0:64, 0:64].astype(np.float64)
        rng = np.random.default_rng(5)
        lit = img.astype(np.float64) + 1.2 * (xx - truth[0]) - 0.9 * (yy - truth[1]) + rng.normal(0, 2, img.shape)
        lit = np.clip(np.round(lit), 0, 255).astype(np.uint8)
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 100, 1e-4)
        prm = sp.CornerModelParams()
        self.assertEqual(prm.illumination, sp.CORNER_LIGHT_AUTO)
        self.assertTrue(prm.censorClipped)
        corners, res = sp.cornerSubPixModelEx(lit, init.copy(), (15, 15), (-1, -1), crit, params=prm)
        err = np.linalg.norm(corners.reshape(2) - truth)
        self.assertLess(err, 0.03)
        self.assertAlmostEqual(res[0, sp.CORNER_COL_OFFSET_U], 1.2, delta=0.15)
        self.assertAlmostEqual(res[0, sp.CORNER_COL_OFFSET_V], -0.9, delta=0.15)
        prm.illumination = sp.CORNER_LIGHT_UNIFORM
        corners_u, _ = sp.cornerSubPixModelEx(lit, init.copy(), (15, 15), (-1, -1), crit, params=prm)
        self.assertGreater(np.linalg.norm(corners_u.reshape(2) - truth), 3 * err)
        prm = sp.CornerModelParams()
        prm.clipLow, prm.clipHigh = 200.0, 100.0
        with self.assertRaises(sp.error):
            sp.cornerSubPixModelEx(lit, init.copy(), (15, 15), (-1, -1), crit, params=prm)

    def test_position_crlb(self):
        # the bound of the default model, its covariance, and how it scales with the noise
        b, cov = sp.cornerPositionCRLB((0.2, -0.1), 0.4, 2.0, 1.5, 90.0, 120.0, 5.0, (7, 7))
        self.assertGreater(b, 0.01)
        self.assertLess(b, 0.1)
        self.assertAlmostEqual(b * b, cov[0, 0] + cov[1, 1], places=12)
        b2, _ = sp.cornerPositionCRLB((0.2, -0.1), 0.4, 2.0, 1.5, 90.0, 120.0, 10.0, (7, 7))
        self.assertAlmostEqual(b2, 2 * b, places=10)
        with self.assertRaises(sp.error):
            sp.cornerPositionCRLB((0, 0), 0.4, 2.0, 0.0, 90.0, 120.0, 5.0, (7, 7))

    def test_bad_input_raises(self):
        img, truth, init = scene()
        crit = (cv.TERM_CRITERIA_COUNT, 10, 0)
        with self.assertRaises(sp.error):
            sp.cornerSubPixModel(img, init.copy(), (1, 1), (-1, -1), crit)


    def test_known_lens(self):
        # a fisheye corner at a 60-degree field angle (f = 400 px, 50 px squares): the lens's bending
        # biases the straight-edge fit; given the lens (CornerModelParams) the fit is straight again
        D = np.array([0.02, -0.004, 0.0005, -0.00003])
        th = np.radians(60)
        ray = np.array([np.sin(th) * np.cos(0.5), np.sin(th) * np.sin(0.5), np.cos(th)])
        e1 = np.array([1.0, 0, 0]) - ray[0] * ray
        e1 /= np.linalg.norm(e1)
        R = np.column_stack([e1, np.cross(ray, e1), ray]) @ cv.Rodrigues(np.array([0.35, -0.35, 0.2]))[0]
        t = 160 * ray - R @ np.array([60.0, 60.0, 0])
        rvec = cv.Rodrigues(R)[0]
        K = np.array([[400.0, 0, 640], [0, 400, 480], [0, 0, 1]])
        truth = sp.projectChessboardCorners(K, D, rvec, t, (6, 6), 20.0, fisheye=True).reshape(-1, 2)[12]
        o = np.round(truth).astype(int) - 40
        img = sp.renderChessboard((int(o[0]), int(o[1]), 81, 81), K, D, rvec, t, (6, 6), 20.0, 40, 210, 1.0, 16, fisheye=True)
        Kp = K.copy()
        Kp[0, 2] -= o[0]
        Kp[1, 2] -= o[1]
        crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 100, 1e-4)
        init = np.array([[truth - o + (0.6, -0.4)]], np.float32)
        err = []
        for lens in (False, True):
            prm = sp.CornerModelParams()
            if lens:
                prm.cameraMatrix = Kp
                prm.distCoeffs = D
                prm.fisheye = True
            c, res = sp.cornerSubPixModelEx(img, init.copy(), (12, 12), (-1, -1), crit, params=prm)
            self.assertEqual(res[0, sp.CORNER_COL_STATUS], sp.CORNER_CONVERGED)
            err.append(np.linalg.norm(c.reshape(2) - (truth - o)))
        self.assertGreater(err[0], 0.02)
        self.assertLess(err[1], 0.1 * err[0])
        prm = sp.CornerModelParams()
        prm.distCoeffs = D  # no camera matrix
        with self.assertRaises(sp.error):
            sp.cornerSubPixModelEx(img, init.copy(), (12, 12), (-1, -1), crit, params=prm)

    def test_weights_and_weighted_pnp(self):
        K = np.array([[800, 0, 320], [0, 800, 240], [0, 0, 1]], np.float64)
        obj = np.array([[(i % 9) * 0.03, (i // 9) * 0.03, 0] for i in range(54)], np.float64)
        rvec, tvec = np.array([0.2, -0.3, 0.1]), np.array([0.05, -0.02, 1.2])
        img, _ = cv.projectPoints(obj, rvec, tvec, K, None)
        img[5] += 30.0  # an outlier
        rmse = np.ones(54)
        rmse[5] = 10.0  # its fit is poor
        w = sp.cornerWeights(rmse)
        self.assertEqual(w[5, 0], 0.0)
        self.assertEqual(w.sum(), 53)
        ok, r, t = sp.solvePnPWeighted(obj, img, K, None, w)
        self.assertTrue(ok)
        self.assertLess(np.linalg.norm(r.reshape(3) - rvec), 1e-8)
        self.assertLess(np.linalg.norm(t.reshape(3) - tvec), 1e-8)
        # the pose's covariance: from 2x2 image covariances (the outlier's all zero) on noisy points
        rng = np.random.default_rng(3)
        noisy = img.reshape(-1, 2) + rng.normal(0, 0.3, (54, 2))
        cov = np.tile([0.09, 0.0, 0.0, 0.09], (54, 1))
        cov[5] = 0
        ok, r, t, C, factor = sp.solvePnPWeightedEx(obj, noisy, K, None, cov)
        self.assertTrue(ok)
        self.assertEqual(C.shape, (6, 6))
        np.testing.assert_array_equal(C, C.T)
        self.assertGreater(np.linalg.eigvalsh(C).min(), 0)
        self.assertLess(abs(factor - 1), 0.4)  # chi^2 / (2m - 6) with the right covariances
        # its standard deviations bound the error (a 6-sigma test on one view)
        e = np.concatenate([r.reshape(3) - rvec, t.reshape(3) - tvec])
        self.assertLess(e @ np.linalg.solve(C, e), 36)
        with self.assertRaises(sp.error):
            sp.solvePnPWeightedEx(obj, noisy[:10], K, None, None)


if __name__ == '__main__':
    if sp is cv:
        NewOpenCVTests.bootstrap()
    else:
        unittest.main()
