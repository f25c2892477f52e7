#!/usr/bin/env python3
"""Runs one peer on every image of the manifest (in the peers' venv, not the system python).

usage: run_peer.py PEER manifest.json out.npz
Writes, per image, the corners the peer reports (N x 2, x y in the peer's own pixel convention;
0 x 2 when it finds no board) and its run time, and the images on which a second run on the same file
in the same process answered otherwise. Board detectors get the board size (inner corners).
"""
import importlib.util
import json
import os
import sys
import time

import cv2
import numpy as np


def peer_libcbdetect():
    from libCBDetect import Checkerboard

    def run(path, board):
        img = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        cb = Checkerboard()  # the package's defaults (polynomial_fit on), no windows/printing
        cb.show_processing = False
        cb.array_to_image(img.astype(np.float64).ravel(), img.shape[0], img.shape[1])
        cb.find_corners()
        cb.find_board_from_corners()
        n = cb.rows * cb.cols
        if n == 0:
            return np.zeros((0, 2))
        u, v = np.zeros(n), np.zeros(n)
        cb.get_board_corners(u, v)
        return np.c_[u, v]
    return run


def peer_pycbd():
    # PyCBD's default pipeline (CBDPipeline(expand=False, predict=False)) is exactly its
    # CheckerboardDetector; the module is loaded by path so that PyCBD.pipelines (torch, gpytorch,
    # matplotlib: only for the optional Gaussian-process enhancement) is not imported.
    import PyCBD
    base = os.path.dirname(PyCBD.__file__)
    spec = importlib.util.spec_from_file_location("pycbd_detector", os.path.join(base, "checkerboard_detection", "checkerboard_detector.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    det = mod.CheckerboardDetector()
    det.detector.show_processing = False

    def run(path, board):
        img = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        board_uv, board_xy, corners_uv = det.detect_checkerboard(img)
        return np.asarray(board_uv, float).reshape(-1, 2)
    return run


def peer_chess_corners():
    import chess_corners as cc
    cfg = cc.DetectorConfig.chess()
    ch = cfg.strategy.chess
    ch.refiner = cc.ChessRefiner.saddle_point()  # ChESS detector + its saddle-point refiner (defaults)
    cfg.strategy = cc.DetectionStrategy.from_chess(ch)
    det = cc.Detector(cfg)

    def run(path, board):
        img = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        return np.asarray(det.detect(np.ascontiguousarray(img)).xy, float).reshape(-1, 2)
    return run


def peer_pyboof():
    import pyboof as pb
    pb.set_max_threads(1)
    dets = {}

    def run(path, board):
        key = tuple(board)
        if key not in dets:
            # ConfigGridDimen counts squares: inner corners + 1
            dets[key] = pb.FactoryFiducialCalibration.chessboardX(pb.ConfigGridDimen(num_rows=board[1] + 1, num_cols=board[0] + 1, square_width=1.0))
        d = dets[key]
        # (pb.ndarray_to_boof of a float32 array gave no detections in PyBoof 0.43.1; loading the file works)
        d.detect(pb.load_single_band(path, np.float32))
        pts = sorted(d.detected_points)
        return np.array([(x, y) for i, x, y in pts], float).reshape(-1, 2)
    return run


def peer_checkerboard():
    import checkerboard

    def run(path, board):
        img = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        np.random.seed(0)  # the package samples gradient angles with np.random
        c, score = checkerboard.detect_checkerboard(img, tuple(board))
        if c is None:
            return np.zeros((0, 2))
        return np.asarray(c, float).reshape(-1, 2)
    return run


PEERS = {"libcbdetect": peer_libcbdetect, "pycbd": peer_pycbd, "chess_corners": peer_chess_corners,
         "pyboof": peer_pyboof, "checkerboard": peer_checkerboard}


def main(peer, manifest_path, out):
    cv2.setNumThreads(1)
    man = json.load(open(manifest_path))
    run = PEERS[peer]()
    res, times, errors, differs = {}, {}, {}, []

    def corners(im, board):
        try:
            p = run(im["path"], board)
        except Exception as e:  # a peer crashing on one image is a failure on that image
            errors[im["name"]] = repr(e)[:200]
            return np.zeros((0, 2))
        return p[np.all(np.isfinite(p), axis=1)] if len(p) else p

    for im in man["images"]:
        board = im.get("board", man["board"])
        t0 = time.perf_counter()
        p = corners(im, board)
        times[im["name"]] = time.perf_counter() - t0
        # the same file again in the same process: a peer whose answer changes is not repeatable
        again = corners(im, board)
        if p.shape != again.shape or not np.array_equal(p, again):
            differs.append(im["name"])
        res[im["name"]] = p
        print("%s %s %d corners %.2fs" % (peer, im["name"], len(p), times[im["name"]]), file=sys.stderr, flush=True)
    np.savez(out, **res)
    json.dump({"times": times, "errors": errors, "repeat_differs": differs}, open(out + ".json", "w"), indent=1)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
