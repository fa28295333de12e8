# The module as `cmake --install` puts it: it finds the framework library
# beside its prefix, and through it the installed plugins, also after the
# prefix is moved.
import os
import shutil
import subprocess
import sys

from conftest import BUILD, LADDER

CHECK = """
import sys, ladderflow
prefix = sys.argv[1]
assert ladderflow.__file__.startswith(prefix), ladderflow.__file__
libraries = {t["library"] for t in ladderflow.plugins()}
assert libraries and all(l.startswith(prefix + "/") for l in libraries), libraries
r = ladderflow.Graph(sys.argv[2]).run()
assert r["found"] is True and r["T_sensor_model"].shape == (4, 4)
print("ok")
"""


def check(prefix):
    (module,) = prefix.glob("**/ladderflow.cpython-*.so")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LADDERFLOW_PLUGIN_PATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(module.parent)
    done = subprocess.run([sys.executable, "-c", CHECK, str(prefix), LADDER], env=env, capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout == "ok\n", done.stderr


def test_the_installed_module_finds_its_plugins(tmp_path):
    prefix = tmp_path / "prefix"
    cmake = os.environ.get("LADDERFLOW_CMAKE", "cmake")
    done = subprocess.run([cmake, "--install", str(BUILD), "--prefix", str(prefix)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    check(prefix)
    moved = tmp_path / "moved"
    shutil.move(prefix, moved)
    check(moved)
