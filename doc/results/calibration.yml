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
   data: [ 5.3358310301390554e+02, 0., 3.4237348221118606e+02, 0.,
       5.3368193972778704e+02, 2.3420180355321111e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8273216370120990e-01, 4.1136618610395588e-02,
       1.0899278660818396e-03, 9.5331808498295804e-05,
       1.3590765779577135e-01 ]
rms: 1.5770974400671606e-01
