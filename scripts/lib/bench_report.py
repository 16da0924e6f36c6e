#!/usr/bin/env python3
"""Collects `meshwire-cli bench` JSON files (one per mesh size) into results.json and writes
docs/benchmarks.md (tables against the anchors and the issues' targets) and the log-log plot
(gnuplot). Called by scripts/bench; standard library only."""

import argparse
import datetime
import json
import math
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Stages of the plot: (key in timings_ms or anchors_ms, where, label, dashed?)
# Anchors (dashed) share the colour of the stage they anchor.
SERIES = [
    ("load", "timings_ms", "load (vtk::readMesh)", 1, "#7f3fbf"),
    ("fields", "timings_ms", "fields (AC+blur+cost)", 1, "#1a9850"),
    ("full_tree", "timings_ms", "full tree", 1, "#2166ac"),
    ("livewire_hover_median", "timings_ms", "livewire hover (median)", 1, "#e08214"),
    ("livewire_hover_walk_total", "timings_ms", "livewire walk (total)", 3, "#e08214"),
    ("livelane_update_median", "timings_ms", "livelane update (median)", 1, "#b2182b"),
    ("snap_median", "timings_ms", "snap (median)", 1, "#4d4d4d"),
    ("pick_median", "timings_ms", "pick, static locator (median)", 1, "#c51b7d"),
    ("vtkCurvatures_mean", "anchors_ms", "vtkCurvatures mean", 2, "#1a9850"),
    ("vtkDijkstra_full", "anchors_ms", "vtkDijkstra full tree (warm)", 2, "#2166ac"),
    ("boost_dijkstra_full", "anchors_ms", "BGL CSR Dijkstra full tree", 4, "#2166ac"),
    ("pick_bruteforce", "anchors_ms", "pick, brute force", 2, "#c51b7d"),
]

# Stages whose growth is checked against n log n.
# The walks are checked by their whole walk's time: that is the stage's work. Their medians
# change regime with size (on small meshes most moves need no tree growth at all, so the
# median is a bare path lookup) and are listed for information only.
GROWTH = ["load", "fields", "full_tree", "livewire_hover_walk_total",
          "livelane_update_walk_total", "snap_median", "pick_median"]
GROWTH_INFO = ["livewire_hover_median", "livelane_update_median"]
GROWTH_SLACK = 1.25  # timer noise and cache effects: 25% over the n log n factor still passes


def level_of(result):
    m = re.search(r"bunny-(\d+)\.vtp$", result.get("mesh", ""))
    return int(m.group(1)) if m else None


def verdict(ok):
    return "**PASS**" if ok else "**FAIL**"


def ms(value):
    if value is None:
        return "-"
    if value >= 100:
        return f"{value:,.0f} ms"
    if value >= 1:
        return f"{value:.2f} ms"
    if value >= 0.01:
        return f"{value:.3f} ms"
    return f"{value * 1000:.2f} us"


def ratio_text(value):
    if value is None:
        return "-"
    return f"{value:.3f}x" if value >= 0.001 else f"{value:.1e}x"


def size_label(v):
    return f"{v / 1e6:.2f}M" if v >= 1e6 else f"{v / 1e3:.0f}k"


