#!/usr/bin/env bash
# Rebuilds the trained policies the app starts with (assets/policies/, compiled into the app):
# 1000 games of 3000 cycles, ASPL blue against pure-Q yellow, 5 v 5, seed 7, with the frozen
# checkpoint evaluation every 100 games, 200 games at game 0 and at the end
# (assets/policies/eval.csv, which the panel plots):
# the paper study's budget and its 5 v 5 run of seed 7 (docs/RESULTS.md), bit for bit.
# Takes about seven minutes here. Rebuild the app afterwards: the files are compiled in.
set -euo pipefail
cd "$(dirname "$0")/.."
out=runs/assets
cargo run --release --no-default-features -- train --team-size 5 --blue aspl --yellow q \
  --games 1000 --cycles 3000 --seed 7 --eval-every 100 --eval-ends-games 200 --out "$out" \
  --force --quiet
mkdir -p assets/policies
for team in blue yellow; do
  # -n: no name or time stamp, so the same policy gives the same bytes.
  gzip -9 -n -c "$out/$team.policy.json" > "assets/policies/$team.policy.json.gz.tmp"
  mv "assets/policies/$team.policy.json.gz.tmp" "assets/policies/$team.policy.json.gz"
done
cp "$out/summary.json" assets/policies/summary.json
cp "$out/eval.csv" assets/policies/eval.csv
echo "wrote assets/policies/{blue,yellow}.policy.json.gz, summary.json and eval.csv"
