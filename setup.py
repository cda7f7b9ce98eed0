"""Builds the `clever` package's extension module `_clever` with the project's CMake and packages it
with python/clever/*.py and the shipped models/ and scenarios/ (clever.data_dir()).

The CMake build directory is $CLEVER_BUILD_DIR, default build/ (the README's): an existing build is
reused and only the `_clever` target is built. $CLEVER_BUILD_JOBS sets the parallel jobs (default 1).
"""
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("CLEVER_BUILD_DIR", os.path.join(ROOT, "build"))
        jobs = os.environ.get("CLEVER_BUILD_JOBS", "1")
        subprocess.check_call([
            "cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DCLEVER_BUILD_PYTHON=ON",
            f"-DPython3_EXECUTABLE={sys.executable}",
        ])
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_clever", "-j", jobs])
        built = os.path.join(build_dir, "python", "clever")
        module = next(f for f in os.listdir(built) if f.startswith("_clever") and f.endswith(".so"))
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
    zip_safe=False,
)
