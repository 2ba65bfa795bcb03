# Sixteen robots on an 8 x 2 lattice of sites in a 29.9 m x 6 m strip, for the
# multi-host test (tests/netns/multihost_test.sh): a robot's certificate box
# spans about half the strip, so the neighbour filter must cut what each agent
# hears. Starts 5 % tighter than the sites, jittered (seed 16).
# Format and units: docs/scenario.md.
name: sixteen-robots
region: [[0, 0], [29.86, 0], [29.86, 6.00], [0, 6.00]]
k1: 1.0
k2: 1.0
interest:
  - {mean: [2.00, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [5.67, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [9.34, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [13.01, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [16.68, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [20.35, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [24.02, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [27.69, 1.50], sigma2: 0.6, weight: 1.0}
  - {mean: [2.00, 4.50], sigma2: 0.6, weight: 1.0}
  - {mean: [5.67, 4.50], sigma2: 0.6, weight: 1.0}
  - {mean: [9.34, 4.50], sigma2: 0.6, weight: 1.0}
  - {mean: [13.01, 4.50], sigma2: 0.6, weight: 1.0}
  - {mean: [16.68, 4.50], sigma2: 0.6, weight: 1.0}
  - {mean: [20.35, 4.50], sigma2: 0.6, weight: 1.0}
  - {mean: [24.02, 4.50], sigma2: 0.6, weight: 1.0}
  - {mean: [27.69, 4.50], sigma2: 0.6, weight: 1.0}
avoid:
  - {mean: [9.95, 3.00], sigma2: 2.0, weight: 0.5}
robots:
  - {id: 1, start: [1.84, 1.48]}
  - {id: 2, start: [5.38, 1.45]}
  - {id: 3, start: [8.86, 1.66]}
  - {id: 4, start: [12.19, 1.63]}
  - {id: 5, start: [15.43, 1.30]}
  - {id: 6, start: [19.24, 1.14]}
  - {id: 7, start: [23.14, 1.31]}
  - {id: 8, start: [26.67, 1.96]}
  - {id: 9, start: [1.73, 4.74]}
  - {id: 10, start: [5.77, 4.52]}
  - {id: 11, start: [8.48, 4.31]}
  - {id: 12, start: [12.56, 4.15]}
  - {id: 13, start: [15.65, 4.16]}
  - {id: 14, start: [19.17, 4.64]}
  - {id: 15, start: [22.74, 4.27]}
  - {id: 16, start: [26.52, 4.80]}
controller: {gain: 2.0, rate_hz: 10, tolerance: 2.0e-4, max_time_s: 120}
hardware: {max_speed_mps: 1.0, max_accel_mps2: 4.0, cmd_timeout_s: 0.5, rate_hz: 50, pose_rate_hz: 20}
