#!/usr/bin/env python3
"""Summary of a tools/soak.sh work folder (docs/soak.md); stdlib only.

Reads samples.csv (RSS of each piece's process over time), pieces.csv (exit codes) and every
piece_*/results.jsonl, prints the summary and writes summary.txt and summary.json into the folder.
Exit code: 0 RSS growth within the threshold and no crash; 1 a crash, an `error` episode, a piece
short of its plan, a descriptor leak or RSS growth beyond --max-growth; 2 bad input. It can be
rerun on a folder at any time, also while a soak runs, to look at it.
"""

import argparse
import csv
import json
import os
import sys

# Samples taken before a process has finished this share of its planned episodes (and at least
# WARMUP_MIN of them) are warm-up: the allocator's arenas, the first scenario loads and the map
# caches grow there, which is not a leak.
WARMUP_SHARE = 0.10
WARMUP_MIN = 100
# A slope is judged only over at least this many episodes after warm-up; below it the page-sized
# steps of RSS dominate the fit.
JUDGE_MIN_SPAN = 500
# Open descriptors of an eval parent: stdio, results.jsonl and one pipe per running episode; more
# than this above its first sample is a descriptor leak (it would end the campaign at the limit).
FD_SLACK = 16


def fail(message):
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def fit(points):
    """Least-squares slope of y over x, or None for fewer than 3 points or no spread in x."""
    if len(points) < 3:
        return None
    n = len(points)
    mx = sum(x for x, _ in points) / n
    my = sum(y for _, y in points) / n
    sxx = sum((x - mx) ** 2 for x, _ in points)
    if sxx == 0:
        return None
    return sum((x - mx) * (y - my) for x, y in points) / sxx


def pooled_slope(groups):
    """One slope for several processes, each with its own intercept (a fixed-effects fit): every
    piece starts a fresh process, so only the growth within a process is comparable."""
    sxy = sxx = 0.0
    for points in groups:
        if len(points) < 3:
            continue
        mx = sum(x for x, _ in points) / len(points)
        my = sum(y for _, y in points) / len(points)
        sxx += sum((x - mx) ** 2 for x, _ in points)
        sxy += sum((x - mx) * (y - my) for x, y in points)
    return sxy / sxx if sxx > 0 else None


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")


def results(path):
    """Episodes of one results.jsonl: complete lines only (a kill may cut the last one)."""
    episodes = []
    if not os.path.exists(path):
        return episodes
    with open(path, "rb") as f:
        data = f.read()
    for number, line in enumerate(data.split(b"\n")[:-1], start=1):
        try:
            episodes.append(json.loads(line))
        except ValueError:
            fail(f"{path}:{number}: line: expected an episode as JSON, got {line[:60]!r}")
    return episodes


def line_offsets(path):
    """Bytes of the first n lines of a results.jsonl, for every n (index n)."""
    offsets = [0]
    if os.path.exists(path):
        with open(path, "rb") as f:
            for line in f:
                if line.endswith(b"\n"):
                    offsets.append(offsets[-1] + len(line))
    return offsets


