"""The FMUs of the chain: where they are and what their model descriptions say.

``FMU_DIR`` is ``$BEVELOID_FMU_DIR``, else ``out/`` of the repository this package lies in (the
package runs from the source tree: scripts/python-env.sh puts ``python/`` on the venv's path).
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "out"
FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", OUT))

# Component name -> FMU file stem (= modelIdentifier), in the chain's order.
COMPONENTS = {"motor": "drive_motor", "gear": "beveloid_gear", "shaft": "flexible_shaft",
              "propeller": "marine_propeller"}


def fmu_path(component: str) -> Path:
    path = FMU_DIR / f"{COMPONENTS[component]}.fmu"
    if not path.exists():
        raise FileNotFoundError(f"{path} is missing: run scripts/build-fmu.sh")
    return path


_MD_CACHE: dict = {}


def model_variables(component: str) -> dict:
    """name -> fmpy ScalarVariable of the component's FMU."""
    if component not in _MD_CACHE:
        from fmpy import read_model_description

        md = read_model_description(str(fmu_path(component)))
        _MD_CACHE[component] = (md, {v.name: v for v in md.modelVariables})
    return _MD_CACHE[component][1]


def model_description(component: str):
    model_variables(component)
    return _MD_CACHE[component][0]
