"""Child process of test_fmpy_host.py's cross-process serialization test
("a versioned byte layout that a different instance, in another
process, restores to continue bit-identically").

Usage: python restore_state_child.py UNZIPDIR STATE_FILE T1 STEPS OUT_JSON

Instantiates a fresh gearpair instance from the extracted FMU in UNZIPDIR,
restores the serialized FMU state read from STATE_FILE, steps STEPS times
from T1 with the DefaultExperiment step and writes the rows of OUTPUTS to
OUT_JSON (json writes floats with repr(), which round-trips every double
exactly, so the parent can compare with ==).
"""

import json
import sys

from fmpy import read_model_description

from gearpair_host import run, slave

OUTPUTS = ["omega1", "omega2", "dte", "meshForce", "meshStiffness", "zeta", "meshDeflection"]


def main(unzipdir, state_file, t1, steps, out_json):
    md = read_model_description(unzipdir)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    b = slave(md, unzipdir, "restored-in-child")
    with open(state_file, "rb") as f:
        data = f.read()
    restored = b.deSerializeFMUstate(data)
    b.setFMUstate(restored)
    b.freeFMUstate(restored)
    rows = run(b, vrs, OUTPUTS, steps, t0=t1)
    b.terminate()
    b.freeInstance()
    with open(out_json, "w") as f:
        json.dump(rows, f)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), sys.argv[5])
