#!/usr/bin/env bash
# Backup tasks on a heterogeneous pool of real machines' worth of compute: three `evocpg
# worker`s, one alone on CPU 0 and two sharing CPU 1 (each at half speed), evaluate Fig. 8's
# walks for one master. Runs alternate backups on and off (A B A B ...) and the median
# generation wall time of each is reported, generation 0 (which waits for the workers) left
# out. Reports numbers; asserts nothing. Needs two CPUs.
#   benchmarks/backup_bench.sh [ROUNDS] [evocpg binary]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rounds="${1:-3}"
evocpg="${2:-$root/build/experiments/evocpg}"
work="$(mktemp -d)"
domain=$((100 + RANDOM % 100))
export CYCLONEDDS_URI="file://$root/configs/dds/loopback.xml"

workers=()
cleanup() {
  for pid in "${workers[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

taskset -c 0 "$evocpg" worker --domain "$domain" >"$work/fast.log" 2>&1 &
workers+=($!)
for half in 1 2; do
  taskset -c 1 "$evocpg" worker --domain "$domain" >"$work/half$half.log" 2>&1 &
  workers+=($!)
done

run() {  # run NAME BACKUPS
  "$evocpg" run "$root/configs/paper/fig8.yaml" walk.duration=3 qea.population=10 \
    qea.observations=1 qea.generations=5 evaluator.kind=dds evaluator.min_workers=3 \
    "evaluator.domain=$domain" "evaluator.backups=$2" --out "$work/$1" >"$work/$1.log" 2>&1
}

for round in $(seq 1 "$rounds"); do
  run "on-$round" true
  run "off-$round" false
done

/usr/bin/python3 - "$work" "$rounds" <<'PY'
import sqlite3, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
def times(name):
    db = sqlite3.connect(f"file:{work}/{name}/run.sqlite?mode=ro", uri=True)
    return [t for (g, t) in db.execute("SELECT generation, wall_time_s FROM generations") if g > 0]
medians = {mode: [statistics.median(times(f"{mode}-{r}")) for r in range(1, rounds + 1)]
           for mode in ("on", "off")}
for mode, label in (("on", "backups on "), ("off", "backups off")):
    print(f"{label}: median generation {statistics.median(medians[mode]):.3f} s "
          f"(per round: {', '.join(f'{m:.3f}' for m in medians[mode])})")
ratio = statistics.median(medians["on"]) / statistics.median(medians["off"])
print(f"generation time with / without backups: {ratio:.3f}")
def results(name):
    db = sqlite3.connect(f"file:{work}/{name}/run.sqlite?mode=ro", uri=True)
    return list(db.execute("SELECT generation, candidate, fitness FROM evaluations ORDER BY 1, 2"))
reference = results("off-1")
same = all(results(f"{m}-{r}") == reference for m in ("on", "off") for r in range(1, rounds + 1))
print("every run's evaluations identical:", "yes" if same else "NO")
PY
