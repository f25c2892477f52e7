#!/usr/bin/env python3
"""The Cramer-Rao bound of a JPEG image of the corner: how close any estimator can come to the ideal corner's bound
once the codec has quantised the image (#37 item 1's JPEG 50 accuracy target).

JPEG (baseline, gray) cuts the image into 8x8 blocks, takes each block's orthonormal DCT and rounds coefficient
(u, v) to a multiple of its step q_uv (libjpeg's luminance table scaled for the quality). The sensor's noise is white,
so the coefficients' noise is white too and each decoded coefficient is an interval observation of mean + N(0, s^2):
it says only which bin [(k - 1/2) q, (k + 1/2) q) the noisy coefficient fell in. Its Fisher information about the mean
mu is

  F(mu) = sum_k (phi(z_k) - phi(z_k+1))^2 / (s^2 (Phi(z_k+1) - Phi(z_k))),   z_k = ((k - 1/2) q - mu) / s,

s^2 = sigma_n^2 + 1/12 (the 8-bit rounding; the ideal bound of the benchmarks counts it too). The corner's
information is J^T diag(F) J, J the model's columns (position, the two edge angles, the blur, offset, gain: the
uniform-light model the fit uses) turned into each block's DCT, over whole blocks. The decoder's rounding to 8 bits
is a function of the bins and adds nothing (the decoded pixels of a block hold at most its bins' information). The
figures per quality, each an RMS over the scenes (sums of variances, as coverage.md's ratio):

  the codec's cost   the bound at the scene over the ideal corner's bound (white noise of variance s^2) from the
                     same pixels: the 4x4 blocks that hold the 31x31 window centred on the corner's pixel;
  at the scene       the bound from those blocks for estimators without bias at the scene itself, over the ideal bound
                     of the centred window (coverage.md's "xCRLB" column divides by the window's); it depends on where
                     each coefficient's mean falls between its bin's edges, which a fraction of a pixel changes;
  averaged (van Trees)  [E I + J_prior]^-1 over a prior of the scene around it (Gaussian: position 0.5 px, the
                     angles 1 deg, the blur 0.05 px, offset and gain 2 levels; E I from PRIOR draws): the bound for any
                     estimator, biased or not, on average over the prior (one image does not tell the coefficients'
                     places in their bins); the prior's own information J_prior is counted, so the figure is a little
                     lower than the data's alone. From the 4x4 blocks (one row and column more than the centred window),
                     and from all the blocks that the fit's window touches when, as in coverage.md, it is centred on
                     the rounded initial corner (the truth +- 1 px), over that window's ideal bound: 4 or 5 blocks on
                     an axis, more pixels than the window, so a lower bound of the fit's (whose least squares reads the
                     window) and a loose one;
  least squares      the model linearised at the truth fitted on the centred window to DRAWS decoded images per scene
                     (OpenCV's codec), and the same draws through the bound's codec (exact DCT, round to the bin): the
                     check that the bound's codec is OpenCV's, and how far least squares is from the bound.

Scenes as coverage.md's (sigma_f 1.5 px, sigma_n 5; edges 30-150 deg apart at a random angle, the corner within half
a pixel of the window's centre pixel, which lies on a block's corner as in the benchmark's patches; dark level
U(0, 63), bright U(191, 255); 4x4 supersampled pixel integration). Seeded; needs python3-numpy, python3-scipy and
python3-opencv (apt).
  python3 scripts/jpeg_bound.py [SCENES] [PRIOR] [DRAWS]      (defaults 200, 16, 100; prints doc/results/jpeg_bound.md)
"""

import cv2
import numpy as np
from scipy.stats import norm

from jpeg_weighting import N, NOISE, SIGMA_F, arguments, jacobian

# ITU-T T.81 Annex K's luminance table, which libjpeg scales by the quality
LUMA = np.array([[16, 11, 10, 16, 24, 40, 51, 61], [12, 12, 14, 19, 26, 58, 60, 55], [14, 13, 16, 24, 40, 57, 69, 56],
                 [14, 17, 22, 29, 51, 87, 80, 62], [18, 22, 37, 56, 68, 109, 103, 77], [24, 35, 55, 64, 81, 104, 113, 92],
                 [49, 64, 78, 87, 103, 121, 120, 101], [72, 92, 95, 98, 112, 100, 103, 99]], float)
S2 = NOISE ** 2 + 1 / 12       # the coefficients' noise variance: the sensor's and the 8-bit rounding
PRIOR_SD = np.array([0.5, 0.5, np.radians(1), np.radians(1), 0.05, 2, 2])  # x, y, the angles, blur, offset, gain


