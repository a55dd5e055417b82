#!/usr/bin/env python3
"""Side-by-side realizability runs of gr1x and BDD solvers (slugs, gr1c) on the same files.

For each spec, every tool decides the same file (gr1x converts it first: slugsin for slugs,
spc for gr1c), runs alternate A B A B for --runs rounds, and the table reports the median
wall time of each tool (process start included), the median of the per-round ratios
tool / gr1x, peak memory (from wait4's rusage), and gr1x's game size. A verdict on which the
tools disagree is printed loudly and makes the exit status 1. See bench/README.md.

Only the Python 3 standard library is needed; --plot uses matplotlib when it is installed
(Debian: python3-matplotlib), else gnuplot (Debian: gnuplot), else says it cannot plot.
"""

import argparse
import csv
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_GR1X = os.path.join(HERE, "..", "build", "release", "tools", "gr1x")


def run_measured(argv, timeout):
    """Runs argv; returns (exit code, or None after a timeout kill; stdout; stderr; seconds; the child's
    peak RSS in KiB, from os.wait4).

    subprocess starts the child with vfork, so no copy of this interpreter's memory is made: an
    os.fork here cost 12 ms a run on the 2-core VM of bench/README.md (page-table copies and the
    copy-on-write faults that follow), added to every tool's time alike. Linux carries the
    runner's own high-water RSS into the child's peak across exec, so no run reads below it
    (about 16 MiB)."""
    start = time.monotonic()
    out_file = tempfile.TemporaryFile()
    err_file = tempfile.TemporaryFile()
    try:
        child = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out_file, stderr=err_file)
    except OSError as e:
        return 127, "", f"{argv[0]}: {e.strerror}", time.monotonic() - start, 0
    # A blocking wait4, with a timer thread for the timeout: polling with short sleeps kept this
    # interpreter waking thousands of times a second on a core that gr1x's second thread wanted.
    # The timer signals through a pidfd, which cannot reach another process once the child is reaped.
    killed = threading.Event()
    pidfd = os.pidfd_open(child.pid)

    def kill():
        killed.set()
        try:
            signal.pidfd_send_signal(pidfd, signal.SIGKILL)
        except ProcessLookupError:
            pass

    timer = threading.Timer(timeout, kill)
    timer.start()
    _, status, usage = os.wait4(child.pid, 0)
    seconds = time.monotonic() - start
    timer.cancel()
    timer.join()
    os.close(pidfd)
    if killed.is_set() and os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGKILL:
        status = None
    child.returncode = 0  # reaped above: Popen must not wait for it again
    out_file.seek(0)
    err_file.seek(0)
    out = out_file.read().decode(errors="replace")
    err = err_file.read().decode(errors="replace")
    code = None if status is None else (os.WEXITSTATUS(status) if os.WIFEXITED(status) else -os.WTERMSIG(status))
    return code, out, err, seconds, usage.ru_maxrss


class Tool:
    def __init__(self, name, path, fmt):
        self.name, self.path, self.fmt = name, path, fmt

    def argv(self, spec, init):
        raise NotImplementedError

    def verdict(self, code, out, err):
        raise NotImplementedError


class Gr1x(Tool):
    def __init__(self, name, path, fmt, extra):
        super().__init__(name, path, fmt)
        self.extra = extra

    def argv(self, spec, init):
        return [self.path, "check", spec, "--json", "--quiet", "--init", init] + self.extra

    def verdict(self, code, out, err):
        return {10: "yes", 20: "no"}.get(code)


class Slugs(Tool):
    def argv(self, spec, init):
        return [self.path] + (["--sysInitRoboticsSemantics"] if init == "all" else []) + [spec]

    def verdict(self, code, out, err):
        if "RESULT: Specification is realizable." in err:
            return "yes"
        if "RESULT: Specification is unrealizable." in err:
            return "no"
        return None


class Gr1c(Tool):
    def argv(self, spec, init):
        return [self.path, "-r"] + (["-n", "ALL_INIT"] if init == "all" else []) + [spec]

    def verdict(self, code, out, err):
        text = (out + err).lower()
        if re.search(r"\bunrealizable\b", text):
            return "no"
        if re.search(r"\brealizable\b", text):
            return "yes"
        return None