def rows_for(r):
    """(stage, value text, anchor, anchor text, ratio text, target text, verdict text)."""
    t, a, q = r["timings_ms"], r["anchors_ms"], r["ratios"]
    level = level_of(r)
    tri = r["triangles"]
    rows = []

    def add(stage, value, anchor="-", anchor_value=None, ratio=None, target="-", ok=None):
        rows.append((stage, ms(value) if isinstance(value, (int, float)) else value, anchor,
                     ms(anchor_value), ratio_text(ratio), target,
                     "-" if ok is None else verdict(ok)))

    add("load", t["load"], target="growth only")
    # Load per format: `meshwire-cli info FILE` (whole process) against VTK's reader alone.
    limits = {"ply": 0.5, "stl": 0.5, "vtp": 1.5}
    names = {"ply": "binary PLY", "stl": "binary STL", "vtp": "VTP"}
    for row in r.get("load_formats", []):
        fmt, ratio = row["format"], row["ratio"]
        anchor = row["anchor"] + (" (default merging)" if fmt == "stl" else "") + " alone"
        limit = limits.get(fmt) if level == 3 else None
        add(f"`info` on {names.get(fmt, fmt)} (whole process)", row["info_process_ms"], anchor,
            row["anchor_ms"], ratio, f"<= {limit}x (issue 13)" if limit else "-",
            ratio <= limit if limit else None)
    # The GUI's open to first hover (`meshwire FILE --bench-open`, run by scripts/bench on the
    # PLY) against the same run's vtkPLYReader row.
    g = r.get("gui_open")
    if g:
        ply = next((row for row in r.get("load_formats", []) if row["format"] == "ply"), None)
        anchor_ms = ply["anchor_ms"] if ply else None
        ratio = g["open_to_first_hover_ms"] / anchor_ms if anchor_ms else None
        add("GUI open to first hover (binary PLY, first frame under Xvfb)",
            g["open_to_first_hover_ms"], "vtkPLYReader alone", anchor_ms, ratio,
            "<= 2x (issue 13)" if level == 3 else "-",
            ratio <= 2.0 if level == 3 and ratio is not None else None)
        gb = g["peak_rss_bytes_per_vertex"]
        rows.append(("GUI open peak RSS", f"{g['peak_rss_bytes'] / 2**20:,.0f} MiB ({gb:.0f} B/vertex)",
                     "-", "-", "-", "<= 400 B/vertex (issue 13)" if level == 3 else "-",
                     verdict(gb <= 400) if level == 3 else "-"))
    # The VTK ratios pair each anchor run with a core run just before it (command_bench.cpp).
    f_mean = q["fields_vs_vtkCurvatures_mean"]
    add("fields", t.get("fields_beside_vtk", t["fields"]), "vtkCurvatures mean",
        a["vtkCurvatures_mean"], f_mean, "<= 0.5x (issues 2, 6)", f_mean <= 0.5)
    if "fields_colors_vs_vtkCurvatures_mean" in q:
        c_mean = q["fields_colors_vs_vtkCurvatures_mean"]
        add("fields, colour term on (generated stroke)", t["fields_colors_beside_vtk"],
            "vtkCurvatures mean", a["vtkCurvatures_mean"], c_mean, "<= 0.5x (issue 12)",
            c_mean <= 0.5)
    add("fields", t.get("fields_beside_gauss", t["fields"]), "vtkCurvatures Gauss", a["vtkCurvatures_gauss"],
        q["fields_vs_vtkCurvatures_gauss"])
    b = q["full_tree_vs_boost"]
    add("full tree", t["full_tree"], "BGL dijkstra_shortest_paths (CSR, float)",
        a["boost_dijkstra_full"], b, "<= 0.5x (issue 6)", b <= 0.5)
    w = q["full_tree_vs_vtkDijkstra"]
    tree_beside = t.get("full_tree_beside_vtk", t["full_tree"])
    add("full tree", tree_beside, "vtkDijkstraGraphGeodesicPath warm", a["vtkDijkstra_full"],
        w, "<= 0.1x (issues 3, 6)", w <= 0.1)
    add("full tree", tree_beside, "vtkDijkstraGraphGeodesicPath cold (with adjacency)",
        a["vtkDijkstra_full_cold"], q["full_tree_vs_vtkDijkstra_cold"])
    add("point to point", "-", "vtkDijkstraGraphGeodesicPath warm, walk ends",
        a["vtkDijkstra_point_to_point"])
    # The two walks: their median (with a target at some sizes), p90 / max, and the total.
    walk_targets = {
        "livewire_hover": {3: (5.0, "<= 5 ms (issue 6)"),
                           2: (3.0, "<= 3 ms (issue 5; core part of the GUI hover)")},
        "livelane_update": {3: (2.0, "<= 2 ms (issue 6)"), 2: (2.0, "<= 2 ms (issue 3)")},
    }
    for key, label in (("livewire_hover", "livewire hover"), ("livelane_update", "livelane update")):
        median = t[key + "_median"]
        limit = walk_targets[key].get(level)
        if limit:
            add(f"{label} median", median, target=limit[1], ok=median <= limit[0])
        else:
            add(f"{label} median", median)
        add(f"{label} p90 / max", f"{ms(t[key + '_p90'])} / {ms(t[key + '_max'])}")
        if key + "_walk_total" in t:
            add(f"{label.split()[0]} walk total", t[key + "_walk_total"], target="growth only")
    sn = t["snap_median"]
    if level == 2:
        add("snap median", sn, target="<= 0.5 ms (issue 3)", ok=sn <= 0.5)
    else:
        add("snap median", sn)
    pk = t["pick_median"]
    brute = a.get("pick_bruteforce")
    if tri >= 4_000_000:
        add("pick median", pk, "vtkCellPicker brute force", brute, q.get("pick_vs_bruteforce"),
            "<= 1 ms at 4.8M triangles (issue 6)", pk <= 1.0)
    else:
        add("pick median", pk, "vtkCellPicker brute force", brute, q.get("pick_vs_bruteforce"))
    if "refine_200_edges" in t:
        # Refinement is local: its time follows the feature, not the mesh (issue 11).
        rf = t["refine_200_edges"]
        add("refine the walk's first 200 edges", rf,
            target="<= 5 ms (issue 11)" if level >= 2 else "-", ok=rf <= 5.0 if level >= 2 else None)
    bpv = r["bytes_per_vertex"]
    rows.append(("bench peak RSS, core part", f"{r['peak_rss_bytes'] / 2**20:,.0f} MiB "
                 f"({bpv:.0f} B/vertex)", "-", "-", "-", "-", "-"))
    if "trace_scissors_peak_rss_bytes" in r:
        tb = r["trace_scissors_bytes_per_vertex"]
        rows.append(("`trace --method scissors` peak RSS",
                     f"{r['trace_scissors_peak_rss_bytes'] / 2**20:,.0f} MiB ({tb:.0f} B/vertex)",
                     "-", "-", "-", "<= 250 B/vertex (issue 6)" if level == 3 else "-",
                     verdict(tb <= 250) if level == 3 else "-"))
    return rows


