%YAML:1.0
---
method: cornerSubPixModel EXACT
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3363981031580727e+02, 0., 3.4219813173517207e+02, 0.,
       5.3376668026868356e+02, 2.3417586541765459e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8032467814468320e-01, 1.8050740570752521e-02,
       1.1168076806984787e-03, 1.4731279772637026e-04,
       1.9610869922585919e-01 ]
rms: 1.5973430032037506e-01
