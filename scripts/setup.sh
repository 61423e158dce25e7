#!/usr/bin/env bash
# Installs what the build and the tests need and is missing: the wasm32 target, rustfmt and
# clippy, the wasm-bindgen CLI of the version Cargo.lock pins, the npm packages and, with
# --browser, Debian's Chromium and ChromeDriver for the browser tests. Safe to run again:
# each step is skipped when already done.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  echo "setup: adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

for component in rustfmt clippy; do
  if ! rustup component list --installed | grep -q "^$component"; then
    echo "setup: adding the $component component (the test command runs the linters)"
    rustup component add "$component"
  fi
done

want=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/"/, "", $3); print $3; exit }' Cargo.lock)
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ]; then
  echo "setup: installing wasm-bindgen-cli $want (found '${have:-none}'); about 4 minutes"
  # Not --locked: the CLI's own lock file pins a crate version the registry here lacks.
  cargo install wasm-bindgen-cli --version "$want"
fi

if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "setup: installing npm packages"
  npm ci --no-audit --no-fund
fi

# The cluster recipes of docs/scaling.md run in the tests: Dask on a local cluster.
if ! .venv-scaling/bin/python -c "import dask.bag, distributed" 2>/dev/null; then
  echo "setup: installing dask and distributed into .venv-scaling (scripts/scaling-requirements.txt)"
  python3 -m venv .venv-scaling
  .venv-scaling/bin/pip install -q -r scripts/scaling-requirements.txt
fi

if [ "${1:-}" = "--browser" ]; then
  if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
    echo "setup: installing Debian's chromium and chromium-driver"
    sudo_cmd=""
    [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
    $sudo_cmd apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq chromium chromium-driver >/dev/null
  fi
fi
