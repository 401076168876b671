"""Builds the compiled part of the `regolith` Python package with the project's CMake, for
`pip install .` (pyproject.toml). The module and the package's .py files come from the CMake
build of the targets _regolith and regolith_python_package; the shipped data (data/) is copied
into the package, where regolith/_paths.py finds it."""

import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.join(os.path.abspath(self.build_temp), "cmake")
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                               "-DREGOLITH_TESTS=OFF", "-DREGOLITH_MPI=OFF",
                               f"-DPython_EXECUTABLE={sys.executable}"])
        jobs = str(os.cpu_count() or 1)
        subprocess.check_call(["cmake", "--build", build, "--target", "_regolith",
                               "regolith_python_package", "--parallel", jobs])
        built = os.path.join(build, "python", "regolith")
        target = os.path.dirname(os.path.abspath(self.get_ext_fullpath(ext.name)))
        os.makedirs(target, exist_ok=True)
        for name in os.listdir(built):
            if name.startswith("_regolith") and name.endswith(".so"):
                shutil.copy2(os.path.join(built, name), self.get_ext_fullpath(ext.name))
        # Copied over what is there (setuptools' own build folder), nothing removed.
        shutil.copytree(os.path.join(ROOT, "data"), os.path.join(target, "data"),
                        dirs_exist_ok=True)


setup(ext_modules=[Extension("regolith._regolith", sources=[])], cmdclass={"build_ext": CMakeBuild})
