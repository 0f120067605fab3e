#!/usr/bin/env bash
# The Python API's tests, in a fresh virtual environment: installs maturin, numpy,
# gymnasium, pettingzoo and pytest (requirements-test.txt), builds the extension into it
# (`maturin develop`, the dev profile, in the workspace's target folder), and runs pytest.
# One test writes a policy file with the command line: the workspace's debug build of
# aspl-soccer, built here when missing (or $ASPL_SOCCER_BIN).
set -euo pipefail
cd "$(dirname "$0")"
python=${PYTHON:-python3}
venv=$(mktemp -d)/venv
trap 'rm -rf "$(dirname "$venv")"' EXIT
"$python" -m venv "$venv"
"$venv/bin/pip" install -q --disable-pip-version-check -r requirements-test.txt
if [ -z "${ASPL_SOCCER_BIN:-}" ]; then
  target=${CARGO_TARGET_DIR:-../target}
  [ -x "$target/debug/aspl-soccer" ] || cargo build --locked --bin aspl-soccer
  export ASPL_SOCCER_BIN=$(cd "$target/debug" && pwd)/aspl-soccer
fi
VIRTUAL_ENV="$venv" PATH="$venv/bin:$PATH" "$venv/bin/maturin" develop --locked -q
"$venv/bin/python" -m pytest -q tests "$@"
