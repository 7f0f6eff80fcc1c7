"""`cmake --install` puts the package into the prefix's Python site folder, and it runs
from there with nothing of the build tree."""

import os
import subprocess
import sys

import pytest


def test_the_installed_package_runs_from_the_prefix(tmp_path):
    build = os.environ.get("REFINERY_BINARY_DIR")
    if not build:
        pytest.skip("REFINERY_BINARY_DIR is not set (ctest sets it to the build folder)")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    assert (site / "refinery" / "__init__.py").is_file()
    config = prefix / "share" / "refinery" / "examples" / "pick_place" / "scenario1.yaml"
    script = ("import refinery; r = refinery.run(refinery.load_config(%r)); "
              "print(refinery.__file__, r.solved, "
              "{p['library'] for p in refinery.plugins() if p['library'].startswith('/')})"
              % str(config))
    env = {"PATH": os.environ.get("PATH", ""), "PYTHONPATH": str(site), "REFINERY_PLUGIN_PATH": ""}
    out = subprocess.run([sys.executable, "-c", script], check=True, capture_output=True,
                         text=True, env=env, cwd=tmp_path).stdout
    assert out.startswith(str(site)) and " True " in out
    assert build not in out  # every plugin came from the prefix
