%YAML:1.0
---
diameter_mm: 10.
green_start_mm: 25.
green_end_mm: 40.
yellow_start_mm: 48.
yellow_end_mm: 63.
tip_offset_mm: 0.
green_hsv_min: !!opencv-matrix
   rows: 1
   cols: 3
   dt: d
   data: [ 45., 100., 50. ]
green_hsv_max: !!opencv-matrix
   rows: 1
   cols: 3
   dt: d
   data: [ 90., 255., 255. ]
yellow_hsv_min: !!opencv-matrix
   rows: 1
   cols: 3
   dt: d
   data: [ 20., 100., 50. ]
yellow_hsv_max: !!opencv-matrix
   rows: 1
   cols: 3
   dt: d
   data: [ 30., 255., 255. ]