def growth_rows(results):
    rows = []
    if len(results) < 2:
        return rows
    lo, hi = results[0], results[-1]
    n0, n1 = lo["vertices"], hi["vertices"]
    nlogn = (n1 * math.log(n1)) / (n0 * math.log(n0))
    for key in GROWTH + GROWTH_INFO:
        t0, t1 = lo["timings_ms"].get(key), hi["timings_ms"].get(key)
        if not t0 or not t1:
            continue
        g = t1 / t0
        slopes = []
        for a, b in zip(results, results[1:]):
            ta, tb = a["timings_ms"][key], b["timings_ms"][key]
            slopes.append(math.log(tb / ta) / math.log(b["vertices"] / a["vertices"]))
        result = verdict(g <= GROWTH_SLACK * nlogn) if key in GROWTH else "- (information)"
        rows.append((key, ms(t0), ms(t1), f"{g:.1f}x", f"{nlogn:.1f}x",
                     ", ".join(f"{s:.2f}" for s in slopes), result))
    return rows


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def machine():
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Linux {platform.release()}"


def load_average():
    """The machine is shared: the 1/5/15-minute load averages when the report is written."""
    try:
        with open("/proc/loadavg") as f:
            return " / ".join(f.read().split()[:3])
    except OSError:
        return "unknown"


