#!/usr/bin/python3
"""mrcal on the corners of subpix_calibrate --mrcal-corners: with the model's weights, without them, and
with cv::cornerSubPix's corners; on OpenCV's left/right photos and on rendered views of a known camera.

  /usr/bin/python3 scripts/mrcal_compare.py BUILD_DIR OUT_DIR     (scripts/mrcal_compare.sh runs it)

For each set of corners, Debian's mrcal-calibrate-cameras (mrcal 2.2, its default solve: outlier rejection,
regularization, the board's warp) calibrates from all the views and from two disjoint halves (the even and
the odd views). Printed: the points mrcal used and the outliers it rejected beyond the self-check's, the RMS
reprojection residual per corner (px, unweighted: |q - q_observed| over mrcal's inliers), mrcal.projection_diff
of the two halves (the cross-validation difference) and, for the rendered views, of each calibration against
the camera that rendered them. A projection difference is the median over mrcal's 60 x 45 grid of the imager,
at infinity, the two models lined up by mrcal's implied transformation (its default without uncertainties:
fitted within min(width, height) / 6 of the centre).
"""
import glob
import os
import subprocess
import sys

import numpy as np
import mrcal

BOARD = (9, 6)
LENS = "LENSMODEL_OPENCV5"   # k1 k2 p1 p2 k3: subpix_calibrate's standard model (cv::calibrateCamera's)
# the rendered views' camera (samples/subpix_calibrate.cpp renderViews): 640 x 480, f 520 px, k1 -0.25, k2 0.05
TRUTH = np.array([520.0, 520.0, 320.0, 240.0, -0.25, 0.05, 0.0, 0.0, 0.0])


def run(cmd, log):
    with open(log, "w") as f:
        p = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if p.returncode not in (0, 3):  # subpix_calibrate: 3 = some inputs skipped
        sys.exit(f"mrcal_compare: {' '.join(cmd)} failed ({p.returncode}), see {log}")


def read_cache(path):
    """the rows of a corners cache, grouped by image in file order"""
    views = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            name = line.split()[0]
            views.setdefault(name, []).append(line)
    return views


def write_cache(path, views, names, unit_weights=False):
    with open(path, "w") as f:
        f.write("# filename x y weight\n")
        for n in names:
            for line in views[n]:
                fl = line.split()
                if unit_weights and fl[3] != "-":
                    fl[3] = "1"
                f.write(" ".join(fl) + "\n")


def calibrate(cache, image_glob, focal, spacing, outdir):
    os.makedirs(outdir, exist_ok=True)
    run(["mrcal-calibrate-cameras", "--corners-cache", cache, "--corners-cache-has-weights", "--lensmodel", LENS,
         "--focal", str(focal), "--object-spacing", str(spacing), "--object-width-n", str(BOARD[0]),
         "--object-height-n", str(BOARD[1]), "--outdir", outdir, image_glob], os.path.join(outdir, "log.txt"))
    return mrcal.cameramodel(os.path.join(outdir, "camera-0.cameramodel"))


def stats(model, given_rejects):
    oi = model.optimization_inputs()
    w = oi["observations_board"][..., 2].ravel()
    inl = w > 0
    e = mrcal.residuals_chessboard(oi) / w[inl, None]  # mrcal's residuals are weight * (q - q_observed)
    return dict(used=int(inl.sum()), outliers=int((~inl).sum()) - given_rejects,
                rms=float(np.sqrt((e ** 2).sum(1).mean())))


def diff(a, b):
    np.random.seed(0)  # mrcal's implied transformation starts from a random rotation: seeded, the digits repeat
    d = mrcal.projection_diff((a, b), use_uncertainties=False)[0]
    return float(np.median(d))


