#!/usr/bin/env bash
# Mutation check, run by hand (not part of the default suite): applies each deliberate mistake
# in tests/mutations/*.patch to the work tree, rebuilds, runs the tests, and reports which tests
# failed. A mutation that no test catches "survives" and makes the script exit 1.
#
#   tests/mutations/run.sh [--all] [PATCH...]
#
# Each patch is a `git diff` with a header before its first `diff --git` line:
#   Mutation: one line saying what the mistake is
#   Suites: a ctest -R regex of the tests expected to catch it (run instead of the whole
#           default suite unless --all is given)
# Needs a clean work tree for the files the patches touch and a configured build/release
# (cmake --preset release). The tree is restored after each mutation, also on Ctrl-C.
# GIN_BUILD_LOCK=FILE: hold flock(FILE) from applying each mutation to restoring the tree, so
# that others sharing the build directory build and test only between mutations.
# GIN_MUTATION_TARGETS="t1 t2 ...": build only these targets per mutation (e.g. the gin
# executables and the test binaries, not the benchmarks), which saves minutes each.
set -euo pipefail
cd "$(dirname "$0")/../.."

all=false
patches=()
for arg in "$@"; do
  case "$arg" in
    --all) all=true ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) patches+=("$arg") ;;
  esac
done
[ ${#patches[@]} -gt 0 ] || patches=(tests/mutations/*.patch)
[ -d build/release ] || { echo "run.sh: no build/release: run 'cmake --preset release' first" >&2; exit 2; }

applied=""
restore() {
  if [ -n "$applied" ]; then
    git apply -R "$applied" && echo "run.sh: restored the tree after $applied" >&2
    applied=""
  fi
}
trap 'restore; exit 130' INT TERM
trap restore EXIT

log_dir=$(mktemp -d /tmp/gin-mutations.XXXXXX)
survivors=0
rows=()
for patch in "${patches[@]}"; do
  name=$(basename "$patch" .patch)
  what=$(sed -n 's/^Mutation: //p' "$patch" | head -n 1)
  suites=$(sed -n 's/^Suites: //p' "$patch" | head -n 1)
  if ! git apply --check "$patch" 2>"$log_dir/$name.apply"; then
    echo "run.sh: $patch does not apply to this tree (see $log_dir/$name.apply)" >&2
    rows+=("| $name | $what | (does not apply) |")
    survivors=$((survivors + 1))
    continue
  fi
  if [ -n "${GIN_BUILD_LOCK:-}" ]; then
    exec 9>"$GIN_BUILD_LOCK"
    flock 9
  fi
  git apply "$patch"
  applied="$patch"
  echo "== $name: $what" >&2
  targets=()
  for t in ${GIN_MUTATION_TARGETS:-}; do targets+=(--target "$t"); done
  if ! cmake --build --preset release "${targets[@]}" >"$log_dir/$name.build" 2>&1; then
    rows+=("| $name | $what | (does not build: $log_dir/$name.build) |")
    survivors=$((survivors + 1))
    restore
    exec 9>&-
    continue
  fi
  filter=()
  if ! $all && [ -n "$suites" ]; then filter=(-R "$suites"); fi
  ctest --preset release "${filter[@]}" >"$log_dir/$name.ctest" 2>&1 || true
  failed=$(sed -n 's/^[[:space:]]*[0-9][0-9]* - \([^ ]*\) .*(.*/\1/p' "$log_dir/$name.ctest" | tr '\n' ' ')
  if [ -z "$failed" ]; then
    survivors=$((survivors + 1))
    rows+=("| $name | $what | **survived** |")
  else
    rows+=("| $name | $what | $failed|")
  fi
  restore
  exec 9>&-
done
echo "run.sh: rebuilding the unmutated tree" >&2
if [ -n "${GIN_BUILD_LOCK:-}" ]; then
  exec 9>"$GIN_BUILD_LOCK"
  flock 9
fi
cmake --build --preset release >"$log_dir/final.build" 2>&1
exec 9>&-

echo "| mutation | mistake | tests that failed |"
echo "| --- | --- | --- |"
printf '%s\n' "${rows[@]}"
echo
echo "logs: $log_dir"
if [ "$survivors" -gt 0 ]; then
  echo "run.sh: $survivors mutation(s) not caught" >&2
  exit 1
fi
