#!/usr/bin/env bash
# Fuzzing in CI: installs the pinned cargo-fuzz if it is missing, seeds the corpora
# (fuzz/seed.sh), builds every target under fuzz/fuzz_targets/ and runs each for FUZZ_SECONDS
# (default 30) with the limits below; prints one line per target with its executions and a
# last line `fuzz-ci: N passed, M failed`, and fails when any target crashes, leaks, times out
# on one input or runs out of memory (libFuzzer's input is kept under fuzz/artifacts/<target>/).
# `make fuzz-ci` runs it for 30 s a target, `make fuzz` for FUZZ_SECONDS (default 1800).
# cargo-fuzz needs nightly flags; the stable toolchain accepts them with RUSTC_BOOTSTRAP=1.
set -euo pipefail
cd "$(dirname "$0")/.."

CARGO_FUZZ_VERSION=0.13.2
FUZZ_SECONDS=${FUZZ_SECONDS:-30}
export RUSTC_BOOTSTRAP=1

# The longest input each target is given: text files of a few pages, and for model files room for
# the committed model (151 KB) to be mutated whole.
max_len() {
  case $1 in
    search_string) echo 4096 ;;
    model_file) echo 262144 ;;
    *) echo 65536 ;;
  esac
}

if [[ $(cargo fuzz --version 2>/dev/null || true) != "cargo-fuzz $CARGO_FUZZ_VERSION" ]]; then
  cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked
fi
bash fuzz/seed.sh
cd fuzz
# cargo-fuzz's default build: release optimisations with debug assertions and overflow checks on,
# under AddressSanitizer, so that an overflow is a crash here as it is in the test suite.
cargo fuzz build
targets=$(cargo fuzz list)

logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
passed=0
failed=0
for target in $targets; do
  log=$logs/$target.log
  status=0
  # -timeout: one input running this long is a hang (grounding that does not terminate, say).
  cargo fuzz run "$target" "corpus/$target" -- \
    -max_total_time="$FUZZ_SECONDS" -max_len="$(max_len "$target")" -rss_limit_mb=2048 \
    -timeout=30 -print_final_stats=1 > "$log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if [[ $status -eq 0 ]]; then
    passed=$((passed + 1))
    echo "fuzz-ci: $target: ${executions:-?} executions in ${FUZZ_SECONDS} s, no crash"
  else
    failed=$((failed + 1))
    echo "fuzz-ci: $target: FAILED (exit $status) after ${executions:-?} executions; its log ends:"
    tail -40 "$log" | sed 's/^/    /'
  fi
done
echo "fuzz-ci: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
