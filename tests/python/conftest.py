"""Shared fixtures of the Python host tests: the packaged gearpair.fmu.

The FMU is $CARGO_TARGET_DIR/fmu/gearpair.fmu (default target/; scripts/test-all.sh
builds it first), or the file named by GEARPAIR_FMU; if it is missing it is built here with
`cargo run --release -p packaging`.
"""

import os
import pathlib
import shutil
import subprocess
import tempfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def fmu_file() -> pathlib.Path:
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    path = pathlib.Path(os.environ.get("GEARPAIR_FMU", target / "fmu" / "gearpair.fmu"))
    if not path.is_file():
        subprocess.run(["cargo", "run", "--release", "-p", "packaging"], cwd=ROOT, check=True)
    return path


@pytest.fixture(scope="session")
def fmu_path() -> str:
    return str(fmu_file())


@pytest.fixture(scope="session")
def model_description(fmu_path):
    from fmpy import read_model_description

    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path):
    from fmpy import extract

    d = tempfile.mkdtemp(prefix="gearpair-fmu-")
    extract(fmu_path, d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def vrs(model_description):
    """Value reference of every variable, by name."""
    return {v.name: v.valueReference for v in model_description.modelVariables}
