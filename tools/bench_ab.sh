#!/usr/bin/env bash
# Measures a change: the benchmarks matching FILTER, built from the working tree and from REV (a commit,
# built in a git worktree under build/ab/), run alternately ROUNDS times (default 5), and the median of
# each side printed with the ratio. Interleaving keeps a busy machine's drift out of the ratio. Both
# sides run the working tree's benchmark sources (bench/), REV's with REV's library, so that a
# benchmark added since REV measures both.
#   tools/bench_ab.sh REV FILTER [ROUNDS]
# e.g. tools/bench_ab.sh 8bdb19e 'BM_DecodeSpeedMesh|BM_DracoDecodeSpeedMesh'
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
rev=$1 filter=$2 rounds=${3:-5}
commit=$(git rev-parse --verify "$rev^{commit}") || { echo "bench_ab: no commit $rev" >&2; exit 2; }
tools/build.sh >/dev/null
base=build/ab/${commit:0:12}
if [ ! -d "$base" ]; then
  git worktree prune
  git worktree add --detach "$base" "$commit" >/dev/null 2>&1
fi
cp bench/*.cc "$base/bench/"
cmake -S "$base" -B "$base/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$base/build" -j"$(nproc)" --target iwavelet_bench >"$base/build.log" 2>&1 || {
  tail -20 "$base/build.log"
  echo "bench_ab: the working tree's benchmarks do not build against $rev ($base/build.log)" >&2
  exit 1
}
export GLIBC_TUNABLES="${GLIBC_TUNABLES:-glibc.malloc.hugetlb=1}"
# The corpus as the working tree's build sees it, for the benchmarks that read it.
export IWAVELET_CORPUS_DIR="${IWAVELET_CORPUS_DIR:-$(cd .. && pwd)/shared/corpus}"
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for ((r = 0; r < rounds; ++r)); do
  for side in now "$rev"; do
    bench=build/iwavelet_bench
    [ "$side" = now ] || bench=$base/build/iwavelet_bench
    "$bench" --benchmark_filter="$filter" --benchmark_min_time=1 2>/dev/null |
      awk -v side="$side" '/^BM_/ { print side, $1, $2, $3 }' >>"$out"
  done
done
python3 - "$out" "$rev" <<'EOF'
import collections, statistics, sys
times = collections.defaultdict(list)
unit = {}
for line in open(sys.argv[1]):
    side, name, value, u = line.split()
    times[(name, side)].append(float(value))
    unit[name] = u
rev = sys.argv[2]
print(f"{'benchmark':40s} {'now':>10s} {rev[:10]:>10s}  ratio (median of {max(len(v) for v in times.values())})")
for name in sorted({n for n, _ in times}):
    now, then = times.get((name, "now")), times.get((name, rev))
    if not now or not then:
        print(f"{name:40s} {'-' if not now else statistics.median(now):>10} {'-' if not then else statistics.median(then):>10}  (one side only)")
        continue
    a, b = statistics.median(now), statistics.median(then)
    print(f"{name:40s} {a:10.3g} {b:10.3g}  {a / b:.3f} ({unit[name]})")
EOF
