%YAML:1.0
---
method: cornerSubPixModel EXACT
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3360947081956954e+02, 0., 3.4213720669035274e+02, 0.,
       5.3373750709445346e+02, 2.3417498685998717e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.8035062229917385e-01, 1.8078966717022669e-02,
       1.1097736140380731e-03, 1.4008530457795983e-04,
       1.9408841762747628e-01 ]
rms: 1.6049241364664280e-01
