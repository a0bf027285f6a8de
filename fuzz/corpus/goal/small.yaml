%YAML:1.0
---
goal_from_rig: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 0., -1.3917310096006535e-01, 9.9026806874157036e-01, -500.,
       -1., -2.2204460492503131e-16, 1.1102230246251565e-16,
       5.9999999999999993e+01, 1.1102230246251565e-16,
       -9.9026806874157036e-01, -1.3917310096006541e-01, 1300., 0., 0.,
       0., 1. ]
goal_width_mm: 5000
goal_height_mm: 2440.
ball_diameter_mm: 220.
ball_mass_kg: 4.2999999999999999e-01
ball_drag_coefficient: 2.5000000000000000e-01
ball_restitution: 5.9999999999999998e-01
ball_bounce_friction: 8.0000000000000004e-01
arm_pivot_mm: !!opencv-matrix
   rows: 1
   cols: 3
   dt: d
   data: [ 0., 0., 1000. ]
arm_length_mm: 1300.
arm_max_speed_deg_s: 720.
arm_max_accel_deg_s2: 7200.
arm_home_deg: -90.
