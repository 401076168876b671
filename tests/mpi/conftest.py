import os
import shutil

import pytest


@pytest.fixture(scope="session")
def cli():
    return os.environ.get("REGOLITH_CLI") or shutil.which("regolith")


@pytest.fixture(scope="session")
def mpirun():
    launcher = os.environ.get("REGOLITH_MPIRUN") or shutil.which("mpirun")
    if not launcher:
        pytest.fail("no mpirun: scripts/setup.sh installs openmpi-bin")
    return launcher


@pytest.fixture(scope="session")
def mpi_env():
    env = dict(os.environ)
    # Open MPI refuses root unless told (CI and containers run as root); one thread per rank,
    # since the ranks oversubscribe this machine's cores.
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMP_NUM_THREADS="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    return env
