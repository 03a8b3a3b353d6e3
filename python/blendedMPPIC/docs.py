"""The numbers of the docs come from the result tables, and only from them.

    python3 -m blendedMPPIC.docs update    # rewrite the generated parts
    python3 -m blendedMPPIC.docs check     # exit 1 if one is out of date
    python3 -m blendedMPPIC.docs keys      # every key a prose number can cite

A result is written once, in the table its study writes (results.dat,
results*.md, trend.md, budget.md, ...).  The docs draw it from there in
two ways:

- a generated block, between '<!-- begin NAME -->' and '<!-- end NAME -->'
  on lines of their own: 'table FILE[#N]' copies the N-th table (default
  the first) of FILE; the others (results, caption, costs, tests) are
  made below;
- a cited number, '<!--@KEY-->0.728<!--/-->': KEY is 'FILE[#N]:ROW:COLUMN'
  (the cell of that row label and column header; '~D' after the key
  rounds it to D decimals).  It renders as the number alone.

'check' also fails on a number with three or more decimals written by
hand in the prose (outside code, blocks and citations) that no table of
the document's own folder holds: a number left behind by a rerun.  Files:
README.md, doc/user-guide.md and the README.md of every tutorial and
validation folder (doc/findings.md and doc/bam-model.md are history and
derivation, each finding with its commit)."""
import decimal
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

BLOCK = re.compile(r"^<!-- begin (.+?) -->\n(.*?)^<!-- end \1 -->$", re.M | re.S)
SETTINGS = set()
CITE = re.compile(r"<!--@([^>]+?)-->(.*?)<!--/-->")
NUMBER = re.compile(r"(?<![\w.])-?\d+\.\d{3,}(?![\w.])")


class DocError(Exception):
    pass


# ---------------------------------------------------------------- tables

def _cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def markdown_tables(text):
    """The pipe tables of a markdown text: (header, rows) each."""
    tables, lines, i = [], text.split("\n"), 0
    while i < len(lines):
        if (lines[i].startswith("|") and i + 1 < len(lines)
                and re.match(r"^\|[\s:|-]+\|$", lines[i + 1].strip())):
            header, rows, i = _cells(lines[i]), [], i + 2
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(_cells(lines[i]))
                i += 1
            tables.append((header, rows))
        else:
            i += 1
    return tables


def dat_table(text):
    """A sweep's results.dat (header '# U model M_mean ...') as one table
    whose row labels are 'MODEL U' ('bam 1.5')."""
    lines = [l for l in text.split("\n") if l.strip()]
    head = [l for l in lines if l.startswith("#")]
    cols = head[-1].lstrip("#").split() if head else []
    rows = []
    for l in lines:
        if l.startswith("#"):
            continue
        w = l.split()
        rows.append(["%s %g" % (w[1], float(w[0]))] + w[2:])
    return [(["run"] + cols[2:], rows)]


def U_label(text):
    """A velocity as the tables' row labels write it: 2.0 -> '2'."""
    return "%g" % float(text)


def tables(path):
    full = os.path.join(ROOT, path)
    if not os.path.isfile(full):
        raise DocError("no table file %s" % path)
    with open(full) as f:
        text = f.read()
    return dat_table(text) if path.endswith(".dat") else markdown_tables(text)


def table(path, n=1):
    t = tables(path)
    if not 1 <= n <= len(t):
        raise DocError("%s has %d tables, not a table %d" % (path, len(t), n))
    return t[n - 1]


def cell(key):
    """The cell 'FILE[#N]:ROW:COLUMN'."""
    try:
        where, row, col = key.split(":", 2)
    except ValueError:
        raise DocError("key '%s': allowed FILE[#N]:ROW:COLUMN" % key)
    path, _, n = where.partition("#")
    if n and not n.isdigit():
        raise DocError("key '%s': the table number after '#' must be a number" % key)
    candidates = [table(path, int(n))] if n else tables(path)
    found = []
    for header, rows in candidates:
        if col not in header:
            continue
        j = header.index(col)
        found += [r[j] for r in rows if r[0] == row and j < len(r)]
    if len(found) != 1:
        raise DocError("key '%s': %s" % (key, "no such cell" if not found
                                         else "%d cells match: give #N" % len(found)))
    return found[0]


def first_number(text):
    m = re.search(r"-?\d+(\.\d+)?", text)
    if not m:
        raise DocError("no number in '%s'" % text)
    return m.group(0)


