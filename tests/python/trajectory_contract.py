"""The trajectory.csv column list as scenarios/README.md documents it ("Outputs", `trajectory.csv`),
read from the README itself so that the test follows the documentation, not a copy of it."""
import fnmatch
import os
import re

_TOKEN = re.compile(r"`([^`]+)`(?=\s*[(,;])")
_NAME = re.compile(r"^[a-z][a-z0-9_]*(\*|\.\.[a-z][a-z0-9_]*)?$")


def _expand(name):
    """q1..q7 -> q1 ... q7; q1_goal..q7_goal; ft_fx..ft_tz -> ft_fx ft_fy ft_fz ft_tx ft_ty ft_tz;
    a glob (tcp_goal_*) stays a pattern."""
    if ".." not in name:
        return [name]
    first, last = name.split("..")
    m1, m2 = re.match(r"^(\D*)(\d+)(.*)$", first), re.match(r"^(\D*)(\d+)(.*)$", last)
    if m1 and m2 and m1.group(1) == m2.group(1) and m1.group(3) == m2.group(3):
        return [f"{m1.group(1)}{i}{m1.group(3)}" for i in range(int(m1.group(2)), int(m2.group(2)) + 1)]
    # A wrench: PREFIX_<a>x .. PREFIX_<b>z is <a>x <a>y <a>z <b>x <b>y <b>z.
    m1, m2 = re.match(r"^(.*_)([a-z])x$", first), re.match(r"^(.*_)([a-z])z$", last)
    if m1 and m2 and m1.group(1) == m2.group(1):
        return [f"{m1.group(1)}{c}{a}" for c in (m1.group(2), m2.group(2)) for a in "xyz"]
    raise ValueError(f"cannot expand the documented column range {name!r}")


def documented_columns(source_dir):
    """The documented names in order; an entry with '*' is a pattern for one or more columns."""
    with open(os.path.join(source_dir, "scenarios", "README.md"), encoding="utf-8") as f:
        text = f.read()
    start = text.index("- `trajectory.csv`")
    end = text.index("Columns not computed", start)
    names = []
    for token in _TOKEN.findall(text[start:end]):
        for part in (p.strip() for p in token.split(",")):
            if _NAME.match(part):
                names.extend(_expand(part))
    return names


def matches_contract(columns, documented):
    """Whether the columns are the documented ones in the documented order (a pattern taking the
    one or more consecutive columns it matches). Returns (ok, why)."""
    i = 0
    for name in documented:
        if "*" in name:
            n = 0
            while i < len(columns) and fnmatch.fnmatchcase(columns[i], name):
                i, n = i + 1, n + 1
            if n == 0:
                return False, f"no column for {name!r} at column {i} ({columns[i:i + 1]})"
        else:
            if i >= len(columns) or columns[i] != name:
                return False, f"column {i} is {columns[i:i + 1]}, documented {name!r}"
            i += 1
    if i != len(columns):
        return False, f"undocumented columns {columns[i:]}"
    return True, ""
