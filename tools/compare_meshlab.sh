#!/usr/bin/env bash
# MeshLab's curvature filter and surfcap's on the same mesh, side by side:
#   tools/compare_meshlab.sh FILE [wp1|wp2]
# runs MeshLab 2020.09's Discrete Curvatures (mean; meshlabserver under xvfb-run, one thread: load,
# filter, save the quality) and `surfcap curvature FILE --no-table --no-png --no-report` (all cores;
# load, fit, write every PLY), prints both wall times, and, when FILE samples a reference workpiece
# (`surfcap workpiece wp1|wp2 ...`, in mm), both errors of H against its exact H
# (`surfcap curvature-error`). Environment: SURFCAP (default build/tools/surfcap), THREADS (surfcap's
# --threads, default all cores), ROUNDS (default 3: each tool runs ROUNDS times in turn, the fastest
# is kept). MeshLab's time leaves out starting the virtual display (timed alone, ROUNDS times).
set -euo pipefail
cd "$(dirname "$0")/.."

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: tools/compare_meshlab.sh FILE [wp1|wp2]" >&2
  exit 2
fi
file="$(realpath "$1")"
reference="${2:-}"
surfcap="$(realpath "${SURFCAP:-build/tools/surfcap}")"
rounds="${ROUNDS:-3}"
threads=()
[ -n "${THREADS:-}" ] && threads=(--threads "$THREADS")
for tool in meshlabserver xvfb-run "$surfcap"; do
  command -v "$tool" > /dev/null || { echo "compare_meshlab: $tool not found (tools/setup.sh installs it)" >&2; exit 1; }
done
[ -f "$file" ] || { echo "compare_meshlab: $file: no such file" >&2; exit 3; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/mean_curvature.mlx" <<'MLX'
<!DOCTYPE FilterScript>
<FilterScript>
 <filter name="Discrete Curvatures">
  <Param type="RichEnum" value="0" name="CurvatureType" enum_val0="Mean Curvature" enum_val1="Gaussian Curvature" enum_val2="RMS Curvature" enum_val3="ABS Curvature" enum_cardinality="4" description="Type:" tooltip=""/>
 </filter>
</FilterScript>
MLX

now() { date +%s.%N; }
minus() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a - b }'; }
fastest() { printf '%s\n' "$@" | sort -g | head -1; }
display=() meshlab=() ours=()
for _ in $(seq "$rounds"); do
  t0=$(now)
  xvfb-run -a -s '-screen 0 640x480x24' true
  t1=$(now)
  xvfb-run -a -s '-screen 0 640x480x24' meshlabserver -i "$file" -o "$work/meshlab.ply" -m vq \
    -s "$work/mean_curvature.mlx" > "$work/meshlab.log" 2>&1 || { cat "$work/meshlab.log" >&2; exit 1; }
  t2=$(now)
  "$surfcap" curvature "$file" "${threads[@]}" --no-table --no-png --no-report -q --name surfcap \
    -o "$work/surfcap" > "$work/surfcap.log"
  t3=$(now)
  display+=("$(minus "$t1" "$t0")") meshlab+=("$(minus "$t2" "$t1")") ours+=("$(minus "$t3" "$t2")")
done
d=$(fastest "${display[@]}") m=$(fastest "${meshlab[@]}") s=$(fastest "${ours[@]}")
vertices=$(grep -m1 -o '[0-9]* points' "$work/surfcap.log" || true)
echo "$(basename "$file") (${vertices:-? points}), fastest of $rounds rounds:"
printf '  MeshLab Discrete Curvatures (mean), 1 thread: %6.2f s (xvfb-run alone, %.2f s, left out)\n' \
  "$(minus "$m" "$d")" "$d"
label="all cores"
[ -n "${THREADS:-}" ] && label="$THREADS thread(s)"
printf '  surfcap curvature, %s:%*s%6.2f s\n' "$label" $((14 - ${#label})) "" "$s"
if [ -n "$reference" ]; then
  echo "  H against the exact $reference (interior of the top, 5 mm margin):"
  "$surfcap" curvature-error "$work/meshlab.ply" --reference "$reference" --quality-scale -1000 |
    sed "s|^$work/meshlab.ply|    MeshLab|"
  "$surfcap" curvature-error "$work/surfcap/surfcap_curvature.ply" --reference "$reference" |
    sed "s|^$work/surfcap/surfcap_curvature.ply|    surfcap|"
fi
