"""Read and plot the tables of the segregation cloud function object
(postProcessing/lagrangian/<cloud>/segregation/<t0>/{segregation,layers}.dat).
Restarts add a folder per start time: the rows of all folders are joined in
time order, a later start replacing the rows it repeats."""
import glob
import os
import re

import numpy as np


def table_files(case, name, cloud="kinematicCloud", function="segregation"):
    """A cloud function object's table files in start-time order, from a
    case, or the one in a folder holding the tables (validation data)."""
    pattern = os.path.join(case, "postProcessing", "lagrangian", cloud,
                           function, "*", name)
    files = sorted(glob.glob(pattern),
                   key=lambda p: float(os.path.basename(os.path.dirname(p))))
    if not files and os.path.isfile(os.path.join(case, name)):
        files = [os.path.join(case, name)]
    if not files:
        raise SystemExit("no %s in %s" % (name, pattern))
    return files


def read_table(case, name, cloud="kinematicCloud", function="segregation"):
    """From a case, or from a folder holding the tables (validation data)."""
    rows = {}
    files = table_files(case, name, cloud, function)
    for f in files:
        for r in np.atleast_2d(np.loadtxt(f, comments="#")):
            rows[round(r[0], 12)] = r
    if not rows:
        raise SystemExit("no rows in %s" % " ".join(files))
    return np.array([rows[t] for t in sorted(rows)])


def segregation(case, cloud="kinematicCloud"):
    """Columns: Time H M x_J then n, mass, hMean per type."""
    return read_table(case, "segregation.dat", cloud)


def demWindow(demDir, U=None):
    """The start (s) of the CFD-DEM window of the runs at U, from
    <demDir>/window: its first number is the start for every U; a line
    "<U> <start>" gives the start at that U (a run of its own length).
    '#' starts a comment.  U None: the start for every U."""
    path = os.path.join(demDir, "window")
    default, own = None, {}
    with open(path) as f:
        for line in f:
            w = line.split("#", 1)[0].split()
            if len(w) == 1 and default is None:
                default = float(w[0])
            elif len(w) == 2:
                own[float(w[0])] = float(w[1])
            elif w:
                raise SystemExit("%s: line '%s': allowed '<start>' (once) or '<U> <start>'"
                                 % (path, line.strip()))
    if default is None:
        raise SystemExit("%s: no start for every U" % path)
    return default if U is None else own.get(float(U), default)


def demTables(demDir):
    """The CFD-DEM references of a DEM folder, by U: [(U, <demDir>/data/
    dem-U<U>, the start of its window)], U as a number, in order."""
    runs = []
    for d in glob.glob(os.path.join(demDir, "data", "dem-U*")):
        U = float(d.rsplit("-U", 1)[1])
        runs.append((U, d, demWindow(demDir, U)))
    return sorted(runs)


def block_mean(x, blocks):
    """The mean of a time series and its standard error from the means of
    blocks consecutive blocks (the rows are correlated, so their own
    scatter overstates how well the mean is known)."""
    b = np.array([y.mean() for y in np.array_split(np.asarray(x), blocks)])
    return np.mean(x), b.std(ddof=1)/np.sqrt(blocks)


def blockMean(case, t0, t1=None, nBlocks=5, cloud="kinematicCloud"):
    """M over [t0, t1] (t1 default: the last row) and the standard error of
    that mean from nBlocks block means (M is correlated row to row, so the
    rows' own scatter overstates how well the mean is known); None when the
    window has fewer than 2 nBlocks rows."""
    S = segregation(case, cloud)
    t1 = S[-1, 0] if t1 is None else t1
    m = S[(S[:, 0] >= t0 - 1e-9) & (S[:, 0] <= t1 + 1e-9), 2]
    if m.size < 2*nBlocks:
        return None
    return block_mean(m, nBlocks)


def layers(case, cloud="kinematicCloud"):
    """Columns: Time H x_J(layer 1, bottom) ... x_J(layer K, top)."""
    return read_table(case, "layers.dat", cloud)


