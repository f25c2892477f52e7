%YAML:1.0
---
method: cornerSubPixModel TANH
image_width: 640
image_height: 480
distortion_model: standard
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3358204297757243e+02, 0., 3.4237001093442302e+02, 0.,
       5.3368413141029851e+02, 2.3416992201695277e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8294583649249710e-01, 4.1502038904404785e-02,
       1.0883142930064582e-03, 9.6507246156285164e-05,
       1.3651320369266254e-01 ]
rms: 1.5777965390566950e-01
