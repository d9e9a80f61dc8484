#!/usr/bin/env bash
# Fuzzes minigl's text formats for a bounded time per target.
#
#   fuzz/run.sh [SECONDS] [TARGET...]      (default: 60 seconds; targets glt, scn, des, capi)
#
# Builds with debug assertions (-a: integer overflow checks too) and optimizations.
# Needs cargo-fuzz (`cargo install cargo-fuzz`). cargo-fuzz asks for nightly-only
# rustc flags (-Zsanitizer=address); on a stable toolchain RUSTC_BOOTSTRAP=1 lets the
# stable compiler accept them, which is what this script does.
#
# The seed corpus of each target is laid out anew from the real inputs: every
# conformance case (conformance/cases/**/*.glt, files under 256 KiB) for `glt`, and the
# example scenes (examples/scenes/*.scn, *.des) for `scn` and `des`. New inputs the
# fuzzer finds stay in fuzz/corpus/<target>/ (not committed); crashes land in
# fuzz/artifacts/<target>/ and become regression tests in conformance/tests/fuzz_regressions.rs.
set -euo pipefail
cd "$(dirname "$0")"
secs="${1:-60}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(glt scn des capi)
export RUSTC_BOOTSTRAP=1

seed() {
    local target="$1" dir="corpus/$1"
    mkdir -p "$dir"
    case "$target" in
        glt)
            find ../conformance/cases -name '*.glt' -size -256k | while read -r f; do
                rel="${f#../conformance/cases/}"
                cp "$f" "$dir/${rel//\//_}"
            done
            ;;
        scn) cp ../examples/scenes/*.scn "$dir/" ;;
        des) cp ../examples/scenes/*.des "$dir/" ;;
        # The C entry points: the conformance streams' bytes as call sequences.
        capi) find ../conformance/cases -name '*.glt' -size -8k | while read -r f; do
                  rel="${f#../conformance/cases/}"
                  cp "$f" "$dir/${rel//\//_}"
              done ;;
    esac
}

cargo fuzz build -O -a
for t in "${targets[@]}"; do
    seed "$t"
    mkdir -p "artifacts/$t"
    set +e
    cargo fuzz run -O -a "$t" "corpus/$t" -- \
        -max_total_time="$secs" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
        -print_final_stats=1 >"fuzz-$t.log" 2>&1
    status=$?
    set -e
    grep -E "^(#[0-9]+ +DONE|==|SUMMARY|stat::number_of_executed_units|Done)" "fuzz-$t.log" | sed "s/^/$t: /" || true
    if [ "$status" -ne 0 ]; then
        echo "fuzz target $t failed (exit $status): see fuzz/fuzz-$t.log and fuzz/artifacts/$t/" >&2
        exit 1
    fi
done
