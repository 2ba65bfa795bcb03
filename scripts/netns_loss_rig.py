#!/usr/bin/env python3
"""The checks of scripts/netns-loss-rig.sh: scenario facts and the run directory.

Usage: netns_loss_rig.py info SCENARIO.yaml
       netns_loss_rig.py check SCENARIO.yaml RUN_DIR START_TIME_OF_DAY
info prints "max_time_s id id ..."; check prints "inside nan_free details"
(netns-loss-rig.sh reads both).
"""
import csv, json, math, pathlib, sys
try:
    import yaml
except ImportError:
    sys.exit("netns-loss-rig: python3-yaml is missing")

def load(path):
    with open(path) as f:
        return yaml.safe_load(f)

def info(scenario):
    d = load(scenario)
    ids = [int(r["id"]) for r in d["robots"]]
    max_time_s = float((d.get("controller") or {}).get("max_time_s", 300))
    print(int(math.ceil(max_time_s)), *ids)

def region_of(scenario):
    ring = [(float(x), float(y)) for x, y in load(scenario)["region"]]
    area2 = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]))
    return ring if area2 > 0 else ring[::-1]

def depth(ring, x, y):
    """Signed distance inside the convex CCW ring (negative: outside), m."""
    d = math.inf
    for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]):
        length = math.hypot(x1 - x0, y1 - y0)
        d = min(d, ((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) / length)
    return d

def non_finite_in(path):
    if path.suffix == ".json":
        bad = []
        json.loads(path.read_text(), parse_constant=lambda c: bad.append(c))
        return len(bad)
    count = 0
    with open(path, newline="") as f:
        for row in csv.reader(f):
            for field in row:
                try:
                    count += not math.isfinite(float(field))
                except ValueError:
                    pass  # a header or a name, not a number
    return count

def mission_delays(logs, start_tod):
    """Seconds from the supervisor's start to each process's 'mission' log line."""
    def tod(hms):
        h, m, sec = hms.split(":")
        return 3600 * int(h) + 60 * int(m) + float(sec)
    delays = {}
    for log in sorted(logs.glob("*.log")):
        if log.stem == "supervisor":
            continue
        delays[log.stem] = math.inf  # never received
        for line in log.read_text(errors="replace").splitlines():
            if "] mission '" in line and line.startswith("["):
                delays[log.stem] = (tod(line[1:line.index("]")]) - tod(start_tod)) % 86400
                break
    return delays

def check(scenario, out, start_tod):
    out = pathlib.Path(out)
    ring = region_of(scenario)
    # Scenario "inside" tolerance (docs/scenario.md): 1e-9 x diameter(E).
    tol = 1e-9 * max(math.dist(a, b) for a in ring for b in ring)
    points = outside = 0
    worst = math.inf
    traj = out / "trajectory.csv"
    if traj.exists():
        with open(traj, newline="") as f:
            for row in csv.DictReader(f):
                x, y = float(row["x"]), float(row["y"])
                points += 1
                d = depth(ring, x, y) if math.isfinite(x) and math.isfinite(y) else -math.inf
                worst = min(worst, d)
                outside += d < -tol
    files = sorted(out.glob("*.csv")) + sorted(out.glob("*.json")) + sorted(out.glob("logs/*.json"))
    nan_files = [f"{p.relative_to(out)}:{n}" for p in files if (n := non_finite_in(p))]
    inside = points > 0 and outside == 0
    delays = mission_delays(out / "logs", start_tod)
    never = [k for k, d in delays.items() if d == math.inf]
    if never:
        mission = "mission_s=never(" + ",".join(never) + ")"
    elif delays:
        slowest = max(delays, key=delays.get)
        mission = f"mission_s={delays[slowest]:.1f}({slowest})"
    else:
        mission = "mission_s=n/a"
    # When the supervisor first heard each robot's agent, s since its start
    # (states.csv t counts from the end of the start-up, summary startup_s later).
    startup_s = 0.0
    if (out / "summary.json").exists():
        startup_s = json.loads((out / "summary.json").read_text()).get("startup_s", 0.0)
    first_heard = {}
    if (out / "states.csv").exists():
        with open(out / "states.csv", newline="") as f:
            for row in csv.DictReader(f):
                first_heard.setdefault(int(row["id"]), startup_s + float(row["t"]))
    robots = [int(r["id"]) for r in load(scenario)["robots"]]
    team = (f"team_s={max(first_heard[i] for i in robots):.1f}"
            if all(i in first_heard for i in robots) else "team_s=n/a")
    print("inside_region=" + ("n/a" if points == 0 else "yes" if inside else "no"),
          "nan_free=" + ("no" if nan_files else "yes"),
          f"points={points}", f"outside={outside}",
          f"min_depth_m={worst:.3g}" if points else "min_depth_m=n/a",
          mission, team,
          "nan_in=" + (",".join(nan_files) or "-"))

{"info": info, "check": check}[sys.argv[1]](*sys.argv[2:])
