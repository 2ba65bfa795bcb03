# A small, quick mission for tests: two robots in a 4 m square, one place to
# cover and one observer beside it. Coordinates are our choice.
# Format and units: docs/scenario.md.
name: two-robots
region: [[0, 0], [4, 0], [4, 4], [0, 4]]
k1: 1.0
k2: 2.0
interest:
  - {mean: [3.0, 3.0], sigma2: 0.5}
avoid:
  - {mean: [3.3, 2.4], sigma2: 0.1, weight: 0.15}
robots:
  - {id: 1, start: [0.5, 0.5]}
  - {id: 2, start: [1.0, 0.5]}
controller: {gain: 1.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 60}