def commit():
    try:
        head = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return head + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def write_plot(results, path):
    series = [s for s in SERIES if all(s[0] in r[s[1]] for r in results)]
    with tempfile.TemporaryDirectory() as tmp:
        dat = os.path.join(tmp, "bench.dat")
        with open(dat, "w") as f:
            for r in results:
                values = [r[where][key] for key, where, _, _, _ in series]
                f.write(" ".join(str(v) for v in [r["vertices"]] + values) + "\n")
        # n log n through the smallest fields figure, for reading growth off the plot.
        n0 = results[0]["vertices"]
        f0 = results[0]["timings_ms"]["fields"]
        plots = []
        for i, (_, _, label, dt, colour) in enumerate(series):
            plots.append(f"'{dat}' using 1:{i + 2} with linespoints lw 2 dt {dt} pt {i % 13 + 1} "
                         f"lc rgb '{colour}' title '{label}'")
        plots.append(f"{f0}*x*log(x)/({n0}*log({n0})) with lines lw 1 dt 3 lc rgb 'gray40' "
                     "title 'n log n (through fields)'")
        script = f"""
set terminal pngcairo size 1150,720 font 'DejaVu Sans,10'
set output '{path}'
set logscale xy
set xrange [{0.7 * n0}:{1.4 * results[-1]['vertices']}]
set format y '10^{{%L}}'
set xtics ({", ".join(f"'{size_label(r['vertices'])}' {r['vertices']}" for r in results)})
set xlabel 'vertices'
set ylabel 'time (ms), median'
set title 'MeshWire stages (solid) and their anchors (dashed), CGAL bunny Loop-subdivided; medians, log-log'
set key outside right top
set grid xtics ytics mytics lc rgb '#dddddd'
plot {", ".join(plots)}
"""
        gp = os.path.join(tmp, "bench.gp")
        with open(gp, "w") as f:
            f.write(script)
        subprocess.run(["gnuplot", gp], check=True)