def kb(value):
    return "-" if value is None else f"{value / 1024:.1f} MB"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("work", help="the soak's work folder")
    parser.add_argument("--max-growth", type=float, default=8192.0,
                        help="kB per 1000 episodes of one process after warm-up (default 8192)")
    args = parser.parse_args()
    work = args.work
    try:
        with open(os.path.join(work, "plan.txt")) as f:
            planned_total, pieces, jobs = (int(v) for v in f.read().split())
    except (OSError, ValueError):
        fail(f"{work}/plan.txt:1: plan: expected 'episodes pieces jobs', got no readable plan")

    samples = read_csv(os.path.join(work, "samples.csv"))
    runs = read_csv(os.path.join(work, "pieces.csv"))
    binary = ""
    if os.path.exists(os.path.join(work, "binary.txt")):
        with open(os.path.join(work, "binary.txt")) as f:
            binary = f.read().strip()

    # Per process (a piece resumed after a stop has two): samples in episode order.
    by_pid = {}
    for row in samples:
        key = (int(row["piece"]), int(row["pid"]))
        by_pid.setdefault(key, []).append(row)

    # A process still running (the folder is looked at during a soak) has samples but no exit yet.
    ended = {(int(r["piece"]), int(r["pid"])) for r in runs}
    for (piece, pid), rows in by_pid.items():
        if (piece, pid) not in ended:
            runs.append({"piece": str(piece), "pid": str(pid), "exit_code": "0", "stopped": "0",
                         "signal": "", "running": True, "episodes": rows[-1]["episodes_piece"],
                         "start_unix": rows[0]["unix_time"], "end_unix": rows[-1]["unix_time"]})
    procs = []
    crashes = []
    for row in runs:
        piece, pid = int(row["piece"]), int(row["pid"])
        code, stopped = int(row["exit_code"]), row["stopped"] == "1"
        rows = by_pid.get((piece, pid), [])
        planned = (planned_total - piece + pieces - 1) // pieces  # tasks i with i mod P == piece
        first = int(rows[0]["episodes_piece"]) if rows else 0
        warm = max(WARMUP_MIN, WARMUP_SHARE * planned)
        # Once every planned episode is in, the parent sorts the results and writes summary.json
        # and report.md: a one-off peak, not growth per episode, so it stays out of the fit.
        running = [r for r in rows if int(r["episodes_piece"]) < planned]
        points = [(int(r["episodes_piece"]), int(r["rss_kb"])) for r in running
                  if int(r["episodes_piece"]) - first >= warm]
        before_report = max((int(r["hwm_kb"]) for r in running), default=None)
        span = points[-1][0] - points[0][0] if points else 0
        slope = fit(points)
        # RSS against the bytes of results kept: what the parent holds per byte of result, which
        # does not depend on how large the results of the scenarios a piece reached are.
        offsets = line_offsets(os.path.join(work, f"piece_{piece}", "results.jsonl"))
        per_byte = fit([(offsets[min(x, len(offsets) - 1)], y * 1024.0) for x, y in points])
        proc = {
            "piece": piece, "pid": pid, "exit_code": code, "signal": row["signal"] or None,
            "stopped_by_user": stopped, "running": bool(row.get("running")),
            "wall_time_s": float(row["end_unix"]) - float(row["start_unix"]),
            "episodes_at_end": int(row["episodes"]), "planned": planned, "samples": len(rows),
            "peak_rss_kb": max((int(r["hwm_kb"]) for r in rows), default=None),
            "final_rss_kb": int(rows[-1]["rss_kb"]) if rows else None,
            "first_rss_kb": int(rows[0]["rss_kb"]) if rows else None,
            "campaign_peak_rss_kb": before_report,
            "peak_child_rss_kb": max((int(r["child_rss_max_kb"]) for r in rows), default=None),
            "max_fds": max((int(r["fds"]) for r in rows), default=None),
            "first_fds": int(rows[0]["fds"]) if rows else None,
            "slope_kb_per_1000": None if slope is None else slope * 1000.0,
            "rss_bytes_per_result_byte": per_byte,
            "slope_span_episodes": span, "judged": slope is not None and span >= JUDGE_MIN_SPAN,
            "points": points,
        }
        procs.append(proc)
        if code != 0 and not stopped:
            crashes.append(f"piece {piece} (pid {pid}): exit code {code}"
                           + (f", signal {row['signal']}" if row["signal"] else ""))

    episodes = []
    short = []
    result_bytes = 0
    for piece in range(pieces):
        path = os.path.join(work, f"piece_{piece}", "results.jsonl")
        result_bytes += os.path.getsize(path) if os.path.exists(path) else 0
        got = results(os.path.join(work, f"piece_{piece}", "results.jsonl"))
        episodes += got
        planned = (planned_total - piece + pieces - 1) // pieces
        ran = [p for p in procs if p["piece"] == piece]
        if (ran and not ran[-1]["stopped_by_user"] and not ran[-1]["running"]
                and ran[-1]["exit_code"] == 0 and len(got) != planned):
            short.append(f"piece {piece}: {len(got)} of {planned} planned episodes")

    errors = [e for e in episodes if e.get("outcome") == "error"]
    child_crashes = [e for e in errors if str(e.get("error", "")).startswith("episode crashed")]
    outcomes = {}
    for e in episodes:
        per = outcomes.setdefault(e.get("system", "?"), {})
        per[e.get("outcome", "?")] = per.get(e.get("outcome", "?"), 0) + 1

    wall = sum(p["wall_time_s"] for p in procs)
    rate = len(episodes) / wall if wall > 0 else None
    # A piece runs its share in canonical order, scenario after scenario, so the rate of a stopped
    # piece is that of the scenarios it reached. The projection uses every (scenario, system)
    # cell's mean episode wall time instead: the soak suite gives every cell the same runs.
    cells = {}
    for e in episodes:
        t = (e.get("metrics") or {}).get("wall_time")
        if isinstance(t, (int, float)):
            cells.setdefault((e.get("scenario"), e.get("system")), []).append(t)
    cell_means = [sum(v) / len(v) for v in cells.values()]
    planned_cells = 0
    try:
        with open(os.path.join(work, "suite.yaml")) as f:
            planned_cells = 3 * sum(1 for line in f if "file:" in line)
    except OSError:
        pass
    busy = sum(sum(v) for v in cells.values())
    # Episode seconds per wall second: what the --jobs workers achieved under this machine's load.
    parallel = busy / wall if wall > 0 else None
    balanced = sum(cell_means) / len(cell_means) if cell_means else None
    projected = (100000 * balanced / parallel) if balanced and parallel else None
    # CPU seconds over episode wall seconds: below 1 when the machine's other load slowed the
    # episodes. With it, the projection for the same machine with nothing else running.
    cpu = sum(max(float(r.get("cpu_s") or 0) for r in rows) - float(rows[0].get("cpu_s") or 0)
              for rows in by_pid.values())
    cores = os.cpu_count() or 1
    cpu_share = cpu / busy if busy > 0 and cpu > 0 else None
    projected_idle = (100000 * balanced * cpu_share / cores) if balanced and cpu_share else None
    overall = pooled_slope([p["points"] for p in procs if p["judged"]])
    overall_any = pooled_slope([p["points"] for p in procs])
    growing = [p for p in procs if p["judged"] and p["slope_kb_per_1000"] > args.max_growth]
    judged = [p for p in procs if p["judged"]]
    leaking_fds = [p for p in procs if p["max_fds"] is not None
                   and p["max_fds"] > p["first_fds"] + 2 * jobs + FD_SLACK]
    line_bytes = result_bytes / len(episodes) if episodes else None
    stopped = any(p["stopped_by_user"] for p in procs)
    unfinished = [i for i in range(pieces) if not any(
        p["piece"] == i and p["exit_code"] == 0 and not p["running"] for p in procs)]

    verdict = []
    if crashes:
        verdict.append(f"{len(crashes)} piece(s) crashed")
    if errors:
        verdict.append(f"{len(errors)} episode(s) ended in error")
    if short:
        verdict.append(f"{len(short)} piece(s) short of their plan")
    if leaking_fds:
        verdict.append(f"open descriptors grew in {len(leaking_fds)} process(es)")
    if growing:
        verdict.append(f"RSS grew beyond {args.max_growth:g} kB per 1000 episodes in "
                       f"{len(growing)} process(es)")
    ok = not verdict

    lines = ["dmsnav soak summary", ""]

    def field(label, text):
        """One labelled line; further lines of text are indented under the first."""
        pad = " " * 19
        lines.append(f"{label:<19}" + text.replace("\n", "\n" + pad))

    field("work folder", os.path.abspath(work))
    field("binary", binary or "-")
    field("episodes", f"{len(episodes)} of {planned_total} planned"
          + (" (stopped before the end)" if stopped or unfinished else ""))
    field("pieces", f"{pieces} (dmsnav eval --shard I/{pieces} --jobs {jobs}); "
          f"{pieces - len(unfinished)} finished")
    field("wall time", f"{wall:.0f} s ({wall / 3600:.2f} h) in the pieces")
    field("rate", "-" if rate is None else
          f"{rate:.2f} episodes/s; {planned_total} episodes take "
          f"{planned_total / rate / 3600:.1f} h, 100000 take {100000 / rate / 3600:.1f} h")
    field("projection", "-" if projected is None else
          f"100000 episodes in {projected / 3600:.1f} h: mean episode {balanced:.2f} s over "
          f"{len(cell_means)} of {planned_cells} (scenario, system) cells,\n"
          f"{parallel:.2f} episodes running at a time on average")
    field("idle projection", "-" if projected_idle is None else
          f"100000 episodes in {projected_idle / 3600:.1f} h on {cores} idle cores "
          f"(the episodes got {cpu_share:.0%} of a core while they ran)")
    field("crashes", "\n".join([str(len(crashes))] + crashes))
    field("error episodes", "\n".join(
        [f"{len(errors)} ({len(child_crashes)} of them a crashed episode process)"]
        + [f"{e.get('scenario')} {e.get('system')} seed {e.get('seed')}: {e.get('error', '')}"
           for e in errors[:20]]))
    field("outcomes", "\n".join(
        f"{system}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
        for system, counts in sorted(outcomes.items())))
    lines += ["", "RSS of each dmsnav eval process (the campaign parent; episodes run in forked",
              "children). first, peak (VmHWM), final: the first, largest and last sample;",
              "campaign: the peak before the last episode (then the parent sorts the results and",
              "writes the reports); slope: kB per 1000 episodes after warm-up",
              f"{'piece':>5} {'pid':>8} {'episodes':>8} {'wall s':>7} {'first':>8} {'peak':>8} "
              f"{'final':>8} {'campaign':>8} {'slope':>13} {'span':>6} {'child pk':>8} "
              f"{'fds':>6} exit"]
    for p in procs:
        slope = "-" if p["slope_kb_per_1000"] is None else f"{p['slope_kb_per_1000']:.1f}"
        if p["slope_kb_per_1000"] is not None and not p["judged"]:
            slope += " (short)"
        exit_text = ("running" if p["running"] else "stopped" if p["stopped_by_user"]
                     else str(p["exit_code"]))
        fds = f"{p['first_fds']}-{p['max_fds']}"
        lines.append(
            f"{p['piece']:>5} {p['pid']:>8} {p['episodes_at_end']:>8} {p['wall_time_s']:>7.0f} "
            f"{kb(p['first_rss_kb']):>8} {kb(p['peak_rss_kb']):>8} {kb(p['final_rss_kb']):>8} "
            f"{kb(p['campaign_peak_rss_kb']):>8} {slope:>13} {p['slope_span_episodes']:>6} "
            f"{kb(p['peak_child_rss_kb']):>8} {fds:>6} {exit_text}")
    peak = max((p["peak_rss_kb"] for p in procs if p["peak_rss_kb"] is not None), default=None)
    final = procs[-1]["final_rss_kb"] if procs else None
    ratios = [p["rss_bytes_per_result_byte"] for p in procs
              if p["judged"] and p["rss_bytes_per_result_byte"] is not None]
    lines.append("")
    field("overall", f"peak {kb(peak)}, final {kb(final)} (the last sample of the last process)")
    if overall is not None:
        field("RSS slope", f"{overall * 1000:.1f} kB per 1000 episodes (a pooled within-process "
              f"fit over {len(judged)} process(es),\nafter warm-up)")
    else:
        field("RSS slope", f"not judged: no process ran {JUDGE_MIN_SPAN} episodes past warm-up"
              + ("" if overall_any is None else
                 f"\n(unjudged fit: {overall_any * 1000:.1f} kB per 1000 episodes)"))
    if ratios:
        field("RSS per result", ", ".join(f"{r:.2f}" for r in ratios)
              + " bytes of RSS per byte of results.jsonl, per judged process")
    field("threshold", f"{args.max_growth:g} kB per 1000 episodes per process")
    field("kept by design", "-" if line_bytes is None else
          f"{line_bytes:.0f} bytes of results.jsonl per episode "
          f"({line_bytes * 1000 / 1024:.0f} kB per 1000): the parent keeps\n"
          "every result in memory for summary.json, so growth of about twice this is expected")
    lines.append("")
    field("verdict", "PASS: RSS growth within the threshold, no crash, no error" if ok else
          "FAIL: " + "; ".join(verdict))
    if short:
        lines += [f"                   {s}" for s in short]
    text = "\n".join(lines) + "\n"
    print(text, end="")
    with open(os.path.join(work, "summary.txt"), "w") as f:
        f.write(text)
    for p in procs:
        del p["points"]
    with open(os.path.join(work, "summary.json"), "w") as f:
        json.dump({
            "episodes": len(episodes), "planned": planned_total, "pieces": pieces, "jobs": jobs,
            "wall_time_s": wall, "episodes_per_s": rate, "projected_100000_s": projected,
            "projected_100000_idle_s": projected_idle, "cells_seen": len(cell_means),
            "crashes": crashes, "error_episodes": len(errors),
            "crashed_episode_processes": len(child_crashes),
            "errors": [{k: e.get(k) for k in ("scenario", "system", "seed", "error")}
                       for e in errors],
            "outcomes": outcomes, "results_bytes_per_episode": line_bytes, "short_pieces": short,
            "processes": procs, "peak_rss_kb": peak, "final_rss_kb": final,
            "slope_kb_per_1000_episodes": None if overall is None else overall * 1000,
            "max_growth_kb_per_1000_episodes": args.max_growth, "pass": ok}, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
