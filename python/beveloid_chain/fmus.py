"""The FMUs of the chain: where they are and what their model descriptions say.

``FMU_DIR`` is ``$BEVELOID_FMU_DIR``, else ``out/`` of the repository this package lies in (the
package runs from the source tree: scripts/python-env.sh puts ``python/`` on the venv's path).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from .archives import check_fmu

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "out"
FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", OUT))

# Component name -> FMU file stem (= modelIdentifier), in the chain's order.
COMPONENTS = {"motor": "drive_motor", "gear": "beveloid_gear", "shaft": "flexible_shaft",
              "propeller": "marine_propeller"}



def stem(component: str) -> str:
    """The FMU (modelIdentifier) of a component: ``COMPONENTS[component]``, where a numbered
    component of the two-stage chain (``gear1``, ``shaft2``) is its kind's FMU."""
    if component in COMPONENTS:
        return COMPONENTS[component]
    kind = re.sub(r"\d+$", "", component)
    if kind not in COMPONENTS:
        raise KeyError(f"no FMU for the component {component!r}")
    return COMPONENTS[kind]


_CHECKED: dict = {}


def fmu_path(component: str) -> Path:
    """The FMU file of ``component`` in ``FMU_DIR``, checked (``archives.check_fmu``: a ZIP
    archive, intact, an FMI 2.0 Co-Simulation FMU of the expected modelIdentifier with the
    binary for this platform) before anything loads it."""
    path = FMU_DIR / f"{stem(component)}.fmu"
    if not path.exists():
        raise FileNotFoundError(f"{path} is missing: run scripts/build-fmu.sh")
    st = path.stat()
    key = (str(path), st.st_size, st.st_mtime_ns)
    if key not in _CHECKED:
        check_fmu(path, expect_identifier=stem(component))
        _CHECKED[key] = True
    return path


_MD_CACHE: dict = {}


def model_variables(component: str) -> dict:
    """name -> fmpy ScalarVariable of the component's FMU."""
    key = stem(component)
    if key not in _MD_CACHE:
        from fmpy import read_model_description

        md = read_model_description(str(fmu_path(component)))
        _MD_CACHE[key] = (md, {v.name: v for v in md.modelVariables})
    return _MD_CACHE[key][1]


def model_description(component: str):
    model_variables(component)
    return _MD_CACHE[stem(component)][0]
