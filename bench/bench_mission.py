#!/usr/bin/env python3
"""The distributed-runtime benchmarks' mission: N robots packed in a corner of
a square of side 10*sqrt(N/10) m, a grid of interest peaks and one observer
in the middle, 20 Hz, max_time_s = DURATION.

  bench_mission.py N DURATION > mission.yaml
"""
import math
import sys

n, duration = int(sys.argv[1]), float(sys.argv[2])
side = 10.0 * math.sqrt(n / 10.0)
k = max(2, round(math.sqrt(n / 2)))
print(f"name: bench-{n}")
print(f"region: [[0, 0], [{side}, 0], [{side}, {side}], [0, {side}]]")
print("k1: 1.0\nk2: 1.0\ninterest_floor: 0.001\ninterest:")
for i in range(k):
    for j in range(k):
        print(f"  - {{mean: [{(i + 0.5) * side / k:.3f}, {(j + 0.5) * side / k:.3f}], sigma2: 0.5}}")
print("avoid:\n  - {mean: [%.3f, %.3f], sigma2: 0.1, weight: 0.1}" % (side / 2, side / 2))
print("robots:")
cols = math.ceil(math.sqrt(n))
for r in range(n):
    print(f"  - {{id: {r + 1}, start: [{0.3 + 0.4 * (r % cols):.2f}, {0.3 + 0.4 * (r // cols):.2f}]}}")
print(f"controller: {{gain: 1.0, rate_hz: 20, tolerance: 1.0e-6, max_time_s: {duration}}}")
