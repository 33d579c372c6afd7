"""`cmake --install` into a temporary prefix: the CLI and the module run from there, outside the tree."""
import os
import subprocess
import sys
import sysconfig

from conftest import BUILD, CLI, EXAMPLE1


def test_install_into_a_prefix_and_run_both(tmp):
    prefix = tmp / "prefix"
    subprocess.run(["cmake", "--install", BUILD, "--prefix", prefix], check=True, capture_output=True)
    cli = prefix / "bin" / "asbal"
    version = sysconfig.get_config_var("py_version_short")
    site = prefix / "lib" / f"python{version}" / "dist-packages"
    assert cli.is_file() and (site / "asbal" / "__init__.py").is_file() and (site / "asbal" / "sweep.py").is_file()
    work = tmp / "work"
    work.mkdir()
    subprocess.run([cli, "run", EXAMPLE1, "--out", "cli", "-q"], cwd=work, check=True, capture_output=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import asbal, sys; r = asbal.run_deck(sys.argv[1], out='py'); print(asbal.__file__); "
            "print(r.final['cycle'])")
    out = subprocess.run([sys.executable, "-c", code, EXAMPLE1], cwd=work, env=env, check=True, capture_output=True,
                         text=True).stdout.split()
    assert out[0] == str(site / "asbal" / "__init__.py")
    assert (work / "py" / "example1_150.csv").read_bytes() == (work / "cli" / "example1_150.csv").read_bytes()
    # and the installed CLI is the built one
    built = subprocess.run([CLI, "--version"], capture_output=True, text=True).stdout
    assert subprocess.run([cli, "--version"], capture_output=True, text=True).stdout == built
    spec_check = subprocess.run([sys.executable, "-m", "asbal.sweep", "--help"], cwd=work, env=env,
                                capture_output=True, text=True)
    assert spec_check.returncode == 0 and "--scheduler" in spec_check.stdout
    # `asbal sweep` finds the installed package itself (no PYTHONPATH)
    bare = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    via_cli = subprocess.run([cli, "sweep", "--help"], cwd=work, env=bare, capture_output=True, text=True)
    assert via_cli.returncode == 0 and via_cli.stdout == spec_check.stdout
