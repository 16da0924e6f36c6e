#!/usr/bin/env bash
# Benchmark smoke run for scripts/test: the smallest benchmark mesh (CGAL's bunny, 37,706
# vertices) once, with few picks and snaps, then the report generator into a temporary
# directory. Fails loudly if the bench breaks, a figure is missing, or a cross-check drifts.
source "$(dirname "$0")/common.sh"
meshwire_build meshwire-cli >/dev/null
cli="$MESHWIRE_BUILD/app/meshwire-cli"
data="$MESHWIRE_BUILD/bench-data"
mkdir -p "$data"
if [ ! -s "$data/bunny00.off" ]; then
  tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -O data/meshes/bunny00.off > "$data/bunny00.off.tmp"
  mv "$data/bunny00.off.tmp" "$data/bunny00.off"
fi
mesh="$data/bunny-0.vtp"
if [ ! -s "$mesh" ]; then
  "$cli" bench "$data/bunny00.off" --subdivide 0 --write "$mesh.tmp.vtp" >/dev/null
  mv "$mesh.tmp.vtp" "$mesh"
fi
run=()
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  run=(xvfb-run -a -s "-screen 0 1280x800x24")
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"${run[@]}" "$cli" bench "$mesh" --repeat 1 --picks 20 --snaps 100 --brute-picks 1 > "$tmp/bunny-0.json"

python3 - "$tmp/bunny-0.json" <<'PY'
import json, math, sys
r = json.load(open(sys.argv[1]))
errors = []
def need(obj, keys, where):
    for k in keys:
        v = obj.get(k)
        if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            errors.append(f"{where}.{k} = {v!r}")
need(r, ["vertices", "triangles", "peak_rss_bytes", "bytes_per_vertex",
         "trace_scissors_peak_rss_bytes"], "bench")
need(r["timings_ms"], ["load", "fields", "full_tree", "fields_beside_vtk", "fields_beside_gauss",
                       "full_tree_beside_vtk", "livewire_hover_median",
                       "livelane_update_median", "snap_median", "pick_median"], "timings_ms")
need(r["anchors_ms"], ["vtkCurvatures_mean", "vtkCurvatures_gauss", "vtkDijkstra_full",
                       "vtkDijkstra_full_cold", "vtkDijkstra_point_to_point",
                       "boost_dijkstra_full", "pick_bruteforce"], "anchors_ms")
need(r["ratios"], ["fields_vs_vtkCurvatures_mean", "full_tree_vs_vtkDijkstra",
                   "full_tree_vs_boost"], "ratios")
c = r["checks"]
if r["vertices"] != 37706: errors.append(f"vertices {r['vertices']} (bunny00 has 37706)")
# Same weights, same source: BGL and the core agree; VTK (edge lengths) agrees with the core's
# length-only tree and point-to-point path.
if c["boost_vs_core_distance_max_rel_diff"] > 1e-4: errors.append(f"BGL vs core {c}")
if c["vtk_vs_core_length_tree_max_rel_diff"] > 1e-4: errors.append(f"VTK vs core {c}")
if abs(c["vtk_point_to_point_length"] - c["core_length_path_length"]) > 1e-6 * c["core_length_path_length"]:
    errors.append("VTK and core point-to-point lengths differ")
if c["picks_hit"] != c["picks_total"]: errors.append("a pick at a surface point missed")
if c["livewire_hover_no_path"] or c["livelane_update_no_path"]: errors.append("a hover found no path")
if r["walk"]["cursor_moves"] < 200: errors.append("fewer than 200 cursor moves")
if errors:
    sys.exit("bench-smoke FAILED:\n  " + "\n  ".join(errors))
print(f"bench-smoke: ok ({r['pick_mode']}; fields {r['timings_ms']['fields']:.1f} ms, "
      f"full tree {r['timings_ms']['full_tree']:.1f} ms)", file=sys.stderr)
PY
python3 "$MESHWIRE_ROOT/scripts/lib/bench_report.py" "$tmp/bunny-0.json" --results "$tmp/results.json" \
  --markdown "$tmp/benchmarks.md" --plot "$tmp/benchmarks-plot.png"
[ -s "$tmp/benchmarks.md" ] && [ -s "$tmp/benchmarks-plot.png" ] || { echo "bench-smoke FAILED: no report" >&2; exit 1; }