def rounded(number, digits):
    """A number as written, to `digits` decimals: 0.715 -> 0.72 (half up on
    the decimal digits, not on the binary float)."""
    q = decimal.Decimal(1).scaleb(-digits)
    return str(decimal.Decimal(number).quantize(q, rounding=decimal.ROUND_HALF_UP))


def cite(spec):
    key, _, digits = spec.partition("~")
    v = first_number(cell(key))
    return rounded(v, int(digits)) if digits else v


def render_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


# ---------------------------------------------------------------- blocks

def M(path, label):
    """M of a run of a sweep's results.dat, 3 decimals."""
    return "%.3f" % float(cell("%s:%s:M_mean" % (path, label)))


def dem_row(path, label):
    """The M means of a DEM comparison's trend.md row, by U column."""
    header, rows = table(path, 1)
    for r in rows:
        if r[0] == label:
            return {U_label(h[2:-4]): first_number(c) for h, c in zip(header, r)
                    if h.startswith("U ")}
    raise DocError("%s: no row '%s'" % (path, label))


def sweep_Us(path, model):
    return [r[0].split()[1] for r in table(path)[1] if r[0].split()[0] == model]


def U_shown(label):
    """A velocity label as the docs show it: 2 -> 2.0, 0.15 -> 0.15."""
    x = float(label)
    return "%.1f" % x if round(x, 1) == x else "%g" % x


def slashed(values):
    return " / ".join(values)


def nearest(ref, models):
    """The model whose M lies nearest the reference on average."""
    err = {name: sum(abs(float(m[u]) - float(ref[u])) for u in ref) / len(ref)
           for name, m in models.items() if all(u in m for u in ref)}
    best = min(err, key=err.get)
    return "%s (mean \\|ΔM\\| %.2f)" % (best, err[best])


def bound_check(path):
    """A2/A3's 'moves by at most X (... bound B ...)' lines of results.md."""
    with open(os.path.join(ROOT, path)) as f:
        text = f.read()
    out = {}
    for model in ("BAM", "stock"):
        m = re.search(r"^- %s: layer profile over (\S+) s moves by at most (\S+) "
                      r"\(.*?noise bound (\S+) " % model, text, re.M)
        if not m:
            raise DocError("%s: no line '- %s: layer profile ...'" % (path, model))
        out[model] = m.groups()
    return out


def block_results():
    """README's results table."""
    rows = []
    dem1 = "validation/Goldschmidt/DEM/trend.md"
    ref = dem_row(dem1, "DEM (DPMFoam)")
    ms = {"BAM": dem_row(dem1, "MP-PIC BAM"),
          "stock": dem_row(dem1, "MP-PIC stock packing"),
          "MPPICFoam": dem_row(dem1, "MPPICFoam (Debian)")}
    Us = list(ref)
    rows.append(["1 size (glass 1.5/2.5 mm), the CFD-DEM's box", slashed(map(U_shown, Us)),
                 "CFD-DEM: " + slashed(ref[u] for u in Us)]
                + [slashed(ms[k][u] for u in Us) for k in ("BAM", "stock", "MPPICFoam")]
                + [nearest(ref, ms)])
    for scene, path, refpath in (
            ("2 size and density (nylon/ceramic), the tutorial",
             "validation/NETLbidisperse/results.dat",
             "validation/NETLbidisperse/DEM/trend.md"),
            ("3 density against size (glass/iron), the tutorial",
             "validation/glassIron/results.dat", None)):
        Us = sweep_Us(path, "bam")
        ms = {k: {u: M(path, "%s %s" % (m, u)) for u in Us
                  if any(r[0] == "%s %s" % (m, u) for r in table(path)[1])}
              for k, m in (("BAM", "bam"), ("stock", "stock"), ("MPPICFoam", "mppic"))}
        cols = [slashed(ms[k].get(u, "–") for u in Us) if ms[k] else "blew up at every U"
                for k in ("BAM", "stock", "MPPICFoam")]
        if refpath:
            d = dem_row(refpath, "DEM (DPMFoam)")
            both = {u: d[u] for u in d if u in Us}
            reftext = "CFD-DEM, its last second: " + ", ".join(
                "%s at %s" % (d[u], U_shown(u)) for u in d)
            near = nearest(both, {k: v for k, v in ms.items() if v})
        else:
            reftext = "experiment: glass up, iron down (M < 1)"
            near = "–"
        rows.append([scene, slashed(map(U_shown, Us)), reftext] + cols + [near])
    for name, path in (("A2 packed bed below U_mf, the tutorial", "validation/packedColumn/results.md"),
                       ("A3 settling column, the tutorial", "validation/settlingColumn/results.md")):
        b = bound_check(path)
        bound = b["BAM"][2]
        rows.append([name, "–", "profile moves < %s over %s s" % (bound, b["BAM"][0].replace("-", "–"))]
                    + ["%s %s" % (b[k][1], "passes" if float(b[k][1]) < float(bound) else "fails")
                       for k in ("BAM", "stock")] + ["–", "–"])
    return render_table(["scene", "U [m/s]", "reference", "BAM", "stock", "MPPICFoam",
                         "nearest the reference"], rows)


