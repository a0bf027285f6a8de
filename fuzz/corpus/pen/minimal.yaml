%YAML:1.0
---
diameter_mm: 9
green_start_mm: 20
green_end_mm: 50
yellow_start_mm: 60
yellow_end_mm: 90
