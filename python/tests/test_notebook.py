"""The example notebook executes (jupyter nbconvert, as a user would run it) and draws its figures."""
import os
import subprocess
import sys

import nbformat

from conftest import SOURCE, python_env


def test_notebook_executes_and_draws(tmp):
    env = python_env()
    env["ASBAL_NOTEBOOK_OUT"] = str(tmp / "out")
    env["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
    subprocess.run([sys.executable, "-m", "jupyter", "nbconvert", "--to", "notebook", "--execute",
                    "--ExecutePreprocessor.timeout=600", "--output-dir", tmp, "--output", "executed.ipynb",
                    SOURCE / "examples" / "python_tutorial.ipynb"], check=True, env=env, capture_output=True)
    nb = nbformat.read(tmp / "executed.ipynb", as_version=4)
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    assert sum("image/png" in o.get("data", {}) for o in outputs) == 3
    for f in ("specimen.png", "example1.png", "sweep.png"):
        assert (tmp / "out" / f).read_bytes()[:4] == b"\x89PNG", f
    figures = sorted(os.listdir(tmp / "out" / "sweep" / "rates-results" / "figures"))
    assert figures == ["coord.png", "s0.png", "vma.png"]
