%YAML:1.0
---
diameter_mm: 9
green_start_mm: 20
green_end_mm: 50
yellow_start_mm: 60
yellow_end_mm: 90
tip_offset_mm: 3
green_hsv_min: [ 40, 60, 40 ]
green_hsv_max: [ 85, 255, 255 ]
