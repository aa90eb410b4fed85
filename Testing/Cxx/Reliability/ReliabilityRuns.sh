#!/usr/bin/env bash
# Whole-tool reliability checks on the generated tube and the Y phantom.
#
#   ReliabilityRuns.sh CHECK TOOL CORPUS WORK
#
# determinism  identical extract runs (also with VTK on one thread) give
#              byte-identical folders
# rerun        a failing second run into the same folder leaves the first
#              result byte for byte as it was, and no temporary files
# interrupt    SIGINT in the middle of a run (while solving the flow): exit 4, the earlier result
#              untouched, no temporary files
# tetgen-crash TetGen crashing in flowcenterline-tetgen (forced with
#              FLOWCENTERLINE_TETGEN_TEST_CRASH=1): exit 3 with a message that
#              says so, the earlier result untouched, no temporary files (also
#              in TMPDIR); Ctrl-C while TetGen runs: exit 4, nothing left
# batch        three cases, one bad: the batch continues, the summary says
#              which failed and why, and a second run redoes only that one
set -uo pipefail
check="$1" tool="$2" corpus="$3" work="$4"
rm -rf "$work"
mkdir -p "$work"
tube="$corpus/tube.stl"
tubeEnds=(--inlet 0,0,0 --outlet 0,0,20)
fail() { echo "FAIL: $*" >&2; exit 1; }

# Every file below $1, with its checksum, sorted: equal lists = equal folders.
snapshot() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }
no_temporaries() {
  local leftovers
  leftovers=$(find "$1" -name '.*tmp*' -o -name '*.tmp-*' | head -5)
  [ -z "$leftovers" ] || fail "temporary files left behind: $leftovers"
}

case "$check" in
determinism)
  "$tool" extract "$tube" "${tubeEnds[@]}" -o "$work/a" --quiet || fail "first run failed"
  "$tool" extract "$tube" "${tubeEnds[@]}" -o "$work/b" --quiet || fail "second run failed"
  # VTK's SMP tools (TBB) on one thread instead of all cores.
  VTK_SMP_MAX_THREADS=1 "$tool" extract "$tube" "${tubeEnds[@]}" -o "$work/c" --quiet || fail "one-thread run failed"
  snapshot "$work/a" > "$work/a.sha256"
  snapshot "$work/b" > "$work/b.sha256"
  snapshot "$work/c" > "$work/c.sha256"
  [ -s "$work/a.sha256" ] || fail "the run wrote nothing"
  diff "$work/a.sha256" "$work/b.sha256" || fail "two runs with the same input differ"
  diff "$work/a.sha256" "$work/c.sha256" || fail "runs with different VTK thread counts differ"
  echo "$(wc -l < "$work/a.sha256") files identical across three runs"
  ;;
rerun)
  "$tool" extract "$tube" "${tubeEnds[@]}" -o "$work/out" --quiet || fail "first run failed"
  snapshot "$work/out" > "$work/before.sha256"
  # Bad input: the outlet is nowhere near the vessel.
  "$tool" extract "$tube" --inlet 0,0,0 --outlet 0,0,900 -o "$work/out" --quiet 2> "$work/err.txt"
  status=$?
  cat "$work/err.txt"
  [ "$status" -eq 2 ] || [ "$status" -eq 3 ] || fail "the failing run exited $status"
  # A stage failure after the flow: too few pressure levels for the tree.
  "$tool" extract "$tube" "${tubeEnds[@]}" --levels 1 -o "$work/out" --quiet 2>> "$work/err.txt"
  status=$?
  [ "$status" -ne 0 ] || fail "--levels 1 unexpectedly succeeded"
  snapshot "$work/out" > "$work/after.sha256"
  diff "$work/before.sha256" "$work/after.sha256" || fail "a failed run changed the earlier result"
  no_temporaries "$work"
  echo "earlier result unchanged after failing runs"
  ;;
interrupt)
  "$tool" extract "$tube" "${tubeEnds[@]}" -o "$work/out" --quiet || fail "first run failed"
  snapshot "$work/out" > "$work/before.sha256"
  # A finer run (a few seconds), interrupted once it is solving the flow.
  "$tool" extract "$tube" "${tubeEnds[@]}" --cells-across 16 --straight-cells-across 16 -o "$work/out" 2> "$work/err.txt" &
  pid=$!
  for _ in $(seq 1 1200); do
    grep -q "Solving flow" "$work/err.txt" 2>/dev/null && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -INT "$pid" 2>/dev/null
  wait "$pid"
  status=$?
  tail -3 "$work/err.txt"
  [ "$status" -eq 4 ] || fail "the interrupted run exited $status, expected 4"
  grep -q "interrupted" "$work/err.txt" || fail "no 'interrupted' message"
  snapshot "$work/out" > "$work/after.sha256"
  diff "$work/before.sha256" "$work/after.sha256" || fail "an interrupted run changed the earlier result"
  no_temporaries "$work"
  echo "interrupted run left the earlier result unchanged"
  ;;
