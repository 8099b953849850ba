#!/usr/bin/env python3
"""What a user feels: whole `toonc` processes, cold, beside the shell pipeline over the same files.

Times, as medians of --runs runs, on this machine, in one run:
  - the glslang floor: a process that compiles one trivial GLSL fragment and one trivial HLSL
    pixel shader (build/bench/toonc_glslang_floor), the cost of glslang's built-in tables;
  - `toonc check` and a cold `toonc build` (a fresh output folder) of 1 preset (comic_ink, every
    section), the 8 bundled presets and 30 presets that use every section, at -j1 and -j2;
  - a no-op rebuild (the same build again: every preset up to date);
  - the shell pipeline over the files toonc emitted: per GLSL/HLSL stage one
    `glslangValidator -V` + `spirv-val` (+ `spirv-cross --reflect` for GLSL), one process after
    another (and two at a time, to set beside -j2).
Prints a Markdown table (docs/benchmarks.md). Needs glslangValidator, spirv-val, spirv-cross.

  python3 bench/whole_process_bench.py --toonc build/toonc --floor build/bench/toonc_glslang_floor

--speedup ROUNDS times only issue 14's -j2 target: cold builds of the 30 every-section presets,
-j1 and -j2 interleaved (j1, j2, j2, j1, ...) for ROUNDS rounds, so a change in the other load on
the machine falls on both; it prints the medians, the speed-up and the load average, and checks
that the two output folders are byte-identical. Needs only toonc.
"""
import argparse
import concurrent.futures
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


CPU = {}  # label -> list of the children's CPU ms (user + system), beside the wall times


def children_cpu_ms():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (r.ru_utime + r.ru_stime) * 1000


def timed(cmd, cwd=None):
    start = time.perf_counter()
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    elapsed = (time.perf_counter() - start) * 1000
    if r.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stderr.decode()[-2000:]))
    return elapsed


def median_ms(runs, fn, label=None):
    """Median wall ms of `runs` calls of fn; the median CPU ms of the children goes to CPU[label]."""
    walls, cpus = [], []
    for _ in range(runs):
        c0 = children_cpu_ms()
        walls.append(fn())
        cpus.append(children_cpu_ms() - c0)
    if label:
        CPU[label] = statistics.median(cpus)
    return statistics.median(walls)


def bundled_presets():
    d = os.path.join(ROOT, "style_presets")
    return sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith(".json") and not f.endswith(".schema.json"))


def every_section_presets(folder, count):
    """`count` variants of comic_ink (every section: outline, edges, hatching, specular, rim)."""
    base = json.load(open(os.path.join(ROOT, "style_presets", "comic_ink.json")))
    base.pop("$schema", None)
    patterns = ["lines", "cross_hatch", "dots"]
    out = []
    for i in range(count):
        p = json.loads(json.dumps(base))
        p["name"] = "every_section_%02d" % i
        p["base_color"] = "#%02x%02x%02x" % (60 + 6 * i, 200 - 4 * i, 120 + 3 * i)
        if isinstance(p.get("outline"), dict) and "width" in p["outline"]:
            p["outline"]["width"] = round(p["outline"]["width"] * (1 + 0.01 * i), 6)
        src = p.get("hatching", {}).get("source")
        if isinstance(src, dict) and src.get("kind") in ("threshold_texture", "rgb_texture") and src.get("texture", "generated") == "generated":
            src["pattern"] = patterns[i % 3]
        path = os.path.join(folder, p["name"] + ".json")
        json.dump(p, open(path, "w"), indent=2)
        out.append(path)
    return out


def texture_presets(folder):
    """study_hatch with a generated 256² and 1024² `lines` texture, and the same preset without
    hatching: `toonc textures` of the first less the last is what drawing the texture costs."""
    base = json.load(open(os.path.join(ROOT, "style_presets", "study_hatch.json")))
    base.pop("$schema", None)
    out = {}
    for size in (256, 1024):
        p = json.loads(json.dumps(base))
        p["name"] = "texture_%d" % size
        p["hatching"]["source"].update({"texture": "generated", "pattern": "lines", "texture_size": size})
        out[size] = os.path.join(folder, p["name"] + ".json")
        json.dump(p, open(out[size], "w"), indent=2)
    bare = json.loads(json.dumps(base))
    bare["name"] = "texture_none"
    bare.pop("hatching")
    out[0] = os.path.join(folder, "texture_none.json")
    json.dump(bare, open(out[0], "w"), indent=2)
    return out


