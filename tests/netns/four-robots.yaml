# Four robots in a 6 m square for the packet-loss rig (tests/netns/loss_test.sh,
# scripts/netns-loss-rig.sh): one interest peak per quadrant, a weak observer in
# the middle, and the robots starting bunched around it, so that each has to
# travel about 1.5 m to its own peak. Format and units: docs/scenario.md.
name: four-robots
region: [[0, 0], [6, 0], [6, 6], [0, 6]]
k1: 1.0
k2: 1.0
interest:
  - {mean: [1.5, 1.5], sigma2: 0.8}
  - {mean: [4.5, 1.5], sigma2: 0.8}
  - {mean: [4.5, 4.5], sigma2: 0.8}
  - {mean: [1.5, 4.5], sigma2: 0.8}
interest_floor: 0.01
avoid:
  - {mean: [3.0, 3.0], sigma2: 0.3, weight: 0.2}
robots:
  - {id: 1, start: [2.5, 2.8]}
  - {id: 2, start: [3.5, 2.6]}
  - {id: 3, start: [3.2, 3.6]}
  - {id: 4, start: [2.6, 3.4]}
controller: {gain: 2.0, rate_hz: 20, tolerance: 1.0e-4, max_time_s: 180}
hardware: {max_speed_mps: 1.0, max_accel_mps2: 4.0}
