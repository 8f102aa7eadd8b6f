#!/bin/bash
# A design study in shards with GNU parallel — on one machine, or on several with
# `parallel -S host1,host2` (acmlab on each, a shared folder) — then merged.
# Overridable from the environment (tests/study_parallel.rs runs this file with a small grid):
#   N        shards, run N at a time (default 3)
#   ACMLAB   the acmlab executable (default: acmlab on PATH)
#   VARY     the varied keys, space-separated KEY=LEVELS (default: the book's 6 × 3 grid, book/src/studies.md)
#   BASE     the flags of every run (default: --voltage 750 --cycles 5)
set -euo pipefail
N=${N:-3}
ACMLAB=${ACMLAB:-acmlab}
VARY=${VARY:-"excitation.frequency_hz=0.3:3:log:6 flap.counterweight_mass_kg=0.040,0.048,0.056"}
BASE=${BASE:-"--voltage 750 --cycles 5"}
STUDY=()
for v in $VARY; do STUDY+=(--vary "$v"); done
# shellcheck disable=SC2206 # BASE is a list of flags
STUDY+=($BASE --jobs 1)
parallel -j "$N" "$ACMLAB" study "${STUDY[@]}" --shard {}/"$N" --out part-{}.csv ::: $(seq "$N")
"$ACMLAB" study merge part-*.csv --out study.csv --plot study.png --chart-output amplitude_deg