def same_tree(a, b):
    """True when folders a and b hold the same files with the same bytes."""
    def files(root):
        return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs
                      if not f.startswith(".toonc"))
    names = files(a)
    if names != files(b):
        return False
    return all(open(os.path.join(a, n), "rb").read() == open(os.path.join(b, n), "rb").read() for n in names)


def batch_speedup(toonc, rounds):
    """Issue 14's target: a cold -j2 build of the 30 every-section presets >= 1.7x -j1."""
    work = tempfile.mkdtemp(prefix="toonc_speedup_")
    try:
        presets = every_section_presets(work, 30)
        walls = {1: [], 2: []}
        loads = []
        for r in range(rounds):
            for j in ((1, 2) if r % 2 == 0 else (2, 1)):
                out = os.path.join(work, "out_j%d" % j)
                shutil.rmtree(out, ignore_errors=True)
                walls[j].append(timed([toonc, "build", "-j%d" % j] + presets + ["-o", out]))
            loads.append(os.getloadavg()[0])
        if not same_tree(os.path.join(work, "out_j1"), os.path.join(work, "out_j2")):
            sys.exit("whole_process_bench: the -j1 and -j2 outputs differ")
        j1, j2 = statistics.median(walls[1]), statistics.median(walls[2])
        print("cold `build` of 30 every-section presets, %d interleaved rounds: -j1 %.0f ms, -j2 %.0f ms (medians), "
              "speed-up %.2fx; outputs identical" % (rounds, j1, j2, j1 / j2))
        print("-j1 runs: %s" % " ".join("%.0f" % w for w in walls[1]))
        print("-j2 runs: %s" % " ".join("%.0f" % w for w in walls[2]))
        print("1-min load average after each round: %s (%d cores)" % (" ".join("%.1f" % l for l in loads), os.cpu_count()))
    finally:
        shutil.rmtree(work, ignore_errors=True)


def shell_commands(out_dir, work):
    """Per emitted GLSL/HLSL stage, the command-line tools' commands (from each manifest)."""
    jobs = []
    n = 0
    for name in sorted(os.listdir(out_dir)):
        manifest = os.path.join(out_dir, name, "manifest.json")
        if not os.path.isfile(manifest):
            continue
        for f in json.load(open(manifest))["files"]:
            if f["language"] not in ("glsl", "hlsl"):
                continue
            src = os.path.join(out_dir, name, f["path"])
            spv = os.path.join(work, "s%d.spv" % n)
            n += 1
            if f["language"] == "glsl":
                jobs.append([["glslangValidator", "-V", "--target-env", "vulkan1.1", src, "-o", spv],
                             ["spirv-val", "--target-env", "vulkan1.1", spv],
                             ["spirv-cross", spv, "--reflect", "--output", spv + ".json"]])
            else:
                stage = "vert" if f["stage"] == "vertex" else "frag"
                jobs.append([["glslangValidator", "-V", "-D", "--target-env", "vulkan1.1", "-S", stage, "-e", f["entry"],
                              src, "-o", spv],
                             ["spirv-val", "--target-env", "vulkan1.1", spv]])
    return jobs


