%YAML:1.0
---
image_width: 1920
image_height: 1200
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.3592920353982302e+03, 0., 9.5950000000000000e+02, 0.,
       1.3592920353982302e+03, 5.9950000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -5.9999999999999998e-02, 1.2000000000000000e-02,
       2.0000000000000001e-04, -1.0000000000000000e-04, 0. ]
