#!/bin/sh
# Coverage-guided fuzzing on a stable toolchain. `cargo fuzz` needs nightly for its
# sanitizer flags; the coverage instrumentation libFuzzer needs is available on stable
# through codegen options, so this builds the targets with those (everything
# `cargo fuzz build --sanitizer none` passes) and runs one target on its corpus.
#
# Usage: fuzz/run-stable.sh TARGET [SECONDS] [more libFuzzer options]
#   TARGET is parse, check or render; SECONDS defaults to 600.
# Crashes go to fuzz/artifacts/TARGET/; run fuzz/seed-corpus.sh first for a corpus.
set -eu
target=$1
seconds=${2:-600}
[ $# -ge 2 ] && shift 2 || shift $#
dir=$(cd "$(dirname "$0")" && pwd)
triple=$(rustc -vV | sed -n 's/^host: //p')
export RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing -Cdebug-assertions -Coverflow-checks"
cd "$dir"
cargo build --release --target "$triple" --target-dir target/stable --bin "$target"
mkdir -p "corpus/$target" "artifacts/$target"
exec "target/stable/$triple/release/$target" -max_total_time="$seconds" -max_len=8192 -timeout=20 \
    -rss_limit_mb=4096 -dict=scene.dict -artifact_prefix="artifacts/$target/" "$@" "corpus/$target"