def run_shell(jobs, workers):
    def one(job):
        for cmd in job:
            r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            if r.returncode != 0:
                sys.exit("shell pipeline failed: %s\n%s" % (" ".join(cmd), r.stderr.decode()[-2000:]))
    start = time.perf_counter()
    if workers == 1:
        for j in jobs:
            one(j)
    else:
        with concurrent.futures.ThreadPoolExecutor(workers) as pool:
            list(pool.map(one, jobs))
    return (time.perf_counter() - start) * 1000


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--toonc", default=os.path.join(ROOT, "build", "toonc"))
    ap.add_argument("--floor", default=os.path.join(ROOT, "build", "bench", "toonc_glslang_floor"))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--json", help="also write the numbers here")
    ap.add_argument("--speedup", type=int, metavar="ROUNDS", help="only the interleaved 30-preset -j1/-j2 cold builds")
    args = ap.parse_args()
    if args.speedup:
        return batch_speedup(args.toonc, args.speedup)
    for tool in ("glslangValidator", "spirv-val", "spirv-cross"):
        if not shutil.which(tool):
            sys.exit("whole_process_bench: %s is not on PATH (scripts/install-deps.sh installs it)" % tool)
    for exe in (args.toonc, args.floor):
        if not os.access(exe, os.X_OK):
            sys.exit("whole_process_bench: %s is missing; build it first (cmake --build build)" % exe)

    work = tempfile.mkdtemp(prefix="toonc_bench_")
    try:
        sets = [("1 preset (comic_ink)", [os.path.join(ROOT, "style_presets", "comic_ink.json")]),
                ("8 bundled presets", bundled_presets()),
                ("30 presets, every section", every_section_presets(work, 30))]
        floor = median_ms(args.runs, lambda: timed([args.floor]), "floor")
        rows, numbers = [], {"glslang_floor_ms": floor, "sets": []}
        counter = [0]

        def fresh_dir():
            counter[0] += 1
            return os.path.join(work, "out%d" % counter[0])

        for label, presets in sets:
            entry = {"set": label, "presets": len(presets)}
            for j in (1, 2):
                entry["check_j%d" % j] = median_ms(args.runs, lambda: timed([args.toonc, "check", "-j%d" % j] + presets),
                                                   label + " check j%d" % j)
                entry["build_j%d" % j] = median_ms(args.runs, lambda: timed([args.toonc, "build", "-j%d" % j] + presets + ["-o", fresh_dir()]),
                                                   label + " build j%d" % j)
            out = fresh_dir()
            timed([args.toonc, "build"] + presets + ["-o", out])
            entry["noop_rebuild"] = median_ms(args.runs, lambda: timed([args.toonc, "build"] + presets + ["-o", out]),
                                              label + " noop")
            jobs = shell_commands(out, work)
            entry["stages"] = len(jobs)
            entry["shell_1"] = median_ms(args.runs, lambda: run_shell(jobs, 1), label + " shell")
            entry["shell_2"] = median_ms(args.runs, lambda: run_shell(jobs, 2))
            numbers["sets"].append(entry)
        textures = texture_presets(work)
        numbers["textures"] = {str(size): median_ms(args.runs, lambda: timed([args.toonc, "textures", path, "-o", fresh_dir()]),
                                                    "textures %s" % (size or "none"))
                               for size, path in textures.items()}

        print("glslang floor (one trivial GLSL fragment + one trivial HLSL pixel shader, one process): %.0f ms\n" % floor)
        print("| job | stages | toonc -j1 | toonc -j2 | shell, 1 at a time | shell, 2 at a time | shell / toonc (1 vs -j1, 2 vs -j2) |")
        print("|---|---|---|---|---|---|---|")
        for e in numbers["sets"]:
            print("| `check`, %s | %d | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.1fx, %.1fx |" % (
                e["set"], e["stages"], e["check_j1"], e["check_j2"], e["shell_1"], e["shell_2"],
                e["shell_1"] / e["check_j1"], e["shell_2"] / e["check_j2"]))
        for e in numbers["sets"]:
            print("| cold `build`, %s | %d | %.0f ms | %.0f ms | | | -j2 speed-up %.2fx |" % (
                e["set"], e["stages"], e["build_j1"], e["build_j2"], e["build_j1"] / e["build_j2"]))
        for e in numbers["sets"]:
            print("| no-op rebuild, %s | | %.0f ms | | | | |" % (e["set"], e["noop_rebuild"]))
        t = numbers["textures"]
        for size in ("256", "1024"):
            print("| `textures`, a generated %s² hatch texture | | %.0f ms (%.0f ms above the same preset without hatching) | | | | |" % (
                size, t[size], t[size] - t["0"]))
        print("\nCPU time (user + system of the processes, medians; less disturbed by other load than wall time):\n")
        print("| job | CPU ms |")
        print("|---|---|")
        for label, ms in CPU.items():
            print("| %s | %.0f |" % (label, ms))
        numbers["cpu_ms"] = CPU
        load = os.getloadavg()
        print("\nload average during the run: %.1f %.1f %.1f on %d cores" % (load[0], load[1], load[2], os.cpu_count()))
        one = numbers["sets"][0]
        print("\n1 preset cold `build` / floor: -j1 %.2fx, -j2 %.2fx; `check` -j2 %.2fx" % (
            one["build_j1"] / floor, one["build_j2"] / floor, one["check_j2"] / floor))
        if args.json:
            json.dump(numbers, open(args.json, "w"), indent=2)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
