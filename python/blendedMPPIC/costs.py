"""What each validation study cost when it last ran to the end: the table
validation/costs.md, one row per entry point and arguments, written by the
study itself (etc/caseFunctions, on exit 0):

    python3 -m blendedMPPIC.costs record ENTRY ARGS CPU WALL

ENTRY is the entry point's path under validation/, ARGS its arguments as
it was called (empty: its defaults, which reproduce its committed result),
CPU the seconds of CPU of the study and everything it waited for (bash's
`times`), WALL its wall-clock seconds.  A new row replaces the one of the
same entry and arguments.  A study that took less than MIN_CPU seconds of
CPU (10; BLENDEDMPPIC_COSTS_MIN overrides) made no runs, only its table
from the runs already there, and is not recorded: it would hide what the
runs cost.  The docs take the table from there
(docs.py: 'table validation/costs.md'); a record in the repository's table
remakes those blocks of the documents at once, so that they do not go
stale."""
import os
import sys

from blendedMPPIC.docs import markdown_tables

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT = os.path.join(ROOT, "validation", "costs.md")
TABLE = os.environ.get("BLENDEDMPPIC_COSTS") or DEFAULT
MIN_CPU = float(os.environ.get("BLENDEDMPPIC_COSTS_MIN") or 10)
HEADER = ["study", "arguments", "CPU [s]", "wall [s]", "CPU / wall"]
TITLE = ("# What each study cost when it last ran to the end\n\n"
         "Written by the studies themselves (etc/caseFunctions, "
         "python/blendedMPPIC/costs.py) when they end without error: CPU of the "
         "study and of every run it waited for, and wall time, on this project's "
         "2-core machines. Arguments: as called; '(defaults)' is the run that "
         "reproduces the committed result.\n")


def read():
    """The rows of the table, as markdown_tables reads them."""
    if not os.path.isfile(TABLE):
        return []
    tables = markdown_tables(open(TABLE).read())
    return tables[0][1] if tables else []


def record(entry, args, cpu, wall):
    if float(wall) <= 0 or float(cpu) < 0:
        raise SystemExit("costs: CPU %s s, wall %s s: not a run" % (cpu, wall))
    if float(cpu) < MIN_CPU:
        print("costs: %s took %.3g s of CPU (< %g): a table remade, not recorded"
              % (entry, float(cpu), MIN_CPU))
        return
    args = "`%s`" % args if args.strip() else "(defaults)"
    row = ["`%s`" % entry, args, "%.3g" % float(cpu), "%.3g" % float(wall),
           "%.2f" % (float(cpu)/float(wall))]
    rows = [r for r in read() if (r[0], r[1]) != (row[0], row[1])] + [row]
    rows.sort(key=lambda r: (r[0], r[1] != "(defaults)", r[1]))
    lines = [TITLE, "| " + " | ".join(HEADER) + " |", "|" + "---|"*len(HEADER)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    tmp = TABLE + ".new.%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, TABLE)
    if TABLE == DEFAULT:
        # the documents that show the table follow it (docs' block)
        from blendedMPPIC.docs import update_block
        update_block("table validation/costs.md")


def main():
    if len(sys.argv) != 6 or sys.argv[1] != "record":
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        sys.exit(2)
    record(*sys.argv[2:])


if __name__ == "__main__":
    main()
