"""The type stub python/dynbody/_core.pyi matches the compiled extension dynbody._core.

mypy's stubtest imports the extension and compares every name of the stub with the runtime
object: classes, functions, methods, properties, parameter names and kinds (positional-only,
keyword-only), defaults, ``__all__``. Names the stub has and the module lacks, or the other
way round, fail. (stubtest cannot see the Rust argument and return types: those are checked
by reading crates/dynbody-py/src; see the comments in the stub.)

mypy is a development dependency, pinned in requirements-dev.lock: its absence is a test
*failure*, not a skip, as for the data packages (conftest.py).
"""

import os
import pathlib
import subprocess
import sys

import dynbody._core
import pytest

# Entries for what the stub cannot express (each with a comment saying why). The file exists
# only when there is such an entry; it is passed to stubtest when it does.
ALLOWLIST = pathlib.Path(dynbody._core.__file__).with_name("_core.stubtest-allowlist")


def test_stub_matches_the_compiled_extension(tmp_path):
    try:
        import mypy.stubtest  # noqa: F401
    except ImportError as e:
        pytest.fail(
            f"mypy is not importable ({e}): it is a development dependency, pinned in the lock file "
            "requirements-dev.lock (`make setup` installs it)"
        )
    command = [
        sys.executable,
        "-m",
        "mypy.stubtest",
        "dynbody._core",
        # No project configuration: the check is the same whatever mypy settings the repository
        # gains later.
        "--mypy-config-file",
        os.devnull,
    ]
    if ALLOWLIST.exists():
        command += ["--allowlist", str(ALLOWLIST)]
    # Run in a scratch directory: stubtest writes a .mypy_cache into the working directory.
    result = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    output = f"$ {' '.join(command)}\n{result.stdout}{result.stderr}"
    print(output)
    assert result.returncode == 0, f"stubtest found differences between _core.pyi and dynbody._core:\n{output}"
    assert "Success: no issues found" in result.stdout, output
