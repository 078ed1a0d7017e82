#!/usr/bin/env bash
# Side-by-side speed of swellcheck's DEM and LAMMPS on the embedded paper
# sample (1133 disks, 2116 bonds), one core each, STEPS steps (default 2000).
#
#   tests/bench/lammps/run_side_by_side.sh BUILD_DIR [STEPS]
#
# Runs swellcheck-bench's DemPaperSample/STEPS and LAMMPS's in.bonded_disks
# three times each, alternating (swellcheck, LAMMPS, swellcheck, ...), and
# prints every run's particle-steps per second, the medians and their ratio
# swellcheck / LAMMPS. README.md says what each code does per step.
# LAMMPS is a benchmark-only dependency: without `lmp` this prints one line
# and exits 0.
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 || "$1" == "-h" || "$1" == "--help" ]]; then
  echo "usage: $0 BUILD_DIR [STEPS]   (STEPS default 2000)" >&2
  exit 2
fi
BUILD_DIR=$1
STEPS=${2:-2000}
REPEATS=5
if ! [[ "$STEPS" =~ ^[1-9][0-9]*$ ]]; then
  echo "STEPS must be a positive integer, not '$STEPS'" >&2
  exit 2
fi

if ! command -v lmp >/dev/null 2>&1; then
  echo "LAMMPS not installed (benchmark only): apt-get install lammps; skipped"
  exit 0
fi
command -v python3 >/dev/null 2>&1 || { echo "python3 is needed to write the LAMMPS data file" >&2; exit 2; }

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/swellcheck-lammps.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
export OMP_NUM_THREADS=1

SWELLCHECK="$BUILD_DIR/app/swellcheck"
BENCH="$BUILD_DIR/tests/bench/swellcheck-bench"

# --- Parameters: the paper-swelling scene's, read from swellcheck if built,
# else the deck's defaults (the same values when this was written).
declare -A P=([En]=1.0 [Et]=0.5 [zeta]=0.1 [mu]=0.1 [skin]=0.1 [rho]=1.0 [dt]=0.0733087052712707)
from_scene=no
if [[ -x "$SWELLCHECK" ]] && "$SWELLCHECK" params paper-swelling > "$TMP/scene.prm" 2>/dev/null; then
  # "set NAME = VALUE" of one subsection.
  get() { awk -v sub_="$1" -v name="$2" '
      $1 == "subsection" { s = $2 } $1 == "end" { s = "" }
      s == sub_ && $1 == "set" { line = $0; sub(/^[ \t]*set[ \t]+/, "", line)
        k = line; sub(/[ \t]*=.*$/, "", k); v = line; sub(/^[^=]*=[ \t]*/, "", v)
        if (k == name) { print v; exit } }' "$TMP/scene.prm"; }
  En=$(get Contact "normal stiffness"); Et=$(get Contact "tangential stiffness")
  zeta=$(get Contact "damping ratio"); mu=$(get Contact "friction")
  skin_d=$(get Integration "neighbour skin"); dmin=$(get Sample "minimum diameter")
  rho=$(get Sample density)
  if [[ -n "$En" && -n "$Et" && -n "$zeta" && -n "$mu" && -n "$skin_d" && -n "$dmin" && -n "$rho" ]]; then
    P[En]=$En; P[Et]=$Et; P[zeta]=$zeta; P[mu]=$mu; P[rho]=$rho
    P[skin]=$(awk -v a="$skin_d" -v b="$dmin" 'BEGIN { printf "%.15g", a * b }')
    from_scene=yes
  fi
  # The time step: a 1-time-unit DEM run of the same scene writes run.json.
  awk 'BEGIN { s = "" } $1 == "subsection" { s = $2 } $1 == "end" { s = "" }
       s == "Integration" && $1 == "set" && $2 == "end" && $3 == "time" { sub(/=.*/, "= 1") } { print }' \
    "$TMP/scene.prm" > "$TMP/probe.prm"
  if "$SWELLCHECK" dem "$TMP/probe.prm" --out "$TMP/probe" > "$TMP/probe.log" 2>&1; then
    run_json=$(find "$TMP/probe" -name run.json -path '*/dem/*' | head -n 1)
    dt=$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["time_step"]))' "$run_json" 2>/dev/null || true)
    [[ -n "$dt" ]] && P[dt]=$dt || from_scene=partly
  else
    from_scene=partly
  fi
fi

# --- The data file.
python3 "$HERE/write_lammps_data.py" --out "$TMP/bonded_disks.data" --density "${P[rho]}" \
  --normal-stiffness "${P[En]}" --skin "${P[skin]}" > "$TMP/data.txt"
val() { awk -v k="$1" '$1 == k { print $2 }' "$TMP/data.txt"; }
meff=$(val meff)

echo "swellcheck vs LAMMPS: embedded paper sample, $STEPS steps, one core each (OMP_NUM_THREADS=1, no MPI)"
echo "parameters (paper-swelling; from swellcheck: $from_scene): dt ${P[dt]}, E_n ${P[En]}, E_t ${P[Et]}," \
     "damping ratio ${P[zeta]}, friction ${P[mu]}, skin ${P[skin]}, density ${P[rho]}, mean pair mass $meff"

