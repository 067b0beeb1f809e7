%YAML:1.0
---
# The simulated Bumblebee XB3, wide pair (left + right, 0.24 m), at 1280x960: the camera description of
# DESIGN.md §5 that the renderer (sim/render) draws with and the image path reads. The intrinsics are the
# ones DESIGN.md §3 gives for the wide-left sensor (fx 983.0, cx 643.6, cy 493.4, 66 deg HFOV); the rendered
# camera has no distortion, so D1 = D2 = 0, R = I and T = (-0.24, 0, 0) (camera 2 is 0.24 m to the right).
# T_head_camera: camera 1 (the left sensor) optical frame (z forward, x right, y down) in the head frame
# (x forward, y left, z up): looking forward, 0.12 m left of the pan axis (half the baseline: the XB3 is
# mounted centred), 0.05 m in front of it and 0.08 m above the tilt axis.
# T_base_head: the head frame at pan = tilt = 0 in the robot base frame: on the base origin, 1.3 m up.
image_size: [ 1280, 960 ]
K1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 983.0, 0., 643.6, 0., 983.0, 493.4, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
K2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 983.0, 0., 643.6, 0., 983.0, 493.4, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -0.24, 0., 0. ]
pair: wide
bayer: GBRG
sensor_bytes: [ right, middle, left ]
T_head_camera: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 0., 0., 1., 0.05,
           -1., 0., 0., 0.12,
           0., -1., 0., 0.08,
           0., 0., 0., 1. ]
T_base_head: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 1., 0., 0., 0.,
           0., 1., 0., 0.,
           0., 0., 1., 1.3,
           0., 0., 0., 1. ]
