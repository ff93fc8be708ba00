#!/usr/bin/env bash
# Runs every fuzz target of a SHADEKIT_FUZZ build (libFuzzer, ASan, UBSan) for a while and prints,
# per target, the executions, executions per second and what it found.
#   scripts/fuzz.sh BUILD_DIR [SECONDS_PER_TARGET] [--merge] [--runs N]
#   --merge   afterwards, minimise what it found into Testing/Fuzz/corpus/<target> (the
#             committed corpus): new coverage only, one file per feature set
#   --runs N  stop each target after N executions instead of after SECONDS
#   --targets "a b"  only these targets (default: every shadekit-fuzz-* of the build)
# Two targets run at a time (the machine's cores); crashes are kept in BUILD_DIR/fuzz-artifacts.
set -euo pipefail
build=${1:?usage: scripts/fuzz.sh BUILD_DIR [SECONDS] [--merge] [--runs N]}
shift
seconds=300
merge=0
runs=""
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --merge) merge=1 ;;
    --runs) runs="$2"; shift ;;
    --targets) only="$2"; shift ;;
    *) seconds="$1" ;;
  esac
  shift
done
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$build" && pwd)
# Leaks of VTK's own, not ShadeKit's (explained in the file); the sanitizer runtime's TLS
# interceptor off, as for every test (CMake/ShadeKitTesting.cmake says why).
export LSAN_OPTIONS="suppressions=$root/Testing/Support/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export ASAN_OPTIONS="intercept_tls_get_addr=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
targets=${only:-$(cd "$build/bin" && ls shadekit-fuzz-* | sed 's/^shadekit-fuzz-//')}
jobs=$(nproc)
mkdir -p "$build/fuzz-artifacts" "$build/fuzz-logs"

run_one() {
  local t=$1
  local work="$build/Testing/Fuzz/work/$t" corpus="$root/Testing/Fuzz/corpus/$t"
  local limit="-max_total_time=$seconds"
  [ -n "$runs" ] && limit="-runs=$runs"
  mkdir -p "$work" "$build/fuzz-artifacts/$t"
  local dirs=("$work" "$build/Testing/Fuzz/seeds/$t")
  [ -d "$corpus" ] && dirs+=("$corpus")
  # -close_fd_mask=2: the libraries' noise to /dev/null, reports to a copy of stderr (ShadeKitFuzzTarget.h)
  "$build/bin/shadekit-fuzz-$t" "${dirs[@]}" $limit -timeout=10 -rss_limit_mb=2048 -close_fd_mask=2 \
    -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t/" > "$build/fuzz-logs/$t.log" 2>&1
  echo $? > "$build/fuzz-logs/$t.status"
}
export -f run_one
export build root seconds runs
printf '%s\n' $targets | xargs -P "$jobs" -I{} bash -c 'run_one {}'

printf '%-8s %12s %10s %8s %s\n' target executions "exec/s" seconds result
failed=0
for t in $targets; do
  log="$build/fuzz-logs/$t.log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  status=$(cat "$build/fuzz-logs/$t.status")
  result="no crash"
  if [ "$status" != 0 ]; then
    result="FAILED (exit $status): $(grep -m1 -E 'ERROR: |SUMMARY: ' "$log" || true) see $log"
    failed=1
  fi
  time=$(( ${execs:-0} / (${rate:-1} > 0 ? ${rate:-1} : 1) ))
  printf '%-8s %12s %10s %8s %s\n' "$t" "${execs:-?}" "${rate:-?}" "$time" "$result"
  if [ "$merge" = 1 ] && [ "$status" = 0 ]; then
    mkdir -p "$root/Testing/Fuzz/corpus/$t"
    "$build/bin/shadekit-fuzz-$t" -merge=1 "$root/Testing/Fuzz/corpus/$t" "$build/Testing/Fuzz/work/$t" \
      > "$build/fuzz-logs/$t.merge.log" 2>&1 || true
  fi
done
exit $failed
