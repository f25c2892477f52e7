#!/usr/bin/env python3
"""What a fit weighted by the noise's covariance could gain under JPEG (#37 item 1's JPEG 50 accuracy).

For the coverage study's corner (sigma_f 1.5 px, sigma_n 5, 31x31 window; edges at random angles 60-120 deg
apart, random sub-pixel centre, dark level U(0, 63), bright U(191, 255), 4x4 supersampled pixel integration), the
noise field nu = JPEG(round(f + noise)) - f is drawn many times per scene and its covariance measured over the
window (shrunk by 10 % towards its diagonal): the weights from the first half of the draws, S (the variance they
give) from the second. With the model linearised at the truth (position, the two edge
angles, the blur, offset, gain and the four illumination planes: 11 columns J), the position's variance of

  least squares                          A^-1 J^T S J A^-1                         (what the fit does),
  weights from S's stationary part       the sandwich with W = (S averaged per lag within 4 px)^-1
                                         (what correlatedNoise's estimate could weight with),
  weights from S itself                  the sandwich with W = S^-1                (GLS with S known: an oracle, S is
                                                                                    measured at the scene's exact position),

over that of white noise, sigma_n^2 (J^T J)^-1 (the ideal corner's bound), as RMS ratios over the scenes.
Seeded; needs python3-numpy, python3-scipy and python3-opencv (apt).
  python3 scripts/jpeg_weighting.py [SCENES] [DRAWS]      (defaults 8, 40000; prints doc/results/jpeg_weighting.md)
"""
import sys

import cv2
import numpy as np
from scipy.special import erf

N, HALF, SIGMA_F, NOISE = 48, 15, 1.5, 5.0
WIN = (slice(N // 2 - HALF, N // 2 + HALF + 1),) * 2
W = 2 * HALF + 1


def render(p, ss=4):
    """the corner's pixel averages (ss x ss points per pixel); p = angles a, b, centre x, y, levels lo, hi, blur"""
    a, b, cx, cy, lo, hi, sig = p
    y, x = np.mgrid[0:N * ss, 0:N * ss]
    x = (x + 0.5) / ss - 0.5 - cx
    y = (y + 0.5) / ss - 0.5 - cy
    c = erf((-np.sin(a) * x + np.cos(a) * y) / (np.sqrt(2) * sig)) * erf((-np.sin(b) * x + np.cos(b) * y) / (np.sqrt(2) * sig))
    c = c.reshape(N, ss, N, ss).mean((1, 3))
    return (lo + hi) / 2 + (hi - lo) / 2 * c


def jacobian(p, win=WIN, planes=True):
    """the linearised model's columns over win (the window by default): x, y, the angles, the blur, then offset,
    gain and (planes) the illumination planes; and the render"""
    cols = []
    for k in (2, 3, 0, 1, 6):
        step = 1e-4
        pp, pm = list(p), list(p)
        pp[k] += step
        pm[k] -= step
        cols.append(((render(pp) - render(pm)) / (2 * step))[win].ravel())
    f = render(p)
    c = ((f - (p[4] + p[5]) / 2) / ((p[5] - p[4]) / 2))[win]
    cols += [np.ones(c.size), c.ravel()]
    if planes:
        v, u = (np.mgrid[win] - N // 2).astype(float)
        cols += [u.ravel(), v.ravel(), (u * c).ravel(), (v * c).ravel()]
    return np.stack(cols, 1), f


def stationary(S, reach=4):
    """S averaged over each lag (dx, dy) within reach px (max norm), zero beyond"""
    idx = np.arange(W * W)
    dy = (idx // W)[:, None] - (idx // W)[None, :]
    dx = (idx % W)[:, None] - (idx % W)[None, :]
    out = np.zeros_like(S)
    for ly in range(-reach, reach + 1):
        for lx in range(-reach, reach + 1):
            m = (dy == ly) & (dx == lx)
            out[m] = S[m].mean()
    return out


def covariance(nu):
    """the draws' covariance over the window, shrunk by 10 % towards its diagonal"""
    d = nu - nu.mean(0)
    S = d.T @ d / (len(nu) - 1)
    return 0.9 * S + 0.1 * np.diag(np.diag(S))


def weighted(J, Wt, S):
    """the covariance of the fit weighted by Wt under noise of covariance S (the sandwich)"""
    B = np.linalg.inv(J.T @ Wt @ J)
    return B @ J.T @ Wt @ S @ Wt @ J @ B


def arguments(*defaults):
    """the command line's integers, each in place of its default"""
    given = [int(a) for a in sys.argv[1:1 + len(defaults)]]
    return given + list(defaults[len(given):])


def main():
    scenes, draws = arguments(8, 40000)
    print("### What a weighted fit could gain under JPEG")
    print()
    print(f"Regenerate: `python3 scripts/jpeg_weighting.py {scenes} {draws}` (OpenCV {cv2.__version__}'s JPEG codec; the script's "
          "docstring has the protocol). The position's RMS error of the model linearised at the truth over the ideal "
          f"corner's bound (white noise σ_n = {NOISE:g}), with the noise covariance S measured from {draws} draws on each of "
          f"{scenes} scenes: least squares (the fit), weights from S's stationary part within 4 px (what "
          "CornerModelParams::correlatedNoise estimates), weights from the full covariance (GLS: its non-stationarity along "
          "the codec's 8×8 grid included; measured on the other half of the draws, so the figure is what those weights "
          "achieve). Those last weights are an oracle's: the covariance measured at the scene's exact position knows where "
          "each DCT coefficient's mean lies in its quantisation bin, which a fraction of a pixel changes and one image does "
          "not tell; the bound for an estimator that does not know it, averaged over the position, is in jpeg_bound.md.")
    print()
    print("| JPEG quality | least squares | weighted, stationary within 4 px | weighted by the full covariance |")
    print("|---|---|---|---|")
    for quality in (95, 75, 50):
        rng = np.random.default_rng(20261225 + quality)
        ratios = []
        for _ in range(scenes):
            a = rng.uniform(0, np.pi)
            p = [a, a + rng.uniform(np.pi / 3, 2 * np.pi / 3), N / 2 + rng.uniform(-1, 1), N / 2 + rng.uniform(-1, 1),
                 rng.uniform(0, 63), rng.uniform(191, 255), SIGMA_F]
            J, f = jacobian(p)
            nu = np.empty((draws, W * W))
            for d in range(draws):
                img = np.clip(np.round(f + rng.normal(0, NOISE, f.shape)), 0, 255).astype(np.uint8)
                ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, quality])
                nu[d] = (cv2.imdecode(buf, cv2.IMREAD_GRAYSCALE).astype(float) - f)[WIN].ravel()
            # the weights from the first half of the draws, the variance they give under the second half's S
            # (an inverse of a covariance measured on the same draws would count their noise as information)
            half = draws // 2
            S1, S2 = covariance(nu[:half]), covariance(nu[half:])
            Ai = np.linalg.inv(J.T @ J)
            white = NOISE ** 2 * np.trace(Ai[:2, :2])
            ratios.append([np.trace(m[:2, :2]) / white for m in (Ai @ J.T @ S2 @ J @ Ai, weighted(J, np.linalg.inv(stationary(S1)), S2),
                                                                 weighted(J, np.linalg.inv(S1), S2))])
        r = np.sqrt(np.mean(ratios, 0))
        print(f"| {quality} | {r[0]:.3f}× | {r[1]:.3f}× | {r[2]:.3f}× |")


if __name__ == "__main__":
    main()
