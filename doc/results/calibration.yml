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
   data: [ 5.3358199370333739e+02, 0., 3.4237001211521687e+02, 0.,
       5.3368407058641469e+02, 2.3416996099501102e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8294484690915073e-01, 4.1496516783351395e-02,
       1.0883231783238431e-03, 9.6485642834066084e-05,
       1.3652273506072266e-01 ]
rms: 1.5777978780994739e-01
