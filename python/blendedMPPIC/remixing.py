"""Issue 38's rule for choosing a mechanism of re-mixing with bubbling
(doc/findings.md, 'Re-mixing with bubbling: the rule'), evaluated on the
runs of validation/remixing/Allvalidate:

    python3 -m blendedMPPIC.remixing RUNDIR RECORDS CANDIDATES DEMDIR BENCHMARK OUT.md

RUNDIR/<candidate>/ holds its runs (c1-U<U>, c2-U<U>, c3-U<U>, c4-*,
c5-*), CANDIDATES the list (NAME|EDITS|what), DEMDIR scene 1's CFD-DEM
folder (data/dem-U<U>, window), BENCHMARK the benchmark's results.dat.
RECORDS/<candidate>/<run>/ keeps, in git, what the rule reads of each run
that ended or stopped (its segregation and layer tables, and run.json:
whether it ended, and why not): the table is remade from these where the
run folder is gone (another machine), and refreshed from a run folder that
is there.  Each criterion is pass, fail, or not run (a run missing); a run
that did not end fails its criterion.  The pick: of the candidates that pass 2-7,
the least criterion 1, once every candidate that has failed none of 2-7 has
all its runs; none, if each fails one of 2-7 (decided even while runs are
missing)."""
import json
import os
import sys

import numpy as np

from blendedMPPIC import segregationData as s
from blendedMPPIC.compareRuns import profileRms, summarise

C1_U = ("1.1", "1.25", "1.4", "1.8")
C2_U = ("1.5", "1.8", "2.0", "2.3", "2.6", "3.0")
C3_U = ("0.15", "0.25", "0.4")
C5 = (("glassIron", 3.0), ("Goldschmidt", 2.0))
C5_VARIANTS = ("cells2", "pppHalf", "pppTwice")


class Missing(Exception):
    pass


def stopped(case):
    """The run stopped before its end: segregationData.failure, or
    watchRun's DIVERGED line in its log (a run without them that has not
    ended is still running, or was cut off, and counts as missing)."""
    if s.failure(case):
        return True
    log = s.solver_log(case)
    return os.path.isfile(log) and "DIVERGED" in open(log, errors="replace").read()


RUNDIR, RECORDS = "run", "data"
TABLES = ("segregation.dat", "layers.dat")


def keep(case, rec):
    """Write the record of a run that ended or stopped: its tables (the
    rows of all its start times, joined) and run.json; returns run.json's
    state."""
    ended = s.ended(case)
    state = dict(ended=ended, why="" if ended else s.fatalMessage(case))
    os.makedirs(rec, exist_ok=True)
    for name in TABLES:
        path = os.path.join(rec, name)
        try:
            rows = s.read_table(case, name)
        except SystemExit:
            # stopped before its first row
            if os.path.exists(path):
                os.remove(path)
            continue
        with open(path, "w") as f:
            f.write("# %s of %s (python/blendedMPPIC/remixing.py keep)\n"
                    % (name, os.path.relpath(case, RUNDIR)))
            np.savetxt(f, rows, fmt="%.10g")
    with open(os.path.join(rec, "run.json"), "w") as f:
        json.dump(state, f, indent=1)
        f.write("\n")
    return state


def source(case):
    """(folder, ended, why) of a run: the run folder when it is there, its
    record refreshed; else its record; Missing when neither has ended or
    stopped."""
    rec = os.path.join(RECORDS, os.path.relpath(case, RUNDIR))
    if os.path.isdir(case) and (s.ended(case) or stopped(case)):
        state = keep(case, rec)
        return case, state["ended"], state["why"]
    state = os.path.join(rec, "run.json")
    if os.path.isfile(state):
        with open(state) as f:
            r = json.load(f)
        return rec, r["ended"], r["why"]
    raise Missing(case + (", not finished" if os.path.isdir(case) else ""))


def run(case, t0, t1=float("inf")):
    """summarise() of a run that ended; a summary with 'ended' False if it
    stopped on an error; Missing if it is not there or not finished."""
    folder, ended, why = source(case)
    if why:
        # stopped at start-up: nothing to summarise
        return dict(ended=False, why=why)
    try:
        r = summarise(os.path.basename(case), folder, t0, t1)
    except (Exception, SystemExit):
        raise Missing(case)
    r["ended"] = ended
    return r


def verdict(ok):
    return {True: "pass", False: "**fail**", None: "not run"}[ok]


def criterion1(d, dem):
    rms, M = [], []
    for U in C1_U:
        ref = os.path.join(dem, "data", "dem-U%s" % U)
        if not os.path.isdir(ref):
            raise Missing(ref)
        r = run(os.path.join(d, "c1-U%s" % U), 2.0, 5.0)
        if not r["ended"]:
            return False, "did not end at %s m/s" % U
        D = summarise("DEM", ref, s.demWindow(dem, U))
        rms.append(profileRms(r, D))
        M.append((r["M"], D["M"]))
    return True, "layer rms %s; mean **%.3f**" % (
        " / ".join("%.3f" % x for x in rms), np.mean(rms)), float(np.mean(rms)), M


