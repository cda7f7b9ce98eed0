#!/usr/bin/env python3
"""Self-test of check_includes.py on tiny source trees written here (README table + a few headers)."""
import os
import sys
import tempfile
import textwrap
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_includes  # noqa: E402

TABLE = """\
# tiny

## What is where

| path | layer | may include |
|---|---|---|
| `models/` | models | see elsewhere |
| `include/clever/core` | values | Eigen |
| `include/clever/control` | laws | core |
| `include/clever/sim` | the adapter | core, MuJoCo |
| `include/clever/runner` | the loop | all above |
| `include/clever/render` | pictures | runner, MuJoCo, OSMesa |

## Next section
| `include/clever/ignored` | not in the table's section | core |
"""


class CheckIncludes(unittest.TestCase):
    def tree(self, files, readme=TABLE):
        root = tempfile.mkdtemp(prefix="check_includes_")
        self.addCleanup(lambda: __import__("shutil").rmtree(root))
        with open(os.path.join(root, "README.md"), "w") as f:
            f.write(readme)
        for path, text in files.items():
            full = os.path.join(root, path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            with open(full, "w") as f:
                f.write(textwrap.dedent(text))
        return root

    def test_a_tree_that_follows_the_table_passes(self):
        root = self.tree({
            "include/clever/core/types.h": "#include <Eigen/Core>\n",
            "include/clever/control/law.h": '#include "clever/core/types.h"\n#include <vector>\n',
            "src/control/law.cc": '#include "clever/control/law.h"\n#include "local.h"\n',
            "include/clever/sim/adapter.h": '#include <mujoco/mujoco.h>\n#include "clever/core/types.h"\n',
            "src/runner/loop.cc": '#include "clever/sim/adapter.h"\n#include "clever/control/law.h"\n',
            # render may include runner, and so (transitively) sim and core; MuJoCo and OSMesa itself.
            "src/render/r.cc": '#include "clever/core/types.h"\n#include "clever/sim/adapter.h"\n'
                               '#include <GL/osmesa.h>\n#include <mujoco/mujoco.h>\n#include "clever/build_info.h"\n',
        })
        self.assertEqual(check_includes.check(root), [])

    def test_a_layer_including_a_layer_above_it_fails(self):
        root = self.tree({"include/clever/core/types.h": '#include <cmath>\n#include "clever/control/law.h"\n',
                          "include/clever/control/law.h": "\n"})
        self.assertEqual(check_includes.check(root), [
            'include/clever/core/types.h:2: core includes control ("clever/control/law.h"); README.md lets core '
            "include: no other layer"])

    def test_mujoco_outside_sim_and_render_fails_even_above_sim(self):
        root = self.tree({"src/control/law.cc": "#include <mujoco/mujoco.h>\n",
                          "src/runner/loop.cc": '  #  include "mujoco/mjmodel.h"\n'})
        self.assertEqual(check_includes.check(root), [
            'src/control/law.cc:1: control includes MuJoCo ("mujoco/mujoco.h"); README.md lets control include: core',
            'src/runner/loop.cc:1: runner includes MuJoCo ("mujoco/mjmodel.h"); README.md lets runner include: '
            "control, core, sim"])

    def test_osmesa_outside_render_fails(self):
        root = self.tree({"src/sim/gl.cc": "#include <GL/osmesa.h>\n"})
        self.assertEqual(len(check_includes.check(root)), 1)
        self.assertIn("sim includes OSMesa", check_includes.check(root)[0])

    def test_a_layer_without_a_row_fails(self):
        root = self.tree({"include/clever/ignored/x.h": "\n", "src/audio/tone.cc": '#include "clever/core/types.h"\n'})
        self.assertEqual(check_includes.check(root), [
            "include/clever/ignored: a layer without a row in README.md's 'What is where' table",
            "src/audio: a layer without a row in README.md's 'What is where' table"])

    def test_an_unknown_name_in_the_table_fails(self):
        root = self.tree({}, readme=TABLE.replace("| core, MuJoCo |", "| core, mujoco |"))
        [problem] = check_includes.check(root)
        self.assertIn("README.md:10: sim may include 'mujoco': not a layer of the table nor a known library", problem)

    def test_a_known_violation_passes_while_it_exists_and_fails_once_gone(self):
        known = {("src/control/law.cc", "MuJoCo")}
        root = self.tree({"src/control/law.cc": "#include <mujoco/mujoco.h>\n"})
        self.assertEqual(check_includes.check(root, known), [])
        os.remove(os.path.join(root, "src/control/law.cc"))
        [problem] = check_includes.check(root, known)
        self.assertIn("src/control/law.cc: no longer includes MuJoCo: remove it from KNOWN_VIOLATIONS", problem)

    def test_the_script_exits_1_on_a_violation_and_0_on_a_clean_tree(self):
        import subprocess
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_includes.py")
        bad = self.tree({"src/core/a.cc": '#include "clever/sim/adapter.h"\n'})
        good = self.tree({"src/sim/a.cc": '#include "clever/core/types.h"\n'})
        self.assertEqual(subprocess.run([sys.executable, script, bad], capture_output=True).returncode, 1)
        self.assertEqual(subprocess.run([sys.executable, script, good], capture_output=True).returncode, 0)


if __name__ == "__main__":
    unittest.main()
