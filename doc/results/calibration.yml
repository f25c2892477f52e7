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
   data: [ 5.3358477402313702e+02, 0., 3.4239627139179959e+02, 0.,
       5.3369046756790522e+02, 2.3408349511384563e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8297729136098476e-01, 4.2019062461577335e-02,
       1.0884348387376135e-03, 9.1924186352236481e-05,
       1.3523983752366950e-01 ]
rms: 1.5829065986613991e-01