def criterion2(d):
    M = []
    for U in C2_U:
        r = run(os.path.join(d, "c2-U%s" % U), 2.0)
        if not r["ended"]:
            return False, "did not end at %s m/s" % U
        M.append(r["M"])
    k = int(np.argmin(M))
    least = float(C2_U[k])
    rise = M[-1] - M[k]
    ok = 1.8 <= least <= 2.6 and rise >= 0.15
    return ok, "M %s at %s m/s; least at %s, M(3.0) − least %+.3f" % (
        " / ".join("%.3f" % m for m in M), " / ".join(C2_U), C2_U[k], rise), M


def criterion3(d):
    parts, ok, nums = [], True, []
    for U in C3_U:
        r = run(os.path.join(d, "c3-U%s" % U), 3.0)
        if not r["ended"]:
            return False, "did not end at %s m/s" % U
        low = r["profile"][0]
        ok &= r["M"] < 1 and low >= 0.9
        parts.append("%.3f, %.2f" % (r["M"], low))
        nums.append((r["M"], low))
    return ok, "M, lowest layer's iron: %s at %s m/s" % (
        "; ".join(parts), " / ".join(C3_U)), nums


def criterion4(d):
    checks = (("A2mixed", 0.0, 0.4), ("A2mixed", 0.0, 1.0), ("A2layered", 0.0, 1.0),
              ("A3", 0.8, 2.0), ("A3", 0.8, 5.0))
    parts, ok = [], True
    for name, t0, t1 in checks:
        folder, ended, _ = source(os.path.join(d, "c4-" + name))
        if not ended:
            return False, "%s did not end" % name
        r = s.drift(folder, t0, t1)
        # nan: a layer of the profile emptied (no parcel in it), which
        # no bound admits
        ok &= bool(r["drift"] <= r["tol"])
        parts.append("%s %g–%g s: %s (bound %.3f)" % (
            name, t0, t1, "a layer emptied" if np.isnan(r["drift"]) else "%.3f" % r["drift"],
            r["tol"]))
    return ok, "profile moves " + "; ".join(parts)


def criterion5(d):
    parts, ok = [], True
    for scene, t0 in C5:
        base = run(os.path.join(d, "c5-%s-base" % scene), t0)
        if not base["ended"]:
            return False, "%s base did not end" % scene
        for v in C5_VARIANTS:
            r = run(os.path.join(d, "c5-%s-%s" % (scene, v)), t0)
            if not r["ended"]:
                return False, "%s %s did not end%s" % (
                    scene, v, (": " + r["why"]) if r.get("why") else "")
            dM = r["M"] - base["M"]
            ok &= abs(dM) <= 0.05
            parts.append("%s %s %+.3f" % (scene, v, dM))
    return ok, "ΔM against the tutorial: " + "; ".join(parts)


def criterion7(name, bench):
    """BAM split with the candidate's edits against BAM split at 1e5 parcels:
    the benchmark's rows of model <name> (best of its rounds)."""
    if name == "bam":
        return True, "BAM split itself"
    best = {}
    if os.path.isfile(bench):
        for line in open(bench):
            w = line.split()
            if len(w) >= 5 and w[0] == "1e5":
                best[w[2]] = min(best.get(w[2], np.inf), float(w[4]))
    if name not in best or "split" not in best:
        raise Missing("benchmark row %s at 1e5" % name)
    ratio = best[name]/best["split"]
    return ratio <= 1.05, "%.3f of BAM split's time per step at 1e5 parcels" % ratio


def evaluate(d, name, dem, bench):
    row = {}
    for k, f in (("1", lambda: criterion1(d, dem)), ("2", lambda: criterion2(d)),
                 ("3", lambda: criterion3(d)), ("4", lambda: criterion4(d)),
                 ("5", lambda: criterion5(d)), ("7", lambda: criterion7(name, bench))):
        try:
            row[k] = f()
        except Missing as e:
            row[k] = (None, "not run (%s)" % os.path.relpath(str(e)))
    row["6"] = (True, "one set of edits in every case")
    return row


def pick(names, rows):
    """The verdict line: a candidate that fails one of 2-7 is out whatever
    its missing runs would give; the pick, the least criterion 1 of those
    passing 2-7, waits for every candidate still in."""
    passing = [n for n, _, _ in names
               if all(rows[n][k][0] is True for k in "234567") and len(rows[n]["1"]) > 2]
    unknown = [n for n, _, _ in names if any(rows[n][k][0] is None for k in "1234567")]
    still = [n for n, _, _ in names if not any(rows[n][k][0] is False for k in "234567")]
    waiting = [n for n in still if n in unknown]
    if not still:
        return ("**No candidate meets the rule.** Each fails the criteria marked above%s."
                % ("; the runs still missing (%s) complete the table and cannot change "
                   "that" % ", ".join(unknown) if unknown else ""))
    if waiting:
        return "No pick yet: runs missing for %s." % ", ".join(waiting)
    best = min(passing, key=lambda n: rows[n]["1"][2])
    return "**Pick: `%s`** (of those passing 2–7: %s)." % (best, ", ".join(passing))


