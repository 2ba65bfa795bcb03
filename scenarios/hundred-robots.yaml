# One hundred robots for scale runs (issue 7: docs/benchmarks.md, scripts/scale-run.sh).
# A 40 m x 36 m convex region with five broad places to cover and three
# observers. The robots start on a jittered 10 x 10 grid in the lower half,
# so each one's cell touches a few neighbours only: what the neighbour filter
# is for. Format and units: docs/scenario.md.
name: hundred-robots

region: [[0, 0], [40, 0], [40, 30], [34, 36], [6, 36], [0, 30]]

k1: 1.0
k2: 1.0

interest:
  - {mean: [10, 10], sigma2: 30, weight: 1.0}
  - {mean: [30, 10], sigma2: 30, weight: 1.0}
  - {mean: [20, 20], sigma2: 40, weight: 1.0}
  - {mean: [10, 28], sigma2: 30, weight: 1.0}
  - {mean: [30, 28], sigma2: 30, weight: 1.0}

avoid:
  - {mean: [20, 8], sigma2: 4, weight: 0.2}
  - {mean: [8, 20], sigma2: 4, weight: 0.2}
  - {mean: [32, 20], sigma2: 4, weight: 0.2}

robots:
  - {id: 1, start: [3.57, 1.96]}
  - {id: 2, start: [7.52, 2.16]}
  - {id: 3, start: [10.68, 1.95]}
  - {id: 4, start: [13.96, 2.03]}
  - {id: 5, start: [16.30, 1.96]}
  - {id: 6, start: [19.46, 2.35]}
  - {id: 7, start: [23.74, 1.87]}
  - {id: 8, start: [26.17, 2.21]}
  - {id: 9, start: [29.24, 1.74]}
  - {id: 10, start: [32.43, 1.88]}
  - {id: 11, start: [4.15, 4.17]}
  - {id: 12, start: [6.85, 4.16]}
  - {id: 13, start: [10.47, 4.12]}
  - {id: 14, start: [13.98, 3.53]}
  - {id: 15, start: [16.98, 3.50]}
  - {id: 16, start: [19.41, 3.72]}
  - {id: 17, start: [23.53, 3.85]}
  - {id: 18, start: [26.03, 4.07]}
  - {id: 19, start: [30.10, 3.59]}
  - {id: 20, start: [32.74, 3.91]}
  - {id: 21, start: [4.48, 5.30]}
  - {id: 22, start: [7.26, 5.97]}
  - {id: 23, start: [10.53, 5.77]}
  - {id: 24, start: [13.93, 5.61]}
  - {id: 25, start: [16.55, 5.67]}
  - {id: 26, start: [20.03, 5.47]}
  - {id: 27, start: [23.63, 5.49]}
  - {id: 28, start: [26.38, 5.81]}
  - {id: 29, start: [29.98, 5.91]}
  - {id: 30, start: [32.98, 5.40]}
  - {id: 31, start: [4.42, 7.73]}
  - {id: 32, start: [7.46, 7.61]}
  - {id: 33, start: [10.42, 7.39]}
  - {id: 34, start: [13.70, 7.12]}
  - {id: 35, start: [17.01, 7.69]}
  - {id: 36, start: [19.60, 7.60]}
  - {id: 37, start: [23.45, 7.10]}
  - {id: 38, start: [25.86, 7.48]}
  - {id: 39, start: [29.26, 7.25]}
  - {id: 40, start: [32.95, 7.52]}
  - {id: 41, start: [4.30, 9.25]}
  - {id: 42, start: [7.00, 8.81]}
  - {id: 43, start: [9.94, 8.95]}
  - {id: 44, start: [13.63, 9.38]}
  - {id: 45, start: [16.45, 9.11]}
  - {id: 46, start: [20.52, 9.12]}
  - {id: 47, start: [23.46, 9.29]}
  - {id: 48, start: [26.59, 9.18]}
  - {id: 49, start: [29.65, 9.36]}
  - {id: 50, start: [32.39, 9.44]}
  - {id: 51, start: [4.45, 10.64]}
  - {id: 52, start: [6.84, 10.80]}
  - {id: 53, start: [9.91, 10.71]}
  - {id: 54, start: [13.77, 10.70]}
  - {id: 55, start: [16.28, 11.36]}
  - {id: 56, start: [19.88, 11.03]}
  - {id: 57, start: [23.17, 10.87]}
  - {id: 58, start: [26.35, 10.76]}
  - {id: 59, start: [29.70, 10.80]}
  - {id: 60, start: [32.37, 10.77]}
  - {id: 61, start: [3.90, 13.14]}
  - {id: 62, start: [7.32, 13.18]}
  - {id: 63, start: [10.28, 12.61]}
  - {id: 64, start: [13.85, 12.55]}
  - {id: 65, start: [17.40, 12.71]}
  - {id: 66, start: [19.73, 12.62]}
  - {id: 67, start: [22.97, 13.15]}
  - {id: 68, start: [26.99, 12.85]}
  - {id: 69, start: [29.28, 12.41]}
  - {id: 70, start: [32.30, 12.64]}
  - {id: 71, start: [4.17, 14.70]}
  - {id: 72, start: [7.62, 14.86]}
  - {id: 73, start: [10.22, 14.74]}
  - {id: 74, start: [13.53, 14.78]}
  - {id: 75, start: [16.42, 14.98]}
  - {id: 76, start: [19.43, 14.69]}
  - {id: 77, start: [23.02, 14.84]}
  - {id: 78, start: [25.97, 14.91]}
  - {id: 79, start: [29.00, 14.79]}
  - {id: 80, start: [33.04, 14.61]}
  - {id: 81, start: [3.61, 16.31]}
  - {id: 82, start: [7.14, 16.17]}
  - {id: 83, start: [9.99, 16.67]}
  - {id: 84, start: [13.66, 16.22]}
  - {id: 85, start: [16.95, 16.51]}
  - {id: 86, start: [19.56, 16.47]}
  - {id: 87, start: [23.30, 16.09]}
  - {id: 88, start: [26.16, 16.69]}
  - {id: 89, start: [29.69, 16.18]}
  - {id: 90, start: [32.67, 16.37]}
  - {id: 91, start: [4.25, 18.49]}
  - {id: 92, start: [6.70, 17.84]}
  - {id: 93, start: [10.33, 17.82]}
  - {id: 94, start: [13.19, 17.88]}
  - {id: 95, start: [16.31, 18.30]}
  - {id: 96, start: [19.51, 18.25]}
  - {id: 97, start: [23.76, 17.91]}
  - {id: 98, start: [26.71, 18.27]}
  - {id: 99, start: [29.20, 18.56]}
  - {id: 100, start: [33.08, 18.10]}

controller: {gain: 8.0, rate_hz: 10, tolerance: 2.0e-4, max_time_s: 600}
hardware: {max_speed_mps: 1.0, max_accel_mps2: 4.0, cmd_loss: 0.0, pose_loss: 0.0,
           cmd_timeout_s: 0.5, rate_hz: 50, pose_rate_hz: 20}
