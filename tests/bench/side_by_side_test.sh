#!/bin/sh
# bench/side_by_side.py end to end, with stand-ins for slugs (no BDD solver is on these
# machines): one that agrees with gr1x, which must give exit 0 and a CSV row per spec, and one
# that gives the opposite verdict, which must be flagged and give exit 1. Also that
# --on-the-fly reaches gr1x. Usage: side_by_side_test.sh PYTHON3 GR1X WORK_DIR
set -eu
python=$1 gr1x=$2 work=$3
runner=$(dirname "$0")/../../bench/side_by_side.py
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAILED: $*"; exit 1; }

# The system may stay at 0 or climb: realizable; the whole game has 100 states, and on the fly
# the solution needs the first two.
printf '[OUTPUT]\nx:0...99\n[SYS_INIT]\nx = 0\n[SYS_TRANS]\nx'"'"' <= x + 1\n' > "$work/climb.structuredslugs"
# Two set inputs in a row leave the system no reply: unrealizable.
printf '[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n!b\n[SYS_TRANS]\nb'"'"' <-> a'"'"'\n!(b & b'"'"')\n' > "$work/forced.structuredslugs"

# A stand-in for slugs: prints slugs' verdict line for gr1x's verdict on the file (the last
# argument), or the opposite one when $1 is "opposite".
stand_in() {
  cat > "$work/slugs_$1" <<EOF
#!/bin/sh
for spec; do :; done
"$gr1x" check --quiet "\$spec" > /dev/null
code=\$?
if [ "$1" = opposite ]; then code=\$((30 - code)); fi
if [ \$code -eq 10 ]; then echo "RESULT: Specification is realizable." >&2; else echo "RESULT: Specification is unrealizable." >&2; fi
EOF
  chmod +x "$work/slugs_$1"
}
stand_in same
stand_in opposite

"$python" "$runner" --gr1x "$gr1x" --slugs "$work/slugs_same" --runs 2 --timeout 60 \
  --csv "$work/same.csv" "$work/climb.structuredslugs" "$work/forced.structuredslugs" > "$work/same.out" 2>&1 ||
  { cat "$work/same.out"; fail "agreeing tools: exit status $?"; }
grep -q "DISAGREE" "$work/same.out" && fail "agreeing tools flagged as disagreeing"
"$python" - "$work/same.csv" <<'EOF' || fail "agreeing tools: CSV"
import csv, sys
rows = {r["spec"].rsplit("/", 1)[-1]: r for r in csv.DictReader(open(sys.argv[1]))}
assert rows["climb.structuredslugs"]["gr1x_verdict"] == "yes", rows
assert rows["climb.structuredslugs"]["slugs_verdict"] == "yes", rows
assert rows["climb.structuredslugs"]["states"] == "100", rows
assert rows["forced.structuredslugs"]["gr1x_verdict"] == "no", rows
assert rows["forced.structuredslugs"]["slugs_verdict"] == "no", rows
assert float(rows["forced.structuredslugs"]["slugs_ratio"]) > 0, rows
EOF

if "$python" "$runner" --gr1x "$gr1x" --slugs "$work/slugs_opposite" --runs 1 --timeout 60 \
  "$work/climb.structuredslugs" > "$work/opposite.out" 2>&1; then
  fail "disagreeing tools: exit status 0"
fi
grep -q "<<< TOOLS DISAGREE" "$work/opposite.out" || fail "disagreeing tools: no flag in the table"
grep -q "ERROR: the tools disagree on" "$work/opposite.out" || fail "disagreeing tools: no error line"

"$python" "$runner" --gr1x "$gr1x" --slugs "$work/slugs_same" --runs 1 --timeout 60 --on-the-fly \
  --csv "$work/fly.csv" "$work/climb.structuredslugs" > "$work/fly.out" 2>&1 || { cat "$work/fly.out"; fail "--on-the-fly"; }
"$python" - "$work/fly.csv" <<'EOF' || fail "--on-the-fly: CSV"
import csv, sys
row = next(csv.DictReader(open(sys.argv[1])))
assert row["gr1x_verdict"] == "yes" and row["states"] == "2", row
EOF
# Families, for the crossover lines: the name up to its first part with a digit.
"$python" - "$(dirname "$runner")" <<'EOF' || fail "family names"
import sys
sys.dont_write_bytecode = True  # leave no cache in the source tree
sys.path.insert(0, sys.argv[1])
from side_by_side import family_of
for name, family in [("cinderella_stepmother_n5c2_6_by_4.slugsin", "cinderella_stepmother"),
                     ("factory_assembly_5x3_1_4errors.slugsin", "factory_assembly"),
                     ("gridworld_8x8_2.slugsin", "gridworld"), ("lift_12.structuredslugs", "lift"),
                     ("firefighting30.spec", "firefighting")]:
    assert family_of("/some/dir/" + name) == family, (name, family_of(name))
EOF
echo "side_by_side.py: agreeing, disagreeing and --on-the-fly runs, and family names, as expected"