def steps(quality):
    """libjpeg's quantisation steps for the quality (jpeg_quality_scaling, baseline: 1..255)"""
    scale = 5000 / quality if quality < 50 else 200 - 2 * quality
    return np.clip(np.floor((LUMA * scale + 50) / 100), 1, 255)


def blocks(img):
    """the orthonormal DCT of each 8x8 block of an image whose sides are multiples of 8, (blocks, 8, 8)"""
    img = img.astype(np.float32)
    return np.array([cv2.dct(np.ascontiguousarray(img[y:y + 8, x:x + 8]))
                     for y in range(0, img.shape[0], 8) for x in range(0, img.shape[1], 8)])


def unblocks(co, shape):
    """the inverse of blocks() for an image of that shape"""
    out = np.zeros(shape)
    per_row = shape[1] // 8
    for i, c in enumerate(co):
        out[(i // per_row) * 8:(i // per_row) * 8 + 8, (i % per_row) * 8:(i % per_row) * 8 + 8] = cv2.idct(c.astype(np.float32))
    return out


def cover(win):
    """the whole blocks that hold a window (slices of the patch, whose origin lies on the codec's grid)"""
    return tuple(slice(w.start // 8 * 8, (w.stop + 7) // 8 * 8) for w in win)


def window(cx, cy):
    """the fit's 31x31 window around pixel (cx, cy)"""
    return slice(cy - 15, cy + 16), slice(cx - 15, cx + 16)


CENTRED = window(N // 2, N // 2)  # the window centred on the corner's pixel (9..39 of the 48x48 patch)
BLOCKS = cover(CENTRED)            # its 4x4 blocks (8..39)


def fisher(mu, q):
    """the Fisher information about mu of the bin that mu + N(0, S2) falls in, bins of width q around multiples of q"""
    s = np.sqrt(S2)
    m = int(np.ceil(8 * s / q.min())) + 2  # the bins within 8 sigma
    k = np.floor(mu / q + 0.5)[:, None] + np.arange(-m, m + 1)
    lo, hi = ((k - 0.5) * q[:, None] - mu[:, None]) / s, ((k + 0.5) * q[:, None] - mu[:, None]) / s
    # each bin's probability from the nearer tail (the difference of two values near 1 loses its digits)
    p = np.where(lo > 0, norm.sf(lo) - norm.sf(hi), norm.cdf(hi) - norm.cdf(lo))
    d = norm.pdf(lo) - norm.pdf(hi)
    return (d * d / np.maximum(p, 1e-300)).sum(1) / S2


def information(p, q, region):
    """the JPEG image's Fisher information about the model's 7 parameters at scene p, from the blocks of region"""
    J, f = jacobian(p, region, planes=False)
    shape = f[region].shape
    Jd = np.stack([blocks(col.reshape(shape)).ravel() for col in J.T], 1)
    F = fisher(blocks(f[region] - 128).ravel().astype(float), np.tile(q.ravel(), Jd.shape[0] // 64))
    return Jd.T @ (Jd * F[:, None])


def ideal(p, region):
    """the ideal corner's position bound (white noise of variance S2) from the pixels of region"""
    J, _ = jacobian(p, region, planes=False)
    return S2 * np.trace(np.linalg.inv(J.T @ J)[:2, :2])


def position(C):
    """the position's bound (trace of its 2x2 block) from an information matrix"""
    return np.trace(np.linalg.inv(C)[:2, :2])


def main():
    scenes, prior, draws = arguments(200, 16, 100)
    print("### The Cramér–Rao bound of a JPEG image of the corner")
    print()
    print(f"Regenerate: `python3 scripts/jpeg_bound.py {scenes} {prior} {draws}` (OpenCV {cv2.__version__}'s JPEG codec; the "
          "script's docstring has the derivation). JPEG rounds each 8×8 block's DCT coefficients to multiples of the "
          "quality's steps, so each coefficient says only which bin its noisy value fell in; that interval observation's "
          "Fisher information gives the Cramér–Rao bound of the image the codec leaves: the position's bound for the "
          f"uniform-light model that the fit uses, RMS over {scenes} scenes of coverage.md's protocol (σ_f = 1.5 px, "
          f"σ_n = {NOISE:g}). The codec's cost: that bound over the ideal corner's bound (white noise and the 8-bit rounding) "
          "from the same pixels, the 4×4 blocks that hold the 31×31 window centred on the corner's pixel. The other bounds "
          "are over the ideal bound of the fit's 31×31 window, the denominator of coverage.md's ×CRLB column: at the scene "
          "(for estimators without bias there) and averaged over a prior of the scene around it (van Trees, for any "
          "estimator on average over the prior: Gaussian, 0.5 px in position, 1° in the angles, 0.05 px in the blur, "
          f"2 levels in offset and gain, {prior} draws; one image does not tell where each coefficient's mean lies in its "
          "bin, which a fraction of a pixel changes), from the 4×4 blocks of the centred window (one row and column more "
          "than the window) and from all the blocks that the fit's window touches when, as in coverage.md, it is "
          "centred on the rounded initial corner (the truth ± 1 px): 4 or 5 blocks on an axis, far more pixels than "
          "the window, so that bound is the lower. Least squares: the model linearised at the truth on the centred window, "
          f"{draws} noise draws per scene through OpenCV's codec and the same draws through the bound's (exact DCT, round "
          "to the bin).")
    print()
    print("| JPEG quality | the codec's cost | bound at the scene, 4×4 blocks (min – max over the scenes) | averaged over the "
          "prior, 4×4 blocks | averaged over the prior, the blocks the fit's window touches | least squares, OpenCV's codec | "
          "least squares, the bound's codec |")
    print("|---|---|---|---|---|---|---|")
    for quality in (95, 75, 50):
        rng = np.random.default_rng(20261226 + quality)
        q = steps(quality)
        t = dict.fromkeys(("local", "same", "ideal", "averaged", "touched", "ideal_init", "ls_cv", "ls_model"), 0.0)
        per = []
        for _ in range(scenes):
            a = rng.uniform(0, np.pi)
            p = [a, a + rng.uniform(np.pi / 6, 5 * np.pi / 6), N / 2 + rng.uniform(-0.5, 0.5), N / 2 + rng.uniform(-0.5, 0.5),
                 rng.uniform(0, 63), rng.uniform(191, 255), SIGMA_F]
            # the window the fit reads in coverage.md: centred on the rounded initial corner, the truth +- 1 px
            init = window(*(int(np.floor(c + rng.uniform(-1, 1) + 0.5)) for c in p[2:4]))
            b1 = position(information(p, q, BLOCKS))
            t["local"] += b1; t["same"] += ideal(p, BLOCKS); t["ideal"] += ideal(p, CENTRED); t["ideal_init"] += ideal(p, init)
            per.append(np.sqrt(b1 / ideal(p, CENTRED)))
            # E I over the prior: the parameters (x, y, angles, blur) drawn directly, offset and gain through the levels
            E, Et = np.zeros((7, 7)), np.zeros((7, 7))
            for _ in range(prior):
                d = rng.normal(0, 1, 7) * PRIOR_SD
                pp = [p[0] + d[2], p[1] + d[3], p[2] + d[0], p[3] + d[1], p[4] + d[5] - d[6], p[5] + d[5] + d[6], p[6] + d[4]]
                E += information(pp, q, BLOCKS) / prior
                Et += information(pp, q, cover(init)) / prior
            t["averaged"] += position(E + np.diag(PRIOR_SD ** -2.0))
            t["touched"] += position(Et + np.diag(PRIOR_SD ** -2.0))
            Jw, f = jacobian(p, CENTRED, planes=False)
            G = np.linalg.solve(Jw.T @ Jw, Jw.T)[:2]  # the linearised least squares' position
            for _ in range(draws):
                g = np.clip(np.round(f + rng.normal(0, NOISE, f.shape)), 0, 255).astype(np.uint8)
                ok, buf = cv2.imencode(".jpg", g, [cv2.IMWRITE_JPEG_QUALITY, quality])
                dec = cv2.imdecode(buf, cv2.IMREAD_GRAYSCALE).astype(float)
                model = f.copy()  # (outside the blocks, which the window does not reach)
                model[BLOCKS] = 128 + unblocks(np.round(blocks(g[BLOCKS] - 128.0) / q) * q, model[BLOCKS].shape)
                for img, key in ((dec, "ls_cv"), (model, "ls_model")):
                    e = G @ (img - f)[CENTRED].ravel()
                    t[key] += e @ e / draws
        r = lambda key, over="ideal": np.sqrt(t[key] / t[over])
        print(f"| {quality} | {r('local', 'same'):.3f}× | {r('local'):.3f}× ({min(per):.3f} – {max(per):.3f}) | {r('averaged'):.3f}× | "
              f"{r('touched', 'ideal_init'):.3f}× | {r('ls_cv'):.3f}× | {r('ls_model'):.3f}× |")


if __name__ == "__main__":
    main()
