# An analogue of Carpin's Fig. 3(b) (Sec. VI): the mission of paper-fig3a.yaml
# (same region, peaks and starts) with a larger k2 and the same k1. Robots 1
# and 5 still approach the top-right phi_1 peak but stop farther from the
# phi_2 peak beside it, robots 7 and 9 likewise in the bottom left (6 takes a
# different path), while 2, 3 and 10, clear of every phi_2 peak, end where they
# did in (a). The paper prints no coordinates: every number is our choice,
# made so that this behaviour shows up robustly. Format: docs/scenario.md.
name: paper-fig3b

# A convex pentagon (a square with its top-right corner cut), counter-clockwise, metres.
region: [[0, 0], [10, 0], [10, 7], [7.5, 10], [0, 10]]

k1: 1.0   # weight of coverage
k2: 5.0   # weight of exposure: 2.5 times that of paper-fig3a.yaml

interest:                     # phi_1: places to cover
  - {mean: [7.0, 7.0], sigma2: 0.5, weight: 2.0}   # top right, beside an observer (robots 1, 5)
  - {mean: [2.5, 2.5], sigma2: 0.5, weight: 2.0}   # bottom left, beside an observer (6, 7, 9)
  - {mean: [2.5, 7.5], sigma2: 0.5, weight: 1.0}   # top left (robot 2)
  - {mean: [7.5, 2.5], sigma2: 0.5, weight: 1.0}   # bottom right (robot 3)
  - {mean: [5.0, 5.0], sigma2: 0.5, weight: 1.0}   # centre (robots 4, 8)
  - {mean: [4.5, 8.5], sigma2: 0.5, weight: 1.0}   # top middle (robot 10)

# With f(r) = -r² an observer's mass rewards distance from it everywhere, so
# k2 times the avoid mass stays well below k1 times the interest mass
# (5 x 0.3 against 8 here, 2 x 0.3 in paper-fig3a.yaml); otherwise the whole
# team would flee into a corner.
avoid:                        # phi_2: observers to stay away from
  - {mean: [8.0, 7.9], sigma2: 0.1, weight: 0.15}  # top right
  - {mean: [1.7, 1.9], sigma2: 0.1, weight: 0.15}  # bottom left

robots:                       # each starts in the basin of the peak it ends at
  - {id: 1, start: [6.0, 6.1]}
  - {id: 2, start: [3.3, 6.5]}
  - {id: 3, start: [6.5, 3.3]}
  - {id: 4, start: [4.2, 5.6]}
  - {id: 5, start: [7.1, 5.7]}
  - {id: 6, start: [3.3, 3.4]}
  - {id: 7, start: [3.5, 2.1]}
  - {id: 8, start: [5.6, 4.3]}
  - {id: 9, start: [2.1, 3.5]}
  - {id: 10, start: [3.9, 7.6]}

controller: {gain: 1.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 300}
hardware: {max_speed_mps: 0.5, max_accel_mps2: 2.0, cmd_loss: 0.0, pose_loss: 0.0,
           cmd_timeout_s: 0.5, rate_hz: 100}
