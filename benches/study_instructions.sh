#!/usr/bin/env bash
# The study benchmark's 6 × 3 grid (0.3–3 Hz × three counterweights, 750 V, 5 cycles) counted in
# instructions instead of seconds: one `acmlab study --jobs 1` against one `acmlab simulate` per
# point, each under valgrind's callgrind, with the share of `Simulation::step` in both. Counts do
# not depend on what else the machine does, so the ratio holds where wall times drift
# (the book, book/src/studies.md). Takes about ten minutes; needs valgrind (apt-get install valgrind).
#
#   bash benches/study_instructions.sh [path/to/acmlab]
set -euo pipefail

acmlab=${1:-target/release/acmlab}
[ -x "$acmlab" ] || { echo "no executable at $acmlab: cargo build --release first" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "valgrind is not installed: apt-get install -y valgrind" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Instructions of a run (the whole process) and of Simulation::step within it.
count() {
    local out=$1
    shift
    valgrind --tool=callgrind --callgrind-out-file="$out" "$@" >/dev/null 2>"$out.log"
    local total step
    total=$(callgrind_annotate "$out" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
    step=$(callgrind_annotate --inclusive=yes "$out" |
        awk '/Simulation::step \[/ && !seen {gsub(",", "", $1); print $1; seen = 1}')
    echo "$total ${step:-0}"
}

grid=(--vary=excitation.frequency_hz=0.3:3:log:6 --vary=flap.counterweight_mass_kg=0.04,0.048,0.056
    --voltage=750 --cycles=5)
read -r study_total study_step < <(count "$work/study.cg" "$acmlab" study "${grid[@]}" --jobs=1 --out="$work/grid.csv")

# The points exactly as the study ran them (its CSV holds the shortest round-trip values).
sim_total=0
sim_step=0
points=0
while IFS=, read -r _ f m _; do
    read -r t s < <(count "$work/sim.cg" "$acmlab" simulate --voltage=750 --cycles=5 \
        --frequency="$f" --set="flap.counterweight_mass_kg=$m")
    sim_total=$((sim_total + t))
    sim_step=$((sim_step + s))
    points=$((points + 1))
done < <(tail -n +2 "$work/grid.csv")

awk -v st="$study_total" -v ss="$study_step" -v mt="$sim_total" -v ms="$sim_step" -v n="$points" 'BEGIN {
    printf "| | instructions | of which Simulation::step | the rest |\n|---|---|---|---|\n"
    printf "| %d x acmlab simulate | %.3f G | %.3f G | %.3f G (%.1f M per process) |\n", n, mt/1e9, ms/1e9, (mt-ms)/1e9, (mt-ms)/n/1e6
    printf "| acmlab study --jobs 1 | %.3f G (%.3f x) | %.3f G | %.3f G (%.1f M per point) |\n", st/1e9, st/mt, ss/1e9, (st-ss)/1e9, (st-ss)/n/1e6
    printf "study overhead over its stepping: %+.1f %%; the stepping alone / the obvious way: %.3f\n", 100*(st/ss-1), ms/mt
}'
