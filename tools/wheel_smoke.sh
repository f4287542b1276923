#!/usr/bin/env bash
# The wheel smoke test (part of `make test`): what a user with only the wheel gets.
#
#   tools/wheel_smoke.sh PYTHON WHEEL_DIR
#
# Builds nothing: WHEEL_DIR holds the wheel `make wheel` built. Creates a clean virtual
# environment in a temporary directory, installs the package's locked requirements
# (requirements.lock, hash-checked) and then the wheel itself with no dependency
# resolution, checks that the installed set is consistent (`pip check`), and from an empty
# directory outside the repository runs what the README promises: `dynbody demo`,
# `dynbody demo --tug`, `dynbody verify` (all cases), `dynbody examples`,
# `dynbody examples copy docking`, `dynbody run` of the copy and of a shipped example by
# name, and a run whose Parquet writer is missing, which must fail before the run.
set -euo pipefail

python=${1:?python interpreter}
wheel_dir=${2:?directory of the wheel}
repo=$(cd "$(dirname "$0")/.." && pwd)
wheel=$(ls -t "$wheel_dir"/dynbody-*.whl | head -n 1)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "wheel smoke test: $wheel in a clean venv, run from $work/empty"
"$python" -m venv "$work/venv"
venv_python="$work/venv/bin/python"
"$venv_python" -m pip install --quiet --disable-pip-version-check --require-hashes -r "$repo/requirements.lock"
"$venv_python" -m pip install --quiet --disable-pip-version-check --no-deps "$wheel"
"$venv_python" -m pip check

mkdir "$work/empty"
cd "$work/empty"
export PATH="$work/venv/bin:$PATH"
unset DYNBODY_DATA_PATH DYNBODY_SCENARIOS
# The package must not be importable from the source tree here.
test "$("$venv_python" -c 'import dynbody, pathlib; print(pathlib.Path(dynbody.__file__).resolve().parents[1])')" = \
  "$(cd "$work/venv" && "$venv_python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"

dynbody --version
dynbody demo | tail -n 3
dynbody demo --tug | tail -n 2
dynbody verify | tail -n 1
dynbody examples
dynbody examples copy docking .
test -f docking.toml
dynbody run docking.toml --no-progress --quiet     # its [recording] file is docking.csv
test -f docking.csv
dynbody run tumbling_tug --no-progress --format parquet | head -n 2
test -f tumbling_tug.parquet
if dynbody examples copy docking . 2>/dev/null; then
  echo "copy over an existing file did not fail" >&2
  exit 1
fi

# Without pyarrow a Parquet run must stop before it starts (exit 2), not after.
"$venv_python" -m pip uninstall --quiet --yes pyarrow
set +e
output=$(dynbody run docking.toml --output no_pyarrow.parquet --no-progress 2>&1)
code=$?
set -e
test "$code" -eq 2
case "$output" in
  *"needs pyarrow"*) ;;
  *) echo "unexpected message: $output" >&2; exit 1 ;;
esac
test ! -e no_pyarrow.parquet
rm docking.csv
dynbody run docking.toml --format csv --no-progress --quiet
test -f docking.csv
echo "wheel smoke test: PASS"
