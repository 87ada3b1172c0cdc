#!/usr/bin/env bash
# Fuzz every input path through surfcap's own loading code with libFuzzer (clang, AddressSanitizer,
# UndefinedBehaviorSanitizer). Usage: tools/fuzz.sh [SECONDS per target, default 600] [TARGET ...]
# Builds into build-fuzz/, seeds each corpus from generated valid and invalid files, prints the
# executions per second and the total for each target, and leaves any crash in build-fuzz/crashes/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(fuzz_input_validation fuzz_xyz fuzz_config fuzz_json fuzz_load_surface)
build="${FUZZ_BUILD_DIR:-build-fuzz}"

for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || { apt-get update -q && apt-get install -y -q "$p"; }
done
cmake -S . -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
  -DSURFCAP_FUZZ=ON -DSURFCAP_TESTS=OFF -DSURFCAP_BENCHMARKS=OFF > "$build.cmake.log" 2>&1 || { cat "$build.cmake.log"; exit 1; }
cmake --build "$build" -j2 --target surfcap "${targets[@]}"

# Seeds: the first byte of each seed selects the format (0 stl, 1 ply, 2 obj, 3 off, 4 pcd, 5 xyz).
seeds="$build/seeds"
rm -rf "$seeds" && mkdir -p "$seeds"
"$build/tools/surfcap" workpiece wp1 --spacing 50 -o "$seeds/wp1.stl" > /dev/null
"$build/tools/surfcap" curvature "$seeds/wp1.stl" -o "$seeds/out" -q --no-png > /dev/null
prefix() { printf "\\x$(printf %02x "$1")"; cat "$2"; }
prefix 0 "$seeds/wp1.stl" > "$seeds/s0"
prefix 1 "$seeds/out/wp1_curvature.ply" > "$seeds/s1"
printf '\x02v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.1\nf 1 2 3\nf 2 4 3\n' > "$seeds/s2"
printf '\x03OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0.1\n3 0 1 2\n3 1 3 2\n' > "$seeds/s3"
printf '\x04VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n0 0 0\n1 0 0\n0 1 0\n' > "$seeds/s4"
printf '\x05# xyz\n0 0 0\n1 0 0.5\n0 1 0.25 0 0 1\n' > "$seeds/s5"
printf '\x01ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$seeds/s6"
mkdir -p "$build/crashes"
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  case "$t" in
    fuzz_config | fuzz_json) cp tools/example-config.json "$corpus/example.json"; printf '{"surface": {"jet_degree": 2}}' > "$corpus/small.json" ;;
    fuzz_xyz) tail -c +2 "$seeds/s5" > "$corpus/a.xyz" ;;
    *) cp "$seeds"/s[0-6] "$corpus/" ;;
  esac
  echo "== $t: $seconds s"
  log="$build/$t.log"
  "$build/tests/fuzz/$t" "$corpus" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=65536 \
    -artifact_prefix="$build/crashes/$t-" -print_final_stats=1 > "$log" 2>&1 || true
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb" "$log" || tail -5 "$log"
  if grep -q "ERROR: \|deadly signal\|Timeout\|out-of-memory" "$log"; then echo "$t: FOUND A PROBLEM, see $log"; fi
done
ls "$build/crashes"
