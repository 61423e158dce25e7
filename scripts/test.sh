#!/usr/bin/env bash
# Every test: native unit and integration tests, wasm-bindgen-test in node, and the browser
# end-to-end tests against the built dist/. Installs what is missing first.
set -euo pipefail
cd "$(dirname "$0")/.."
export NO_COLOR=1
bash scripts/setup.sh --browser

echo "== the house's habits: formatting, lints and docs, warnings denied"
cargo fmt --check
cargo clippy --release --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --release --no-deps

echo "== native tests (cargo test --release)"
cargo test --release

echo "== wasm-bindgen-test in node"
cargo test --release --target wasm32-unknown-unknown --test wasm_api

echo "== build the page"
bash scripts/build-wasm.sh
npx vite build --logLevel warn
node scripts/precompress.mjs dist
npx vite build --config vite.offline.config.js --logLevel warn
node scripts/csp-offline.mjs

echo "== node and browser tests (node --test)"
node --test tests/node/
