#!/usr/bin/env bash
# Fuzzes the codec with libFuzzer (fuzz/): tools/fuzz.sh MINUTES [decode|round_trip|gltf|both|all] [--fast]
#
# Targets: decode (any bytes through the decoding facade), round_trip (a mesh built from the bytes, encoded
# and decoded), gltf (any bytes as a .glb or .gltf through the glTF reader and the transcoder); both:
# decode and round_trip (the default); all: the three.
#
# Installs clang 14 and its libFuzzer runtime when missing, configures ./build-fuzz with clang++-14
# (IWAVELET_BUILD_FUZZERS: ASan + UBSan + libFuzzer; the codec's libraries, the glTF one and tinygltf
# included, instrumented for coverage), builds the fuzzers and runs each for MINUTES minutes (both, all:
# one after the other; FUZZ_PARALLEL=1 runs them side by side) with -rss_limit_mb=512 -timeout=1 (and the
# dictionary fuzz/<target>.dict where there is one), on a working corpus in build-fuzz/corpus/<target>
# seeded from testdata/fuzz/<target> and testdata/fuzz/findings/<target> (the repository's corpora are
# only read). A crash, timeout or out-of-memory input is copied into testdata/fuzz/findings/<target>/ and
# the fuzzer restarts for the rest of its minutes. At the end: executions, exec/s, coverage (cov, ft),
# corpus size and peak RSS from libFuzzer's final statistics, per target.
#
# --fast: the same targets without ASan and UBSan (IWAVELET_FUZZ_SANITIZERS empty), in ./build-fuzz-fast
# with a corpus of their own there: the round trip runs about 15 times faster, for the properties the
# targets check themselves (lossless, deterministic, prefixes), not for memory errors.
#
# Environment: FUZZ_BUILD_DIR=DIR builds and keeps the corpora in DIR instead of ./build-fuzz (or
# ./build-fuzz-fast); FUZZ_NO_FINDINGS=1 leaves testdata/fuzz/findings/<target> out of the seeds (a finding
# not fixed yet stops every run at once, as it is the first input tried); FUZZ_FORK=N runs N worker
# processes per target (libFuzzer -fork=N, which also keeps going after a crash, a timeout or an
# out-of-memory input; its status lines count cov differently and give no final statistics, so the
# summary has the last status line's executions and no peak RSS); FUZZ_FLAGS="-max_len=4096 ..." passes
# more flags to libFuzzer. An interrupt (Ctrl-C, or SIGINT to a fuzzer) ends that target's run early with its
# statistics. The exit status is 1 when anything was found.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: tools/fuzz.sh MINUTES [decode|round_trip|gltf|both|all] [--fast]" >&2; exit 2; }
fast=0
args=()
for a in "$@"; do
  if [ "$a" = --fast ]; then fast=1; else args+=("$a"); fi
done
[ ${#args[@]} -ge 1 ] && [ ${#args[@]} -le 2 ] || usage
minutes=${args[0]}
which=${args[1]:-both}
[[ "$minutes" =~ ^[0-9]+([.][0-9]+)?$ ]] || usage
case "$which" in
  decode | round_trip | gltf) targets=("$which") ;;
  both) targets=(decode round_trip) ;;
  all) targets=(decode round_trip gltf) ;;
  *) usage ;;
esac
seconds=$(awk -v m="$minutes" 'BEGIN { s = int(m * 60 + 0.5); print (s < 1 ? 1 : s) }')
fork=${FUZZ_FORK:-0}
[[ "$fork" =~ ^[0-9]+$ ]] || { echo "FUZZ_FORK must be a number of workers" >&2; exit 2; }

# clang and libFuzzer (Debian: clang, libclang-rt-14-dev), as tools/setup.sh installs packages.
if ! command -v clang++-14 > /dev/null ||
   ! dpkg-query -W -f='${Status}' libclang-rt-14-dev 2> /dev/null | grep -q "install ok installed"; then
  echo "fuzz: installing clang and libclang-rt-14-dev"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update
  "${sudo_cmd[@]}" apt-get install -y clang libclang-rt-14-dev
fi
tools/setup.sh  # the project's own build dependencies (Draco and the rest)

if [ "$fast" = 1 ]; then
  build=${FUZZ_BUILD_DIR:-build-fuzz-fast} sanitizers="" what="libFuzzer, no sanitizers"
else
  build=${FUZZ_BUILD_DIR:-build-fuzz} sanitizers="address,undefined" what="libFuzzer, ASan, UBSan"
fi
mkdir -p "$build"
echo "fuzz: configuring and building $build (clang++-14, $what)"
CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIWAVELET_BUILD_FUZZERS=ON \
  "-DIWAVELET_FUZZ_SANITIZERS=$sanitizers" -DIWAVELET_BUILD_TESTS=OFF -DIWAVELET_BUILD_TOOLS=OFF \
  -DIWAVELET_BUILD_BENCHMARKS=OFF -DIWAVELET_INSTALL=OFF > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
