# Ten robots in the spirit of Carpin's Fig. 3(a): they start clustered in the
# bottom-left corner and spread out to cover the phi_1 peaks (sigma2 = 0.5)
# while keeping clear of the phi_2 peaks (sigma2 = 0.1) placed beside some of
# them. The paper prints no coordinates, so every number here is our choice.
# Format and units: docs/scenario.md.
name: default

# A convex hexagon, counter-clockwise, metres.
region: [[0, 0], [8, 0], [10, 3], [10, 10], [2, 10], [0, 7]]

k1: 1.0   # weight of coverage
k2: 2.0   # weight of exposure

interest:                     # phi_1: places to cover
  - {mean: [2.0, 7.5], sigma2: 0.5, weight: 1.0}
  - {mean: [7.5, 8.0], sigma2: 0.5, weight: 1.0}
  - {mean: [8.0, 2.5], sigma2: 0.5, weight: 1.0}
  - {mean: [4.5, 4.5], sigma2: 0.5, weight: 1.0}
  - {mean: [2.5, 2.5], sigma2: 0.5, weight: 1.0}
  - {mean: [5.5, 8.5], sigma2: 0.5, weight: 1.0}

# With f(r) = -r² an observer's mass rewards distance from it everywhere, so
# k2 times the avoid mass must stay well below k1 times the interest mass, or
# the whole team flees into a corner: here 2 x 0.45 against 6.
avoid:                        # phi_2: observers to stay away from
  - {mean: [8.4, 8.8], sigma2: 0.1, weight: 0.15}   # beside the top-right peak
  - {mean: [2.8, 6.8], sigma2: 0.1, weight: 0.15}   # beside the top-left peak
  - {mean: [7.3, 1.8], sigma2: 0.1, weight: 0.15}   # beside the bottom-right peak

# Every robot is a disc of radius 0.1 m (a TurtleBot-sized robot): bodies stay
# inside the region and never overlap (docs/scenario.md, robot_radius_m).
robot_radius_m: 0.1

robots:                       # a 5 x 2 cluster in the bottom-left corner, 20 cm apart
  - {id: 1, start: [0.5, 0.5]}
  - {id: 2, start: [0.9, 0.5]}
  - {id: 3, start: [1.3, 0.5]}
  - {id: 4, start: [1.7, 0.5]}
  - {id: 5, start: [2.1, 0.5]}
  - {id: 6, start: [0.5, 0.9]}
  - {id: 7, start: [0.9, 0.9]}
  - {id: 8, start: [1.3, 0.9]}
  - {id: 9, start: [1.7, 0.9]}
  - {id: 10, start: [2.1, 0.9]}

controller: {gain: 1.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 300}
hardware: {max_speed_mps: 0.5, max_accel_mps2: 2.0, cmd_loss: 0.0, pose_loss: 0.0,
           cmd_timeout_s: 0.5, rate_hz: 100}
