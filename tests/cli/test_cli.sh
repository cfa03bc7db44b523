#!/usr/bin/env bash
# End-to-end checks of the meshqa command on the bundled sample meshes.
# usage: test_cli.sh MESHQA_EXECUTABLE DATA_DIR [FAULTY_PLUGIN_DIR]
# With MESHQA_TEST_SANITIZED=1 (a sanitized build, which has no Python module) the
# plots and correlations, which run in the module, and the sweep whose jobs crash
# and run out of memory on purpose (AddressSanitizer catches the signals and
# reserves more memory than the limit) are left out.
set -u
meshqa=$1
data=$2
faulty=${3:-}
sanitized=${MESHQA_TEST_SANITIZED:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_ok NAME COMMAND...: exit 0; output in $work/out, errors in $work/err.
expect_ok() {
  local name=$1; shift
  if "$@" >"$work/out" 2>"$work/err"; then pass; else fail "$name: exit $? ($(head -c 300 "$work/err"))"; fi
}
# expect_error NAME TEXT COMMAND...: non-zero exit and a one-line message containing TEXT.
expect_error() {
  local name=$1 text=$2; shift 2
  if "$@" >"$work/out" 2>"$work/err"; then fail "$name: succeeded but should have failed"; return; fi
  if ! grep -qF -- "$text" "$work/err"; then fail "$name: message lacks '$text': $(cat "$work/err")"; return; fi
  if [ "$(grep -c . "$work/err")" -ne 1 ]; then fail "$name: expected one line, got: $(cat "$work/err")"; return; fi
  pass
}
contains() { grep -qF -- "$2" "$work/out" && pass || fail "$1: output lacks '$2': $(head -c 500 "$work/out")"; }

bunny="$data/bunny2503.off"

expect_ok list "$meshqa" list
for id in laplacian 3drwpsnr hausdorff rms; do contains "list $id" "$id"; done

expect_ok help "$meshqa" help laplacian
for flag in --factor --iterations --preserve-boundaries 0.03; do contains "help laplacian" "$flag"; done
expect_ok help-metric "$meshqa" help 3drwpsnr
contains "help 3drwpsnr" "--variant"
contains "help 3drwpsnr" "higher is better"

expect_ok info "$meshqa" info "$bunny"
contains info "2503"
contains info "4968"
expect_ok info-json "$meshqa" info --json "$bunny"
contains info-json '"boundary_loops"'

expect_ok filter "$meshqa" filter laplacian "$bunny" -o "$work/smooth.ply" --factor 0.3 --iterations 10 --quiet
[ -s "$work/smooth.ply" ] && pass || fail "filter wrote nothing"
expect_ok filter-flag "$meshqa" filter laplacian --preserve-boundaries "$bunny" -o "$work/smooth_b.off"

expect_ok metric "$meshqa" metric 3drwpsnr "$bunny" "$work/smooth.ply" --json
contains "metric json" '"metric": "3drwpsnr"'
contains "metric json" '"scalars"'
value=$(/usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["value"])' <"$work/out" 2>/dev/null)
/usr/bin/python3 -c "import sys; v=float('$value'); sys.exit(0 if 0 < v < 1000 else 1)" 2>/dev/null && pass || fail "3drwpsnr value '$value'"

expect_ok metric-same "$meshqa" metric 3drwpsnr "$bunny" "$bunny" --json
contains "identical meshes" '"value": "inf"'

expect_ok metric-csv "$meshqa" metric hausdorff "$bunny" "$work/smooth.ply" --csv --map "$work/map.ply"
contains "csv header" "metric,scalar,value,unit"
contains "csv rows" "hausdorff,hausdorff,"
head -c 400 "$work/map.ply" | grep -q "property double" && pass || fail "map.ply lacks a scalar property"

expect_ok compare "$meshqa" compare "$bunny" "$work/smooth.ply"
for id in 3drwpsnr hausdorff rms; do contains "compare $id" "$id"; done
expect_ok compare-diff "$meshqa" compare "$data/cow.off" "$data/cow_simp.off"
contains "compare n/a" "not-applicable"

# Errors: non-zero exit with one line naming the problem.
expect_error missing-file "nonexistent.off" "$meshqa" info "$work/nonexistent.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' >"$work/truncated.off"
expect_error truncated "truncated.off" "$meshqa" metric 3drwpsnr "$bunny" "$work/truncated.off"
expect_error vertex-count "vertices" "$meshqa" metric 3drwpsnr "$data/cow.off" "$data/cow_simp.off"
expect_error unknown-plugin "no metric named 'nope'" "$meshqa" metric nope "$bunny" "$bunny"
expect_error bad-param "--factor" "$meshqa" filter laplacian "$bunny" -o "$work/x.off" --factor 2
expect_error unknown-param "unknown option --strength; the plugin's parameters are --factor" "$meshqa" filter laplacian "$bunny" -o "$work/x.off" --strength 2
expect_error no-output "no output file" "$meshqa" filter laplacian "$bunny"
expect_error map-extension "name the file *.ply" "$meshqa" metric hausdorff "$bunny" "$work/smooth.ply" --map "$work/m.off"

# Every verb: --help and -h print its usage (exit 0), an unknown option and a
# missing argument are usage errors (exit 2, one line).
status_is() {  # status_is NAME EXPECTED COMMAND...
  local name=$1 expected=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$expected" ]; then fail "$name: exit $got, expected $expected ($(head -c 300 "$work/err"))"; return; fi
  if [ "$expected" -eq 2 ] && [ "$(grep -c . "$work/err")" -ne 1 ]; then fail "$name: expected one line, got: $(cat "$work/err")"; return; fi
  pass
}
for verb in list help info filter metric compare sweep merge plot correlate bench; do
  status_is "$verb --help" 0 "$meshqa" "$verb" --help
  contains "$verb --help" "usage: meshqa $verb"
  status_is "$verb -h" 0 "$meshqa" "$verb" -h
  status_is "$verb --no-such-option" 2 "$meshqa" "$verb" --no-such-option
done
for verb in help info filter metric compare sweep merge plot correlate bench; do
  status_is "$verb without arguments" 2 "$meshqa" "$verb"
done
status_is "filter laplacian --help" 0 "$meshqa" filter laplacian --help
contains "filter laplacian --help" "--preserve-boundaries"
"$meshqa" >/dev/null 2>"$work/err"; [ $? -eq 2 ] && grep -q "usage: meshqa VERB" "$work/err" && pass || fail "no verb: not exit 2 with the overview"
status_is "unknown verb" 2 "$meshqa" nosuchverb
status_is "typo in a sweep option" 2 "$meshqa" sweep spec.json --out "$work/x" --shrad 1/2
[ ! -e "$work/x" ] && pass || fail "a sweep with a mistyped option ran"

# A failed save leaves an existing file untouched.
cp "$bunny" "$work/keep.off"
before=$(md5sum <"$work/keep.off")
expect_error bad-extension "keep.xyz" "$meshqa" filter laplacian "$bunny" -o "$work/keep.xyz"
[ "$(md5sum <"$work/keep.off")" = "$before" ] && pass || fail "existing file changed"

# Experiments: sweep, resume from the cache, shards + merge, plots, correlation.
spec="$(dirname "$0")/../experiments/small-sweep.json"
expect_ok sweep "$meshqa" sweep "$spec" --out "$work/sweep" --quiet
contains "sweep markdown" "| Model | Metric | factor = 0.1 | factor = 0.3 |"
headline_rows() { /usr/bin/python3 -c 'import csv,sys; print(sum(r["headline"] == "true" for r in csv.DictReader(open(sys.argv[1]))))' "$1"; }
[ "$(headline_rows "$work/sweep/results.csv")" -eq 24 ] && pass || fail "sweep: expected 24 headline rows"
[ "$(tail -n +2 "$work/sweep/results-wide.csv" | wc -l)" -eq 8 ] && pass || fail "sweep: expected 8 rows in the wide table"
"$meshqa" sweep "$spec" --out "$work/sweep" >"$work/out" 2>"$work/err"
[ "$(grep -c '(cached)' "$work/err")" -eq 24 ] && pass || fail "resume: not every result came from the cache"
expect_ok shard1 "$meshqa" sweep "$spec" --out "$work/s1" --shard 1/2 --quiet
expect_ok shard2 "$meshqa" sweep "$spec" --out "$work/s2" --shard 2/2 --quiet
expect_ok merge "$meshqa" merge "$work/s1" "$work/s2" --out "$work/merged"
cut -d, -f1-7 "$work/sweep/results.csv" | sort >"$work/a"
cut -d, -f1-7 "$work/merged/results.csv" | sort >"$work/b"
cmp -s "$work/a" "$work/b" && pass || fail "merged shards differ from the single run"
expect_error bad-shard "--shard" "$meshqa" sweep "$spec" --out "$work/x" --shard 3/2
if [ "$sanitized" = 0 ]; then  # plots and correlations (the Python module)
expect_ok plot-png "$meshqa" plot "$work/sweep/results.csv" -o "$work/plot.png"
head -c 8 "$work/plot.png" | grep -q PNG && pass || fail "plot.png is not a PNG"
expect_ok plot-svg "$meshqa" plot "$work/sweep/results.json" -o "$work/plot.svg" --normalise
grep -q "<svg" "$work/plot.svg" && pass || fail "plot.svg is not an SVG"
[ ! -s "$work/err" ] && pass || fail "plot printed on stderr: $(cat "$work/err")"
# Subjective scores that fall with the smoothing factor: 3DrwPSNR (which falls too)
# must correlate positively after the fit, with Spearman = 1 within each model.
{
  echo "model,distortion,parameters,mos"
  echo "bunny,laplacian,factor=0.1;iterations=5,4.5"
  echo "bunny,laplacian,factor=0.3;iterations=5,2.0"
  echo "hand,laplacian,factor=0.2;iterations=5,4.0"
  echo "hand,laplacian,factor=0.4;iterations=5,1.5"
  echo "bunny,noise,intensity=0.001;seed=3,4.8"
  echo "bunny,noise,intensity=0.004;seed=3,4.6"
  echo "hand,noise,intensity=0.001;seed=3,4.9"
  echo "hand,noise,intensity=0.004;seed=3,4.2"
} >"$work/mos.csv"
expect_ok correlate "$meshqa" correlate "$work/sweep/results.csv" "$work/mos.csv"
contains "correlate" "SROCC"
# columns: metric group n fit PLCC CI SROCC CI KROCC CI RMSE
/usr/bin/python3 - "$work/out" <<'PY' && pass || fail "correlate: SROCC of 3drwpsnr on bunny should be 1: $(cat "$work/out")"
import re, sys
for line in open(sys.argv[1]):
    f = re.split(r"\s{2,}", line.strip())
    if f[:3] == ["3drwpsnr", "bunny", "4"]:
        sys.exit(0 if f[6] == "1.000" else 1)
sys.exit(1)
PY
expect_ok correlate-json "$meshqa" correlate "$work/sweep/results.csv" "$work/mos.csv" --json
/usr/bin/python3 -c 'import json,sys; rows=json.load(open(sys.argv[1])); sys.exit(0 if rows and "plcc_low" in rows[0] else 1)' "$work/out" && pass || fail "correlate --json"
fi

# SIGTERM while a large mesh is being saved: the temporary is deleted, the process
# ends by the signal, and no half-written target appears. (When the save is done
# before the signal lands, or the file renamed into place just before, the target
# must be complete instead.)
"$meshqa" filter subdivide "$data/armadillo.off" --iterations 2 -o "$work/big.off" --quiet 2>"$work/err" &
saver=$!
for _ in $(seq 1 3000); do
  compgen -G "$work/big.off.tmp-*" >/dev/null && break
  kill -0 "$saver" 2>/dev/null || break
  sleep 0.005
done
kill -TERM "$saver" 2>/dev/null
wait "$saver"
status=$?
if compgen -G "$work/big.off.tmp-*" >/dev/null; then
  fail "SIGTERM during a save left a temporary file"
elif [ "$status" -eq 0 ] || { [ "$status" -eq 143 ] && [ -e "$work/big.off" ]; }; then
  "$meshqa" info "$work/big.off" >/dev/null 2>&1 && pass || fail "a save that finished wrote a broken file"
else
  [ "$status" -eq 143 ] && [ ! -e "$work/big.off" ] && pass ||
    fail "SIGTERM during a save: exit $status, target exists: $([ -e "$work/big.off" ] && echo yes || echo no)"
fi

# Plugins that misbehave are refused or contained by name; the others keep working.
if [ -n "$faulty" ]; then
  mkdir -p "$work/faulty"
  cp "$faulty"/fixture_plugin_{unresolved,registration_throws,throws_int}.so "$work/faulty/"
  export MESHQA_PLUGIN_PATH="$work/faulty"
  expect_ok faulty-list "$meshqa" list
  contains faulty-list "fixture-unresolved"
  "$meshqa" compare "$bunny" "$bunny" --quiet >"$work/out" 2>"$work/err"
  [ $? -eq 1 ] && pass || fail "compare with faulty plugins should exit 1"
  contains faulty-compare "undefined symbol: meshqa_fixture_symbol_nobody_defines"
  contains faulty-compare "fixture_plugin_registration_throws.so: failed while listing its plugins"
  contains faulty-compare "fixture-throws_int  "
  grep -E "^msdm2 +0 " "$work/out" >/dev/null && pass || fail "msdm2 must still run beside faulty plugins"
  expect_error faulty-metric "fixture-throws_int threw something that is not a std::exception" \
    "$meshqa" metric fixture-throws_int "$bunny" "$bunny"
  # A sweep runs each job in a child process: a crash, an abort, a hang past the time
  # limit and an allocation past the memory limit fail only their own rows.
  if [ "$sanitized" = 0 ]; then  # the sweep with crashing jobs
  cp "$faulty"/fixture_plugin_{segfault,abort,hangs,hogs_memory}.so "$work/faulty/"
  cat >"$work/faults.json" <<JSON
{"name": "faults", "models": [{"name": "bunny", "file": "$(cd "$(dirname "$bunny")" && pwd)/$(basename "$bunny")"}],
 "distortions": [{"label": "noise", "filter": "noise", "grid": {"intensity": [0.001], "seed": 3}}],
 "metrics": ["rms", "fixture-segfault", "fixture-throws_int", "fixture-abort", "fixture-hangs", "fixture-hogs_memory"]}
JSON
  "$meshqa" sweep "$work/faults.json" -o "$work/faults" --time-limit 2 --max-memory 2G >"$work/out" 2>"$work/err"
  [ $? -eq 1 ] && pass || fail "a sweep with failed rows should exit 1"
  for expected in "rms: 6.36501" "fixture-segfault: failed (the job's process crashed: signal 11" \
    "fixture-throws_int: failed (fixture-throws_int threw something that is not a std::exception)" \
    "fixture-abort: failed (the job's process crashed: signal 6" \
    "fixture-hangs: failed (the job's process ran past the time limit of 2 s and was stopped)" \
    "fixture-hogs_memory: failed (ran out of memory"; do
    grep -qF -- "$expected" "$work/err" && pass || fail "faulty sweep: no '$expected' in: $(cat "$work/err")"
  done
  [ ! -e "$work/faults/.jobs" ] && pass || fail "the sweep left its job folders behind"
  "$meshqa" sweep "$work/faults.json" -o "$work/faults" --time-limit 2 --max-memory 2G >"$work/out" 2>"$work/err"
  grep -qF "rms: 6.36501" "$work/err" && grep -qF "(cached)" "$work/err" && pass || fail "rerun: rms not cached"
  fi
  unset MESHQA_PLUGIN_PATH
fi

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
