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
   data: [ 5.3358986841657861e+02, 0., 3.4233853377600411e+02, 0.,
       5.3369004473673795e+02, 2.3412371163667149e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8188831195917519e-01, 3.4101371512587068e-02,
       1.0856372538406833e-03, 1.2926815421295142e-04,
       1.4975210942788766e-01 ]
rms: 1.5790873348572446e-01
