"""The FMU tests' shared set-up: every temporary file the tests and the importers under test make
goes into this run's pytest folder.

fmpy's ``simulate_fmu`` unpacks an FMU into a new temporary folder and removes it only when the
run returns: a run that raises (what the robustness and bad-input tests ask for) leaves 11–12 MB
behind, several dozen times per run of the suite. With ``TMPDIR`` (read by Python's ``tempfile``
and by the child processes and native libraries the tests start) pointed into the session's
pytest folder, they go with it (scripts/test-fmu.sh keeps only failed tests' folders).
"""

import os
import tempfile

import pytest


@pytest.fixture(scope="session", autouse=True)
def temporary_files_in_the_pytest_folder(tmp_path_factory):
    """``TMPDIR`` and ``tempfile.tempdir`` point to a folder of this session for its whole run."""
    folder = tmp_path_factory.mktemp("tmpdir")
    saved = os.environ.get("TMPDIR"), tempfile.tempdir
    os.environ["TMPDIR"] = str(folder)
    tempfile.tempdir = str(folder)
    yield folder
    if saved[0] is None:
        os.environ.pop("TMPDIR", None)
    else:
        os.environ["TMPDIR"] = saved[0]
    tempfile.tempdir = saved[1]
