#!/usr/bin/env python3
"""Calibrate a camera from chessboard photos with cv2.cornerSubPix and with cv2.cornerSubPixModel,
and compare (the Python side of samples/subpix_calibrate.cpp). Needs the cv2 of the in-tree build
(source <build>/setup_vars.sh).

    calibrate_compare.py [--board 9x6] image_or_folder ...
"""
import argparse
import glob
import os
import sys
import time

import numpy as np
import cv2 as cv


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--board', default='9x6', help='inner corners, WxH')
    ap.add_argument('inputs', nargs='+')
    args = ap.parse_args()
    board = tuple(int(v) for v in args.board.split('x'))
    files = []
    for p in args.inputs:
        files += sorted(glob.glob(os.path.join(p, '*.jpg')) + glob.glob(os.path.join(p, '*.png'))) if os.path.isdir(p) else [p]
    views = []
    for f in files:
        img = cv.imread(f, cv.IMREAD_GRAYSCALE)
        if img is None:
            print('warning: cannot read', f, file=sys.stderr)
            continue
        ok, corners = cv.findChessboardCorners(img, board)
        if not ok:
            print('warning: no %dx%d board in %s' % (board[0], board[1], f), file=sys.stderr)
            continue
        views.append((img, corners))
    if len(views) < 3:
        print('error: %d usable views, at least 3 are needed' % len(views), file=sys.stderr)
        return 1
    obj = np.zeros((board[0] * board[1], 3), np.float32)
    obj[:, :2] = np.mgrid[0:board[0], 0:board[1]].T.reshape(-1, 2)
    crit = (cv.TERM_CRITERIA_EPS + cv.TERM_CRITERIA_COUNT, 100, 1e-4)
    # window: half the smallest corner spacing minus one pixel, at most 15 (as subpix_calibrate)
    d = min(min(np.linalg.norm(np.diff(c.reshape(board[1], board[0], 2), axis=a), axis=2).min() for a in (0, 1))
            for _, c in views)
    w = int(max(2, min(15, np.floor(d / 2) - 1)))
    win = (w, w)
    print('window %dx%d' % (2 * w + 1, 2 * w + 1))
    size = views[0][0].shape[::-1]
    print('| method | RMS reproj. px | fx | fy | cx | cy | rejected | refine ms |')
    print('|---|---|---|---|---|---|---|---|')
    for name in ('cv2.cornerSubPix', 'cv2.cornerSubPixModel'):
        pts, rejected, t0 = [], 0, time.perf_counter()
        for img, c in views:
            if name == 'cv2.cornerSubPix':
                pts.append(cv.cornerSubPix(img, c.copy(), win, (-1, -1), crit))
            else:
                refined, res = cv.cornerSubPixModelEx(img, c.copy(), win, (-1, -1), crit)
                w = cv.cornerWeights(res)  # boxplot self-check of the fit RMSE
                rejected += int((w == 0).sum())
                pts.append(refined)
        ms = 1e3 * (time.perf_counter() - t0)
        rms, K, D, _, _ = cv.calibrateCamera([obj] * len(pts), pts, size, None, None)
        print('| %s | %.4f | %.2f | %.2f | %.2f | %.2f | %d | %.1f |' % (name, rms, K[0, 0], K[1, 1], K[0, 2], K[1, 2], rejected, ms))
    return 0


if __name__ == '__main__':
    sys.exit(main())