# --- One LAMMPS run: prints "rate loop_time atoms steps neighbours builds".
lammps_run() {
  local log="$TMP/lammps.$1.log"
  if ! lmp -nocite -in "$HERE/in.bonded_disks" -log "$log" -screen none \
        -var data "$TMP/bonded_disks.data" -var steps "$STEPS" -var dt "${P[dt]}" \
        -var En "${P[En]}" -var Et "${P[Et]}" -var zeta "${P[zeta]}" -var mu "${P[mu]}" \
        -var skin "${P[skin]}" -var meff "$meff" > /dev/null 2>&1 || grep -q '^ERROR' "$log"; then
    echo "LAMMPS failed:" >&2; grep -E '^ERROR|^Last command' "$log" >&2 || tail -n 5 "$log" >&2
    return 1
  fi
  # Energies of the last thermo line must be finite.
  if awk '/^Step /{ on = 1; next } /^Loop time/{ on = 0 } on' "$log" | grep -qiE 'nan|inf'; then
    echo "LAMMPS: non-finite energies" >&2; return 1
  fi
  awk '
    /^Loop time of/ { t = $4; n = $9; m = $12 }
    /^Total # of neighbors/ { nb = $NF }
    /^Neighbor list builds/ { b = $NF }
    END { if (t == "" || t <= 0) exit 1; printf "%.6e %s %s %s %s %s\n", m * n / t, t, m, n, nb, b }' "$log"
}

# --- One swellcheck run: prints the rate, or nothing.
bench_filter="^DemPaperSample/${STEPS}(/|\$)"
have_bench=no
if [[ ! -x "$BENCH" ]]; then
  echo "swellcheck: $BENCH not built (cmake --build $BUILD_DIR --target swellcheck-bench); LAMMPS figures only"
elif ! "$BENCH" --benchmark_list_tests=true --benchmark_filter="$bench_filter" 2>/dev/null | grep -q '^DemPaperSample/'; then
  echo "swellcheck: swellcheck-bench has no DemPaperSample/$STEPS benchmark; LAMMPS figures only"
else
  have_bench=yes
fi
swellcheck_run() {
  "$BENCH" --benchmark_filter="$bench_filter" --benchmark_format=json > "$TMP/bench.json" 2> "$TMP/bench.err" || {
    echo "swellcheck-bench failed:" >&2; tail -n 5 "$TMP/bench.err" >&2; return 1; }
  python3 - "$TMP/bench.json" <<'PY'
import json, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b["name"].startswith("DemPaperSample/") and b.get("run_type", "iteration") == "iteration"]
if not runs or runs[0].get("error_occurred") or "particle_steps_per_second" not in runs[0]:
    sys.stderr.write("swellcheck-bench: DemPaperSample gave no particle_steps_per_second "
                     + str(runs[0].get("error_message", "")) + "\n" if runs else "swellcheck-bench: no DemPaperSample result\n")
    sys.exit(1)
print("%.6e" % runs[0]["particle_steps_per_second"])
PY
}

sc_rates=() ; lmp_rates=()
for r in $(seq 1 "$REPEATS"); do
  if [[ $have_bench == yes ]]; then
    rate=$(swellcheck_run) || exit 1
    sc_rates+=("$rate")
    printf 'run %d  swellcheck %10.4g particle-steps/s\n' "$r" "$rate"
  fi
  read -r rate loop atoms steps neighbours builds < <(lammps_run "$r") || exit 1
  [[ -n "${rate:-}" ]] || exit 1
  lmp_rates+=("$rate")
  printf 'run %d  LAMMPS     %10.4g particle-steps/s  (%s atoms x %s steps in %s s)\n' "$r" "$rate" "$atoms" "$steps" "$loop"
done

median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
lmp_median=$(median "${lmp_rates[@]}")
bonds_lmp=$(awk '/^ +[0-9]+ bonds$/ { print $1; exit }' "$TMP/lammps.1.log")

near=$(val pairs_within_skin); near_bonded=$(val bonded_pairs_within_skin)
# Does LAMMPS's pair list hold the bonded pairs? (LAMMPS 29Sep2021's granular
# "size" neighbour lists ignore special_bonds; newer versions may drop them.)
if (( 2 * (neighbours - (near - near_bonded)) > near_bonded )); then
  listed="including the bonded pairs: at the start $near pairs are within the skin, $near_bonded of them bonded,"
  listed="$listed $(val bonded_overlapping_pairs) bonded pairs overlap and get a contact force on top of the bond"
else
  listed="the bonded pairs excluded: at the start $near pairs are within the skin, $near_bonded of them bonded"
fi
echo "LAMMPS work per step: $bonds_lmp bonds (harmonic: central spring only); $neighbours granular pairs in its" \
     "neighbour list ($listed); $builds neighbour list builds"
echo "swellcheck work per step: $(val bonds) bonds (normal, tangential and rotational springs, damping, yield check)" \
     "of swelling disks; $(( near - near_bonded )) unbonded candidate contacts at the start"
printf 'median LAMMPS     %10.4g particle-steps/s\n' "$lmp_median"
if [[ $have_bench == yes ]]; then
  sc_median=$(median "${sc_rates[@]}")
  printf 'median swellcheck %10.4g particle-steps/s\n' "$sc_median"
  awk -v a="$sc_median" -v b="$lmp_median" 'BEGIN { printf "ratio swellcheck/LAMMPS %.3f\n", a / b }'
fi
