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
   data: [ 5.3358204345183140e+02, 0., 3.4237001125696827e+02, 0.,
       5.3368413201090493e+02, 2.3416992137534442e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8294587823552036e-01, 4.1502329779588343e-02,
       1.0883139664716716e-03, 9.6507027375173325e-05,
       1.3651265078219743e-01 ]
rms: 1.5777967350431363e-01
