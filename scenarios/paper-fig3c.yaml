# An analogue of Carpin's Fig. 3(c) (Sec. VI): sliding motions. Two robots,
# k1 = 1 and k2 = 8, so H strongly rewards covertness over coverage; phi_2 is
# one broad observer (sigma2 = 0.6) in the middle of the region, phi_1 two
# peaks (sigma2 = 0.5) near the boundary. Both robots are pushed to the
# boundary: robot 1 reaches the left edge, slides up along it to the top-left
# vertex and stops there (no feasible direction: both active edges have
# lambda <= 0); robot 2 reaches the bottom edge and stops where its gradient is
# orthogonal to that edge (one active edge, lambda <= 0, d = 0). The paper
# prints no coordinates: the region (that of paper-fig3a.yaml), the peaks,
# their weights and the starts are our choice, made so that this behaviour
# shows up robustly (it survives moving the starts by 0.3 m). Here, unlike in
# (a) and (b), k2 times the avoid mass (8 x 0.2) is comparable to k1 times the
# interest mass (2): fleeing to the boundary is the point. Format: docs/scenario.md.
name: paper-fig3c

# The region of paper-fig3a.yaml, counter-clockwise, metres. Edge k joins
# vertex k to k+1: edge 0 is the bottom (y = 0), edge 3 the top (y = 10),
# edge 4 the left (x = 0).
region: [[0, 0], [10, 0], [10, 7], [7.5, 10], [0, 10]]

k1: 1.0
k2: 8.0

interest:                     # phi_1
  - {mean: [5.0, 1.2], sigma2: 0.5, weight: 1.0}   # near the bottom edge
  - {mean: [1.5, 8.8], sigma2: 0.5, weight: 1.0}   # near the top-left vertex

avoid:                        # phi_2
  - {mean: [4.5, 5.5], sigma2: 0.6, weight: 0.2}

robots:
  - {id: 1, start: [2.0, 6.0]}
  - {id: 2, start: [9.3, 3.5]}

controller: {gain: 1.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 120}
hardware: {max_speed_mps: 0.5, max_accel_mps2: 2.0, cmd_loss: 0.0, pose_loss: 0.0,
           cmd_timeout_s: 0.5, rate_hz: 100}
