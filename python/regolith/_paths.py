"""Where the package finds regolith's shipped data, at run time: $REGOLITH_DATA, else inside the
package (a `pip install .`), else beside it as an installed prefix lays it out
(PREFIX/lib/regolith/python/regolith -> PREFIX/share/regolith/data) or as the build tree does
(BUILD/python/regolith -> BUILD/share/regolith/data). No source or build path is written into
the package."""

import os

_HERE = os.path.dirname(os.path.abspath(__file__))
_CANDIDATES = (os.path.join(_HERE, "data"),
               os.path.join(_HERE, "..", "..", "..", "..", "share", "regolith", "data"),
               os.path.join(_HERE, "..", "..", "share", "regolith", "data"))


def data_dir():
    """The data folder; FileNotFoundError naming the places looked at when none exists."""
    env = os.environ.get("REGOLITH_DATA")
    if env:
        if not os.path.isdir(env):
            raise FileNotFoundError(f"REGOLITH_DATA = '{env}': not a folder")
        return env
    for candidate in _CANDIDATES:
        if os.path.isdir(candidate):
            return os.path.realpath(candidate)
    raise FileNotFoundError("cannot find regolith's data: looked in "
                            + ", ".join(os.path.normpath(c) for c in _CANDIDATES)
                            + " (set REGOLITH_DATA)")
