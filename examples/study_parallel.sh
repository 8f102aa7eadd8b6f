#!/bin/bash
# A design study in shards with GNU parallel — on one machine, or on several with
# `parallel -S host1,host2` (acmlab on each, a shared folder) — then merged.
set -euo pipefail
N=${N:-3}
STUDY=(--vary excitation.frequency_hz=0.3:3:log:6 --vary flap.counterweight_mass_kg=0.040,0.048,0.056
       --voltage 750 --cycles 5 --jobs 1)
parallel -j "$N" acmlab study "${STUDY[@]}" --shard {}/"$N" --out part-{}.csv ::: $(seq "$N")
acmlab study merge part-*.csv --out study.csv --plot study.png --chart-output amplitude_deg
