"""The chain as an SSP 1.0 archive (``write_ssp``): ``SystemStructure.ssd`` with the FMUs under
``resources/``, their start values as inline parameter bindings and libcosim's (OSP) fixed-step
algorithm as an annotation.

Every component's parameter set has the one name ``PARAMETER_SET``: engines that apply one named
parameter set at a time (Ecos: ``init(parameter_set=...)``) then apply the values of every
component, as libcosim (which applies every binding) does. With one name per component, Ecos
applied one component's values and ran the rest on their FMUs' defaults."""

from __future__ import annotations

import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .archives import atomic_output, check_ssp
from .chain import Chain
from .fmus import fmu_path, model_variables, stem

# The name of the parameter set of every component (one set for the whole system).
PARAMETER_SET = "initialValues"

# Connector units for the SSD (SI, FMI unit names of the FMUs).
UNITS = {"N.m": {"kg": 1, "m": 2, "s": -2}, "rad/s": {"s": -1, "rad": 1}}
CONNECTOR_UNIT = {
    "motor.torque": "N.m", "drive.torque": "N.m", "shaft.torque": "N.m", "load.torque": "N.m",
    "pinion.speed": "rad/s", "gear.speed": "rad/s", "shaft.speed": "rad/s",
    "flange_a.speed": "rad/s", "flange_a.torque": "N.m", "flange_b.speed": "rad/s",
    "flange_b.torque": "N.m", "flange_b.speed_input": "rad/s", "flange_b.drive_torque": "N.m",
}



def sources(chain: Chain) -> dict:
    """{component: its FMU's path in the archive}: ``resources/<modelIdentifier>.fmu``, or, for
    an FMU that several components use (the two gear pairs and the two shafts of the two-stage
    chain), one copy per component, ``resources/<component>/<modelIdentifier>.fmu``. Ecos 0.7.2
    makes one instance of an FMU file that several components name (measured: the second
    component's parameter values reached both); with a file each, every component is its own
    instance there too. libcosim and fmpy take either."""
    comps = chain.components()
    count = {}
    for c in comps:
        count[stem(c)] = count.get(stem(c), 0) + 1
    return {c: (f"resources/{c}/{stem(c)}.fmu" if count[stem(c)] > 1
                else f"resources/{stem(c)}.fmu") for c in comps}


def _description(chain: Chain) -> str:
    if chain.stages == 2:
        return ("drive motor -> stage-1 beveloid gear pair -> intermediate shaft -> stage-2 "
                "beveloid gear pair -> propeller shaft -> marine propeller (drivetrain mode)")
    return "drive motor -> beveloid gear pair (drivetrain mode) -> marine propeller"


def _ssv_value(var, value) -> str:
    ty = var.type
    if ty == "Real":
        return f'<ssv:Real value="{float(value)!r}"/>'
    if ty == "Integer":
        return f'<ssv:Integer value="{int(value)}"/>'
    if ty == "Boolean":
        return f'<ssv:Boolean value="{"true" if value else "false"}"/>'
    raise ValueError(f"{var.name}: unsupported type {ty}")


def _unit_xml(name: str) -> str:
    exps = " ".join(f'{k}="{v}"' for k, v in UNITS[name].items())
    return f'      <ssc:Unit name="{name}"><ssc:BaseUnit {exps}/></ssc:Unit>'


def system_structure(chain: Chain) -> str:
    """The SystemStructure.ssd (SSP 1.0) of the chain."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<ssd:SystemStructureDescription version="1.0" name="MarineDrivetrain"',
        '    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"',
        '    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"',
        '    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"',
        '    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations"',
        '    generationTool="beveloid python -m beveloid_chain">',
        f'  <ssd:System name="drivetrain" description="{_description(chain)}">',
        "    <ssd:Elements>",
    ]
    used = {}
    source = sources(chain)
    for comp in chain.components():
        variables = model_variables(comp)
        lines.append(f'      <ssd:Component name="{comp}" source="{source[comp]}" '
                     'type="application/x-fmu-sharedlibrary">')
        lines.append("        <ssd:Connectors>")
        for a, out, b, inp in chain.connections():
            for c, name, kind in ((a, out, "output"), (b, inp, "input")):
                if c == comp:
                    unit = CONNECTOR_UNIT[name]
                    used[unit] = True
                    lines.append(f'          <ssd:Connector name="{name}" kind="{kind}">'
                                 f'<ssc:Real unit="{unit}"/></ssd:Connector>')
        lines.append("        </ssd:Connectors>")
        values = chain.values(comp)
        if values:
            lines += [
                "        <ssd:ParameterBindings>",
                "          <ssd:ParameterBinding>",
                "            <ssd:ParameterValues>",
                f'              <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">',
                "                <ssv:Parameters>",
            ]
            for name, value in values.items():
                var = variables[name]
                lines.append(f"                  <ssv:Parameter name={quoteattr(name)}>"
                             f"{_ssv_value(var, value)}</ssv:Parameter>")
            lines += [
                "                </ssv:Parameters>",
                "              </ssv:ParameterSet>",
                "            </ssd:ParameterValues>",
                "          </ssd:ParameterBinding>",
                "        </ssd:ParameterBindings>",
            ]
        lines.append("      </ssd:Component>")
    lines.append("    </ssd:Elements>")
    lines.append("    <ssd:Connections>")
    for a, out, b, inp in chain.connections():
        lines.append(f'      <ssd:Connection startElement="{a}" startConnector="{out}" '
                     f'endElement="{b}" endConnector="{inp}"/>')
    lines.append("    </ssd:Connections>")
    lines.append("  </ssd:System>")
    lines.append("  <ssd:Units>")
    lines += [_unit_xml(u) for u in UNITS if u in used]
    lines.append("  </ssd:Units>")
    lines += [
        f'  <ssd:DefaultExperiment startTime="0" stopTime="{chain.stop!r}">',
        "    <ssd:Annotations>",
        '      <ssc:Annotation type="com.opensimulationplatform">',
        "        <osp:Algorithm>",
        f'          <osp:FixedStepAlgorithm baseStepSize="{chain.step!r}"/>',
        "        </osp:Algorithm>",
        "      </ssc:Annotation>",
        "    </ssd:Annotations>",
        "  </ssd:DefaultExperiment>",
        "</ssd:SystemStructureDescription>",
    ]
    return "\n".join(lines) + "\n"


def expected_components(chain: Chain) -> dict:
    """{component: modelIdentifier} that an SSP of ``chain`` holds."""
    return {c: stem(c) for c in chain.components()}


def write_ssp(chain: Chain, path: Path) -> Path:
    """Writes the .ssp archive: SystemStructure.ssd and resources/<modelIdentifier>.fmu (each
    FMU checked first, ``fmus.fmu_path``). The archive is written to a temporary file beside
    ``path``, checked as an engine would read it (``archives.check_ssp``) and then renamed to
    ``path``: on any error nothing is left at ``path`` (an existing file there is kept)."""
    path = Path(path)
    ssd = system_structure(chain)
    fmus = {member: fmu_path(c) for c, member in sources(chain).items()}
    with atomic_output(path) as tmp:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("SystemStructure.ssd", ssd)
            for member, fmu in fmus.items():
                z.write(fmu, member)
        check_ssp(tmp, expected_components(chain))
    return path
