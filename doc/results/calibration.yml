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
   data: [ 5.3361905436524614e+02, 0., 3.4210167479878237e+02, 0.,
       5.3372635903795879e+02, 2.3418858024219227e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8027235386227189e-01, 2.1519353954305685e-02,
       1.1053111994471089e-03, 8.4867239929832742e-05,
       1.8453768288255720e-01 ]
rms: 1.5911926241944518e-01
