#!/usr/bin/env python3
"""Runs OpenCV's samples/python/calibrate.py with cv2.cornerSubPix replaced by
subpix.cornerSubPixModel (the drop-in), and says how many calls it took.

    calibrate_swap.py [--no-swap] CALIBRATE_PY [calibrate.py's arguments ...]
"""
import os
import runpy
import sys

import cv2
import subpix

swap = sys.argv[1] != '--no-swap'
args = sys.argv[1:] if swap else sys.argv[2:]
calls = []
if swap:
    def cornerSubPix(*a, **kw):  # (counted, to show the sample went through it)
        calls.append(1)
        return subpix.cornerSubPixModel(*a, **kw)
    cv2.cornerSubPix = cornerSubPix
script = os.path.abspath(args[0])
sys.path.insert(0, os.path.dirname(script))  # (its `common` module)
sys.argv = [script] + args[1:]
runpy.run_path(script, run_name='__main__')
print('cornerSubPix calls through subpix.cornerSubPixModel:', len(calls))
