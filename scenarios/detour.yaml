# Beyond the paper: cumulative exposure on the way (docs/paper.md, "Beyond the
# paper: cumulative exposure"). Four robots start along the west wall; the
# interest peaks lie along the east side, and one observer sits in the middle,
# on the straight routes of robots 2 and 3. Where the robots end it hardly sees
# them (φ2 there is below 1e-8, against 0.06 at its peak); on the way it does.
# transit_exposure_weight bends their paths around it; set it to 0 for the
# paper's paths. Format and units: docs/scenario.md.
name: detour

region: [[0, 0], [12, 0], [12, 8], [0, 8]]   # metres, counter-clockwise

k1: 1.0
k2: 1.0

interest:
  - {mean: [10.0, 1.5], sigma2: 1.5, weight: 1.0}
  - {mean: [10.0, 3.4], sigma2: 1.5, weight: 1.0}
  - {mean: [10.0, 4.6], sigma2: 1.5, weight: 1.0}
  - {mean: [10.0, 6.5], sigma2: 1.5, weight: 1.0}

avoid:
  - {mean: [5.5, 4.0], sigma2: 0.8, weight: 0.3}   # the observer, mid-way

robot_radius_m: 0.1

robots:
  - {id: 1, start: [0.8, 1.6]}
  - {id: 2, start: [0.8, 3.2]}
  - {id: 3, start: [0.8, 4.8]}
  - {id: 4, start: [0.8, 6.4]}

# path_exposure_weight (k3) would also weigh φ2 where the robots end;
# transit_exposure_weight (k3t) acts only on the way.
controller: {gain: 1.0, rate_hz: 10, tolerance: 1e-4, max_time_s: 300, transit_exposure_weight: 10000}
hardware: {max_speed_mps: 0.5}
