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
   data: [ 5.3358199378726408e+02, 0., 3.4237001222250234e+02, 0.,
       5.3368407084149260e+02, 2.3416996219496281e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8294483130003439e-01, 4.1496373593799832e-02,
       1.0883233623453165e-03, 9.6485611779090788e-05,
       1.3652299787505212e-01 ]
rms: 1.5777978237455684e-01
