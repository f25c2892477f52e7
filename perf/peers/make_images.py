#!/usr/bin/env python3
"""Writes the images of the peers comparison (system python + the subpix cv2).

Rendered boards (cv2.renderChessboard, 16x16 supersampled, exact truth from
cv2.projectChessboardCorners) for table 2 and for the pixel-centre check, and the list of OpenCV's
left*/right* photos for table 1. Output: <work>/manifest.json, <work>/truth.npz, <work>/img/*.
Seeded: the same files on every run.
"""
import json
import os
import sys

import cv2
import numpy as np

BOARD = (9, 6)            # inner corners
SQUARES = (BOARD[0] + 1, BOARD[1] + 1)
W, H = 640, 480
DARK, BRIGHT = 40.0, 210.0
PSF = 1.5
NOISE = 5.0
N_PER_COND = 8
SUPERSAMPLE = 16
CONDITIONS = ["ideal", "ramp10", "falloff20", "clip50", "jpeg75"]
COND_LABEL = {
    "ideal": "ideal (σ_psf 1.5 px, noise σ 5)",
    "ramp10": "additive ramp 10 % of contrast / 31 px",
    "falloff20": "falloff, gain plane 20 % / 31 px",
    "clip50": "bright clipped, 50 % over 255",
    "jpeg75": "JPEG quality 75",
}


def random_pose(rng, K, squares, square_px_range=(40, 55), margin=25):
    """A mild random pose: in-plane angle 5-35 deg (either sign, never axis-parallel), tilt up to 20 deg,
    square size in square_px_range at the board centre; the whole board inside the image with a margin."""
    f = K[0, 0]
    while True:
        a = np.deg2rad(rng.uniform(5, 35)) * rng.choice([-1, 1])
        tx, ty = np.deg2rad(rng.uniform(-20, 20, 2))
        R = cv2.Rodrigues(np.array([tx, 0, 0]))[0] @ cv2.Rodrigues(np.array([0, ty, 0]))[0] @ cv2.Rodrigues(np.array([0, 0, a]))[0]
        rvec = cv2.Rodrigues(R)[0].ravel()
        z = f / rng.uniform(*square_px_range)
        centre = np.array([squares[0] / 2.0, squares[1] / 2.0, 0])
        off = np.array([rng.uniform(-40, 40) * z / f, rng.uniform(-30, 30) * z / f, z])
        tvec = off - R @ centre
        outline = np.array([[0, 0, 0], [squares[0], 0, 0], [0, squares[1], 0], [squares[0], squares[1], 0]], float)
        p = cv2.projectPoints(outline, rvec, tvec, K, None)[0].reshape(-1, 2)
        if p[:, 0].min() > margin and p[:, 1].min() > margin and p[:, 0].max() < W - 1 - margin and p[:, 1].max() < H - 1 - margin:
            return rvec, tvec


def to_u8(img, rng):
    return np.clip(np.round(img + rng.normal(0, NOISE, img.shape)), 0, 255).astype(np.uint8)


def fit_range(img):
    """map the levels affinely into 0..255 where they left it (as doc/results/robustness.md)"""
    lo, hi = float(img.min()), float(img.max())
    if lo >= 0 and hi <= 255:
        return img
    nlo, nhi = max(lo, 0.0), min(hi, 255.0)
    return (img - lo) / (hi - lo) * (nhi - nlo) + nlo


