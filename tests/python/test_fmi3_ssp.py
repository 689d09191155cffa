"""The SSP systems with the FMI 3.0 FMUs (dist/fmi3/<system>.ssp, written by scripts/fmi3-systems from
scripts/build-fmus): the FMI 2.0 system with each component's FMU swapped for its FMI 3.0 archive and
nothing else. Checked: the same SystemStructure.ssd and parameter set; each component the FMI 3.0 FMU
of the same model; every connector a variable of that FMU's FMI 3.0 description with the causality the
SSD gives. Run: with a pamsim that imports FMI 3.0 (engineer e3's branch), the demo system gives the
FMI 2.0 system's CSV byte for byte; the pamsim of this branch reads FMI 2.0 FMUs only and the run is
skipped with that reason. FMPy 0.3.32's simulate_ssp instantiates every component as FMU2Slave, so it
does not run FMI 3.0 systems."""
import hashlib
import io
import pathlib
import subprocess
import zipfile

import lxml.etree as etree
import pytest

from test_pamsim_fmpy import pamsim_binary

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SYSTEMS = ["rehab-ilc.ssp", "rig-ilc.ssp", "rehab-ilc-paper.ssp"]


def archive(path):
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmus first")
    return zipfile.ZipFile(path)


def description(fmu_bytes):
    with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as fmu:
        return etree.fromstring(fmu.read("modelDescription.xml"))


@pytest.mark.parametrize("system", SYSTEMS)
def test_the_fmi3_system_is_the_fmi2_system_with_the_fmi3_fmus(system):
    with archive(DIST / system) as two, archive(DIST / "fmi3" / system) as three:
        assert two.namelist() == three.namelist()
        for name in two.namelist():
            if not name.endswith(".fmu"):
                assert two.read(name) == three.read(name), name
        ssd = etree.fromstring(three.read("SystemStructure.ssd"))
        components = ssd.findall(f".//{SSD}Component")
        assert components
        for component in components:
            md2 = description(two.read(component.get("source")))
            md3 = description(three.read(component.get("source")))
            assert md2.get("fmiVersion") == "2.0" and md3.get("fmiVersion") == "3.0"
            identifier = md3.find("CoSimulation").get("modelIdentifier")
            assert identifier == md2.find("CoSimulation").get("modelIdentifier")
            fmu3 = (DIST / "fmi3" / f"{identifier}.fmu").read_bytes()
            assert three.read(component.get("source")) == fmu3
            variables = {v.get("name"): v.get("causality") for v in md3.find("ModelVariables")}
            for connector in component.findall(f"{SSD}Connectors/{SSD}Connector"):
                name = connector.get("name")
                assert variables.get(name) == connector.get("kind"), f"{identifier}: {name}"


def pamsim_reads_fmi3(pamsim):
    shown = subprocess.run([pamsim, "ssp", "show", str(DIST / "fmi3" / "rehab-ilc.ssp")],
                           capture_output=True, text=True)
    return shown.returncode == 0, shown.stderr.strip()


def test_pamsim_runs_the_fmi3_demo_system_as_the_fmi2_one(tmp_path):
    pamsim = pamsim_binary()
    reads, why = pamsim_reads_fmi3(pamsim)
    if not reads:
        assert "FMI 3.0" in why, why
        pytest.skip(f"this pamsim imports FMI 2.0 FMUs only: {why.splitlines()[-1]}")
    digests = []
    for ssp in [DIST / "rehab-ilc.ssp", DIST / "fmi3" / "rehab-ilc.ssp"]:
        out = tmp_path / f"{ssp.parent.name}.csv"
        subprocess.run([pamsim, "run", str(ssp), "--algorithm", "gauss-seidel", "--out", str(out)],
                       check=True, capture_output=True)
        digests.append(hashlib.sha256(out.read_bytes()).hexdigest())
    assert digests[0] == digests[1]
