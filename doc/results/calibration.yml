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
   data: [ 5.3358204589153866e+02, 0., 3.4237001937986031e+02, 0.,
       5.3368413202047736e+02, 2.3416991652202373e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8294563395841016e-01, 4.1500206125798023e-02,
       1.0883185868403903e-03, 9.6510397127891115e-05,
       1.3651698628989467e-01 ]
rms: 1.5777976795348636e-01
