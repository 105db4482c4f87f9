#!/usr/bin/python3
"""Regenerate the figures of the planner tables (README.md "Results",
"Teams" and max-coverage's coverage, docs/planners.md's tables of them) in
one command.

For each scenario data/S.json (or those named by --only) and each team size
K in --uavs, it runs, one command at a time (the times are wall clock and
must be taken on an idle machine):

  1. ./build/clm plan data/S.json --planner least-speed --jobs J [--uavs K]
         -o OUT/S.K.plan.json                                      (timed)
  2. reads the plan file's `complete_at` (exact, fractions.Fraction), or,
     when it is missing, the plan's `search.fallback`;
  3. ./build/clm verify data/S.json --plan OUT/S.K.plan.json --v-uav V
         [--uavs K] --json
     with V = complete_at exactly as the plan file writes it: checks that
     temporal.status is "complete" and, for K > 1, reads
     plan.min_separation;
  3b. with --min-speed, for K = 1 only:
     ./build/clm min-speed data/S.json --plan OUT/S.1.plan.json --tol 0.05 --json
     whose complete.hi is the figure of README's "Results" table and of the
     K = 1 column of the team tables (complete_at, the planner's own bracket,
     can differ from it by up to 0.05 m/s: straight 19.850 against 19.844);
     the K = 1 column and the ratios K / K = 1 then use it;
  4. with --min-uavs V1,V2,...: ./build/clm min-uavs data/S.json --v-uav V
         --max 6 --json, per scenario and speed.

With --max-coverage V1,V2,... it also fills the coverage table of README
and docs/planners.md, per scenario and speed V:

  5. ./build/clm plan data/S.json --planner max-coverage --v-uav V --jobs J
         -o OUT/S.mc.V.plan.json                                   (timed)
     and reads the plan file's `coverage.percent`, the enclosure it certified;
  6. ./build/clm verify data/S.json --plan OUT/S.mc.V.plan.json --v-uav V
         --json, the same figure recomputed from the plan alone
         (the table shows step 5's, and a note where the two are disjoint);
  7. ./build/clm verify data/S.json --planner clm-certified --v-uav V
         --json, clm-certified's coverage beside it.

It prints a markdown table on stdout (complete_at rounded up to 3 decimals,
ceil(x * 1000) / 1000 as the README does; plan wall time; least separation
for K > 1, the lower end of its enclosure rounded to 0.1 m) and writes
OUT/tables.json with the exact figures, the commands, exit codes and times.
A command that exits non-zero is recorded with the first line of its stderr
and the run goes on. Python 3, standard library only.
"""

import argparse
import datetime
import json
import math
import os
import resource
import shlex
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class RawNumber(str):
    """A JSON non-integer number kept as its source text (nothing is lost to doubles)."""


def load_json_exact(text):
    return json.loads(text, parse_float=RawNumber)


def to_fraction(value):
    """Fraction of a rational string "a/b", a decimal string or a JSON number."""
    if value is None:
        return None
    return Fraction(str(value).strip())


