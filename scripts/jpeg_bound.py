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
uniform-light model the fit uses) turned into each block's DCT, over the 4x4 blocks that hold the fit's 31x31 window
(one row and column more than the window: a bound for more data, so lower). The decoder's rounding to 8 bits is a
function of the bins and adds nothing. Three figures per quality, each the RMS over the scenes over the ideal
corner's bound (white noise, the 31x31 window; coverage.md's "xCRLB" column divides by the same):

  at the scene       the bound for estimators without bias at the scene itself; it depends on where each
                     coefficient's mean falls between its bin's edges, which a shift of a fraction of a pixel changes;
  averaged (van Trees)  [E I + J_prior]^-1 over a prior of the scene around it (Gaussian: position 0.5 px, the
                     angles 1 deg, the blur 0.05 px, offset and gain 2 levels; E I from PRIOR draws): the bound for any
                     estimator, biased or not, on average over the prior (an estimator given one image cannot know
                     the coefficients' places in their bins); the prior's own information J_prior is counted, so the
                     figure is a little lower than the data's alone;
  least squares      the model linearised at the truth fitted to DRAWS decoded images per scene (OpenCV's codec), and
                     the same draws through the bound's codec (exact DCT, round to the bin): the check that the
                     bound's codec is OpenCV's and how far the fit's least squares is from the bound.

Scenes as coverage.md's (sigma_f 1.5 px, sigma_n 5; edges 30-150 deg apart at a random angle, the corner within half
a pixel of the window's centre pixel, which lies on a block's corner as in the benchmark's patches; dark level
U(0, 63), bright U(191, 255); 4x4 supersampled pixel integration). Seeded; needs python3-numpy, python3-scipy and
python3-opencv (apt).
  python3 scripts/jpeg_bound.py [SCENES] [PRIOR] [DRAWS]      (defaults 200, 16, 100; prints doc/results/jpeg_bound.md)
"""

import cv2
import numpy as np
from scipy.stats import norm

from jpeg_weighting import N, NOISE, SIGMA_F, WIN, arguments, jacobian

# ITU-T T.81 Annex K's luminance table, which libjpeg scales by the quality
LUMA = np.array([[16, 11, 10, 16, 24, 40, 51, 61], [12, 12, 14, 19, 26, 58, 60, 55], [14, 13, 16, 24, 40, 57, 69, 56],
                 [14, 17, 22, 29, 51, 87, 80, 62], [18, 22, 37, 56, 68, 109, 103, 77], [24, 35, 55, 64, 81, 104, 113, 92],
                 [49, 64, 78, 87, 103, 121, 120, 101], [72, 92, 95, 98, 112, 100, 103, 99]], float)
BLOCKS = (slice(8, 40),) * 2   # the 4x4 blocks that hold the window (pixels 9..39 of the 48x48 patch)
S2 = NOISE ** 2 + 1 / 12       # the coefficients' noise variance: the sensor's and the 8-bit rounding
PRIOR_SD = np.array([0.5, 0.5, np.radians(1), np.radians(1), 0.05, 2, 2])  # x, y, the angles, blur, offset, gain


def steps(quality):
    """libjpeg's quantisation steps for the quality (jpeg_quality_scaling, baseline: 1..255)"""
    scale = 5000 / quality if quality < 50 else 200 - 2 * quality
    return np.clip(np.floor((LUMA * scale + 50) / 100), 1, 255)


def blocks(img):
    """the orthonormal DCT of each 8x8 block of a 32x32 image, (16, 8, 8)"""
    img = img.astype(np.float32)
    return np.array([cv2.dct(np.ascontiguousarray(img[y:y + 8, x:x + 8])) for y in range(0, 32, 8) for x in range(0, 32, 8)])


def unblocks(co):
    """the inverse of blocks()"""
    out = np.zeros((32, 32))
    for i, c in enumerate(co):
        out[(i // 4) * 8:(i // 4) * 8 + 8, (i % 4) * 8:(i % 4) * 8 + 8] = cv2.idct(c.astype(np.float32))
    return out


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


def information(p, q):
    """the JPEG image's Fisher information about the model's 7 parameters at scene p, over BLOCKS"""
    J, f = jacobian(p, BLOCKS, planes=False)
    Jd = np.stack([blocks(col.reshape(32, 32)).ravel() for col in J.T], 1)
    F = fisher(blocks(f[BLOCKS] - 128).ravel().astype(float), np.tile(q.ravel(), 16))
    return Jd.T @ (Jd * F[:, None])


def position(C):
    return np.trace(np.linalg.inv(C)[:2, :2])


def main():
    scenes, prior, draws = arguments(200, 16, 100)
    print("### The Cramér–Rao bound of a JPEG image of the corner")
    print()
    print(f"Regenerate: `python3 scripts/jpeg_bound.py {scenes} {prior} {draws}` (OpenCV {cv2.__version__}'s JPEG codec; the "
          "script's docstring has the derivation). JPEG rounds each 8×8 block's DCT coefficients to multiples of the "
          "quality's steps, so each coefficient says only which bin its noisy value fell in; that interval observation's "
          "Fisher information gives the Cramér–Rao bound of the image the codec leaves. The position's bound for the "
          "uniform-light model that the fit uses, from the 4×4 blocks that hold the 31×31 window, RMS over "
          f"{scenes} scenes of coverage.md's protocol (σ_f = 1.5 px, σ_n = {NOISE:g}). First, the codec's cost: that bound over the ideal "
          "corner's bound from the same blocks (white noise and the 8-bit rounding). Then each figure over the ideal bound "
          "of the 31×31 window, the denominator of coverage.md's ×CRLB column (the blocks hold one row and column "
          "more than the window, so these bounds are a little lower than the window's own): the bound at the scene "
          "(for estimators without bias there); the bound averaged over a prior of the scene around it (van Trees, for "
          "any estimator on average over the prior: Gaussian, 0.5 px in position, 1° in the angles, 0.05 px in the blur, "
          f"2 levels in offset and gain, {prior} draws; an estimator given one image cannot know where each "
          "coefficient's mean lies in its bin, which a fraction of a pixel changes); least squares with the model "
          f"linearised at the truth on the window, {draws} noise draws per scene through OpenCV's codec and the same draws "
          "through the bound's (exact DCT, round to the bin).")
    print()
    print("| JPEG quality | the codec's cost | bound at the scene (min – max over the scenes) | bound averaged over the prior | "
          "least squares, OpenCV's codec | least squares, the bound's codec |")
    print("|---|---|---|---|---|---|")
    for quality in (95, 75, 50):
        rng = np.random.default_rng(20261226 + quality)
        q = steps(quality)
        local, averaged, ideal, same, ls_cv, ls_model, per = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, []
        for _ in range(scenes):
            a = rng.uniform(0, np.pi)
            p = [a, a + rng.uniform(np.pi / 6, 5 * np.pi / 6), N / 2 + rng.uniform(-0.5, 0.5), N / 2 + rng.uniform(-0.5, 0.5),
                 rng.uniform(0, 63), rng.uniform(191, 255), SIGMA_F]
            Jw, f = jacobian(p, WIN, planes=False)
            Ai = np.linalg.inv(Jw.T @ Jw)
            b0 = S2 * np.trace(Ai[:2, :2])
            Jb, _ = jacobian(p, BLOCKS, planes=False)
            same += S2 * np.trace(np.linalg.inv(Jb.T @ Jb)[:2, :2])
            b1 = position(information(p, q))
            # E I over the prior: the parameters (x, y, angles, blur) drawn directly, offset and gain through the levels
            E = np.zeros((7, 7))
            for _ in range(prior):
                d = rng.normal(0, 1, 7) * PRIOR_SD
                pp = [p[0] + d[2], p[1] + d[3], p[2] + d[0], p[3] + d[1], p[4] + d[5] - d[6], p[5] + d[5] + d[6], p[6] + d[4]]
                E += information(pp, q) / prior
            b2 = position(E + np.diag(PRIOR_SD ** -2.0))
            local += b1; averaged += b2; ideal += b0; per.append(np.sqrt(b1 / b0))
            for _ in range(draws):
                g = np.clip(np.round(f + rng.normal(0, NOISE, f.shape)), 0, 255).astype(np.uint8)
                ok, buf = cv2.imencode(".jpg", g, [cv2.IMWRITE_JPEG_QUALITY, quality])
                dec = cv2.imdecode(buf, cv2.IMREAD_GRAYSCALE).astype(float)
                model = f.copy()  # (outside the blocks, which the window does not reach)
                model[BLOCKS] = 128 + unblocks(np.round(blocks(g[BLOCKS] - 128.0) / q) * q)
                e_cv, e_model = ((Ai @ Jw.T @ (img - f)[WIN].ravel())[:2] for img in (dec, model))
                ls_cv += e_cv @ e_cv / draws
                ls_model += e_model @ e_model / draws
        r = lambda v: np.sqrt(v / ideal)
        print(f"| {quality} | {np.sqrt(local / same):.3f}× | {r(local):.3f}× ({min(per):.3f} – {max(per):.3f}) | {r(averaged):.3f}× | {r(ls_cv):.3f}× | {r(ls_model):.3f}× |")


if __name__ == "__main__":
    main()