def drift(case, t0, t1=None, cloud="kinematicCloud"):
    """How far the layer profile moves from its value at t0 over [t0, t1]
    (t1 default: the last row): the largest |x_J(t) - x_J(t0)| over the
    layers and rows, and a noise bound for it, 3 sigma of a layer's
    composition as the mean of n parcels of types drawn at random
    (sigma = sqrt(x (1 - x)/n), n = parcels/nLayers, x = the mean jetsam
    fraction): the change a random reshuffle of parcels across the layer
    boundaries could make.  Also M and H at t0 and t1, the range of H
    over the window, and whether the per-type parcel counts stayed."""
    L = layers(case, cloud)
    S = segregation(case, cloud)
    t1 = L[-1, 0] if t1 is None else t1
    w = (L[:, 0] >= t0 - 1e-9) & (L[:, 0] <= t1 + 1e-9)
    if not w.any():
        raise SystemExit("no rows of %s in [%g, %g]" % (case, t0, t1))
    Lw = L[w]
    d = np.abs(Lw[:, 2:] - Lw[0, 2:])
    j = np.unravel_index(np.argmax(d), d.shape)
    ws = (S[:, 0] >= t0 - 1e-9) & (S[:, 0] <= t1 + 1e-9)
    Sw = S[ws]
    counts = S[:, 4::3]
    n = counts[0].sum()
    x = S[0, 3]
    k = Lw.shape[1] - 2
    return dict(
        t0=Lw[0, 0], t1=Lw[-1, 0], drift=d.max(), layer=j[1] + 1,
        at=Lw[j[0], 0], tol=3*np.sqrt(x*(1 - x)/(n/k)), parcels=int(n),
        nLayers=k, M0=Sw[0, 2], M1=Sw[-1, 2], H0=Sw[0, 1], H1=Sw[-1, 1],
        Hmin=Sw[:, 1].min(), Hmax=Sw[:, 1].max(),
        conserved=bool((counts == counts[0]).all()),
        profile0=Lw[0, 2:], profile1=Lw[-1, 2:])


def describe(label, r):
    return ("%s: layer profile over %.3g-%.3g s moves by at most %.3f "
            "(layer %d at %.3g s; 3-sigma noise bound %.3f for %d parcels in "
            "%d layers), M %.3f -> %.3f, H %.4f -> %.4f m (range %.4f-%.4f), "
            "parcel counts %s"
            % (label, r["t0"], r["t1"], r["drift"], r["layer"], r["at"],
               r["tol"], r["parcels"], r["nLayers"], r["M0"], r["M1"],
               r["H0"], r["H1"], r["Hmin"], r["Hmax"],
               "conserved" if r["conserved"] else "CHANGED"))


def solver_log(case):
    """The solver's log of a case, log.<application of system/controlDict>
    as RunFunctions names it (log.blendedMPPICFoam, log.MPPICFoam,
    log.DPMFoam); log.blendedMPPICFoam when the controlDict names none."""
    app = "blendedMPPICFoam"
    path = os.path.join(case, "system", "controlDict")
    if os.path.isfile(path):
        with open(path, errors="replace") as f:
            for line in f:
                words = line.replace(";", " ").split()
                if len(words) >= 2 and words[0] == "application":
                    app = words[1]
                    break
    return os.path.join(case, "log." + app)


def _log_path(case, log):
    """log (a file name in case) or, when it is None, the solver's log."""
    return os.path.join(case, log) if log else solver_log(case)


# A window is steady when its least-squares trend of M is at most this (per
# second): the validation's criterion for a mean worth comparing
STEADY = 0.03


def trend(t, m):
    """The least-squares slope of m over t; nan with fewer than 3 points."""
    return np.polyfit(t, m, 1)[0] if len(t) > 2 else np.nan


def blowups(case, factor=1e6, log=None):
    """Times at which the cloud's linear kinetic energy in the solver's log
    jumped above factor times its median over the run (1e6: a thousand
    times the typical rms speed of the parcels): steps where a cell
    over-packed and the contact stress threw parcels out at absurd speeds
    (the run then goes on and the bed re-settles).  One time per event
    (the first step of each excursion above the threshold); [] if the log
    is missing or has no energies."""
    path = _log_path(case, log)
    if not os.path.isfile(path):
        return []
    t, ke, now = [], [], None
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("Time = "):
                now = float(line.split()[2])
            elif "Linear kinetic energy" in line and now is not None:
                t.append(now)
                ke.append(float(line.split()[-1]))
    if not ke:
        return []
    ke = np.array(ke)
    above = ke > factor*np.median(ke)
    starts = np.flatnonzero(above & ~np.r_[False, above[:-1]])
    return [t[i] for i in starts]