def study(name, build, out, args, image_glob, focal, spacing, truth=None):
    d = os.path.join(out, name)
    os.makedirs(d, exist_ok=True)
    cache = os.path.join(d, "corners.vnl")
    run([os.path.join(build, "samples", "subpix_calibrate"), "--mrcal-corners", cache, "--out", os.path.join(d, "cal.yml")] + args,
        os.path.join(d, "subpix_calibrate.txt"))
    if image_glob is None:  # the default data: OpenCV's left*.jpg where subpix_calibrate found them
        image_glob = os.path.join(os.path.dirname(next(iter(read_cache(cache)))), "left*.jpg")
    sets = [("cornerSubPixModel EXACT", "model's weights", read_cache(cache), False),
            ("cornerSubPixModel EXACT", "none (1)", read_cache(cache), True),
            ("cv::cornerSubPix", "none (1)", read_cache(os.path.join(d, "corners.cornersubpix.vnl")), False)]
    rows = []
    for k, (corners, weights, views, unit) in enumerate(sets):
        names = list(views)
        rejects = sum(l.split()[3] == "-" and l.split()[1] != "-" for n in names for l in views[n])
        models = []
        for part, sel in (("all", names), ("even", names[0::2]), ("odd", names[1::2])):
            c = os.path.join(d, f"set{k}_{part}.vnl")
            write_cache(c, views, sel, unit)
            models.append(calibrate(c, image_glob, focal, spacing, os.path.join(d, f"set{k}_{part}")))
        s = stats(models[0], rejects)
        row = [corners, weights, f"{len(names)}", f"{rejects}", f"{s['used']}", f"{s['outliers']}", f"{s['rms']:.4f}",
               f"{diff(models[1], models[2]):.4f}"]
        if truth is not None:
            true = mrcal.cameramodel(intrinsics=(LENS, truth), imagersize=models[0].imagersize())
            row += [f"{diff(models[0], true):.4f}", f"{diff(models[1], true):.4f} / {diff(models[2], true):.4f}"]
        rows.append(row)
    return rows


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    build, out = sys.argv[1], sys.argv[2]
    head = ["corners", "weights", "views", "rejected by the self-check", "points mrcal used", "mrcal's outliers",
            "RMS residual px", "halves' projection diff px"]
    photos = [("OpenCV's left*.jpg (13 photos, 640 × 480)", "left", [], None, 530, 0.025)]
    sd = os.environ.get("SUBPIX_DATA")
    right = sorted(glob.glob(os.path.join(sd, "right[0-9]*.jpg"))) if sd else []
    if right:
        photos.append((f"OpenCV's right*.jpg ({len(right)} photos)", "right", right, os.path.join(sd, "right*.jpg"), 530, 0.025))
    for title, name, args, g, focal, spacing in photos:
        print(f"\n{title}; mrcal {LENS}, --focal {focal}\n")
        print("| " + " | ".join(head) + " |\n|" + "---|" * len(head))
        for r in study(name, build, out, args, g, focal, spacing):
            print("| " + " | ".join(r) + " |")
    print("\nColumns: the points mrcal used after its own outlier rejection, which also leaves out the self-check's rejects "
          "(`-` in the cache); the RMS residual per corner in pixels, unweighted (|q − q_observed| over mrcal's inliers; a "
          "weighted solve minimises the weighted residual, so its plain RMS can be larger); mrcal.projection_diff of the "
          "calibrations from the even and the odd views (median over a 60 × 45 grid of the imager, at infinity, lined up "
          "by mrcal's implied transformation) — the cross-validation difference.")
    rend = os.path.join(out, "rendered")
    print(f"\nRendered views of a known camera (subpix_calibrate --rendered 0.4 --views 24: 640 × 480, f = 520 px, "
          f"k1 = −0.25, k2 = 0.05, σ_f = 1 px, σ_n = 2); mrcal {LENS}, --focal 520\n")
    h = head + ["all views against the truth px", "even / odd half against the truth px"]
    print("| " + " | ".join(h) + " |\n|" + "---|" * len(h))
    for r in study("rendered", build, out, ["--rendered", "0.4", "--views", "24"],
                   os.path.join(rend, "rendered", "rendered*.png"), 520, 0.025, TRUTH):
        print("| " + " | ".join(r) + " |")
    print("\nThe last two columns: mrcal.projection_diff of each calibration against the camera that rendered the views, "
          "the same statistic as the halves' difference.")


if __name__ == "__main__":
    main()
