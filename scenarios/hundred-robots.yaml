# One hundred robots for scale runs (issue 7: scripts/scale-run.sh,
# docs/benchmarks.md): a field of 100 sites to watch on a 10 x 10 lattice
# (sigma2 = 0.6 m2 each) and three observers to keep clear of, in a 40 m x 36 m
# convex region. The robots start on a lattice 5 % tighter than the sites',
# jittered by up to 0.6 m, and spread out by up to 2 m. Each robot's cell
# touches a handful of neighbours only (what the neighbour filter is for) and
# the optimum is well defined: simulate with gains 1, 2 and 4 ends within
# 16 mm of itself, so a distributed run can be held to 1e-3 of the diameter.
# The sites, starts and jitter come from a seeded generator (seed 7).
# Format and units: docs/scenario.md.
name: hundred-robots

region: [[0, 0], [40, 0], [40, 30], [34, 36], [6, 36], [0, 30]]

k1: 1.0
k2: 1.0

interest:
  - {mean: [3.50, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 3.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 6.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 9.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 12.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 15.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 18.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 21.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 24.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 27.00], sigma2: 0.6, weight: 1.0}
  - {mean: [3.50, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [7.17, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [10.84, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [14.51, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [18.18, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [21.85, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [25.52, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [29.19, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [32.86, 30.00], sigma2: 0.6, weight: 1.0}
  - {mean: [36.53, 30.00], sigma2: 0.6, weight: 1.0}

avoid:
  - {mean: [12.0, 13.5], sigma2: 2.0, weight: 0.5}
  - {mean: [27.0, 22.5], sigma2: 2.0, weight: 0.5}
  - {mean: [20.0, 31.0], sigma2: 2.0, weight: 0.5}

# Every robot is a disc of radius 0.25 m.
robot_radius_m: 0.25

robots:
  - {id: 1, start: [3.21, 2.53]}
  - {id: 2, start: [7.09, 2.44]}
  - {id: 3, start: [10.44, 2.79]}
  - {id: 4, start: [13.35, 2.96]}
  - {id: 5, start: [16.82, 2.87]}
  - {id: 6, start: [20.34, 2.46]}
  - {id: 7, start: [24.25, 3.34]}
  - {id: 8, start: [27.38, 2.62]}
  - {id: 9, start: [31.47, 3.49]}
  - {id: 10, start: [34.90, 2.83]}
  - {id: 11, start: [4.00, 5.26]}
  - {id: 12, start: [7.34, 5.55]}
  - {id: 13, start: [9.97, 5.34]}
  - {id: 14, start: [13.65, 6.18]}
  - {id: 15, start: [16.99, 5.90]}
  - {id: 16, start: [21.02, 5.65]}
  - {id: 17, start: [24.40, 5.28]}
  - {id: 18, start: [27.30, 5.45]}
  - {id: 19, start: [31.53, 5.71]}
  - {id: 20, start: [34.58, 5.90]}
  - {id: 21, start: [3.37, 8.41]}
  - {id: 22, start: [7.26, 8.89]}
  - {id: 23, start: [10.09, 8.74]}
  - {id: 24, start: [13.91, 9.10]}
  - {id: 25, start: [17.65, 8.40]}
  - {id: 26, start: [21.43, 8.19]}
  - {id: 27, start: [24.25, 8.96]}
  - {id: 28, start: [27.41, 8.64]}
  - {id: 29, start: [30.76, 8.85]}
  - {id: 30, start: [35.12, 8.74]}
  - {id: 31, start: [3.88, 11.28]}
  - {id: 32, start: [7.15, 11.61]}
  - {id: 33, start: [10.49, 11.45]}
  - {id: 34, start: [14.29, 12.03]}
  - {id: 35, start: [17.34, 11.70]}
  - {id: 36, start: [20.33, 11.74]}
  - {id: 37, start: [24.52, 12.09]}
  - {id: 38, start: [28.22, 11.24]}
  - {id: 39, start: [31.18, 11.70]}
  - {id: 40, start: [34.23, 11.45]}
  - {id: 41, start: [3.03, 13.89]}
  - {id: 42, start: [6.38, 14.67]}
  - {id: 43, start: [9.95, 14.05]}
  - {id: 44, start: [13.75, 14.80]}
  - {id: 45, start: [16.87, 14.29]}
  - {id: 46, start: [20.92, 14.81]}
  - {id: 47, start: [24.73, 14.79]}
  - {id: 48, start: [27.56, 14.25]}
  - {id: 49, start: [31.15, 14.81]}
  - {id: 50, start: [35.35, 13.93]}
  - {id: 51, start: [3.04, 16.88]}
  - {id: 52, start: [6.59, 17.18]}
  - {id: 53, start: [10.50, 16.92]}
  - {id: 54, start: [13.29, 17.10]}
  - {id: 55, start: [17.21, 17.28]}
  - {id: 56, start: [21.40, 17.43]}
  - {id: 57, start: [24.36, 17.34]}
  - {id: 58, start: [28.04, 16.66]}
  - {id: 59, start: [31.80, 17.54]}
  - {id: 60, start: [35.25, 17.56]}
  - {id: 61, start: [3.30, 19.93]}
  - {id: 62, start: [6.44, 20.21]}
  - {id: 63, start: [9.87, 19.53]}
  - {id: 64, start: [13.54, 19.64]}
  - {id: 65, start: [17.18, 19.51]}
  - {id: 66, start: [20.26, 19.63]}
  - {id: 67, start: [23.87, 19.89]}
  - {id: 68, start: [27.26, 20.50]}
  - {id: 69, start: [31.45, 19.63]}
  - {id: 70, start: [34.51, 19.87]}
  - {id: 71, start: [3.26, 22.45]}
  - {id: 72, start: [7.33, 23.49]}
  - {id: 73, start: [10.36, 22.88]}
  - {id: 74, start: [13.39, 22.42]}
  - {id: 75, start: [17.18, 22.62]}
  - {id: 76, start: [21.25, 22.49]}
  - {id: 77, start: [23.77, 23.44]}
  - {id: 78, start: [27.86, 22.48]}
  - {id: 79, start: [31.37, 22.33]}
  - {id: 80, start: [34.84, 23.47]}
  - {id: 81, start: [3.86, 25.99]}
  - {id: 82, start: [6.62, 25.59]}
  - {id: 83, start: [10.00, 26.08]}
  - {id: 84, start: [13.92, 26.08]}
  - {id: 85, start: [17.17, 25.42]}
  - {id: 86, start: [21.23, 26.33]}
  - {id: 87, start: [24.77, 26.12]}
  - {id: 88, start: [28.21, 26.04]}
  - {id: 89, start: [30.99, 25.77]}
  - {id: 90, start: [34.63, 25.18]}
  - {id: 91, start: [2.86, 28.34]}
  - {id: 92, start: [6.62, 28.83]}
  - {id: 93, start: [10.95, 28.54]}
  - {id: 94, start: [14.41, 29.19]}
  - {id: 95, start: [17.92, 28.44]}
  - {id: 96, start: [20.52, 28.27]}
  - {id: 97, start: [23.98, 28.25]}
  - {id: 98, start: [27.98, 29.08]}
  - {id: 99, start: [31.73, 28.58]}
  - {id: 100, start: [34.99, 28.96]}

controller: {gain: 2.0, rate_hz: 10, tolerance: 2.0e-4, max_time_s: 300}
hardware: {max_speed_mps: 1.0, max_accel_mps2: 4.0, cmd_loss: 0.0, pose_loss: 0.0,
           cmd_timeout_s: 0.5, rate_hz: 50, pose_rate_hz: 20}
