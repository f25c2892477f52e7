#!/usr/bin/env python3
"""Evaluates the peers comparison (system python + the subpix cv2) and writes doc/results/peers.md.

usage: evaluate.py WORK OUT.md PEER...    (WORK holds manifest.json, truth.npz, peer_<name>.npz,
versions.txt from scripts/peers.sh)
"""
import json
import os
import sys

import cv2
import numpy as np

CRIT = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-4)  # samples/subpix_calibrate.cpp
FCC_FLAGS = cv2.CALIB_CB_ADAPTIVE_THRESH + cv2.CALIB_CB_NORMALIZE_IMAGE
MATCH_PX = 2.0
FAIL_PX = 0.5
PEER_LABEL = {"libcbdetect": "libcbdetect 1.0.5", "pycbd": "PyCBD 1.5.1 (default pipeline)",
              "chess_corners": "chess-corners 1.6.0 (ChESS + saddle point)", "pyboof": "PyBoof 0.43.1 chessboardX",
              "checkerboard": "checkerboard 0.2.4"}
OURS = "cv2.cornerSubPixModel"
REFINE_ONLY = ("cv2.cornerSubPix", OURS)


def window_from_spacing(views, board):
    """samples/samples_utility.hpp windowFromSpacing: half the smallest neighbour spacing minus 1, 2..15"""
    dmin = 1e9
    for c in views:
        g = np.asarray(c, float).reshape(board[1], board[0], 2)
        dmin = min(dmin, np.linalg.norm(np.diff(g, axis=1), axis=2).min(), np.linalg.norm(np.diff(g, axis=0), axis=2).min())
    return max(2, min(15, int(np.floor(dmin / 2)) - 1))


def match(ref, pts):
    """for each reference corner the nearest reported corner within MATCH_PX (NaN where none)"""
    out = np.full((len(ref), 2), np.nan)
    if len(pts) == 0:
        return out
    d = np.linalg.norm(ref[:, None, :] - pts[None, :, :], axis=2)
    j = d.argmin(1)
    ok = d[np.arange(len(ref)), j] < MATCH_PX
    out[ok] = pts[j[ok]]
    return out


