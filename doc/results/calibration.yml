%YAML:1.0
---
method: cornerSubPixModel TANH
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3361205029161135e+02, 0., 3.4213457892707351e+02, 0.,
       5.3373704639599976e+02, 2.3416801175397234e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8051820096198216e-01, 1.8840465430073772e-02,
       1.1074417145516722e-03, 1.3887672364668605e-04,
       1.9336266024886695e-01 ]
rms: 1.6053560103077102e-01