tetgen-crash)
  "$tool" extract "$tube" "${tubeEnds[@]}" -o "$work/out" --quiet || fail "first run failed"
  snapshot "$work/out" > "$work/before.sha256"
  mkdir -p "$work/tmp"
  TMPDIR="$work/tmp" FLOWCENTERLINE_TETGEN_TEST_CRASH=1 \
    "$tool" extract "$tube" "${tubeEnds[@]}" -o "$work/out" --quiet 2> "$work/err.txt"
  status=$?
  cat "$work/err.txt"
  [ "$status" -eq 3 ] || fail "the run whose TetGen crashed exited $status, expected 3"
  grep -q "^flowcenterline: .*TetGen crashed on this surface" "$work/err.txt" || fail "no message saying TetGen crashed"
  snapshot "$work/out" > "$work/after.sha256"
  diff "$work/before.sha256" "$work/after.sha256" || fail "the failed run changed the earlier result"
  no_temporaries "$work"
  [ -z "$(ls -A "$work/tmp")" ] || fail "TetGen's temporary files left in TMPDIR: $(ls -A "$work/tmp")"
  # Ctrl-C while TetGen runs (the terminal signals the tool and its helper):
  # exit 4, the earlier result untouched, TetGen's files removed.
  # A fine mesh everywhere, so that TetGen is still running when the signal comes.
  TMPDIR="$work/tmp" "$tool" extract "$tube" "${tubeEnds[@]}" --cells-across 16 --straight-cells-across 16 \
    --straight-wall-refinement 1.25 -o "$work/out" 2> "$work/err.txt" &
  pid=$!
  for _ in $(seq 1 1200); do
    grep -q "TetGen -" "$work/err.txt" 2>/dev/null && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -INT $(pgrep -P "$pid") "$pid" 2>/dev/null
  wait "$pid"
  status=$?
  tail -2 "$work/err.txt"
  [ "$status" -eq 4 ] || fail "the run interrupted in TetGen exited $status, expected 4"
  snapshot "$work/out" > "$work/after.sha256"
  diff "$work/before.sha256" "$work/after.sha256" || fail "the interrupted run changed the earlier result"
  [ -z "$(ls -A "$work/tmp")" ] || fail "TetGen's temporary files left in TMPDIR after Ctrl-C: $(ls -A "$work/tmp")"
  # In process (--in-process-tetgen) the helper is not used: the same run succeeds.
  FLOWCENTERLINE_TETGEN_TEST_CRASH=1 "$tool" extract "$tube" "${tubeEnds[@]}" --in-process-tetgen \
    -o "$work/in-process" --quiet || fail "the in-process run failed"
  echo "a TetGen crash is exit 3 with a message; the earlier result is unchanged"
  ;;
batch)
  y="$work/y.stl"
  yEnds=$("$tool" phantom y -o "$y") || fail "phantom failed"
  read -r _ yInlet _ yOutlet1 _ yOutlet2 <<< "$yEnds"
  cp "$tube" "$work/tube.stl"
  cp "$corpus/two-components.stl" "$work/broken.stl"
  cat > "$work/list.csv" <<EOF
# case list of the batch test
input,inlet,outlets,options
tube.stl,"0,0,0","0,0,20",--cells-across 8
broken.stl,"0,0,0","0,0,20",
y.stl,"$yInlet","$yOutlet1;$yOutlet2",--cells-across 8 --quiet
EOF
  "$tool" batch "$work/list.csv" -o "$work/out" 2> "$work/err1.txt"
  status=$?
  cat "$work/err1.txt"
  [ "$status" -eq 3 ] || fail "the batch with a bad case exited $status, expected 3"
  cat "$work/out/summary.csv"
  summary="$work/out/summary.csv"
  [ "$(head -1 "$summary")" = "case,status,exit_code,error,seconds" ] || fail "summary header"
  grep -q '^tube,ok,0,,' "$summary" || fail "tube case not ok"
  grep -q '^y,ok,0,,' "$summary" || fail "y case not ok (the batch must continue past a failure)"
  grep -q '^broken,failed,2,.*component' "$summary" || fail "broken case not reported with its error"
  [ -f "$work/out/tube/completed" ] && [ -f "$work/out/y/completed" ] || fail "completed markers missing"
  [ ! -f "$work/out/broken/completed" ] || fail "a failed case is marked completed"
  [ -f "$work/out/tube/centerline.vtp" ] && [ -f "$work/out/y/paths.vtp" ] || fail "case outputs missing"
  [ -s "$work/out/broken/log.txt" ] || fail "the failed case has no log"
  snapshot "$work/out/tube" > "$work/tube-before.sha256"
  # Resume: finished cases are not redone, the failed one is retried.
  "$tool" batch "$work/list.csv" -o "$work/out" 2> "$work/err2.txt"
  status=$?
  cat "$work/err2.txt"
  [ "$status" -eq 3 ] || fail "the resumed batch exited $status, expected 3"
  grep -q '^tube,done-earlier,0,,' "$summary" || fail "tube redone on resume"
  grep -q '^y,done-earlier,0,,' "$summary" || fail "y redone on resume"
  grep -q '^broken,failed,2,' "$summary" || fail "broken case not retried"
  snapshot "$work/out/tube" > "$work/tube-after.sha256"
  diff "$work/tube-before.sha256" "$work/tube-after.sha256" || fail "a finished case changed on resume"
  # Fixing the bad case and resuming completes the batch.
  cp "$tube" "$work/broken.stl"
  "$tool" batch "$work/list.csv" -o "$work/out" --quiet || fail "the repaired batch did not finish"
  grep -q '^broken,ok,0,,' "$summary" || fail "repaired case not ok"
  echo "batch continued past the failure and resumed"
  ;;
*)
  fail "unknown check $check"
  ;;
esac
