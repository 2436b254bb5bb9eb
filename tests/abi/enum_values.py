#!/usr/bin/python3
"""The numeric values of the public headers' constants, against a baseline.

  enum_values.py list  INCLUDE_DIR CC            print NAME VALUE, one a line
  enum_values.py check INCLUDE_DIR CC BASELINE   compare with BASELINE

A caller compiles these values into its own code, and most are passed as
`int`, so abidiff (which sees only the types of exported functions) does not
check them. The constants are every enumerator of every enum in
INCLUDE_DIR/rotorsfd/**/*.h and every RSFD_/SFDOPT_ macro defined as an
integer (RSFD_NAME_MAX, a buffer size, ...; not the *_VERSION_* macros, which
change at each release). Their names come from the preprocessed headers; the
values from a C program compiled against INCLUDE_DIR with CC, so an
enumerator without `=` or defined by another gets the value the compiler
gives it.

check fails (exit 1) on a removed constant or a changed value; an added one
passes and is reported. Exit 2: the headers did not compile.
"""
import os
import re
import subprocess
import sys
import tempfile

MACRO = re.compile(r"^#define ((?:RSFD|SFDOPT)_\w+) +\(?-?[0-9]+[uUlL]*\)?\s*$")
ENUM = re.compile(r"\benum\b\s*\w*\s*\{([^{}]*)\}")
IDENT = re.compile(r"[A-Za-z_]\w*")


def headers(inc):
    """Every public header, as the name a program includes it by."""
    out = []
    for d, _, files in os.walk(os.path.join(inc, "rotorsfd")):
        out += [os.path.relpath(os.path.join(d, f), inc) for f in files if f.endswith(".h")]
    return sorted(out)


def top_level_split(body):
    """Split an enum body at the commas outside parentheses (attributes)."""
    parts, depth, cur = [], 0, ""
    for c in body:
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        if c == "," and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += c
    return parts + [cur]


def names(inc, cc, tmp):
    """Enumerator and integer-macro names, in the order the headers give them."""
    src = os.path.join(tmp, "all.c")
    with open(src, "w") as f:
        f.write("".join('#include "%s"\n' % h for h in headers(inc)))
    pre = subprocess.run([cc, "-std=c99", "-E", "-P", "-I", inc, src], check=True,
                         capture_output=True, text=True).stdout
    pre = re.sub(r'"(\\.|[^"\\])*"', '""', pre)  # commas in deprecation texts
    found = []
    for m in ENUM.finditer(pre):
        for entry in top_level_split(m.group(1)):
            ident = IDENT.search(entry)
            if ident:
                found.append(ident.group(0))
    macros = subprocess.run([cc, "-std=c99", "-E", "-dM", "-I", inc, src], check=True,
                            capture_output=True, text=True).stdout
    for line in sorted(macros.splitlines()):
        m = MACRO.match(line)
        if m and "_VERSION_" not in m.group(1):
            found.append(m.group(1))
    return src, found


def values(inc, cc):
    """[(name, value)] of every public constant, in header order."""
    with tempfile.TemporaryDirectory() as tmp:
        src, found = names(inc, cc, tmp)
        prog = os.path.join(tmp, "values.c")
        with open(prog, "w") as f:
            f.write('#include <stdio.h>\n#include "%s"\nint main(void) {\n' % src)
            for n in found:
                f.write('  printf("%%s %%lld\\n", "%s", (long long)(%s));\n' % (n, n))
            f.write("  return 0;\n}\n")
        exe = os.path.join(tmp, "values")
        subprocess.run([cc, "-std=c99", "-w", "-I", inc, prog, "-o", exe], check=True)
        out = subprocess.run([exe], check=True, capture_output=True, text=True).stdout
    return [tuple(line.split()) for line in out.splitlines()]


def read_baseline(path):
    with open(path) as f:
        rows = [line.split() for line in f if line.strip() and not line.startswith("#")]
    return {r[0]: r[1] for r in rows}


def main(argv):
    if len(argv) == 4 and argv[1] == "list":
        for n, v in values(argv[2], argv[3]):
            print(n, v)
        return 0
    if len(argv) != 5 or argv[1] != "check":
        sys.stderr.write(__doc__)
        return 2
    now = dict(values(argv[2], argv[3]))
    base = read_baseline(argv[4])
    bad = 0
    for n, v in base.items():
        if n not in now:
            print("FAIL: %s (= %s) was removed" % (n, v))
            bad += 1
        elif now[n] != v:
            print("FAIL: %s changed from %s to %s" % (n, v, now[n]))
            bad += 1
    added = [n for n in now if n not in base]
    for n in added:
        print("added: %s = %s" % (n, now[n]))
    if bad:
        print("FAIL: %d of %d recorded constants removed or renumbered (baseline %s)"
              % (bad, len(base), argv[4]))
        return 1
    print("ok: %d recorded constants keep their values, %d added" % (len(base), len(added)))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except subprocess.CalledProcessError as e:
        sys.stderr.write("enum_values.py: %s exited %d\n%s" % (e.cmd[0], e.returncode, e.stderr or ""))
        sys.exit(2)
