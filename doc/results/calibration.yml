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
   data: [ 5.3358986841828869e+02, 0., 3.4233853376086194e+02, 0.,
       5.3369004473870689e+02, 2.3412371164328968e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8188831198624320e-01, 3.4101371716044937e-02,
       1.0856372539346068e-03, 1.2926815360089590e-04,
       1.4975210904538039e-01 ]
rms: 1.5790873348572468e-01