def ended(case, log=None):
    """Whether the solver finished the run (its log has End); False when
    there is no log."""
    path = _log_path(case, log)
    if not os.path.isfile(path):
        return False
    with open(path, errors="replace") as f:
        return any(line.startswith("End") for line in f)


def maxTheta(case, log=None):
    """The largest cell volume fraction of any step (v1912's 'Max cell
    volume fraction' lines of the solver's log); 0 when there are none."""
    m = 0.0
    with open(_log_path(case, log), errors="replace") as f:
        for line in f:
            if "Max cell volume fraction" in line:
                m = max(m, float(line.split()[-1]))
    return m


def phiStats(case, t0, t1=float("inf"), log=None):
    """BAM's blending over t0 <= t <= t1 from the solver's log (its
    'Blended acceleration: mean phi = .., fraction of parcels at phi = 1:
    ..' lines): the mean over the steps of the mean phi and of the fraction
    of parcels at phi = 1; None when the log has no such lines (a stock
    run, MPPICFoam, DEM)."""
    path = _log_path(case, log)
    if not os.path.isfile(path):
        return None
    mean, full, now = [], [], None
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("Time = "):
                now = float(line.split()[2])
            elif "Blended acceleration: mean phi" in line and now is not None \
                    and t0 - 1e-9 <= now <= t1 + 1e-9:
                words = line.replace(",", " ").split()
                mean.append(float(words[words.index("=") + 1]))
                full.append(float(words[-1]))
    if not mean:
        return None
    return float(np.mean(mean)), float(np.mean(full))


def stoppedByGuard(case, log=None):
    """Whether the solver's maxParcelSpeed guard stopped the run."""
    path = _log_path(case, log)
    if not os.path.isfile(path):
        return False
    with open(path, errors="replace") as f:
        return any("above maxParcelSpeed" in line for line in f)


def failure(case, log=None):
    """What stopped a run that did not end: the guard, a floating point
    exception, another fatal error, or None (still running, or cut off)."""
    path = _log_path(case, log)
    if not os.path.isfile(path):
        return None
    with open(path, errors="replace") as f:
        text = f.read()
    if "above maxParcelSpeed" in text:
        return "blew up (guard)"
    if re.search(r"^Floating point exception", text, re.M):
        return "floating point exception"
    if "FOAM FATAL" in text:
        return "fatal error"
    return None


def fatalMessage(case, log=None):
    """The first line of the message of the fatal error in a run's log, or
    an empty string."""
    path = _log_path(case, log)
    lines = open(path, errors="replace").read().split("\n") if os.path.isfile(path) else []
    for i, line in enumerate(lines):
        if "FOAM FATAL" in line:
            return next((m.strip() for m in lines[i + 1:] if m.strip()), "")
    return ""


def blowupNote(runs):
    """The markdown line under a results table that lists the blow-ups of
    its runs, from (label, case) pairs, and for each run whether it went on
    (runs made before the solver had its maxParcelSpeed guard) or the guard
    stopped it; '' when there are none."""
    bad = [(label, blowups(case), case) for label, case in runs]
    bad = [(label, b, case) for label, b, case in bad if b]
    if not bad:
        return ""
    return ("**Blow-ups** (the cloud's kinetic energy above 10⁶ × its median"
            " in one step: a cell over-packed and parcels were thrown out;"
            " `segregationData.blowups`): %s. Rows after"
            " them are not of the same bed." % "; ".join(
                "%s at t = %s s (%s)" % (
                    label, ", ".join("%.4g" % t for t in b),
                    "stopped there by the solver's maxParcelSpeed guard"
                    if stoppedByGuard(case) else "the run went on")
                for label, b, case in bad))
