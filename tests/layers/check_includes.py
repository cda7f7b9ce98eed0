#!/usr/bin/env python3
"""Checks that every layer's #include lines respect the README's layer table ("What is where").

  check_includes.py [ROOT]      # ROOT: a source tree (default: this script's, two directories up)

The table is the one place the rules live: a row whose path is `include/clever/<layer>` declares the layer, and
its "may include" cell is a comma-separated list of
  - layers: the layer may include their headers and, transitively, whatever they may include;
  - `all above`: every layer in a row above this one (and, transitively, what those may include);
  - libraries: MuJoCo and OSMesa are checked, and only where listed (never passed on to the layers above);
    the other known names (Eigen, yaml-cpp, ...) are documentation.
Files checked: include/clever/<layer>/** and src/<layer>/** (.h, .cc). A directory there without a row is an
error, as is a name in the cell that is neither a layer nor a known library. Exit status 1 on any violation, each
printed as FILE:LINE: message.
"""
import os
import re
import sys

# Libraries checked, and the #include paths that mean them.
CHECKED_LIBRARIES = {
    "MuJoCo": re.compile(r"^mujoco/"),
    "OSMesa": re.compile(r"^GL/osmesa\.h$"),
}
DOCUMENTED_LIBRARIES = {"Eigen", "nanoflann", "yaml-cpp", "nlohmann_json", "libsndfile", "CLI11", "GLFW"}

# Violations that exist today and are being fixed, as (file, what it includes). The check fails when one of them
# is gone, so that its line here goes too.
KNOWN_VIOLATIONS = set()

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
LAYER_PATH = re.compile(r"^`?include/clever/([A-Za-z0-9_]+)/?`?$")


class TableError(Exception):
    pass


def parse_table(readme_path):
    """Returns [(layer, [items])] in table order, from the "What is where" section."""
    with open(readme_path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    try:
        start = next(i for i, l in enumerate(lines) if re.match(r"^#+\s*What is where\s*$", l))
    except StopIteration:
        raise TableError(f"{readme_path}: no 'What is where' section")
    rows = []
    for number, line in enumerate(lines[start + 1:], start + 2):
        if line.startswith("#"):
            break
        if not line.startswith("|"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        m = LAYER_PATH.match(cells[0]) if cells else None
        if not m:
            continue
        if len(cells) < 3:
            raise TableError(f"{readme_path}:{number}: the row of {cells[0]} has no 'may include' cell")
        items = [i.strip().strip("`") for i in cells[2].split(",") if i.strip()]
        rows.append((m.group(1), items, number))
    if not rows:
        raise TableError(f"{readme_path}: no row with an include/clever/<layer> path under 'What is where'")
    return rows


def allowed_sets(rows, readme_path):
    """Layer -> (layers it may include, libraries it may include), with the layer closure taken."""
    names = [r[0] for r in rows]
    direct, libraries = {}, {}
    for index, (layer, items, number) in enumerate(rows):
        direct[layer], libraries[layer] = set(), set()
        for item in items:
            if item == "all above":
                direct[layer].update(names[:index])
            elif item in names:
                direct[layer].add(item)
            elif item in CHECKED_LIBRARIES:
                libraries[layer].add(item)
            elif item not in DOCUMENTED_LIBRARIES:
                raise TableError(f"{readme_path}:{number}: {layer} may include '{item}': not a layer of the table "
                                 f"nor a known library ({', '.join(sorted(DOCUMENTED_LIBRARIES | set(CHECKED_LIBRARIES)))})")
    closure = {}
    for layer in names:
        seen, todo = set(), list(direct[layer])
        while todo:
            other = todo.pop()
            if other not in seen:
                seen.add(other)
                todo.extend(direct[other])
        seen.add(layer)
        closure[layer] = seen
    return closure, libraries


def included(path):
    """What an include path means: ('layer', name), ('library', name) or None (anything else)."""
    if path == "clever/build_info.h":  # generated, with clever::core's include directory
        return ("layer", "core")
    m = re.match(r"^clever/([A-Za-z0-9_]+)/", path)
    if m:
        return ("layer", m.group(1))
    for name, pattern in CHECKED_LIBRARIES.items():
        if pattern.match(path):
            return ("library", name)
    return None


def check(root, known_violations=frozenset()):
    """Returns the violations (strings) of the tree at `root`."""
    readme = os.path.join(root, "README.md")
    try:
        rows = parse_table(readme)
        closure, libraries = allowed_sets(rows, readme)
    except TableError as e:
        return [str(e)]
    problems, known_seen = [], set()
    for top in ("include/clever", "src"):
        base = os.path.join(root, top)
        if not os.path.isdir(base):
            continue
        for layer in sorted(os.listdir(base)):
            layer_dir = os.path.join(base, layer)
            if not os.path.isdir(layer_dir):
                continue
            if layer not in closure:
                problems.append(f"{top}/{layer}: a layer without a row in README.md's 'What is where' table")
                continue
            for dirpath, _, files in os.walk(layer_dir):
                for name in sorted(files):
                    if not name.endswith((".h", ".cc")):
                        continue
                    full = os.path.join(dirpath, name)
                    rel = os.path.relpath(full, root)
                    with open(full, encoding="utf-8", errors="replace") as f:
                        for number, line in enumerate(f, 1):
                            m = INCLUDE.match(line)
                            what = included(m.group(1)) if m else None
                            if what is None:
                                continue
                            kind, target = what
                            if kind == "layer" and target in closure[layer]:
                                continue
                            if kind == "library" and target in libraries[layer]:
                                continue
                            if (rel, target) in known_violations:
                                known_seen.add((rel, target))
                                continue
                            may = sorted(closure[layer] - {layer}) + sorted(libraries[layer])
                            problems.append(f"{rel}:{number}: {layer} includes {target} (\"{m.group(1)}\"); README.md "
                                            f"lets {layer} include: {', '.join(may) if may else 'no other layer'}")
    for rel, target in sorted(set(known_violations) - known_seen):
        problems.append(f"{rel}: no longer includes {target}: remove it from KNOWN_VIOLATIONS in {__file__}")
    return problems


def main():
    own_tree = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    root = sys.argv[1] if len(sys.argv) > 1 else own_tree
    # KNOWN_VIOLATIONS are this tree's; another tree (the self-test's) is checked without them.
    problems = check(root, KNOWN_VIOLATIONS if os.path.samefile(root, own_tree) else frozenset())
    for p in problems:
        print(p)
    if problems:
        print(f"check_includes: {len(problems)} violation(s) of the layer table in {os.path.join(root, 'README.md')}")
        return 1
    print("check_includes: every #include of include/clever/<layer> and src/<layer> respects README.md's table")
    return 0


if __name__ == "__main__":
    sys.exit(main())
