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
   data: [ 5.3358310358834149e+02, 0., 3.4237348301318667e+02, 0.,
       5.3368194030675375e+02, 2.3420180239250993e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8273216818279406e-01, 4.1136690143212300e-02,
       1.0899277089040178e-03, 9.5331485558724385e-05,
       1.3590748439580477e-01 ]
rms: 1.5770973625473456e-01