def plot(names, rows, png):
    """The numbers of criteria 1-3 that people would rather look at: M
    against U in scenes 1 (with the CFD-DEM) and 2 (the band where the
    experiment's least M lies), scene 3's M and its lowest layer's iron
    (with the bound 0.9).  A candidate whose runs of a scene are not all
    there is left out of that panel."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    (a1, a2), (a3, a4) = ax
    dem = None
    for i, (n, _, _) in enumerate(names):
        st = dict(marker="os^vD"[i % 5], color="C%d" % i, label=n)
        r = rows[n]
        if len(r["1"]) > 3:
            a1.plot([float(u) for u in C1_U], [m for m, _ in r["1"][3]], **st)
            dem = [m for _, m in r["1"][3]]
        if len(r["2"]) > 2:
            a2.plot([float(u) for u in C2_U], r["2"][2], **st)
        if len(r["3"]) > 2:
            a3.plot([float(u) for u in C3_U], [m for m, _ in r["3"][2]], **st)
            a4.plot([float(u) for u in C3_U], [x for _, x in r["3"][2]], **st)
    if dem:
        a1.plot([float(u) for u in C1_U], dem, "k--s", label="CFD-DEM")
    a2.axvspan(1.8, 2.6, color="grey", alpha=0.15, label="least M (experiment)")
    a3.axhline(1, color="grey", ls=":")
    a4.axhline(0.9, color="grey", ls=":", label="bound 0.9")
    for a, title, yl in ((a1, "1: scene 1, the DEM box (t 2–5 s)", "M"),
                         (a2, "2: scene 2 (t ≥ 2 s)", "M"),
                         (a3, "3: scene 3, glass up where M < 1 (t ≥ 3 s)", "M"),
                         (a4, "3: scene 3's lowest layer", "iron fraction")):
        a.set_title(title, fontsize=9)
        a.set_xlabel("U (m/s)")
        a.set_ylabel(yl)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle("Issue 38's rule: the candidates (validation/remixing)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main():
    global RUNDIR, RECORDS
    if len(sys.argv) != 7:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        sys.exit(2)
    rundir, RECORDS, cands, dem, bench, out = sys.argv[1:]
    RUNDIR = rundir
    names = []
    for line in open(cands):
        if line.strip() and not line.startswith("#"):
            w = line.rstrip("\n").split("|")
            names.append((w[0], w[1], w[2] if len(w) > 2 else ""))
    rows = {n: evaluate(os.path.join(rundir, n), n, dem, bench) for n, _, _ in names}

    lines = ["# Issue 38's rule applied: every candidate against every criterion", "",
             "The rule: `doc/findings.md`, 'Re-mixing with bubbling: the rule', written "
             "before these runs. Runs and this table: `validation/remixing/Allvalidate` "
             "(python/blendedMPPIC/remixing.py). Criterion 1 ranks; 2–7 pass or fail.", "",
             "| candidate | edits | " + " | ".join("%s" % k for k in "1234567") + " |",
             "|---|---|" + "---|"*7]
    for n, e, _ in names:
        r = rows[n]
        lines.append("| `%s` | %s | " % (n, "`%s`" % e if e else "(none)") + " | ".join(
            ("%s: %s" % (verdict(r[k][0]), r[k][1]) if r[k][0] is not None else r[k][1])
            if k != "1" else
            ("%s" % r[k][1] if r[k][0] is not None else r[k][1]) for k in "1234567") + " |")
    lines.append("")
    lines.append("Criteria: 1 scene 1 against the CFD-DEM (mean layer rms over %s m/s); "
                 "2 scene 2's least M at 1.8–2.6 m/s and M(3.0) at least 0.15 above it; "
                 "3 scene 3 glass up with an iron-rich lowest layer (≥ 0.9) at %s m/s; "
                 "4 A2 (mixed, layered) and A3 within their bounds; 5 |ΔM| ≤ 0.05 on "
                 "twice the cells and half and twice the particles a parcel; 6 one setting; "
                 "7 cost ≤ 1.05 of BAM split at 1e5 parcels."
                 % (" / ".join(C1_U), " / ".join(C3_U)))
    lines.append("")
    lines.append(pick(names, rows))
    png = os.path.splitext(out)[0] + ".png"
    plot(names, rows, png)
    lines.append("")
    lines.append("![criteria 1-3](%s)" % os.path.basename(png))
    open(out, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
