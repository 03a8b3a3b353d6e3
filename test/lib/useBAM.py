#!/usr/bin/env python3
"""Switch a kinematicCloudProperties from a stock packing model to the
blended acceleration model wrapping it:

    useBAM.py <kinematicCloudProperties> <scheme> "<blendingFunction entries>"

e.g. useBAM.py constant/kinematicCloudProperties split "type table; phi constant 0;"
The stock model's <name>Coeffs dictionary is copied into
blendedAccelerationCoeffs as the inner model's coefficients."""
import re
import sys


def block(text, name):
    """The text of 'name { ... }' (first one), with its span."""
    m = re.search(r"\b%s\s*\{" % re.escape(name), text)
    if not m:
        raise SystemExit("useBAM.py: no %s dictionary" % name)
    depth, i = 0, m.end() - 1
    while True:
        if text[i] == "{":
            depth += 1
        elif text[i] == "}":
            depth -= 1
            if depth == 0:
                return text[m.start():i + 1], (m.start(), i + 1)
        i += 1


def main():
    path, scheme, blending = sys.argv[1:4]
    text = open(path).read()
    m = re.search(r"^(\s*)packingModel\s+(\w+)\s*;", text, re.M)
    if not m:
        raise SystemExit("useBAM.py: no packingModel entry in " + path)
    inner = m.group(2)
    coeffs = block(text, inner + "Coeffs")[0] if inner != "none" else ""
    new = """%(ind)spackingModel blendedAcceleration;

%(ind)sblendedAccelerationCoeffs
%(ind)s{
%(ind)s    scheme          %(scheme)s;
%(ind)s    packingModel    %(inner)s;
%(ind)s    %(coeffs)s
%(ind)s    blendingFunction { %(blending)s }
%(ind)s}
""" % dict(ind=m.group(1).strip("\n"), scheme=scheme, inner=inner,
           coeffs=coeffs, blending=blending)
    text = text[:m.start()] + "\n" + new + text[m.end():]
    open(path, "w").write(text)


if __name__ == "__main__":
    main()
