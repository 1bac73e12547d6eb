"""The chain as an SSP 1.0 archive (``write_ssp``): ``SystemStructure.ssd`` with the FMUs under
``resources/``, their start values as inline parameter bindings and libcosim's (OSP) fixed-step
algorithm as an annotation."""

from __future__ import annotations

import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .chain import Chain
from .fmus import COMPONENTS, fmu_path, model_variables

# Connector units for the SSD (SI, FMI unit names of the FMUs).
UNITS = {"N.m": {"kg": 1, "m": 2, "s": -2}, "rad/s": {"s": -1, "rad": 1}}
CONNECTOR_UNIT = {
    "motor.torque": "N.m", "drive.torque": "N.m", "shaft.torque": "N.m", "load.torque": "N.m",
    "pinion.speed": "rad/s", "gear.speed": "rad/s", "shaft.speed": "rad/s",
    "flange_a.speed": "rad/s", "flange_a.torque": "N.m", "flange_b.speed": "rad/s",
    "flange_b.torque": "N.m",
}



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
        '  <ssd:System name="drivetrain" description="drive motor -> beveloid gear pair '
        '(drivetrain mode) -> marine propeller">',
        "    <ssd:Elements>",
    ]
    used = {}
    for comp in chain.components():
        stem = COMPONENTS[comp]
        variables = model_variables(comp)
        lines.append(f'      <ssd:Component name="{comp}" source="resources/{stem}.fmu" '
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
                f'              <ssv:ParameterSet version="1.0" name="{comp}">',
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


def write_ssp(chain: Chain, path: Path) -> Path:
    """Writes the .ssp archive: SystemStructure.ssd and resources/<modelIdentifier>.fmu."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", system_structure(chain))
        for comp in chain.components():
            z.write(fmu_path(comp), f"resources/{COMPONENTS[comp]}.fmu")
    return path