def ceil_3(x):
    """ceil(x * 1000) / 1000 as a decimal string with 3 decimals (x >= 0)."""
    n = math.ceil(x * 1000)
    sign = "-" if n < 0 else ""
    n = abs(n)
    return "%s%d.%03d" % (sign, n // 1000, n % 1000)


def floor_3(x):
    """floor(x * 1000) / 1000, 3 decimals (x >= 0): a lower bound printed is
    never above the certified one."""
    n = math.floor(x * 1000)
    return "%d.%03d" % (n // 1000, n % 1000)


def round_1(x):
    """x rounded to the nearest multiple of 1/10 (half up), 1 decimal (x >= 0).
    (The enclosures' lower ends sit 1e-17 below round figures: 199.99999999999999999
    is the tables' 200.0.)"""
    n = math.floor(x * 10 + Fraction(1, 2))
    return "%d.%d" % (n // 10, n % 10)


def round_3(x):
    """x rounded to the nearest multiple of 1/1000 (half up), 3 decimals."""
    n = math.floor(x * 1000 + Fraction(1, 2))
    return "%d.%03d" % (n // 1000, n % 1000)


def bracket(value):
    """{"lo", "hi"} of a JSON enclosure as exact text, or None."""
    return {"lo": str(value["lo"]), "hi": str(value.get("hi"))} if isinstance(value, dict) else None


def first_line(text):
    for line in text.splitlines():
        if line.strip():
            return line.strip()
    return ""


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def run(cmd, timeout=None):
    """Runs cmd in the repository folder; returns a record with its times."""
    load = os.getloadavg()[0]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    rec = {"command": shlex.join(cmd), "load_before": round(load, 2)}
    try:
        p = subprocess.run(cmd, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, timeout=timeout)
        rc, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc = None
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        err = "timed out after %s s" % timeout
    except OSError as e:
        rc, out, err = None, "", "cannot run: %s" % e
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    rec["exit"] = rc
    rec["wall_s"] = round(wall, 3)
    # CPU of the command and the worker processes it waited for.
    rec["cpu_s"] = round((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), 3)
    if rc != 0:
        rec["error"] = first_line(err) or "exit status %s, nothing on stderr" % rc
    return rec, out, err


def plan_and_verify(args, scenario, k, out_dir):
    scen_path = os.path.join("data", scenario + ".json")
    plan_path = os.path.join(out_dir, "%s.%d.plan.json" % (scenario, k))
    uavs = ["--uavs", str(k)] if k > 1 else []
    cell = {"scenario": scenario, "uavs": k, "plan_file": plan_path}

    cmd = [args.clm, "plan", scen_path, "--planner", "least-speed", "--jobs", str(args.jobs)] + uavs + ["-o", plan_path]
    log("[%s K=%d] %s" % (scenario, k, shlex.join(cmd)))
    rec, _, _ = run(cmd, args.timeout)
    cell["plan"] = rec
    log("[%s K=%d]   plan: exit %s, %.1f s wall" % (scenario, k, rec["exit"], rec["wall_s"]))
    if rec["exit"] != 0:
        return cell
    try:
        with open(plan_path, encoding="utf-8") as fh:
            plan = load_json_exact(fh.read())
    except (OSError, ValueError) as e:
        cell["plan"]["error"] = "cannot read the plan file: %s" % e
        return cell

    search = plan.get("search") if isinstance(plan.get("search"), dict) else {}
    cell["search"] = {key: str(val) for key, val in search.items()}
    if "uavs" in plan and isinstance(plan["uavs"], list):
        cell["plan_uavs"] = len(plan["uavs"])
    raw = plan.get("complete_at")
    if raw is None:
        cell["complete_at"] = None
        cell["fallback"] = search.get("fallback") or "the plan file has no complete_at and no search.fallback"
        log("[%s K=%d]   no complete_at: %s" % (scenario, k, cell["fallback"]))
        return cell
    v_text = str(raw)
    v = to_fraction(v_text)
    cell["complete_at"] = v_text
    cell["complete_at_fraction"] = "%d/%d" % (v.numerator, v.denominator)
    cell["complete_at_ceil3"] = ceil_3(v)
    if k == 1 and args.min_speed:
        cell["min_speed"] = min_speed(args, scenario, plan_path)

    cmd = [args.clm, "verify", scen_path, "--plan", plan_path, "--v-uav", v_text] + uavs + ["--json"]
    log("[%s K=%d] %s" % (scenario, k, shlex.join(cmd)))
    rec, out, _ = run(cmd, args.timeout)
    cell["verify"] = rec
    if rec["exit"] != 0:
        cell["verified"] = False
        return cell
    try:
        report = load_json_exact(out)
    except ValueError as e:
        rec["error"] = "verify --json printed no JSON: %s" % e
        cell["verified"] = False
        return cell
    temporal = report.get("temporal") or {}
    spatial = report.get("spatial") or {}
    rec["temporal_status"] = str(temporal.get("status"))
    rec["timely"] = temporal.get("timely") if isinstance(temporal.get("timely"), bool) else str(temporal.get("timely"))
    rec["gap_free"] = spatial.get("gap_free") if isinstance(spatial.get("gap_free"), bool) else str(spatial.get("gap_free"))
    rec["coverage_percent"] = bracket(temporal.get("coverage_percent"))
    rep_plan = report.get("plan") or {}
    rec["plan_length"] = bracket(rep_plan.get("length"))
    cell["verified"] = temporal.get("status") == "complete"
    log("[%s K=%d]   verify at %s: %s (%.1f s)" % (scenario, k, v_text, rec["temporal_status"], rec["wall_s"]))
    if k > 1:
        sep = rep_plan.get("min_separation")
        if isinstance(sep, dict) and sep.get("lo") is not None:
            cell["min_separation"] = bracket(sep)
            cell["min_separation_round1"] = round_1(to_fraction(sep["lo"]))
        else:
            cell["min_separation"] = None
    return cell


def run_report(args, tag, scenario, command, *rest):
    """`clm COMMAND data/S.json REST... --json`, logged and timed: its run
    record and its JSON report (None when it failed or printed no JSON,
    the record then saying why)."""
    cmd = [args.clm, command, os.path.join("data", scenario + ".json")] + list(rest) + ["--json"]
    log("[%s] %s" % (tag, shlex.join(cmd)))
    rec, out, _ = run(cmd, args.timeout)
    if rec["exit"] != 0:
        return rec, None
    try:
        return rec, load_json_exact(out)
    except ValueError as e:
        rec["error"] = "%s --json printed no JSON: %s" % (command, e)
        return rec, None


def min_speed(args, scenario, plan_path):
    rec, rep = run_report(args, scenario + " K=1", scenario, "min-speed", "--plan", plan_path, "--tol", args.min_speed_tol)
    if rep is None:
        return rec
    for key in ("complete", "timely", "any_plan_lower_bound", "ratio_to_lower_bound"):
        rec[key] = bracket(rep.get(key))
    rec["reason"] = rep.get("reason")
    if rec["complete"]:
        rec["complete_hi_ceil3"] = ceil_3(to_fraction(rec["complete"]["hi"]))
    log("[%s K=1]   min-speed: complete %s (%.1f s)" % (scenario, rec["complete"], rec["wall_s"]))
    return rec


def baseline(args, scenario, planner):
    """`clm min-speed data/S.json --planner P`: README's `clm` and
    `clm-certified` columns."""
    rec, rep = run_report(args, scenario, scenario, "min-speed", "--planner", planner, "--tol", args.min_speed_tol)
    res = {"scenario": scenario, "planner": planner, "run": rec}
    if rep is not None:
        for key in ("complete", "timely"):
            res[key] = bracket(rep.get(key))
    return res


def baseline_text(res, notes):
    if res is None:
        return "-"
    if res["run"]["exit"] != 0 or "error" in res["run"]:
        notes.append("%s %s: min-speed failed: %s" % (res["scenario"], res["planner"], res["run"].get("error")))
        return "error [%d]" % len(notes)
    if res.get("complete"):
        return ceil_3(to_fraction(res["complete"]["hi"]))
    timely = res.get("timely")
    return "none (gaps)" + ("; timely " + ceil_3(to_fraction(timely["hi"])) if timely else "")


def figure(cell):
    """The exact figure of a cell: min-speed's complete.hi for K = 1 when it
    ran and bracketed, else complete_at; None when there is none."""
    if cell is None:
        return None
    ms = cell.get("min_speed")
    if ms is not None:
        comp = ms.get("complete")
        return to_fraction(comp["hi"]) if ms.get("exit") == 0 and comp else None
    return to_fraction(cell["complete_at"]) if cell.get("complete_at") is not None else None


def min_uavs(args, scenario, v):
    rec, rep = run_report(args, scenario, scenario, "min-uavs", "--v-uav", v, "--max", str(args.max_uavs))
    res = {"scenario": scenario, "v_uav": v, "run": rec}
    if rep is not None:
        res["complete"] = rep.get("complete")
        res["uavs"] = int(str(rep.get("uavs"))) if rep.get("uavs") is not None else None
        res["planner"] = rep.get("planner")
        res["min_separation"] = bracket(rep.get("min_separation"))
        res["tried"] = rep.get("tried")
    log("[%s]   min-uavs at %s: %s (%.1f s)" % (scenario, v, res.get("uavs", rec.get("error")), rec["wall_s"]))
    return res


def verify_coverage(args, scenario, v, *source):
    """`clm verify data/S.json SOURCE... --v-uav V --json`: its run record with
    the temporal status and coverage enclosure."""
    rec, rep = run_report(args, scenario, scenario, "verify", *source, "--v-uav", v)
    if rep is not None:
        temporal = rep.get("temporal") or {}
        rec["temporal_status"] = str(temporal.get("status"))
        rec["coverage_percent"] = bracket(temporal.get("coverage_percent"))
    return rec


def max_coverage(args, scenario, v, out_dir):
    """max-coverage's plan at v, its certified coverage, the same recomputed
    by `clm verify`, and clm-certified's coverage at v."""
    scen_path = os.path.join("data", scenario + ".json")
    plan_path = os.path.join(out_dir, "%s.mc.%s.plan.json" % (scenario, v))
    res = {"scenario": scenario, "v_uav": v, "plan_file": plan_path}
    cmd = [args.clm, "plan", scen_path, "--planner", "max-coverage", "--v-uav", v, "--jobs", str(args.jobs), "-o", plan_path]
    log("[%s] %s" % (scenario, shlex.join(cmd)))
    rec, _, _ = run(cmd, args.timeout)
    res["plan"] = rec
    log("[%s]   max-coverage at %s: exit %s, %.1f s wall" % (scenario, v, rec["exit"], rec["wall_s"]))
    if rec["exit"] == 0:
        try:
            with open(plan_path, encoding="utf-8") as fh:
                plan = load_json_exact(fh.read())
            res["coverage"] = bracket((plan.get("coverage") or {}).get("percent"))
            search = plan.get("search") if isinstance(plan.get("search"), dict) else {}
            res["search"] = {key: str(val) for key, val in search.items()}
        except (OSError, ValueError) as e:
            rec["error"] = "cannot read the plan file: %s" % e
        res["verify"] = verify_coverage(args, scenario, v, "--plan", plan_path)
    res["clm_certified"] = verify_coverage(args, scenario, v, "--planner", "clm-certified")
    return res


def percent_text(enclosure):
    """An enclosure of a percentage rounded outward to 2 decimals, "100"
    when it is exactly 100."""
    lo, hi = to_fraction(enclosure["lo"]), to_fraction(enclosure["hi"])
    if lo == 100:
        return "100"
    low = "%d.%02d" % divmod(math.floor(lo * 100), 100)
    n = math.ceil(hi * 100)
    return "%s-%d.%02d" % (low, n // 100, n % 100)


def disjoint(a, b):
    return to_fraction(a["hi"]) < to_fraction(b["lo"]) or to_fraction(b["hi"]) < to_fraction(a["lo"])


def coverage_markdown(result):
    speeds = result["max_coverage_speeds"]
    head = ["scenario"]
    for v in speeds:
        head += ["clm-certified %s" % v, "max-coverage %s" % v]
    head.append("max-coverage planning time at %s" % " / ".join(speeds))
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    notes = []
    for s in result["scenarios"]:
        row, times = [s], []
        for v in speeds:
            m = next((m for m in result["max_coverage"] if m["scenario"] == s and m["v_uav"] == v), None)
            if m is None:
                row += ["-", "-"]
                times.append("-")
                continue
            base = m["clm_certified"]
            if base.get("coverage_percent"):
                row.append(percent_text(base["coverage_percent"]))
            else:
                notes.append("%s clm-certified at %s: %s" % (s, v, base.get("error") or "no coverage enclosure"))
                row.append("error [%d]" % len(notes))
            rec = m["plan"]
            if rec["exit"] != 0 or "error" in rec or not m.get("coverage"):
                notes.append("%s max-coverage at %s: %s" % (s, v, rec.get("error") or "no coverage in the plan file"))
                row.append("error [%d]" % len(notes))
            else:
                text = "**%s**" % percent_text(m["coverage"])
                check = (m.get("verify") or {}).get("coverage_percent")
                if not check or disjoint(check, m["coverage"]):
                    notes.append("%s max-coverage at %s: `clm verify` gives %s" % (
                        s, v, percent_text(check) if check else (m.get("verify") or {}).get("error")))
                    text += " [%d]" % len(notes)
                row.append(text)
            wall = rec["wall_s"]
            times.append("%.1f" % wall if wall < 1 else "%.0f" % wall)
        row.append(" / ".join(times) + " s")
        lines.append("| " + " | ".join(row) + " |")
    out = "\n".join(lines) + "\n"
    out += ("\nCoverage percent, enclosures rounded outward to 2 decimals: max-coverage's from its plan file's"
            " `coverage.percent` (`clm plan --planner max-coverage --v-uav V`), clm-certified's from `clm verify"
            " --planner clm-certified --v-uav V` (its default --tol 0.001); planning time is the wall clock of `clm plan`.\n")
    if notes:
        out += "\n" + "\n".join("[%d] %s" % (i + 1, n) for i, n in enumerate(notes)) + "\n"
    return out


def cell_text(cell, notes):
    if cell is None:
        return "-"
    if cell["plan"]["exit"] != 0 or "error" in cell["plan"]:
        notes.append("%s K = %d: plan failed: %s" % (cell["scenario"], cell["uavs"], cell["plan"].get("error")))
        return "error [%d]" % len(notes)
    wall = "%.0f s" % cell["plan"]["wall_s"]
    if cell.get("complete_at") is None:
        notes.append("%s K = %d: no complete_at: %s" % (cell["scenario"], cell["uavs"], cell.get("fallback")))
        return "none [%d] (%s)" % (len(notes), wall)
    text = cell["complete_at_ceil3"]
    ms = cell.get("min_speed")
    if ms is not None:
        if ms.get("exit") != 0 or "error" in ms or not ms.get("complete"):
            notes.append("%s K = 1: min-speed gave no bracket: %s" % (
                cell["scenario"], ms.get("error") or ms.get("reason")))
            text = "none [%d]; complete_at %s" % (len(notes), text)
        else:
            text = ms["complete_hi_ceil3"]
    if not cell.get("verified"):
        ver = cell.get("verify", {})
        why = ver.get("error") or "temporal.status %s" % ver.get("temporal_status")
        notes.append("%s K = %d: not verified complete at %s: %s" % (cell["scenario"], cell["uavs"], cell["complete_at"], why))
        text += " (unverified [%d])" % len(notes)
    return "%s (%s)" % (text, wall)


def markdown(result):
    ks = result["uavs"]
    speeds = result["min_uavs_speeds"]
    multi = [k for k in ks if k > 1]
    baselines = result.get("baselines", [])
    planners = sorted({b["planner"] for b in baselines}, key=["clm", "clm-certified"].index)
    head = ["scenario"] + planners + ["K = %d (plan wall)" % k for k in ks]
    with_bound = 1 in ks and any(c.get("min_speed") for c in result["runs"])
    if 1 in ks:
        head += ["K = %d / K = 1" % k for k in multi]
        if with_bound:
            head.append("any-plan bound")
    if multi:
        head.append("min separation K = %s (m)" % " / ".join(str(k) for k in multi))
    head += ["min-uavs at %s m/s" % v for v in speeds]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    notes = []
    for s in result["scenarios"]:
        cells = {c["uavs"]: c for c in result["runs"] if c["scenario"] == s}
        row = [s] + [baseline_text(next((b for b in baselines if b["scenario"] == s and b["planner"] == p), None), notes)
                     for p in planners]
        row += [cell_text(cells.get(k), notes) for k in ks]
        if 1 in ks:
            base = figure(cells.get(1))
            for k in multi:
                top = figure(cells.get(k))
                row.append(round_3(top / base) if base and top else "-")
            if with_bound:
                ms = cells.get(1, {}).get("min_speed") or {}
                bound = ms.get("any_plan_lower_bound")
                row.append(floor_3(to_fraction(bound["lo"])) if bound else "-")
        if multi:
            seps = []
            for k in multi:
                c = cells.get(k, {})
                seps.append(c.get("min_separation_round1") or "-")
            row.append(" / ".join(seps))
        for v in speeds:
            m = next((m for m in result["min_uavs"] if m["scenario"] == s and m["v_uav"] == v), None)
            if m is None:
                row.append("-")
            elif m["run"]["exit"] != 0 or "error" in m["run"]:
                notes.append("%s min-uavs at %s: %s" % (s, v, m["run"].get("error")))
                row.append("error [%d]" % len(notes))
            elif m.get("complete"):
                row.append("%s (%s, %.0f s)" % (m["uavs"], m["planner"], m["run"]["wall_s"]))
            else:
                row.append("> %s (%.0f s)" % (m["uavs"], m["run"]["wall_s"]))
        lines.append("| " + " | ".join(row) + " |")
    out = "\n".join(lines) + "\n"
    out += ("\nK = k: least-speed's `complete_at` (m/s), rounded up to 3 decimals, and the wall time of `clm plan`;"
            " min separation: lower end of `plan.min_separation` from `clm verify --json`, rounded to 0.1 m.\n")
    if with_bound:
        out += ("K = 1 with --min-speed: upper end of `clm min-speed --plan ... --tol %s` (rounded up), as README's"
                " \"Results\"; any-plan bound: its `any_plan_lower_bound`, lower end, rounded down to 3 decimals.\n"
                % result["min_speed_tol"])
    elif 1 in ks:
        out += ("K = 1 is the planner's `complete_at`; README's K = 1 figures are `clm min-speed --tol 0.05` on that"
                " plan (pass --min-speed).\n")
    if planners:
        out += ("%s: upper end of `clm min-speed data/S.json --planner P --tol %s` (rounded up); \"none (gaps)\": the plan"
                " is never complete, with the upper end of its least timely speed.\n" % (", ".join(planners), args_tol(result)))
    if notes:
        out += "\n" + "\n".join("[%d] %s" % (i + 1, n) for i, n in enumerate(notes)) + "\n"
    return out


def args_tol(result):
    return result.get("baseline_tol") or "0.05"


def main():
    ap = argparse.ArgumentParser(
        description="Regenerate the least-speed planner tables (README.md, docs/planners.md): "
                    "plan, verify and optionally min-uavs on each scenario, one run at a time.")
    ap.add_argument("--only", metavar="S1,S2,...", help="scenarios (names of data/*.json without .json); default all")
    ap.add_argument("--uavs", metavar="K1,K2,...", default="1,2,3,4", help="team sizes (default 1,2,3,4; \"\" for none, with --max-coverage)")
    ap.add_argument("--min-uavs", metavar="V1,V2,...", help="also run `clm min-uavs --v-uav V --max 6` per scenario at each V (the tables use 12,8)")
    ap.add_argument("--max-coverage", metavar="V1,V2,...",
                    help="also plan max-coverage at each V and verify it and clm-certified there (the coverage table uses 15,20,25)")
    ap.add_argument("--min-speed", action="store_true",
                    help="for K = 1 also run `clm min-speed --plan P --tol 0.05`, the figure README's tables use for one UAV")
    ap.add_argument("--baselines", action="store_true",
                    help="also bracket the clm and clm-certified plans (`clm min-speed --planner P`), README's first columns")
    ap.add_argument("--min-speed-tol", default="0.05", help="--tol of min-speed (default 0.05)")
    ap.add_argument("--max-uavs", type=int, default=6, help="--max of min-uavs (default 6)")
    ap.add_argument("--out", metavar="DIR", help="output folder for the plan files and tables.json (default: a fresh folder under /tmp)")
    ap.add_argument("--clm", default="./build/clm", help="the clm binary, relative to the repository (default ./build/clm)")
    ap.add_argument("--jobs", type=int, default=2, help="--jobs of clm plan (default 2)")
    ap.add_argument("--timeout", type=float, default=None, help="seconds after which a command is stopped and recorded as failed (default none)")
    args = ap.parse_args()

    try:
        ks = [int(x) for x in args.uavs.split(",") if x.strip()]
    except ValueError:
        ap.error("--uavs: a comma-separated list of integers")
    if any(k < 1 for k in ks):
        ap.error("--uavs: team sizes must be >= 1")
    if not ks and not args.max_coverage:
        ap.error("--uavs: no team size (an empty list needs --max-coverage)")
    all_scenarios = sorted(f[:-5] for f in os.listdir(os.path.join(REPO, "data")) if f.endswith(".json"))
    if args.only:
        scenarios = [s.strip() for s in args.only.split(",") if s.strip()]
        missing = [s for s in scenarios if s not in all_scenarios]
        if missing:
            ap.error("--only: unknown scenario(s) %s (have: %s)" % (", ".join(missing), ", ".join(all_scenarios)))
    else:
        scenarios = all_scenarios
    def speed_list(flag, text):
        out = [v.strip() for v in text.split(",") if v.strip()] if text else []
        for v in out:
            try:
                if to_fraction(v) <= 0:
                    raise ValueError
            except (ValueError, ZeroDivisionError):
                ap.error("%s: %r is not a positive number" % (flag, v))
        return out

    speeds = speed_list("--min-uavs", args.min_uavs)
    coverage_speeds = speed_list("--max-coverage", args.max_coverage)
    clm_path = os.path.join(REPO, args.clm)
    if not os.access(clm_path, os.X_OK):
        ap.error("%s is not an executable (build first)" % clm_path)

    if args.out:
        out_dir = os.path.abspath(args.out)
        os.makedirs(out_dir, exist_ok=True)
    else:
        out_dir = tempfile.mkdtemp(prefix="clm-tables-", dir="/tmp")
    log("output folder: %s" % out_dir)

    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, text=True).stdout.strip() or None
        dirty = bool(subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO,
                                    stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout.strip())
    except OSError:
        commit, dirty = None, None
    result = {
        "generated": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "commit": commit, "tracked_changes": dirty, "clm": args.clm, "jobs": args.jobs,
        "cpus": os.cpu_count(), "scenarios": scenarios, "uavs": ks, "min_uavs_speeds": speeds,
        "min_speed_tol": args.min_speed_tol if args.min_speed else None,
        "max_coverage_speeds": coverage_speeds,
        "runs": [], "min_uavs": [], "baselines": [], "max_coverage": [],
        "baseline_tol": args.min_speed_tol if args.baselines else None,
    }
    json_path = os.path.join(out_dir, "tables.json")

    def save():
        with open(json_path + ".tmp", "w", encoding="utf-8") as fh:
            json.dump(result, fh, indent=1)
            fh.write("\n")
        os.replace(json_path + ".tmp", json_path)

    t0 = time.monotonic()
    for s in scenarios:
        if args.baselines:
            for p in ("clm", "clm-certified"):
                result["baselines"].append(baseline(args, s, p))
                save()
        for k in ks:
            result["runs"].append(plan_and_verify(args, s, k, out_dir))
            save()
        for v in speeds:
            result["min_uavs"].append(min_uavs(args, s, v))
            save()
        for v in coverage_speeds:
            result["max_coverage"].append(max_coverage(args, s, v, out_dir))
            save()
    result["total_wall_s"] = round(time.monotonic() - t0, 1)
    save()
    log("tables.json: %s (%.0f s in all)" % (json_path, result["total_wall_s"]))
    if ks:
        sys.stdout.write(markdown(result))
    if coverage_speeds:
        sys.stdout.write(("\n" if ks else "") + coverage_markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
