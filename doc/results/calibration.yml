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
   data: [ 5.3358427839366107e+02, 0., 3.4237456229593926e+02, 0.,
       5.3368392353933905e+02, 2.3419984011335762e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8279370191916881e-01, 4.1701526462116209e-02,
       1.0898577061897623e-03, 9.6057140437735285e-05,
       1.3470911319984019e-01 ]
rms: 1.5771365679106522e-01
