#!/usr/bin/env bash
# Writes the family members of the side-by-side table in bench/README.md into DIR, with
# `gr1x generate` (structuredslugs; side_by_side.py converts them for each BDD tool).
# Usage: bench/make_families.sh DIR [GR1X]   (GR1X defaults to build/release/tools/gr1x)
set -euo pipefail
dir=${1:?usage: bench/make_families.sh DIR [GR1X]}
gr1x=${2:-build/release/tools/gr1x}
mkdir -p "$dir"
for w in 8 12 16 20 28 40 56; do "$gr1x" generate gridworld --width "$w" --height 5 --obstacles 2 -o "$dir/gridworld_$w.structuredslugs"; done
for r in 6 12 24 48 200 800; do "$gr1x" generate firefighting --rooms "$r" -o "$dir/firefighting_$r.structuredslugs"; done
for r in 6 12 24; do "$gr1x" generate patrol --rooms "$r" -o "$dir/patrol_$r.structuredslugs"; done
"$gr1x" generate patrol --rooms 16 --sensors 4 --actions 3 -o "$dir/patrol_48.structuredslugs"
"$gr1x" generate patrol --rooms 32 --sensors 6 --actions 4 -o "$dir/patrol_96.structuredslugs"
for c in 3 4 5 6 7; do "$gr1x" generate arbiter --clients "$c" -o "$dir/arbiter_$c.structuredslugs"; done
for f in 4 6 8 10 11 12; do "$gr1x" generate lift --floors "$f" -o "$dir/lift_$f.structuredslugs"; done
