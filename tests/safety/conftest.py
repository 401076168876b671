import os
import shutil

import pytest


@pytest.fixture(scope="session")
def cli():
    """Path of the built `regolith` program (CTest passes it in REGOLITH_CLI)."""
    path = os.environ.get("REGOLITH_CLI") or shutil.which("regolith")
    if not path:
        pytest.fail("REGOLITH_CLI is not set and no regolith program is on PATH")
    return path
