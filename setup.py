"""Builds the `clever` package's extension module `_clever` with the project's CMake and packages it
with python/clever/*.py and the shipped models/ and scenarios/ (clever.data_dir()).

The CMake build directory is $CLEVER_BUILD_DIR, default build/ (the README's): an existing build is
reused and only the `_clever` target is built. $CLEVER_BUILD_JOBS sets the parallel jobs (default 1).
"""
import os
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("CLEVER_BUILD_DIR", os.path.join(ROOT, "build"))
        jobs = os.environ.get("CLEVER_BUILD_JOBS", "1")
        configure = ["cmake", "-S", ROOT, "-B", build_dir, "-DCLEVER_BUILD_PYTHON=ON"]
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            # A new build directory: this interpreter's base (a venv's is gone once the venv is).
            base = getattr(sys, "_base_executable", sys.executable)
            configure += ["-DCMAKE_BUILD_TYPE=Release", f"-DPython3_EXECUTABLE={base}"]
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_clever", "-j", jobs])
        built = os.path.join(build_dir, "python", "clever")
        module = "_clever" + sysconfig.get_config_var("EXT_SUFFIX")
        if not os.path.exists(os.path.join(built, module)):
            raise RuntimeError(f"{build_dir} builds the module for another Python than this one "
                               f"({sys.executable}: {module}, found {os.listdir(built)}); set "
                               "CLEVER_BUILD_DIR to a new directory")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(built, module), target)
        # The shipped data, beside the package (clever.data_dir() looks in clever/data first).
        data = os.path.join(os.path.dirname(target), "data")
        for sub in ("models", "scenarios"):
            shutil.rmtree(os.path.join(data, sub), ignore_errors=True)
            shutil.copytree(os.path.join(ROOT, sub), os.path.join(data, sub))


setup(
    packages=["clever"],
    package_dir={"": "python"},
    ext_modules=[Extension("clever._clever", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own staging, inside the CMake build directory's tree rather than beside it.
    options={"build": {"build_base": os.path.join("build", "setuptools")}},
    zip_safe=False,
)
