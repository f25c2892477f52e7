"""subpix: sub-pixel chessboard corners at the Cramér–Rao bound, beside any cv2.

The API of OpenCV's subpix module with the names, arguments and return values of the cv2 bindings
(``cv2.cornerSubPixModel`` is ``subpix.cornerSubPixModel``): numpy arrays in and out, a
``subpix.error`` (with cv2.error's attributes) for bad input. The package carries its own OpenCV,
statically linked and private: it imports beside any opencv-python / opencv-contrib-python.

    import cv2, subpix
    ok, corners = cv2.findChessboardCorners(gray, (9, 6))
    corners = subpix.cornerSubPixModel(gray, corners, (5, 5), (-1, -1), criteria)
    corners, results = subpix.cornerSubPixModelEx(gray, corners, (5, 5), (-1, -1), criteria)
    weights = subpix.cornerWeights(results)           # the boxplot self-check (paper Eq. 12)

``cv2.cornerSubPix = subpix.cornerSubPixModel`` makes code written for cv2.cornerSubPix use it.
"""
from ._subpix import *  # noqa: F401,F403  (the whole API)
from ._subpix import __version__, opencv_version, error  # noqa: F401
