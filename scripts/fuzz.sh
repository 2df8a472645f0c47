#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": clang with ASan and UBSan) and runs each from
# its kept corpus for a bounded time. Fails on any crash, leak, timeout or out-of-memory.
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default 30 s; targets: scene_json obj image)
# New interesting inputs go to build/fuzz/corpus-work/<target>/ (the kept corpus in
# fuzz/corpus/<target>/ is only read; copy a new input there by hand to keep it). A failing
# input is saved as build/fuzz/artifacts/<target>/crash-* (or leak-, timeout-, oom-) and
# its reproduction command is printed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene_json obj image)
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: the time per target must be a whole number of seconds, got '$seconds'" >&2; exit 1;; esac

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

# Per-input limits: 10 s (a hang), 2 GiB of memory (-rss_limit_mb; a malloc above it is an
# out-of-memory finding too). Leak detection is on by default under ASan.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
for target in "${targets[@]}"; do
  binary="build/fuzz/fuzz/fuzz_${target}"
  [ -x "$binary" ] || { echo "fuzz.sh: no such target: $target" >&2; exit 1; }
  work="build/fuzz/corpus-work/${target}"
  artifacts="build/fuzz/artifacts/${target}/"
  mkdir -p "$work" "$artifacts"
  extra=()
  [ -f "fuzz/${target}.dict" ] && extra+=("-dict=fuzz/${target}.dict")
  echo "fuzz.sh: ${target} for ${seconds} s"
  if ! "$binary" "$work" "fuzz/corpus/${target}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=65536 -artifact_prefix="$artifacts" -print_final_stats=1 "${extra[@]}" \
        >"build/fuzz/${target}.log" 2>&1; then
    failed+=("$target")
    echo "fuzz.sh: ${target} FAILED (log build/fuzz/${target}.log):" >&2
    grep -E "ERROR|SUMMARY|Test unit written|==[0-9]+==" "build/fuzz/${target}.log" | head -20 >&2 || true
    echo "fuzz.sh: reproduce with  $binary <the artifact above>" >&2
  else
    grep -E "stat::number_of_executed_units|cov:|corp:" "build/fuzz/${target}.log" | tail -2
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz.sh: ${targets[*]}: no crash, leak or timeout in ${seconds} s each"
