#!/usr/bin/env bash
# flowcenterline path and report, run as a user runs them, on the Y phantom.
#
#   CommandLineRuns.sh CHECK TOOL CHECKER SCHEMA WORK [XVFB_RUN]
#
# extract      generates the Y phantom and extracts its centerline into WORK/out
#              (the fixture the other checks read)
# path         path OUT --to 2 in every format, to the default file, to -o FILE
#              and (json, csv) to standard output; CHECKER validates each file
# path-errors  bad outlet, missing folder, bad --step, bad --format, no --to:
#              exit 1 or 2, a message naming the problem, nothing written
# report       report OUT -o REPORT: the pictures (expected size, not blank)
#              and the HTML page; through XVFB_RUN when given, else skipped
#              (77) without a display
set -uo pipefail
check="$1" tool="$2" checker="$3" schema="$4" work="$5" xvfb="${6:-}"
out="$work/../extract/out"
fail() { echo "FAIL: $*" >&2; exit 1; }
# Files below the output folder, sorted, to see what a command added.
listing() { (cd "$out" && find . -type f | sort); }

case "$check" in
extract)
  rm -rf "$work" && mkdir -p "$work"
  endpoints=$("$tool" phantom y -o "$work/y.stl") || fail "phantom y failed"
  # shellcheck disable=SC2086 # the endpoint options are words
  "$tool" extract "$work/y.stl" $endpoints --cells-across 6 -o "$work/out" --quiet || fail "extract failed"
  for f in centerline.vtp tree.json surface.vtp isobars.vtp; do
    [ -s "$work/out/$f" ] || fail "extract wrote no $f"
  done
  echo "extracted the Y phantom: $endpoints"
  ;;
path)
  rm -rf "$work" && mkdir -p "$work"
  [ -s "$out/tree.json" ] || fail "no extract output in $out"
  tree="$out/tree.json"
  rm -f "$out"/path-*
  # Default file name per format, in the extract folder.
  declare -A default=([json]=path-2.json [csv]=path-2.csv [mrk]=path-2.mrk.json [vtp]=path-2.vtp)
  for format in json csv mrk vtp; do
    "$tool" path "$out" --to 2 --step 0.5 --format "$format" || fail "path --format $format exited $?"
    [ -s "$out/${default[$format]}" ] || fail "path --format $format wrote no $out/${default[$format]}"
    "$tool" path "$out" --to "outlet 1" --step 0.5 --format "$format" -o "$work/explicit.$format" \
      || fail "path --format $format -o FILE exited $?"
    [ -s "$work/explicit.$format" ] || fail "path --format $format -o FILE wrote nothing"
  done
  # The default format is json.
  "$tool" path "$out" --to 2 --step 0.5 -o "$work/default-format.json" || fail "path without --format failed"
  cmp -s "$work/default-format.json" "$out/path-2.json" || fail "path without --format is not the json file"
  cmp -s "$work/explicit.json" "$out/path-2.json" || fail "--to 2 and --to 'outlet 1' differ"

  json="$out/path-2.json"
  "$checker" path-json "$json" "$schema" 0.5 "$tree" || fail "$json"
  "$checker" path-json "$work/explicit.json" "$schema" 0.5 "$tree" || fail "$work/explicit.json"
  "$checker" path-csv "$out/path-2.csv" "$json" || fail "$out/path-2.csv"
  "$checker" path-csv "$work/explicit.csv" "$json" || fail "$work/explicit.csv"
  "$checker" path-mrk "$out/path-2.mrk.json" || fail "$out/path-2.mrk.json"
  "$checker" path-mrk "$work/explicit.mrk" || fail "$work/explicit.mrk"
  "$checker" path-vtp "$out/path-2.vtp" "$json" || fail "$out/path-2.vtp"
  "$checker" path-vtp "$work/explicit.vtp" "$json" || fail "$work/explicit.vtp"

  # Standard output: the same document, nothing written.
  before=$(listing)
  "$tool" path "$out" --to 2 --step 0.5 -o - > "$work/stdout.json" || fail "path -o - (json) failed"
  "$tool" path "$out" --to 2 --step 0.5 --format csv -o - > "$work/stdout.csv" || fail "path -o - (csv) failed"
  [ "$before" = "$(listing)" ] || fail "path -o - wrote into the folder"
  "$checker" path-json "$work/stdout.json" "$schema" 0.5 "$tree" || fail "json on standard output"
  cmp -s "$work/stdout.csv" "$out/path-2.csv" || fail "csv on standard output differs from the file"

  # Another step: the spacing follows it.
  "$tool" path "$out" --to 3 --step 2 -o "$work/step2.json" || fail "path --to 3 --step 2 failed"
  "$checker" path-json "$work/step2.json" "$schema" 2 "$tree" || fail "$work/step2.json"
  rm -f "$out"/path-*
  echo "path: json, csv, mrk and vtp pass"
  ;;
