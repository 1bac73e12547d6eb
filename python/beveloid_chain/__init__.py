"""The marine drivetrain co-simulation chain: drive motor -> beveloid gear pair -> propeller.

    motor.motor.torque      -> gear.drive.torque      [N.m]
    gear.pinion.speed       -> motor.shaft.speed      [rad/s]
    gear.gear.speed         -> propeller.shaft.speed  [rad/s]
    propeller.shaft.torque  -> gear.load.torque       [N.m]

or, with the flexible shaft between the gear and the propeller (``Chain(shaft=True)``,
``--shaft``): gear.gear.speed -> shaft.flange_a.speed, shaft.flange_a.torque ->
gear.load.torque, shaft.flange_b.speed -> propeller.shaft.speed, propeller.shaft.torque ->
shaft.flange_b.torque; or the two-stage gearbox (``Chain(stages=2)``, ``--stages 2``): motor ->
gear1 -> shaft1 (massless coupling, shaft.driven_end = 2) -> gear2 -> shaft2 (propeller shaft)
-> propeller (``TWO_STAGE_CONNECTIONS``).

The gear FMU runs in its drivetrain mode (model.drive_mode = 2: the mesh phase follows the
pinion angle, the speeds come from the torques).

The package (``import beveloid_chain as ch``; imported by tests/python/test_chain.py,
test_chain_cli.py and scripts/run-up.py; scripts/python-env.sh puts ``python/`` on the venv's
path):

- ``Chain`` (``chain``): parameters of the FMUs, communication step, stop time;
  ``operating_point(chain)``: the steady state by hand;
- ``fmus``: where the FMUs are (``$BEVELOID_FMU_DIR``, else out/) and their model descriptions;
- ``write_ssp(chain, path)`` (``ssp``): an SSP 1.0 archive, ``SystemStructure.ssd`` with the
  FMUs under ``resources/`` and their parameters as inline parameter bindings, every
  component's set named ``PARAMETER_SET``;
- ``check_ssp``, ``check_fmu``, ``ArchiveError``, ``atomic_output`` (``archives``): archives
  checked before any engine sees them, output files never left half-written;
- ``run_libcosim(ssp, chain, ...)`` (``libcosim``): libcosim's fixed-step master (libcosimpy),
  in-process; ``run_libcosim_subprocess`` runs it in a child process (``python -m
  beveloid_chain libcosim-child``);
- ``run_ecos(ssp, chain)``, ``run_ecos_subprocess`` (``ecos``): the archive on Ecos (ecospy),
  the second SSP engine; ``unpacked_ssp`` unpacks an archive for ``EcosSimulation`` and
  removes it afterwards (Ecos leaves its own unpacked copies in the temporary folder);
- ``run_fmpy(chain, order=...)`` (``fmpy_master``): a small fmpy master loop, Jacobi
  (libcosim's order) or Gauss-Seidel;
- ``save_result``, ``load_result``, ``steady_means`` (``results``); ``speed`` (``speed``);
- ``main`` (``cli``): the command line, ``scripts/chain.py`` or ``python -m beveloid_chain``.
"""

from .archives import ArchiveError, atomic_output, check_fmu, check_ssp
from .chain import (
    CONNECTIONS,
    GEAR_STAGE1,
    GEAR_STAGE2,
    TWO_STAGE_COMPONENTS,
    TWO_STAGE_CONNECTIONS,
    checked_quantities,
    GEAR_CHAIN,
    GEAR_CHEAP,
    RECORD,
    RPM,
    SHAFT_CONNECTIONS,
    Chain,
    operating_point,
    propeller_torque,
    start_value,
)
from .cli import MAX_STEPS, main
from .fmpy_master import Slave, run_fmpy
from .ecos import run_ecos, run_ecos_subprocess, unpacked_ssp
from .fmus import (COMPONENTS, FMU_DIR, OUT, ROOT, fmu_path, model_description, model_variables,
                   stem)
from .libcosim import (EngineError, LibcosimError, initial_values, run_libcosim,
                       run_libcosim_subprocess)
from .results import load_result, save_result, steady_means
from .speed import speed
from .ssp import CONNECTOR_UNIT, PARAMETER_SET, UNITS, system_structure, write_ssp

__all__ = [
    "CONNECTIONS", "GEAR_CHAIN", "GEAR_CHEAP", "RECORD", "RPM", "SHAFT_CONNECTIONS", "Chain",
    "operating_point", "propeller_torque", "start_value", "MAX_STEPS", "main", "Slave",
    "run_fmpy", "COMPONENTS", "FMU_DIR", "OUT", "ROOT", "fmu_path", "model_description",
    "model_variables", "LibcosimError", "initial_values", "run_libcosim",
    "run_libcosim_subprocess", "load_result", "save_result", "steady_means", "speed",
    "CONNECTOR_UNIT", "UNITS", "system_structure", "write_ssp",
    "ArchiveError", "atomic_output", "check_fmu", "check_ssp", "GEAR_STAGE1", "GEAR_STAGE2",
    "TWO_STAGE_COMPONENTS", "TWO_STAGE_CONNECTIONS", "checked_quantities", "run_ecos",
    "run_ecos_subprocess", "stem", "EngineError", "PARAMETER_SET", "unpacked_ssp",
]
