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
   data: [ 5.3359258499798159e+02, 0., 3.4233218618445790e+02, 0.,
       5.3369227074439391e+02, 2.3412728247474814e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8187051882622000e-01, 3.3995379155583337e-02,
       1.0852654005248940e-03, 1.2902297396632072e-04,
       1.4994543297435034e-01 ]
rms: 1.5794545667223431e-01