fuzzer_targets=()
for t in "${targets[@]}"; do fuzzer_targets+=("${t}_fuzzer"); done
cmake --build "$build" -j "$(nproc)" --target "${fuzzer_targets[@]}" > "$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log"; exit 1; }

# A 32 MB quarantine instead of ASan's 256 MB: with Draco's large histograms (qp up to 20) the default
# pushes the round-trip fuzzer's RSS near the 512 MB limit, and it is slower.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:quarantine_size_mb=32}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
read -r -a extra_flags <<< "${FUZZ_FLAGS:-}"
if [ "$fork" -gt 0 ]; then
  extra_flags+=(-fork="$fork" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
fi

# Runs one target for $seconds in all, restarting after each finding; writes its summary to
# $build/logs/<target>.summary.
run_target() {
  local t=$1
  local corpus=$build/corpus/$t artifacts=$build/artifacts/$t findings=testdata/fuzz/findings/$t
  local logs=$build/logs stamp
  stamp=$(date +%Y%m%d-%H%M%S)
  mkdir -p "$corpus" "$artifacts" "$logs"
  local seeds=("testdata/fuzz/$t") dict=()
  [ -d "$findings" ] && [ "${FUZZ_NO_FINDINGS:-0}" != 1 ] && seeds+=("$findings")
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  local start=$SECONDS left=$seconds run=0 found=0 execs=0 cov="" ft="" corp="" rss=0 slowest=0
  while [ "$left" -gt 0 ]; do
    run=$((run + 1))
    local log=$logs/$t-$stamp-run$run.log
    echo "fuzz: $t: run $run, ${left}s, log $log"
    local status=0
    "$build/fuzz/${t}_fuzzer" -rss_limit_mb=512 -timeout=1 -max_total_time="$left" -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "${dict[@]}" "${extra_flags[@]}" "$corpus" "${seeds[@]}" > "$log" 2>&1 || status=$?
    # Executions: the final statistics, or (fork mode, which prints none) the last status line's count.
    local n line
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    line=$(grep -E '^#[0-9]+.*cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || true)
    [ -z "$n" ] && [ -n "$line" ] && n=$(sed -E 's/^#([0-9]+).*/\1/' <<< "$line")
    execs=$((execs + ${n:-0}))
    if [ -n "$line" ]; then
      cov=$(sed -E 's/.*cov: ([0-9]+).*/\1/' <<< "$line")
      ft=$(sed -E 's/.*ft: ([0-9]+).*/\1/' <<< "$line")
      corp=$(sed -E 's/.*corp: ([0-9]+(\/[0-9]+[a-zA-Z]*)?).*/\1/' <<< "$line")
    fi
    local r
    r=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
    [ "${r:-0}" -gt "$rss" ] && rss=${r:-0}
    r=$(sed -n 's/^stat::slowest_unit_time_sec: *//p' "$log" | tail -1)
    [ "${r:-0}" -gt "$slowest" ] && slowest=${r:-0}
    local new=0 a
    for a in "$artifacts"/crash-* "$artifacts"/timeout-* "$artifacts"/oom-* "$artifacts"/leak-*; do
      [ -e "$a" ] || continue
      mkdir -p "$findings"
      cp "$a" "$findings/"
      echo "fuzz: $t: FOUND $(basename "$a") (copied into $findings/; log $log)"
      grep -m 12 -E 'ERROR|SUMMARY|fuzz property|runtime error|#[0-9]+ 0x' "$log" | sed 's/^/    /' || true
      rm -f "$a"
      new=$((new + 1))
    done
    found=$((found + new))
    if grep -q 'libFuzzer: run interrupted' "$log"; then
      echo "fuzz: $t: interrupted"
      break
    fi
    if [ "$status" -ne 0 ] && [ "$new" -eq 0 ]; then
      echo "fuzz: $t: the fuzzer failed (status $status) without an artifact; see $log" >&2
      tail -20 "$log" >&2
      found=$((found + 1))
      break
    fi
    left=$((seconds - (SECONDS - start)))
  done
  local elapsed=$((SECONDS - start))
  local rate=0
  [ "$elapsed" -gt 0 ] && rate=$((execs / elapsed))
  printf '%-10s executions %d in %ds (%d exec/s), cov %s ft %s, corpus %s, peak RSS %s MB, slowest input %ss, runs %d, findings %d\n' \
    "$t" "$execs" "$elapsed" "$rate" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$rss" "$slowest" "$run" "$found" \
    > "$logs/$t.summary"
  [ "$found" -eq 0 ]
}

status=0
if [ "${FUZZ_PARALLEL:-0}" = 1 ] && [ ${#targets[@]} -gt 1 ]; then
  pids=()
  for t in "${targets[@]}"; do run_target "$t" & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p" || status=1; done
else
  for t in "${targets[@]}"; do run_target "$t" || status=1; done
fi
echo "fuzz: summary"
for t in "${targets[@]}"; do cat "$build/logs/$t.summary"; done
exit $status