def main(work, photo_dir):
    os.makedirs(os.path.join(work, "img"), exist_ok=True)
    cv2.setNumThreads(1)
    K = np.array([[900.0, 0, (W - 1) / 2.0], [0, 900.0, (H - 1) / 2.0], [0, 0, 1]])
    rng = np.random.default_rng(20240611)
    manifest = {"board": BOARD, "conditions": CONDITIONS, "cond_label": COND_LABEL, "images": []}
    truth = {}
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float64)
    rel = []  # falloff: the gain's relative slope at each corner, per 31 px
    for k in range(N_PER_COND):
        rvec, tvec = random_pose(rng, K, SQUARES)
        gt = cv2.projectChessboardCorners(K, None, rvec, tvec, SQUARES, 1.0).reshape(-1, 2)
        base = cv2.renderChessboard((0, 0, W, H), K, None, rvec, tvec, SQUARES, 1.0, DARK, BRIGHT, PSF, SUPERSAMPLE).astype(np.float64)
        clip_hi = 255.0 + 0.5 * (255.0 - DARK)
        clipped = cv2.renderChessboard((0, 0, W, H), K, None, rvec, tvec, SQUARES, 1.0, DARK, clip_hi, PSF, SUPERSAMPLE).astype(np.float64)
        th = rng.uniform(0, 2 * np.pi)
        t = (xx - W / 2.0) * np.cos(th) + (yy - H / 2.0) * np.sin(th)  # px along a random direction from the centre
        for cond in CONDITIONS:
            if cond == "ideal" or cond == "jpeg75":
                img = base
            elif cond == "ramp10":
                img = fit_range(base + 0.10 * (BRIGHT - DARK) * t / 31.0)
            elif cond == "falloff20":
                # a gain plane 1 + 0.2 t0 / 31 px, t0 from the image corner where the light is lowest (gain >= 1
                # on the whole image; a plane through the centre would turn negative on a whole board)
                t0 = t - t.min()
                img = fit_range(base * (1 + 0.20 * t0 / 31.0))
                tc = (gt[:, 0] - W / 2.0) * np.cos(th) + (gt[:, 1] - H / 2.0) * np.sin(th) - t.min()
                rel.extend(list(0.20 / (1 + 0.20 * tc / 31.0)))
            elif cond == "clip50":
                img = clipped
            u8 = to_u8(img, rng)
            name = "%s_%02d" % (cond, k)
            if cond == "jpeg75":
                path = os.path.join(work, "img", name + ".jpg")
                ok, buf = cv2.imencode(".jpg", u8, [cv2.IMWRITE_JPEG_QUALITY, 75])
                open(path, "wb").write(buf.tobytes())
            else:
                path = os.path.join(work, "img", name + ".png")
                cv2.imwrite(path, u8)
            truth[name] = gt
            manifest["images"].append({"name": name, "path": path, "set": "render", "cond": cond})
    # pixel-centre check: a large, noise-free board with many corners (17 x 12 inner corners, ~35 px squares)
    big = (18, 13)
    for k in range(2):
        while True:
            a = np.deg2rad(rng.uniform(8, 30)) * (1 if k == 0 else -1)
            rvec = np.array([0.0, 0.0, a])
            tvec = np.array([0.0, 0.0, 900.0 / 34.0]) - cv2.Rodrigues(rvec)[0] @ np.array([big[0] / 2.0, big[1] / 2.0, 0])
            Kb = np.array([[900.0, 0, 499.5 + rng.uniform(-0.5, 0.5)], [0, 900.0, 399.5 + rng.uniform(-0.5, 0.5)], [0, 0, 1]])
            break
        gt = cv2.projectChessboardCorners(Kb, None, rvec, tvec, big, 1.0).reshape(-1, 2)
        img = cv2.renderChessboard((0, 0, 1000, 800), Kb, None, rvec, tvec, big, 1.0, DARK, BRIGHT, PSF, SUPERSAMPLE)
        u8 = np.clip(np.round(img), 0, 255).astype(np.uint8)
        name = "centre_%d" % k
        path = os.path.join(work, "img", name + ".png")
        cv2.imwrite(path, u8)
        truth[name] = gt
        manifest["images"].append({"name": name, "path": path, "set": "centre", "cond": "centre", "board": [big[0] - 1, big[1] - 1]})
    for side in ("left", "right"):
        for i in range(1, 15):
            p = os.path.join(photo_dir, "%s%02d.jpg" % (side, i))
            if os.path.exists(p):
                manifest["images"].append({"name": os.path.basename(p), "path": p, "set": side, "cond": "photo"})
    manifest["falloff_rel_slope"] = [float(min(rel)), float(np.median(rel)), float(max(rel))]
    np.savez(os.path.join(work, "truth.npz"), **truth)
    json.dump(manifest, open(os.path.join(work, "manifest.json"), "w"), indent=1)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
