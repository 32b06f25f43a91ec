"""Build configuration beyond pyproject.toml: the one compiled module.

``hyperfan.polyhedra._motzkin`` (C, the Python C API only) is the fast path of the exact
double description that every surface cone goes through; see
``hyperfan/polyhedra/_motzkin.c``.  It is optional: without a C compiler the build goes on
without it and hyperfan uses the pure-Python double description, with the same results.
"""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "hyperfan.polyhedra._motzkin",
            sources=["hyperfan/polyhedra/_motzkin.c"],
            extra_compile_args=["-O2"],
            optional=True,
        )
    ]
)