def main(work, out_md, peers):
    cv2.setNumThreads(1)
    man = json.load(open(os.path.join(work, "manifest.json")))
    truth = dict(np.load(os.path.join(work, "truth.npz")))
    board = tuple(man["board"])
    peer_raw = {p: dict(np.load(os.path.join(work, "peer_%s.npz" % p))) for p in peers}
    peer_meta = {p: json.load(open(os.path.join(work, "peer_%s.npz.json" % p))) for p in peers}
    images = {im["name"]: im for im in man["images"]}
    gray = {n: cv2.imread(im["path"], cv2.IMREAD_GRAYSCALE) for n, im in images.items()}

    # ---- OpenCV's detectors on every image
    fcc, sb = {}, {}
    for n, im in images.items():
        b = tuple(im.get("board", board))
        ok, c = cv2.findChessboardCorners(gray[n], b, flags=FCC_FLAGS)
        fcc[n] = c.reshape(-1, 2).astype(np.float64) if ok else np.zeros((0, 2))
        ok, c = cv2.findChessboardCornersSB(gray[n], b, flags=cv2.CALIB_CB_ACCURACY)  # (NORMALIZE_IMAGE biases it)
        sb[n] = c.reshape(-1, 2).astype(np.float64) if ok else np.zeros((0, 2))

    # ---- pixel-centre convention of each detector: mean offset vs the exact truth on the centre boards
    centre = [n for n, im in images.items() if im["set"] == "centre"]
    conv_rows, corr = [], {}
    win_c = window_from_spacing([truth[n] for n in centre], tuple(images[centre[0]]["board"]))
    dets = [("cv2.findChessboardCorners", fcc), ("cv2.findChessboardCornersSB ACCURACY", sb)] + [(p, peer_raw[p]) for p in peers]
    for name, res in dets:
        d = np.concatenate([match(truth[n], res[n]) - truth[n] for n in centre])
        ok = np.all(np.isfinite(d), axis=1)
        m = d[ok].mean(0) if ok.any() else np.array([np.nan, np.nan])
        c = np.array([-0.5 if abs(v - 0.5) < 0.15 else 0.5 if abs(v + 0.5) < 0.15 else 0.0 for v in m])
        corr[name] = c
        conv_rows.append((PEER_LABEL.get(name, name), int(ok.sum()), len(d), m, c))
    # ours and cv::cornerSubPix from truth + U(-1, 1) on the same boards, for reference
    rng = np.random.default_rng(7)
    for name in REFINE_ONLY:
        d = []
        for n in centre:
            init = (truth[n] + rng.uniform(-1, 1, truth[n].shape)).astype(np.float32).reshape(-1, 1, 2)
            f = cv2.cornerSubPix if name == "cv2.cornerSubPix" else cv2.cornerSubPixModel
            r = f(gray[n], init, (win_c, win_c), (-1, -1), CRIT)
            d.append(r.reshape(-1, 2) - truth[n])
        d = np.concatenate(d)
        conv_rows.append((name + " (from truth ± U(−1, 1))", len(d), len(d), d.mean(0), np.zeros(2)))
    for p in peers:
        peer_raw[p] = {n: v + corr[p] if len(v) else v for n, v in peer_raw[p].items()}
    fcc_c = {n: v + corr["cv2.findChessboardCorners"] if len(v) else v for n, v in fcc.items()}
    sb_c = {n: v + corr["cv2.findChessboardCornersSB ACCURACY"] if len(v) else v for n, v in sb.items()}

    lines = []
    W = lines.append
    W("### Corner refiners of other projects (PyPI) vs cv2.cornerSubPixModel")
    W("")
    W("Regenerate: `bash scripts/peers.sh` (a venv with the peers, pinned; each peer runs in its own process on the "
      "same image files; evaluation with the system python and this module's cv2). Not part of CI.")
    W("")
    W("Versions: " + open(os.path.join(work, "versions.txt")).read().strip().replace("\n", ", ") + ".")
    W("")
    W("Peers as called: libcbdetect: `Checkerboard()` with its defaults (polynomial_fit on), `find_corners`, "
      "`find_board_from_corners`; PyCBD: its default pipeline (`CBDPipeline()`: expand and predict off, i.e. its "
      "`CheckerboardDetector`: libcbdetect with normalisation, `strict_grow` off and rescaling to 400–2000 px; the "
      "Gaussian-process enhancement needs torch and was not run); chess-corners: `DetectorConfig.chess()` with "
      "`ChessRefiner.saddle_point()` (all other settings default; it reports every X-corner it finds, no board); "
      "PyBoof: `FactoryFiducialCalibration.chessboardX` (1 thread); checkerboard: `detect_checkerboard(gray, (9, 6))` "
      "with `np.random.seed(0)` per image. Corners of every detector are matched to the reference corners by nearest "
      "neighbour within %g px. OpenCV's refiners: criteria (COUNT+EPS, 100, 1e-4) and the window of "
      "samples/subpix_calibrate (`windowFromSpacing`); cv2.cornerSubPixModel is the default call (no self-check, no lens)."
      % MATCH_PX)
    W("")
    W("#### Pixel-centre convention (checked first)")
    W("")
    W("Two noise-free exact renders (17×12 inner corners, ~34 px squares, rotated 8–30°, σ_psf 1.5 px), mean offset "
      "(reported − truth) over the matched corners; OpenCV's convention is pixel centres at integer coordinates. A mean "
      "within 0.15 px of ±0.5 px is corrected by ∓0.5 px for that method everywhere below.")
    W("")
    W("| method | corners matched | mean dx px | mean dy px | correction applied |")
    W("|---|---|---|---|---|")
    for name, k, tot, m, c in conv_rows:
        cs = "none" if not c.any() else "x %+.1f, y %+.1f" % (c[0], c[1])
        W("| %s | %d / %d | %+.3f | %+.3f | %s |" % (name, k, tot, m[0], m[1], cs))
    W("")

    # ---- table 1: calibration on the photos
    summary = []
    for side in ("left", "right"):
        names = [n for n, im in images.items() if im["set"] == side]
        ref_views = [n for n in names if len(fcc[n])]
        win = window_from_spacing([fcc[n] for n in ref_views], board)
        obj = np.zeros((board[0] * board[1], 3), np.float32)
        obj[:, :2] = np.mgrid[0:board[0], 0:board[1]].T.reshape(-1, 2)
        size = gray[names[0]].shape[::-1]
        methods = {}
        methods["cv2.findChessboardCorners (no refinement)"] = {n: fcc[n] for n in ref_views}
        methods["cv2.cornerSubPix"] = {n: cv2.cornerSubPix(gray[n], fcc[n].astype(np.float32).reshape(-1, 1, 2).copy(), (win, win), (-1, -1), CRIT).reshape(-1, 2).astype(np.float64) for n in ref_views}
        methods[OURS] = {n: cv2.cornerSubPixModel(gray[n], fcc[n].astype(np.float32).reshape(-1, 1, 2).copy(), (win, win), (-1, -1), CRIT).reshape(-1, 2).astype(np.float64) for n in ref_views}
        methods["cv2.findChessboardCornersSB ACCURACY"] = {n: match(fcc[n], sb_c[n]) for n in ref_views}
        for p in peers:
            methods[PEER_LABEL[p]] = {n: match(fcc[n], peer_raw[p][n]) for n in ref_views}
        W("#### Table 1%s: calibration on OpenCV's %s*.jpg" % ("a" if side == "left" else "b", side))
        W("")
        W("%d photos, 9×6 board found by cv2.findChessboardCorners in %d (its corners are the reference order and the "
          "initial corners of the two refiners); window %d×%d (winSize %d); square size 1; "
          "cv2.calibrateCameraExtended, default model (k1, k2, p1, p2, k3), ± its std of the intrinsics. A view is "
          "used by a method only when all 54 corners are matched."
          % (len(names), len(ref_views), 2 * win + 1, 2 * win + 1, win))
        W("")
        W("| method | views used | corners missing in dropped views | RMS reproj. px | per-view RMS median | per-view RMS max | fx | fy | cx | cy | %s RMS on the same views |" % OURS)
        W("|---|---|---|---|---|---|---|---|---|---|---|")
        best = []
        for mname, res in methods.items():
            used = [n for n in ref_views if np.all(np.isfinite(res[n]))]
            miss = sum(int((~np.all(np.isfinite(res[n]), axis=1)).sum()) for n in ref_views if n not in used)
            dropped = [n for n in ref_views if n not in used]
            if len(used) < 3:
                W("| %s | %d / %d | %d | – | – | – | – | – | – | – | – |" % (mname, len(used), len(ref_views), miss))
                continue
            rms, K, D, rv, tv, sI, sE, pv = cv2.calibrateCameraExtended([obj] * len(used), [res[n].astype(np.float32).reshape(-1, 1, 2) for n in used], size, None, None)
            sI = sI.ravel()
            pv = pv.ravel()
            vu = "%d / %d" % (len(used), len(ref_views)) + ("" if not dropped else " (no " + ", ".join(dropped) + ")")
            ours_same = cv2.calibrateCameraExtended([obj] * len(used), [methods[OURS][n].astype(np.float32).reshape(-1, 1, 2) for n in used], size, None, None)[0]
            W("| %s | %s | %d | %.4f | %.3f | %.3f | %.2f±%.2f | %.2f±%.2f | %.2f±%.2f | %.2f±%.2f | %.4f |"
              % (mname, vu, miss, rms, np.median(pv), pv.max(), K[0, 0], sI[0], K[1, 1], sI[1], K[0, 2], sI[2], K[1, 2], sI[3], ours_same))
            best.append((rms, mname, len(used) == len(ref_views), ours_same))
        W("")
        best.sort()
        summary.append((side, best))

    # ---- table 2: rendered boards
    rnames = [n for n, im in images.items() if im["set"] == "render"]
    win_r = window_from_spacing([truth[n] for n in rnames], board)
    rng = np.random.default_rng(11)
    init = {n: (truth[n] + rng.uniform(-1, 1, truth[n].shape)) for n in rnames}
    rmethods = {}
    rmethods["cv2.findChessboardCorners (no refinement)"] = {n: match(truth[n], fcc_c[n]) for n in rnames}
    rmethods["cv2.cornerSubPix"] = {n: cv2.cornerSubPix(gray[n], init[n].astype(np.float32).reshape(-1, 1, 2).copy(), (win_r, win_r), (-1, -1), CRIT).reshape(-1, 2).astype(np.float64) for n in rnames}
    rmethods[OURS] = {n: cv2.cornerSubPixModel(gray[n], init[n].astype(np.float32).reshape(-1, 1, 2).copy(), (win_r, win_r), (-1, -1), CRIT).reshape(-1, 2).astype(np.float64) for n in rnames}
    rmethods["cv2.findChessboardCornersSB ACCURACY"] = {n: match(truth[n], sb_c[n]) for n in rnames}
    for p in peers:
        rmethods[PEER_LABEL[p]] = {n: match(truth[n], peer_raw[p][n]) for n in rnames}
    conds = man["conditions"]
    per = len([n for n in rnames if images[n]["cond"] == conds[0]])
    ncorn = per * board[0] * board[1]
    W("#### Table 2: rendered boards, exact ground truth")
    W("")
    W("%d images per condition (the same images for every method), 640×480, 9×6 inner corners, squares 40–55 px, "
      "in-plane angle 5–35°, tilt up to 20°, gray levels 40/210, σ_psf 1.5 px, Gaussian noise σ 5 gray levels, 16×16 "
      "supersampled (cv2.renderChessboard, truth cv2.projectChessboardCorners); %d corners per condition. Ramp: an "
      "additive plane in a random direction, 10 %% of the contrast per 31 px; falloff: gray levels × (1 + 0.2·t/31 px), "
      "t along a random direction from the image corner where the light is lowest (a plane through the centre "
      "would turn negative on a whole board), so the gain's slope relative to the local level is, at the corners, "
      "%.1f–%.1f %% / 31 px (median %.1f %%); both then mapped affinely into 0..255 where they "
      "left it. Clipped: bright level 255 + 50 %% of (255 − dark). JPEG: cv2.imencode quality 75. cv2.cornerSubPix and "
      "cv2.cornerSubPixModel start at truth + U(−1, 1) px (window %d×%d); the detectors (findChessboardCorners, SB, "
      "peers) run on the whole image. RMS of the radial error (px) over the corners that did not fail; fail = "
      "error > %.1f px or not found (board not detected, or no reported corner within %g px)."
      % (per, ncorn, 100 * man["falloff_rel_slope"][0], 100 * man["falloff_rel_slope"][2], 100 * man["falloff_rel_slope"][1], 2 * win_r + 1, 2 * win_r + 1, FAIL_PX, MATCH_PX))
    W("")
    W("| method | " + " | ".join("%s RMS | fail" % man["cond_label"][c] for c in conds) + " |")
    W("|---|" + "---|---|" * len(conds))
    cells = {}
    for mname, res in rmethods.items():
        row = []
        for c in conds:
            e = np.concatenate([np.linalg.norm(res[n] - truth[n], axis=1) for n in rnames if images[n]["cond"] == c])
            good = np.isfinite(e) & (e <= FAIL_PX)
            rms = float(np.sqrt(np.mean(e[good] ** 2))) if good.any() else float("nan")
            nf = int((~good).sum())
            cells[(mname, c)] = (rms, nf)
            row.append("%s | %d" % ("%.4f" % rms if np.isfinite(rms) else "–", nf))
        W("| %s | %s |" % (mname, " | ".join(row)))
    W("")

    # ---- summary, from the figures above
    W("#### Summary (generated from the tables above)")
    W("")
    for side, best in summary:
        full = [b for b in best if b[2]]
        s = "- Table 1%s (%s): lowest calibration RMS %.4f px: %s" % ("a" if side == "left" else "b", side, best[0][0], best[0][1])
        if not best[0][2]:
            s += " (on %s's views only, where %s has %.4f px)" % (best[0][1], OURS, best[0][3])
        ours = [b for b in best if b[1] == OURS][0]
        rank = [b[1] for b in best].index(OURS) + 1
        s += "; %s %.4f px (rank %d of %d)." % (OURS, ours[0], rank, len(best))
        if rank > 1:
            s += " Ours is not the lowest here."
        W(s)
    for c in conds:
        rows = [(cells[(m, c)][1], cells[(m, c)][0], m) for m in rmethods]
        byrms = sorted([r for r in rows if np.isfinite(r[1])], key=lambda r: r[1])
        o = cells[(OURS, c)]
        s = "- Table 2, %s: lowest RMS %.4f px: %s (%d fails)" % (man["cond_label"][c], byrms[0][1], byrms[0][2], byrms[0][0])
        if byrms[0][2] != OURS:
            s += "; %s %.4f px (%d fails): ours is not the lowest" % (OURS, o[0], o[1])
            if byrms[0][0] > o[1]:
                s += " (the lowest has more failures, whose corners are left out of its RMS)"
        else:
            second = byrms[1]
            s += "; next %s %.4f px (%d fails)" % (second[2], second[1], second[0])
        W(s + ".")
    W("- The refine-only methods start within 1 px of the truth and never miss a corner; the detectors must find the "
      "board themselves, so their failures include missed boards and corners.")
    n_images = len(man["images"])
    for p in peers:
        d = peer_meta[p].get("repeat_differs", [])
        W("- Run twice on each of the %d images in the same process, %s answered otherwise on %d%s." % (
            n_images, PEER_LABEL[p], len(d), (" (%s): its figures above are one run's, another's differ" % ", ".join(d[:6])
                                              + (", …" if len(d) > 6 else "")) if d else ""))
    errs = {p: peer_meta[p]["errors"] for p in peers if peer_meta[p]["errors"]}
    if errs:
        for p, e in errs.items():
            W("- %s raised on %d images (counted as not found), e.g. %s" % (PEER_LABEL[p], len(e), next(iter(e.values()))))
    W("")
    open(out_md, "w").write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
