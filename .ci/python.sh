#!/usr/bin/env bash
# CI stage: the Python package built from the repository (maturin, PyO3 abi3) into a fresh virtual
# environment, then its pytest suite. Installs what it needs: python3 with venv (apt-get, when
# missing and root), maturin, pytest and the package's dependencies (pip, from the registry).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! python3 -c "import venv, ensurepip" >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3 python3-venv python3-pip >/dev/null
    else
        echo "python stage: python3 with venv is missing and cannot be installed here (not root or no apt-get)" >&2
        exit 1
    fi
fi
# The extension module is a member of the workspace (formatted and linted with it by .ci/run) and
# builds into its target folder after the command-line program, so the engine crates and their
# dependencies compile once for both. The wheel is built by maturin directly and installed with its
# test extras: the same build backend as `pip install ./python`, without pip's isolated rebuild.
# The comparisons run the command-line program of the same commit.
cargo build --release -q -p stochrail
venv="${STOCHRAIL_VENV:-$(mktemp -d)/venv}"
python3 -m venv "$venv"
"$venv/bin/pip" install -q --upgrade pip
"$venv/bin/pip" install -q "maturin>=1.5,<2"
wheels=$(mktemp -d)
"$venv/bin/maturin" build --release --quiet -m python/Cargo.toml -o "$wheels"
wheel=$(ls "$wheels"/stochrail-*.whl)
"$venv/bin/pip" install -q "$wheel[test]"
STOCHRAIL_BIN="$PWD/target/release/stochrail" "$venv/bin/python" -m pytest -q python/tests
