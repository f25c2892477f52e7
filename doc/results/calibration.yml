%YAML:1.0
---
method: cornerSubPixModel TANH
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3357522430452570e+02, 0., 3.4215930370516827e+02, 0.,
       5.3369356812608089e+02, 2.3414747500137463e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8023495804237286e-01, 1.7910370494592504e-02,
       1.1110610231020489e-03, 1.3835178769265916e-04,
       1.9499267074446183e-01 ]
rms: 1.6004199113047357e-01
