#!/usr/bin/env bash
# Sweep throughput and memory, measured side by side (bench/README.md, "Sweeps").
#
#   bench/sweep_throughput.sh [--car] [BUILD_DIR]
#
# 1. cases/s with --jobs 1 and --jobs 2, alternated ROUNDS times on the same sweep (the
#    machine is shared and noisy: the rounds are printed, compare within one round);
# 2. peak RSS (/usr/bin/time -v) of a sweep of N and of 4N cases: memory flat in the cases;
# 3. the tables of the --jobs 1 and --jobs 2 runs, and of a run SIGKILLed twice and resumed,
#    compared byte for byte (cmp).
# Default: a 32-case bench sweep (PI gain x integral time, ~10 ms of CPU a case) for 1 and 3.
# --car: the issue's 216-case car sweep sweeps/car_controllers_mu_d.yaml (~0.1 s of CPU a
# case, a few minutes) for 1 and 3. Memory (2) always uses N = 128 bench cases.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
car=0
if [[ "${1:-}" == "--car" ]]; then car=1; shift; fi
build=${1:-$here/build}
awdsim=$build/awdsim
rounds=${ROUNDS:-2}
work=$(mktemp -d /tmp/awdsim_sweep_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT

# a bench sweep of gains x integral times: n_gain x 4 cases
bench_spec() {  # FILE N_GAIN
  local gains
  gains=$(seq -s, 1 "$2" | sed 's/[0-9]\+/&e5/g')
  cat >"$1" <<YAML
base: $here/scenarios/bench/pi_10rpm.yaml
axes:
  - {key: controller.gain_s_m3, values: [$gains]}
  - {key: controller.integral_time_s, range: {start: 0.08, stop: 0.32, count: 4}}
YAML
}

if ((car)); then
  spec=$here/sweeps/car_controllers_mu_d.yaml
else
  spec=$work/bench32.yaml
  bench_spec "$spec" 8
fi

# runs a sweep and prints its rate by wall time and its CPU time per case (user + system, all
# threads): on a machine that other work keeps busy the wall rate of 2 jobs shows only the
# cores left free, while CPU per case shows whether the threads cost each other anything
timed_sweep() {  # OUT JOBS
  local n
  /usr/bin/time -f "%e %U %S" -o "$1.time" \
    "$awdsim" sweep "$spec" --out "$1" --jobs "$2" --progress none >/dev/null
  n=$(($(wc -l <"$1/results.csv") - 1))
  awk -v n="$n" '{ printf "%d cases in %.2f s = %.2f cases/s, CPU %.1f ms per case", n, $1, n / $1, 1000 * ($2 + $3) / n }' "$1.time"
}

echo "# sweep throughput: $spec"
for r in $(seq 1 "$rounds"); do
  echo "round $r: load $(cut -d' ' -f1 /proc/loadavg) on $(nproc) cores"
  echo "round $r: --jobs 1: $(timed_sweep "$work/j1_$r" 1)"
  echo "round $r: --jobs 2: $(timed_sweep "$work/j2_$r" 2)"
done

echo "# identical tables"
cmp "$work/j1_1/results.csv" "$work/j2_1/results.csv" && echo "jobs 1 == jobs 2: identical"
# kill twice (after some rows, then after more), resume, compare
kill_after_rows() {  # OUT ROWS
  "$awdsim" sweep "$spec" --out "$1" --jobs 2 --resume --progress none >/dev/null &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    if [[ -f "$1/results.csv" ]] && (($(wc -l <"$1/results.csv") > $2)); then
      kill -KILL "$pid"
      break
    fi
    sleep 0.01
  done
  wait "$pid" 2>/dev/null || true
  echo "killed with $(($(wc -l <"$1/results.csv") - 1)) rows"
}
kill_after_rows "$work/killed" 5
kill_after_rows "$work/killed" 12
"$awdsim" sweep "$spec" --out "$work/killed" --jobs 2 --resume --progress none | sed -n 2p
cmp "$work/j1_1/results.csv" "$work/killed/results.csv" && echo "killed + resumed == jobs 1: identical"

echo "# peak memory, N and 4N bench cases (--jobs 2)"
n_gain=32
for scale in 1 4; do
  f=$work/mem_$scale.yaml
  bench_spec "$f" $((n_gain * scale))
  /usr/bin/time -v "$awdsim" sweep "$f" --out "$work/mem_$scale" --jobs 2 --progress none \
    2>"$work/time_$scale.txt" >/dev/null
  rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$work/time_$scale.txt")
  echo "$((n_gain * scale * 4)) cases: peak RSS $rss kB"
done