path-errors)
  rm -rf "$work" && mkdir -p "$work"
  [ -s "$out/tree.json" ] || fail "no extract output in $out"
  rm -f "$out"/path-*
  # expect_failure EXPECTED_REGEX ARGS...: exit 1 (usage) or 2 (input), the
  # message matches, neither the folder nor WORK gains a file.
  expect_failure() {
    local expected="$1"; shift
    local before status
    before=$(listing; find "$work" -type f ! -name err.txt | sort)
    "$tool" path "$@" > "$work/stdout.txt" 2> "$work/err.txt"
    status=$?
    echo "path $*: exit $status: $(tail -1 "$work/err.txt")"
    { [ "$status" -eq 1 ] || [ "$status" -eq 2 ]; } || fail "path $* exited $status, expected 1 or 2"
    grep -Eq -- "$expected" "$work/err.txt" || fail "path $*: the message does not match '$expected'"
    rm -f "$work/stdout.txt"
    [ "$before" = "$(listing; find "$work" -type f ! -name err.txt | sort)" ] || fail "path $* wrote a file"
  }
  expect_failure "outlet 9" "$out" --to "outlet 9" -o "$work/a.json"
  expect_failure "outlet 9" "$out" --to "outlet 9"
  expect_failure "missing-folder" "$work/missing-folder" --to 2 -o "$work/a.json"
  expect_failure "--step" "$out" --to 2 --step 0 -o "$work/a.json"
  expect_failure "--step" "$out" --to 2 --step -1 -o "$work/a.json"
  expect_failure "--step" "$out" --to 2 --step abc -o "$work/a.json"
  expect_failure "xml" "$out" --to 2 --format xml -o "$work/a.json"
  expect_failure "xml" "$out" --to 2 --format xml
  expect_failure "--to" "$out"
  expect_failure "standard output" "$out" --to 2 --format vtp -o -
  echo "path: bad input refused, nothing written"
  ;;
report)
  rm -rf "$work" && mkdir -p "$work"
  [ -s "$out/tree.json" ] || fail "no extract output in $out"
  runner=()
  if [ -n "$xvfb" ]; then
    # -noreset: the report opens a window per picture, and an X server that
    # resets when its last client leaves breaks the connection of the next.
    runner=("$xvfb" -a -s "-noreset -screen 0 1280x1024x24")
  elif [ -z "${DISPLAY:-}" ]; then
    echo "SKIPPED: no X display and no xvfb-run (this VTK renders through X)"
    exit 77
  fi
  # xvfb-run -a can pick a display another xvfb-run starting at the same
  # moment takes: then either its Xvfb fails to start or the X connection
  # breaks under the renderer ("bad X server connection", VTK's message).
  # Try again on those errors only.
  for attempt in 1 2 3; do
    "${runner[@]}" "$tool" report "$out" -o "$work/report" 2> "$work/report-err.txt"
    status=$?
    cat "$work/report-err.txt" >&2
    [ "$status" -ne 0 ] && grep -q -e "Xvfb failed to start" -e "bad X server connection" "$work/report-err.txt" && { sleep "$attempt"; continue; }
    break
  done
  [ "$status" -eq 0 ] || fail "report exited $status"
  "$checker" png "$work/report/centerline.png" 1200 900 || fail "centerline.png"
  "$checker" png "$work/report/isobars.png" 1200 900 || fail "isobars.png"
  "$checker" png "$work/report/radius-2.png" 1000 500 || fail "radius-2.png"
  "$checker" png "$work/report/radius-3.png" 1000 500 || fail "radius-3.png"
  html="$work/report/index.html"
  [ -s "$html" ] || fail "no index.html"
  for picture in centerline.png isobars.png radius-2.png radius-3.png; do
    grep -q "src=\"$picture\"" "$html" || fail "index.html does not show $picture"
  done
  grep -q "<table" "$html" || fail "index.html has no measurement table"
  # Without -o: usage error, nothing rendered.
  "$tool" report "$out" 2> "$work/err.txt"
  status=$?
  [ "$status" -eq 1 ] || [ "$status" -eq 2 ] || fail "report without -o exited $status"
  grep -q -- "-o REPORTDIR" "$work/err.txt" || fail "report without -o: no message naming -o"
  echo "report: pictures and page written"
  ;;
*)
  fail "unknown check $check"
  ;;
esac
