"""Random set-ups of the dual stage with the realistic defaults, run by the orchestrator: track,
speed, every anchor misaligned uniformly in +-0.5 m, wind seed and instrument seed drawn from
SEED; turbulent wind, support deflection and H-infinity on. Prints each run's coarse max and
nozzle max over the whole run and while the Controller prints (true errors, from results.csv),
and how many hold 1 mm and 0.5 mm.

    python3 tests/python/random_setups.py N SEED target/release/orchestrator OUTDIR

(after `cargo xtask package && cargo build --release -p orchestrator`; two runs at a time).
Each run stops 2 s after the track's end: the thesis campaign's stop times (the track's
duration plus 2 s) plus the Controller's default start delay of 1 s."""
import csv, math, os, random, subprocess, sys, concurrent.futures as cf
N = int(sys.argv[1]); seed = int(sys.argv[2]); orch = sys.argv[3]; out = sys.argv[4]
START_DELAY = 1.0
# The thesis campaign's stop times (docs/report): each track's duration at each speed + 2 s.
rng = random.Random(seed)
dur = {("spiral",0.1):392.3,("spiral",0.3):132.9,("spiral",0.5):81.6,("circle",0.1):224.2,("circle",0.3):76.9,("circle",0.5):47.9,
       ("square",0.1):271.2,("square",0.3):92.6,("square",0.5):57.0,("full_story",0.1):330.0,("full_story",0.3):112.2,("full_story",0.5):69.0}
jobs = []
for k in range(N):
    track = rng.choice(["spiral","circle","square","full_story"]); speed = rng.choice([0.1,0.3,0.5])
    p = {"Controller.trajectory": track, "Controller.speed": speed, "Coarse.wind_mode": "model",
         "Controller.enable_hinf": "true", "Coarse.deflection_enabled": "true",
         "Coarse.wind_seed": rng.randrange(1, 10**6), "Sensors.sensor_seed": rng.randrange(1, 10**6)}
    for i in range(1,5):
        for a in ("dx","dy"):
            p[f"Coarse.anchor_{a}_{i}"] = round(rng.uniform(-0.5,0.5),4)
    jobs.append((k, track, speed, p, dur[(track,speed)] + START_DELAY))
def run(j):
    k, track, speed, p, stop = j
    d = f"{out}/{k}"
    args = [orch, "run", "--stop", str(stop), "--out", d]
    for n, v in p.items(): args += ["--param", f"{n}={v}"]
    rc = subprocess.run(args, capture_output=True).returncode
    allm = pm = am = 0.0
    with open(f"{d}/results.csv") as f:
        for row in csv.DictReader(f):
            eB = math.hypot(float(row['Fine.x_B'])-float(row['Controller.x_ref']), float(row['Fine.y_B'])-float(row['Controller.y_ref']))
            eA = math.hypot(float(row['Coarse.x_A'])-float(row['Controller.x_ref']), float(row['Coarse.y_A'])-float(row['Controller.y_ref']))
            allm = max(allm, eB); am = max(am, eA)
            if row['Controller.printing'] in ('1','true'): pm = max(pm, eB)
    os.remove(f"{d}/results.csv")
    return k, track, speed, rc, am, allm, pm, p
with cf.ThreadPoolExecutor(2) as ex:
    res = list(ex.map(run, jobs))
for k, track, speed, rc, am, allm, pm, p in res:
    print(f"{k:3d} {track:10s} {speed} rc={rc} coarse {am*1e3:7.2f} mm nozzle whole {allm*1e3:.3f} printing {pm*1e3:.3f} mm")
w = max(res, key=lambda r: r[6]); print("worst printing", w[6]*1e3, w[1], w[2], w[7])
print("worst whole", max(r[5] for r in res)*1e3, "failed", sum(r[3] != 0 for r in res), "of", N,
      "within 1 mm while printing", sum(r[6] <= 1e-3 for r in res), "within 0.5 mm", sum(r[6] <= 0.5e-3 for r in res))
