# Sourced by the scripts: maps SUBPIX_OPENCV_VERSION (or the older SUBPIX_OPENCV_SUITE) to where
# its source comes from and to the module names of that version. Sets
#   OCV_VERSION  4.6.0 | 4.10.0 | 4.14.0 | 5.1.0
#   OCV_SUITE    Debian suite of the source package (4.6.0: bookworm), empty for a PyPI sdist
#   OCV_PYPI, OCV_SHA256   the opencv-python sdist's version and checksum (PyPI only)
#   OCV_MODULES  OpenCV's modules the in-tree build needs (BUILD_LIST without subpix)
#   OCV_OPTIONS  the version's extra CMake options (features the tests do not need, off)
case "${SUBPIX_OPENCV_VERSION:-}:${SUBPIX_OPENCV_SUITE:-}" in
  :|4.6.0:*|:bookworm) OCV_VERSION=4.6.0;  OCV_SUITE=bookworm ;;
  # (4.10.0 came from Debian trixie's source package; its mirror no longer serves that version's
  # files: the PyPI sdist, as for the current releases)
  4.10.0:*|:trixie) OCV_VERSION=4.10.0; OCV_SUITE=""; OCV_PYPI=4.10.0.84
            OCV_SHA256=72d234e4582e9658ffea8e9cae5b63d488ad06994ef12d81dc303b17472f3526 ;;
  4.14.0:*) OCV_VERSION=4.14.0; OCV_SUITE=""; OCV_PYPI=4.14.0.94
            OCV_SHA256=afadc76a38a07713a4c2b4702da917cf0ed489be57e2a40a34e670189731de7d ;;
  5.1.0:*)  OCV_VERSION=5.1.0;  OCV_SUITE=""; OCV_PYPI=5.1.0.95
            OCV_SHA256=3d4a901a458e9503c92610f237850cfc970c66b3f1cc94f45f2942715280ebab ;;
  *) echo "SUBPIX_OPENCV_VERSION: one of 4.6.0 4.10.0 4.14.0 5.1.0 (got '${SUBPIX_OPENCV_VERSION:-}${SUBPIX_OPENCV_SUITE:-}')" >&2
     exit 2 ;;
esac
OCV_OPTIONS=()
case $OCV_VERSION in
  4.*) OCV_MODULES=core,imgproc,imgcodecs,videoio,highgui,calib3d,features2d,flann,ts,python3,python_bindings_generator ;;
  # 5.x: calib3d split into geometry (solvePnP, projectPoints), calib (calibrateCamera), stereo;
  # findChessboardCorners and ArUco in objdetect; features2d is features
  5.*) OCV_MODULES=core,imgproc,imgcodecs,videoio,highgui,features,flann,geometry,calib,stereo,objdetect,ts,python3,python_bindings_generator
       # (putText's text shaping, AVIF and GIF codecs: new in 5.x, not needed here)
       OCV_OPTIONS=(-DWITH_HARFBUZZ=OFF -DWITH_AVIF=OFF -DWITH_IMGCODEC_GIF=OFF) ;;
esac
