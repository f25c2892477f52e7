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
   data: [ 5.3358310358819369e+02, 0., 3.4237348301363039e+02, 0.,
       5.3368194030660061e+02, 2.3420180239232255e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8273216817846047e-01, 4.1136690110152391e-02,
       1.0899277088772309e-03, 9.5331485623238643e-05,
       1.3590748446102349e-01 ]
rms: 1.5770973625473497e-01