def block_caption():
    """The caption of README's figure (validation/Goldschmidt/DEM/M_vs_U.png)."""
    path = "validation/Goldschmidt/DEM/trend.md"
    header, rows = table(path, 1)
    ref = dem_row(path, "DEM (DPMFoam)")
    Us = list(ref)
    lab = {"DEM (DPMFoam)": "the CFD-DEM", "MP-PIC BAM": "BAM",
           "MP-PIC stock packing": "stock MP-PIC", "MPPICFoam (Debian)": "Debian's MPPICFoam"}
    parts, least = [], []
    for r in rows:
        if r[0] in lab:
            m = dem_row(path, r[0])
            parts.append("%s %s" % (lab[r[0]], slashed(m[u] for u in Us)))
            least.append("%s at %s" % (lab[r[0]], r[header.index("least M at")]))
    return ("*Scene 1 (1.5/2.5 mm glass, 50/50) on the CFD-DEM's box, the tutorial's "
            "settings: the mixing index M (1 mixed, 0 separated) at %s m/s: %s. "
            "Least M (most separated): %s.*"
            % (slashed(Us), "; ".join(parts), "; ".join(least)))


COSTS = (  # tutorial, the run that measures it: table, run label
    ("Goldschmidt", "validation/Goldschmidt/results.md", "run/bam_U1.1"),
    ("NETLbidisperse", "validation/NETLbidisperse/results.md", "run/bam_U2.0"),
    ("glassIron", "validation/glassIron/results.md", "run/bam_U0.25"),
    ("packedColumn", "validation/packedColumn/results.md", "packedColumn bam"),
    ("settlingColumn", "validation/settlingColumn/results.md", "settlingColumn bam"),
)


def end_time(case):
    with open(os.path.join(case, "system", "controlDict")) as f:
        m = re.search(r"^endTime\s+([^;\s]+);", f.read(), re.M)
    if not m:
        raise DocError("%s: no endTime" % case)
    return float(m.group(1))


def block_costs(only=None):
    """The tutorials' solver CPU, from the runs of their validation; with
    `only`, one sentence for that tutorial."""
    costs = [c for c in COSTS if only in (None, c[0])]
    if not costs:
        raise DocError("block 'cost %s': no such tutorial (%s)"
                       % (only, ", ".join(c[0] for c in COSTS)))
    rows = []
    for tut, path, label in costs:
        with open(os.path.join(ROOT, path)) as f:
            text = f.read()
        m = re.search(r"^- %s: .*?ExecutionTime = (\S+) s" % re.escape(label), text, re.M)
        if not m:
            raise DocError("%s: no ExecutionTime of '%s'" % (path, label))
        simulated = _simulated(path, label, text)
        per = float(m.group(1)) / simulated
        tend = end_time(os.path.join(ROOT, "tutorials", "blendedMPPICFoam", tut))
        rows.append(["`%s`" % tut, "%g" % tend, "%.0f" % per, "%.0f" % (per * tend),
                     "%s s of `%s` (%s)" % (m.group(1), label, path)])
    if only:
        r = rows[0]
        return ("Its solver takes about %s s of CPU for the %s s it simulates (measured on "
                "`%s` of %s)." % (r[3], r[1], label, path))
    return render_table(["tutorial", "`./Allrun` simulates [s]", "solver CPU per simulated s",
                         "so `./Allrun` about [s of CPU]", "measured on"], rows)


def _simulated(path, label, text):
    """How long the run of a cost simulated: a sweep's t_end in results.dat,
    else the '<N> s' of the results.md's first line."""
    if label.startswith("run/"):
        model, U = label[4:].split("_U")
        return float(cell("%s:%s %s:t_end" % (path.replace("results.md", "results.dat"),
                                              model, U_label(U))))
    m = re.search(r"^Tutorial `[^`]+`, (\S+) s,", text, re.M)
    if not m:
        raise DocError("%s: no 'Tutorial `...`, N s,' line" % path)
    return float(m.group(1))