def write_markdown(results, meta, path, plot_name):
    lines = ["# Benchmarks", "",
             "Generated by `scripts/bench` (do not edit by hand; rerun it). Each figure is the median",
             "of the `--repeat` runs of one `meshwire-cli bench` process per mesh; every ratio is taken",
             "between figures of the same process.", "",
             f"- Date: {meta['date']}; commit {meta['commit']}",
             f"- Machine: {meta['machine']}; bench threads: {results[0].get('threads', '?')}",
             f"- Load average (1/5/15 min) when the run ended: {meta.get('load_average', '?')} "
             "(other work shares the cores; absolute times scale with it, ratios less so)",
             f"- Picking: `{results[0].get('pick_mode', '?')}`",
             f"- Whole `scripts/bench` run: {meta.get('total_seconds', '?')} s", "",
             "Meshes: CGAL's `bunny00.off` (Debian `libcgal-demo`) Loop-subdivided with",
             "`vtkLoopSubdivisionFilter`, written as uncompressed VTP:", ""]
    lines.append(table(["level", "vertices", "triangles", "repeat"],
                       [(level_of(r), f"{r['vertices']:,}", f"{r['triangles']:,}", r["repeat"])
                        for r in results]))
    # Summary of every target that applies.
    summary = []
    for r in results:
        for row in rows_for(r):
            if row[6] != "-":
                measured = f"{row[4]} ({row[1]} vs {row[3]})" if row[4] != "-" else row[1]
                summary.append((size_label(r["vertices"]), row[0], row[2] if row[2] != "-" else "",
                                measured, row[5], row[6]))
    for row in growth_rows(results):
        summary.append(("all", f"growth of {row[0]}", "", f"{row[3]} vs n log n {row[4]}",
                        "<= n log n (issue 6)", row[6]))
    lines += ["", "## Targets", "", table(["size", "stage", "anchor", "measured", "target", "result"],
                                          summary)]
    for r in results:
        lines += ["", f"## {r['vertices']:,} vertices, {r['triangles']:,} triangles "
                  f"(level {level_of(r)}, repeat {r['repeat']})", "",
                  table(["stage", "MeshWire (ms)", "anchor", "anchor (ms)", "ratio", "target",
                         "result"], rows_for(r))]
        c, m, wk = r["checks"], r["memory"], r["walk"]
        lines += ["",
                  f"Walk: {wk['path_vertices']} vertices from {wk['start']} to {wk['end']} "
                  f"(length {wk['length']:.4g}), {wk['cursor_moves']} cursor moves; livelane "
                  f"window {wk['livelane_window']:.4g} (8 L), {c['livelane_update_auto_seeds']} "
                  "automatic seeds. "
                  f"Checks: BGL vs core distances max rel. diff "
                  f"{c['boost_vs_core_distance_max_rel_diff']:.1e}; VTK vs core length-only tree "
                  f"{c['vtk_vs_core_length_tree_max_rel_diff']:.1e}; VTK point-to-point length "
                  f"{c['vtk_point_to_point_length']:.6g} vs core {c['core_length_path_length']:.6g}; "
                  f"picks hitting {c['picks_hit']}/{c['picks_total']}, brute force agreeing "
                  f"{c['bruteforce_picks_agreeing']}. Memory: baseline "
                  f"{m['baseline_rss_bytes'] / 2**20:.0f} MiB, after load "
                  f"{m['after_load_rss_bytes'] / 2**20:.0f} MiB, core peak "
                  f"{m['core_peak_rss_bytes'] / 2**20:.0f} MiB "
                  f"({m['core_attributable_bytes_per_vertex']:.0f} B/vertex above the baseline), "
                  f"with the VTK anchors {m['process_peak_rss_bytes'] / 2**20:.0f} MiB."]
        gui = r.get("gui_open")
        if gui and "hover_ms" in gui:
            lines += ["", "GUI open, medians from process start: read and shown "
                      f"{gui['opened_ms']:,.0f} ms, first frame {gui['first_frame_ms']:,.0f} ms, "
                      f"fields and locator ready {gui['fields_ready_ms']:,.0f} ms, then the seed "
                      f"{gui['seed_ms']:,.0f} ms and the first hover {gui['hover_ms']:,.0f} ms "
                      "(livewire grows the seed's tree up to the hovered vertex); CPU time of "
                      f"every thread to the first hover {gui.get('cpu_to_first_hover_ms', 0):,.0f} ms."]
    g = growth_rows(results)
    if g:
        lines += ["", "## Growth", "",
                  f"Time at the largest over time at the smallest mesh, against the n log n factor "
                  f"for the same vertex counts; PASS within {GROWTH_SLACK}x of it (timer noise). "
                  "Slopes are log-log between consecutive sizes (1 = linear).", "",
                  table(["stage", "smallest (ms)", "largest (ms)", "growth", "n log n", "slopes",
                         "result"], g)]
    if plot_name:
        lines += ["", "## Plot", "", f"![time against vertex count, log-log]({plot_name})"]
    lines += ["", "## What is measured", "",
              "- **load**: `vtk::readMesh` of the VTP (VTK reader, merge of coincident points, core mesh).",
              "- **`info` on a format**: the 2.4M-vertex mesh also written as binary PLY "
              "(vtkPLYWriter) and binary STL (vtkSTLWriter); `meshwire-cli info FILE` timed as a "
              "whole process (spawned by the bench's helper, wall time), alternated with VTK's "
              "reader alone in the bench process (vtkPLYReader; vtkSTLReader with its default "
              "merging; vtkXMLPolyDataReader) on the same file, warm page cache; medians of the "
              "repeats.",
              "- **fields**: `core::MeshFields(mesh).update()` with the default options (AC normal, "
              "normalized blur, default cost), a new `MeshFields` per run. Against vtkCurvatures "
              "each anchor run is paired with a fields run just before it, and the row shows the "
              "median of those (this machine's speed drifts over the seconds between a stage and "
              "its anchor). **fields, colour term on**: the same with `--color-weight 1` on a "
              "generated painted stroke (`bench --colors`, `core::paintPlaneStroke`).",
              "- **full tree**: `core::ShortestPathTree` `reset` + `growAll` from the walk's first vertex "
              "on `fields.weight`. BGL: `dijkstra_shortest_paths` on a `compressed_sparse_row_graph` "
              "(32-bit ids) with the same float weights and source (graph built once, not timed). "
              "VTK: `vtkDijkstraGraphGeodesicPath` with `StopWhenEndReached` off on edge lengths "
              "(its own weights); warm = second run reusing its adjacency, cold = new filter; as "
              "for the fields, each VTK run is paired with a core full tree just before it.",
              "- **livewire hover / livelane update**: a `core::LivePath` started at the walk's first "
              "vertex, `hover()` timed at each vertex of the walk (the length-only path between two "
              "far-apart vertices from a fixed seed, walked back and forth to at least 200 moves); "
              "livelane window 8 L. The median of the per-run medians; p90 and max beside them. "
              "The walk total is the sum of a run's hover times (median over runs): the stage's "
              "whole work, whose growth is checked against n log n.",
              "- **snap**: `core::snapVertex` from 1000 random vertices per run (fixed seed).",
              "- **pick**: `vtkCellPicker` with a `vtkStaticCellLocator` built once, at the screen "
              "positions of 200 random surface points per run in an 800x600 offscreen render window "
              "(Xvfb + Mesa here); brute force = `vtkCellPicker` without a locator, 3 picks.",
              "- **peak RSS**: VmHWM of the bench process after the core stages (loading included, "
              "before any VTK copy or anchor exists); `trace --method scissors` between the walk's "
              "ends is run as a child of a helper forked before the mesh was loaded, and its "
              "`wait4` `ru_maxrss` is its whole-process peak.", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def merge_gui_open(target, runs):
    """Adds the GUI open runs (their JSON) to a bench result as "gui_open": medians and runs."""
    with open(target) as f:
        result = json.load(f)
    samples = []
    for p in runs:
        with open(p) as f:
            samples.append(json.load(f))
    samples = [s for s in samples if "error" not in s]
    if not samples:
        return
    gui = {"runs": samples}
    for key in ("open_to_first_hover_ms", "first_frame_ms", "fields_ready_ms", "peak_rss_bytes",
                "peak_rss_bytes_per_vertex"):
        gui[key] = statistics.median(s[key] for s in samples)
    # Where the time goes (the runs' own clock from process start): read and shown, the first
    # frame, the fields, the first hover's tree.
    for key in ("opened_ms", "seed_ms", "hover_ms"):
        if all(key in s for s in samples):
            gui[key] = statistics.median(s[key] for s in samples)
    # The CPU time (every thread): what the wall time would be on two quiet cores, roughly.
    if all("cpu_to_first_hover_ms" in s for s in samples):
        gui["cpu_to_first_hover_ms"] = statistics.median(s["cpu_to_first_hover_ms"] for s in samples)
    result["gui_open"] = gui
    with open(target, "w") as f:
        json.dump(result, f, indent=2)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("inputs", nargs="+")
    parser.add_argument("--results")
    parser.add_argument("--merge-gui-open", metavar="RESULT",
                        help="add the GUI open runs (the inputs) to RESULT and stop")
    parser.add_argument("--markdown")
    parser.add_argument("--plot")
    parser.add_argument("--total-seconds", type=int)
    args = parser.parse_args()
    if args.merge_gui_open:
        merge_gui_open(args.merge_gui_open, args.inputs)
        return
    if not args.results:
        parser.error("--results is needed")
    results = []
    for p in args.inputs:
        with open(p) as f:
            results.append(json.load(f))
    results.sort(key=lambda r: r["vertices"])
    meta = {"date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), "commit": commit(),
            "machine": machine(), "load_average": load_average(), "total_seconds": args.total_seconds}
    with open(args.results, "w") as f:
        json.dump({"schema": 1, "meta": meta, "sizes": results}, f, indent=1)
    if args.plot:
        write_plot(results, args.plot)
    if args.markdown:
        plot_name = os.path.relpath(args.plot, os.path.dirname(args.markdown)) if args.plot else None
        write_markdown(results, meta, args.markdown, plot_name)
    # A figure missing or non-positive means the bench broke: fail loudly.
    bad = [(r["mesh"], k) for r in results for k in ("load", "fields", "full_tree")
           if not r["timings_ms"].get(k, 0) > 0]
    if bad:
        sys.exit(f"bench_report: missing timings {bad}")


if __name__ == "__main__":
    main()
