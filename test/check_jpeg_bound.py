#!/usr/bin/env python3
"""Checks the facts scripts/jpeg_bound.py's bound rests on: its quantisation steps are those OpenCV writes into its
JPEG files (the DQT segment), its DCT is the codec's (the bins read back from OpenCV's decoded images are those of
the bound's codec), and its Fisher information of an interval observation is that of the bins' probabilities (its
limits, and the score's variance by Monte Carlo). Exits non-zero, naming the failure."""
import os
import sys

import cv2
import numpy as np
from scipy.stats import norm

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from jpeg_bound import S2, blocks, fisher, steps  # noqa: E402

failures = []


def check(name, ok):
    print(("ok: " if ok else "FAIL: ") + name)
    if not ok:
        failures.append(name)


def written_steps(quality):
    """the 8-bit luminance table (id 0) of a gray JPEG that cv2.imencode writes, in row order"""
    ok, buf = cv2.imencode(".jpg", np.full((16, 16), 128, np.uint8), [cv2.IMWRITE_JPEG_QUALITY, quality])
    b = buf.tobytes()
    i = b.index(b"\xff\xdb")
    assert b[i + 4] == 0, "a 16-bit or non-zero table first"
    zigzag = np.frombuffer(b[i + 5:i + 69], np.uint8).astype(float)
    # the zigzag order: along the anti-diagonals, alternating direction
    order = sorted(((u, v) for u in range(8) for v in range(8)), key=lambda t: (t[0] + t[1], t[0] if (t[0] + t[1]) % 2 else t[1]))
    table = np.zeros((8, 8))
    for k, (u, v) in enumerate(order):
        table[u, v] = zigzag[k]
    return table


for quality in (50, 75, 95):
    check(f"quality {quality}: the bound's steps are OpenCV's DQT table", np.array_equal(steps(quality), written_steps(quality)))
# the bins of OpenCV's codec, read back from its decoded images, against the bound's codec on the same 8-bit images
# (levels within 40..215: nothing clips; libjpeg's integer DCT moves a coefficient near a bin's edge by one bin; at
# quality 95 the steps of 1-2 levels are within the decoder's own rounding to 8 bits, which hides the bins)
rng = np.random.default_rng(2)
for quality in (50, 75):
    q = steps(quality)
    same = near = total = 0
    for _ in range(20):
        y, x = np.mgrid[0:64, 0:64]
        f = 128 + 80 * np.tanh((np.cos(rng.uniform(0, np.pi)) * (x - 32) + np.sin(rng.uniform(0, np.pi)) * (y - 32)) / rng.uniform(1, 4))
        g = np.clip(np.round(f + rng.normal(0, 5, f.shape)), 0, 255).astype(np.uint8)
        ok, buf = cv2.imencode(".jpg", g, [cv2.IMWRITE_JPEG_QUALITY, quality])
        read = np.round(blocks(cv2.imdecode(buf, cv2.IMREAD_GRAYSCALE) - 128.0) / q)
        mine = np.round(blocks(g - 128.0) / q)
        same += np.sum(read == mine); near += np.sum(np.abs(read - mine) <= 1); total += read.size
    check(f"quality {quality}: the bins of OpenCV's decoded images are the bound's codec's ({100 * same / total:.2f} %, the rest one bin off)",
          same >= 0.99 * total and near == total)
s = np.sqrt(S2)
one = np.ones(1)
check("fine bins: the information of the unquantised value, 1 / s^2", abs(fisher(np.zeros(1), 1e-3 * one)[0] * S2 - 1) < 1e-4)
check("a wide bin around the mean: next to no information", fisher(np.zeros(1), 40 * s * one)[0] * S2 < 1e-12)
check("a wide bin's edge at the mean: two halves, 4 phi(0)^2 / s^2",
      abs(fisher(np.array([20 * s]), 40 * s * one)[0] * S2 - 4 * norm.pdf(0) ** 2) < 1e-9)
# the score's variance over draws of the bin, at bins of two noise sigmas and a mean off their centre
rng = np.random.default_rng(1)
q, mu = 2 * s, 0.3 * s
k = np.floor((mu + rng.normal(0, s, 2000000)) / q + 0.5)
lo, hi = ((k - 0.5) * q - mu) / s, ((k + 0.5) * q - mu) / s
score = (norm.pdf(lo) - norm.pdf(hi)) / (s * (norm.cdf(hi) - norm.cdf(lo)))
F = fisher(np.array([mu]), q * one)[0]
check(f"the score's variance over 2000000 draws ({np.mean(score ** 2) * S2:.4f} / s^2) is the information ({F * S2:.4f} / s^2)",
      abs(np.mean(score ** 2) / F - 1) < 0.01)
sys.exit(1 if failures else 0)
