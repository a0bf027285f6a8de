%YAML:1.0
---
imagelist:
  - "left01.jpg"
  - "/abs/right01.jpg"
