"""Builds the third-party FMUs of the tests (issue 16) into a folder, from registry packages:

* `AngleSensor.fmu`: FMI 2.0 Co-Simulation by PythonFMU 0.7 (`tests/fmus/pythonfmu/`);
* `AngleSensor3.fmu`: FMI 3.0 Co-Simulation by pythonfmu3 (`tests/fmus/pythonfmu3/`);
* `ControllerContainer.fmu`: FMPy's container FMU (FMI 2.0 Co-Simulation, the binary shipped in
  the FMPy wheel) around this project's `dist/pam_arm_controller.fmu` (`scripts/build-fmus`),
  exposing its inputs, parameters and outputs.

Beside each FMU, `<name>/modelDescription.xml` is the description it ships, for the Rust tests
(`modelDescription/tests/third_party.rs`). Usage:

    .venv/bin/python tests/fmus/build_third_party.py OUT [--controller dist/pam_arm_controller.fmu]

Prints one line per FMU built. Without the controller FMU the container is skipped with a line
saying so (and the Rust test, which asks for it, fails).
"""

import argparse
import shutil
import sys
import tempfile
import uuid
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def build_pythonfmu(out: Path) -> Path:
    from pythonfmu import FmuBuilder

    return Path(FmuBuilder.build_FMU(HERE / "pythonfmu" / "AngleSensor.py", dest=out))


def build_pythonfmu3(out: Path) -> Path:
    from pythonfmu3 import FmuBuilder

    return Path(FmuBuilder.build_FMU(HERE / "pythonfmu3" / "AngleSensor3.py", dest=out))


def container_description(component_md, name: str):
    """The container's own description: `time`, then the component's inputs, parameters and
    outputs under the same names, with its outputs and the initial unknowns FMI 2.0 section
    2.2.8 asks for."""
    from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable, Unknown

    md = ModelDescription(
        fmiVersion="2.0",
        modelName=name,
        instantiationToken="{" + str(uuid.uuid5(uuid.NAMESPACE_URL, "pam-arm/" + name)) + "}",
        description="FMPy container FMU around pam_arm_controller (issue 16 fixture)",
        generationTool="FMPy container_fmu",
        coSimulation=CoSimulation(modelIdentifier="container_fmu", canHandleVariableCommunicationStepSize=True),
    )
    e = component_md.defaultExperiment
    md.defaultExperiment = DefaultExperiment(startTime=e.startTime, stopTime=e.stopTime, stepSize=e.stepSize)
    # The container steps its components with this step (its configuration requires one).
    md.coSimulation.fixedInternalStepSize = float(e.stepSize)
    md.unitDefinitions = component_md.unitDefinitions
    md.typeDefinitions = component_md.typeDefinitions
    # The container's value reference 0 is its independent variable: its binary maps value
    # reference i to the (i - 1)-th variable of its configuration.
    time = ModelVariable(name="time", type="Real", causality="independent", variability="continuous")
    md.modelVariables.append(time)
    mappings = {}
    for v in component_md.modelVariables:
        if v.causality not in ("input", "parameter", "output"):
            continue
        # FMPy 0.3.32's container names an Enumeration's type "Enumeration" in its
        # configuration, which its binary does not read ("unknown variant `Enumeration`"):
        # such a variable is exposed as the Integer it is at the C API (fmi2Integer).
        enumeration = v.type == "Enumeration"
        kind = "Integer" if enumeration else v.type
        copy = ModelVariable(name=v.name, type=kind, causality=v.causality, variability=v.variability)
        copy.description = v.description
        copy.initial = v.initial if v.causality == "output" else None
        copy.start = v.start
        copy.unit = v.unit
        copy.declaredType = None if enumeration else v.declaredType
        md.modelVariables.append(copy)
        mappings[copy] = v
    for copy in md.modelVariables:
        if copy.causality == "output":
            md.outputs.append(Unknown(variable=copy))
            if copy.initial in (None, "approx", "calculated") and copy.variability != "constant":
                md.initialUnknowns.append(Unknown(variable=copy))
    return md, mappings


def build_container(out: Path, controller: Path) -> Path:
    from fmpy import read_model_description
    from fmpy.container_fmu import Configuration
    from fmpy.container_fmu.cli import create_container_fmu
    from fmpy.container_fmu.config import Component

    component_md = read_model_description(controller)
    md, mappings = container_description(component_md, "ControllerContainer")
    component = Component(name="controller", filename=controller, modelDescription=component_md)
    configuration = Configuration(
        parallelDoStep=False,
        modelDescription=md,
        components=[component],
        connections=[],
        variableMappings={copy: [(component, v)] for copy, v in mappings.items()},
    )
    target = out / "ControllerContainer.fmu"
    with tempfile.TemporaryDirectory() as unzipdir:
        create_container_fmu(configuration, Path(unzipdir), target)
    return target


def extract_description(fmu: Path) -> Path:
    folder = fmu.parent / fmu.stem
    folder.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(fmu) as archive:
        (folder / "modelDescription.xml").write_bytes(archive.read("modelDescription.xml"))
    return folder / "modelDescription.xml"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--controller", type=Path, default=ROOT / "dist" / "pam_arm_controller.fmu")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    built = [build_pythonfmu(args.out), build_pythonfmu3(args.out)]
    if args.controller.is_file():
        built.append(build_container(args.out, args.controller.resolve()))
    else:
        print(f"skipped ControllerContainer.fmu: no {args.controller} (run scripts/build-fmus)")
    for fmu in built:
        print(f"built {fmu} ({extract_description(fmu)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
