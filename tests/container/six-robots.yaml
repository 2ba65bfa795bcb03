# The container test's mission: six robots in a 6 m square, six places to
# cover and one observer, quick to converge. Coordinates are our choice.
# Format and units: docs/scenario.md.
name: six-robots
region: [[0, 0], [6, 0], [6, 6], [0, 6]]
k1: 1.0
k2: 1.0
interest:
  - {mean: [1.5, 1.5], sigma2: 0.6}
  - {mean: [4.5, 1.5], sigma2: 0.6}
  - {mean: [1.5, 4.5], sigma2: 0.6}
  - {mean: [4.5, 4.5], sigma2: 0.6}
  - {mean: [3.0, 3.0], sigma2: 0.6}
  - {mean: [3.0, 5.2], sigma2: 0.6}
interest_floor: 0.01
avoid:
  - {mean: [5.5, 3.0], sigma2: 0.2, weight: 0.1}
robots:
  - {id: 1, start: [1.0, 1.0]}
  - {id: 2, start: [1.6, 1.0]}
  - {id: 3, start: [2.2, 1.0]}
  - {id: 4, start: [1.0, 1.6]}
  - {id: 5, start: [1.6, 1.6]}
  - {id: 6, start: [2.2, 1.6]}
controller: {gain: 2.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 240}
hardware: {max_speed_mps: 1.0, max_accel_mps2: 4.0}