def convert(gr1x, spec, fmt, folder):
    """The spec in `fmt`, as gr1x writes it (the file itself when it already is)."""
    if spec.endswith("." + fmt):
        return spec
    target = os.path.join(folder, os.path.splitext(os.path.basename(spec))[0] + "." + fmt)
    code, _, err, _, _ = run_measured([gr1x, "convert", spec, "--to", fmt, "-o", target, "--quiet"], 600)
    if code != 0:
        raise RuntimeError(f"gr1x convert {spec} --to {fmt} failed: {err.strip()}")
    return target


def family_of(path):
    """The name up to its first part with a digit: 'factory_assembly_5x3_1_4errors' ->
    'factory_assembly', 'gridworld_8x8_2' -> 'gridworld', 'firefighting30' -> 'firefighting'.
    Sizes come from gr1x's state counts."""
    stem = os.path.splitext(os.path.basename(path))[0]
    return re.sub(r"\d+$", "", re.sub(r"[_-][^_-]*\d.*$", "", stem)) or stem


def plot(rows, tools, target):
    families = sorted({r["family"] for r in rows})
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        plt = None
    if plt is not None:
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
        for family in families:
            for tool in tools:
                points = sorted((r["states"], r[f"{tool}_median_s"], r[f"{tool}_rss_kib"]) for r in rows
                                if r["family"] == family and r.get(f"{tool}_median_s") is not None and r["states"])
                if not points:
                    continue
                xs = [p[0] for p in points]
                axes[0].plot(xs, [p[1] for p in points], marker="o", label=f"{family} {tool}")
                axes[1].plot(xs, [p[2] / 1024 for p in points], marker="o", label=f"{family} {tool}")
        for ax, label in zip(axes, ["wall seconds (median)", "peak RSS MiB"]):
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("game states (gr1x)")
            ax.set_ylabel(label)
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(target)
        return True
    if shutil.which("gnuplot"):
        # Two panels (time, memory); a colour per family, a dash pattern per tool.
        with tempfile.TemporaryDirectory() as folder:
            series = {"time": [], "memory": []}
            for fi, family in enumerate(families):
                for ti, tool in enumerate(tools):
                    data = os.path.join(folder, f"{family}_{tool}.dat")
                    with open(data, "w") as f:
                        for r in sorted(rows, key=lambda r: r["states"] or 0):
                            if r["family"] == family and r.get(f"{tool}_median_s") is not None and r["states"]:
                                f.write(f"{r['states']} {r[f'{tool}_median_s']} {r[f'{tool}_rss_kib'] / 1024}\n")
                    style = f"with linespoints lc {fi + 1} dt {ti + 1} pt {ti + 5} title '{family} {tool}'"
                    series["time"].append(f"'{data}' using 1:2 {style}")
                    series["memory"].append(f"'{data}' using 1:3 {style}")
            svg = target.endswith(".svg")
            script = (f"set terminal {'svg' if svg else 'pngcairo'} size 1200,480; set output '{target}';"
                      "set multiplot layout 1,2; set logscale xy; set xlabel 'game states (gr1x)'; set key left top font ',8';"
                      f"set ylabel 'wall seconds (median)'; plot {', '.join(series['time'])};"
                      f"set ylabel 'peak RSS MiB'; plot {', '.join(series['memory'])}; unset multiplot")
            subprocess.run(["gnuplot", "-e", script], check=True)
        return True
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("specs", nargs="+", help="spec files (any format gr1x reads) or directories")
    ap.add_argument("--gr1x", default=DEFAULT_GR1X)
    ap.add_argument("--slugs", help="path of a slugs binary (default: 'slugs' on PATH, if there)")
    ap.add_argument("--gr1c", help="path of a gr1c binary (default: 'gr1c' on PATH, if there)")
    ap.add_argument("--runs", type=int, default=3, help="rounds of A B A B (default 3)")
    ap.add_argument("--timeout", type=float, default=120, help="seconds per run (default 120)")
    ap.add_argument("--init", choices=["ae", "all"], default="ae")
    ap.add_argument("--csv", help="write the rows as CSV here")
    ap.add_argument("--plot", help="write time and memory vs size plots here (.png or .svg)")
    ap.add_argument("--on-the-fly", action="store_true",
                    help="run gr1x check --on-the-fly (safety specs; 'states' is then the states it discovered)")
    a = ap.parse_args()

    tools = [Gr1x("gr1x", a.gr1x, None, ["--on-the-fly"] if a.on_the_fly else [])]
    for cls, name, fmt, given in ((Slugs, "slugs", "slugsin", a.slugs), (Gr1c, "gr1c", "spc", a.gr1c)):
        path = given or shutil.which(name)
        if path:
            tools.append(cls(name, path, fmt))
    specs = []
    for s in a.specs:
        if os.path.isdir(s):
            for root, _, files in sorted(os.walk(s)):
                specs += [os.path.join(root, f) for f in sorted(files)
                          if f.endswith((".slugsin", ".structuredslugs", ".spec", ".spc"))]
        else:
            specs.append(s)

    rows, disagreements = [], []
    names = [t.name for t in tools]
    header = f"{'spec':<50} {'states':>9} {'edges':>11} " + " ".join(f"{n + ' s':>9} {n + ' MiB':>9}" for n in names)
    header += " " + " ".join(f"{n + '/gr1x':>11}" for n in names[1:]) + "  verdicts"
    print(header)
    with tempfile.TemporaryDirectory() as folder:
        for spec in specs:
            files = {}
            for t in tools:
                try:
                    files[t.name] = spec if t.fmt is None else convert(a.gr1x, spec, t.fmt, folder)
                except RuntimeError as e:
                    print(f"{spec}: {e}", file=sys.stderr)
            times = {n: [] for n in files}
            rss = {n: 0 for n in files}
            verdicts = {n: set() for n in files}
            game = {}
            for _ in range(a.runs):
                for t in tools:
                    if t.name not in files:
                        continue
                    code, out, err, seconds, peak = run_measured(t.argv(files[t.name], a.init), a.timeout)
                    v = "timeout" if code is None else t.verdict(code, out, err) or f"error ({code})"
                    verdicts[t.name].add(v)
                    if v in ("yes", "no"):
                        times[t.name].append(seconds)
                    rss[t.name] = max(rss[t.name], peak)
                    if t.name == "gr1x" and code in (10, 20):
                        game = json.loads(out)
            row = {"spec": spec, "family": family_of(spec), "states": game.get("states"), "edges": game.get("edges")}
            for n in files:
                row[f"{n}_median_s"] = statistics.median(times[n]) if times[n] else None
                row[f"{n}_rss_kib"] = rss[n]
                row[f"{n}_verdict"] = "/".join(sorted(verdicts[n]))
            for n in list(files)[1:]:
                if times["gr1x"] and times[n] and len(times[n]) == len(times["gr1x"]):
                    row[f"{n}_ratio"] = statistics.median(x / y for x, y in zip(times[n], times["gr1x"]))
            decided = {n: next(iter(v)) for n, v in verdicts.items() if len(v) == 1 and next(iter(v)) in ("yes", "no")}
            if len(set(decided.values())) > 1:
                disagreements.append(spec)
            rows.append(row)
            cells = f"{os.path.relpath(spec):<50} {row['states'] or '-':>9} {row['edges'] or '-':>11} "
            cells += " ".join(f"{row.get(n + '_median_s') or float('nan'):>9.3f} {row.get(n + '_rss_kib', 0) / 1024:>9.1f}"
                              for n in names)
            cells += " " + " ".join(f"{row.get(n + '_ratio') or float('nan'):>11.2f}" for n in names[1:])
            cells += "  " + " ".join(f"{n}={row.get(n + '_verdict', '-')}" for n in names)
            if spec in disagreements:
                cells += "   <<< TOOLS DISAGREE"
            print(cells, flush=True)

    if a.csv:
        keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in ("spec", "family", "states", "edges"), k))
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(rows)
    for n in names[1:]:
        for family in sorted({r["family"] for r in rows}):
            faster = [r for r in sorted(rows, key=lambda r: r["states"] or 0)
                      if r["family"] == family and (r.get(f"{n}_ratio") or 2) < 1]
            if faster:
                print(f"crossover: {n} is faster than gr1x on {family} from {faster[0]['states']} states "
                      f"({os.path.relpath(faster[0]['spec'])})")
    if a.plot and not plot(rows, names, a.plot):
        print("cannot plot: install python3-matplotlib or gnuplot", file=sys.stderr)
    if disagreements:
        print("\nERROR: the tools disagree on: " + ", ".join(disagreements), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