def test_names():
    out = subprocess.run(["bash", os.path.join(ROOT, "Alltest"), "-list"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout
    fast = re.search(r"^fast tests:(.*)$", out, re.M).group(1).split()
    long = re.search(r"^long validations \(-long\):(.*)$", out, re.M).group(1).split()
    return fast, long


def header_sentence(path, least=40, most=300):
    """The first sentences of a script's header comment block (between its
    first two '#---' lines), to the first '.' or ':' outside parentheses
    after `least` characters, at most `most` characters."""
    with open(path) as f:
        lines = f.read().split("\n")
    text, inside = [], False
    for l in lines:
        if l.startswith("#---"):
            if inside:
                break
            inside = True
        elif inside:
            if not l.startswith("#"):
                break
            text.append(l[1:].strip())
    words = " ".join(text)
    depth, out = 0, ""
    for i, c in enumerate(words):
        out += c
        depth += {"(": 1, ")": -1}.get(c, 0)
        if (c in ".:" and depth == 0 and len(out) >= least
                and (i + 1 == len(words) or words[i + 1] == " ")):
            break
    out = out.strip().rstrip(":") + ("." if out.rstrip().endswith(":") else "")
    if len(out) > most:
        out = out[:most].rsplit(" ", 1)[0] + " …"
    return out.replace("|", "\\|")


def block_tests():
    """The tests of ./Alltest -list with the first sentence of each one's header."""
    fast, long = test_names()
    rows = [["`%s`" % t, header_sentence(os.path.join(ROOT, "test", t, "run"))]
            for t in fast]
    rows += [["`%s` (-long)" % v,
              header_sentence(os.path.join(ROOT, "validation", v, "Allvalidate"))]
             for v in long]
    return render_table(["test", "what it checks"], rows)


GENERATORS = {"results": block_results, "caption": block_caption,
              "costs": block_costs, "tests": block_tests}


def generate(name):
    if name.startswith("table "):
        spec = name[6:].strip()
        path, _, n = spec.partition("#")
        if n and not n.isdigit():
            raise DocError("block '%s': the table number after '#' must be a number" % name)
        return render_table(*table(path, int(n) if n else 1))
    if name.startswith("cost "):
        return block_costs(name[5:].strip())
    if name not in GENERATORS:
        raise DocError("unknown block '%s' (table FILE[#N], %s)"
                       % (name, ", ".join(sorted(GENERATORS))))
    return GENERATORS[name]()


# ---------------------------------------------------------------- documents

def documents():
    docs = ["README.md", "doc/user-guide.md"]
    docs += sorted(f for f in repo_files("tutorials") + repo_files("validation")
                   if f.endswith("README.md"))
    return [d for d in docs if os.path.isfile(os.path.join(ROOT, d))]


FENCE = re.compile(r"```.*?```", re.S)
CODE = re.compile(r"```.*?```|`[^`\n]*`", re.S)


def outside(code, text, fn):
    """fn applied to the parts of a markdown text outside the matches of
    `code` (fenced blocks, or those and code spans), where the markers
    are shown, not used."""
    out, last = [], 0
    for m in code.finditer(text):
        out += [fn(text[last:m.start()]), m.group(0)]
        last = m.end()
    return "".join(out + [fn(text[last:])])


def remake_blocks(text, only=None):
    """The text with its generated blocks remade (those named `only`, if
    given)."""
    def block(m):
        name = m.group(1)
        if only is not None and name != only:
            return m.group(0)
        return "<!-- begin %s -->\n%s\n<!-- end %s -->" % (name, generate(name), name)
    return outside(FENCE, text, lambda part: BLOCK.sub(block, part))


def regenerate(text):
    """The text with its blocks and citations remade."""
    text = remake_blocks(text)
    return outside(CODE, text, lambda part: CITE.sub(
        lambda m: "<!--@%s-->%s<!--/-->" % (m.group(1), cite(m.group(1))), part))


def update_block(name):
    """Remake only the blocks named `name` in every document (a study
    that rewrote the table they show: costs.py); the rest of each
    document is left as it is.  Returns the documents changed."""
    changed = []
    for doc in documents():
        path = os.path.join(ROOT, doc)
        with open(path) as f:
            text = f.read()
        new = remake_blocks(text, name)
        if new != text:
            with open(path, "w") as f:
                f.write(new)
            changed.append(doc)
    return changed


NUMBERS = re.compile(r"(?<![\w.])[-+]?\d+\.\d+(?![\w.])")


def file_numbers(paths):
    held = set()
    for f in paths:
        with open(os.path.join(ROOT, f), errors="replace") as fh:
            held.update(m.lstrip("+") for m in NUMBERS.findall(fh.read()))
    return held


def repo_files(top):
    """The files under `top` that the repository holds (git's list in a
    clone; every file in a copy without .git), never a run's output."""
    if os.path.isdir(os.path.join(ROOT, ".git")):
        out = subprocess.run(["git", "ls-files", "--", top], cwd=ROOT, capture_output=True,
                             text=True, check=True).stdout.split("\n")
    else:
        out = [os.path.relpath(os.path.join(d, f), ROOT)
               for d, _, fs in os.walk(os.path.join(ROOT, top)) for f in fs]
    return [f for f in out if f and "/run/" not in f]


def settings_numbers():
    """The numbers of the cases' dictionaries: settings, not results."""
    return file_numbers(f for f in repo_files("tutorials") + repo_files("validation")
                        if re.search(r"/(constant|system|0\.orig)/", f))


def folder_numbers(doc):
    """The numbers the tables of a document's folder (and below) hold; a
    tutorial's README draws on its validation folder's tables."""
    top = os.path.dirname(doc)
    m = re.match(r"tutorials/blendedMPPICFoam/([^/]+)$", top)
    if m:
        top = "validation/" + m.group(1)
    if not top.startswith("validation"):
        return set()
    return file_numbers(f for f in repo_files(top)
                        if re.search(r"\.(md|dat)$", f) and not f.endswith("README.md"))


def loose_numbers(doc, text):
    """Numbers of 3 or more decimals written by hand that no table of the
    document's folder holds (rounded as the prose gives it)."""
    bare = outside(FENCE, text, lambda part: BLOCK.sub("", part))
    bare = CODE.sub("", outside(CODE, bare, lambda part: CITE.sub("", part)))
    bare = re.sub(r"\d+\.\d+ (mm|µm|um)\b", "", bare)   # lengths: the set-up's
    held = folder_numbers(doc) | SETTINGS
    loose = []
    for x in NUMBER.findall(bare):
        d = len(x.split(".")[1])
        if not any(len(h.split(".")[1]) >= d and rounded(h, d) == rounded(x, d)
                   for h in held):
            loose.append(x)
    return loose


def main(argv):
    global SETTINGS
    SETTINGS = settings_numbers()
    mode = argv[1] if len(argv) > 1 else "check"
    if mode == "keys":
        for path in sorted(f for f in repo_files("validation")
                           if re.search(r"(\.md|/results[^/]*\.dat)$", f)):
            if path.endswith("README.md"):
                continue
            for n, (header, rows) in enumerate(tables(path), 1):
                print("%s#%d:ROW:COLUMN  rows: %s  columns: %s"
                      % (path, n, ", ".join(r[0] for r in rows[:4])
                         + (", ..." if len(rows) > 4 else ""), ", ".join(header[1:])))
        return 0
    if mode not in ("check", "update"):
        print("usage: python3 -m blendedMPPIC.docs [check|update|keys]", file=sys.stderr)
        return 2
    stale, errors = [], []
    for doc in documents():
        path = os.path.join(ROOT, doc)
        with open(path) as f:
            text = f.read()
        try:
            new = regenerate(text)
        except DocError as e:
            errors.append("%s: %s" % (doc, e))
            continue
        if new != text:
            if mode == "update":
                with open(path, "w") as f:
                    f.write(new)
                print("updated %s" % doc)
            else:
                names = [m.group(1) for m, n in zip(BLOCK.finditer(text), BLOCK.finditer(new))
                         if m.group(0) != n.group(0)]
                names += ["@" + m.group(1) for m, n in zip(CITE.finditer(text), CITE.finditer(new))
                          if m.group(0) != n.group(0)]
                stale.append("%s: out of date: %s" % (doc, ", ".join(names)))
        for x in loose_numbers(doc, new):
            errors.append("%s: %s is written by hand and no table of its folder holds it"
                          % (doc, x))
    for line in stale + errors:
        print(line)
    n = len(documents())
    if stale or errors:
        print("docs: %d of %d documents out of date, %d errors (python3 -m blendedMPPIC.docs update)"
              % (len(stale), n, len(errors)))
        return 1
    print("docs: %d documents, every generated block and cited number up to date" % n)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except DocError as e:
        sys.exit("docs: %s" % e)
