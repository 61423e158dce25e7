#!/usr/bin/env bash
# Builds the wasm module and its JS glue into www/pkg (ES module, `--target web`), then
# shrinks it with binaryen's wasm-opt from npm (Debian's is too old for current rustc).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --lib --target wasm32-unknown-unknown
wasm-bindgen --target web --out-dir www/pkg --out-name smclab \
  target/wasm32-unknown-unknown/release/smclab.wasm
# The page compiles the module itself and hands it to its workers, so the glue's default URL
# (which would make Vite bundle the module a second time inside the worker) goes.
sed -i "s|new URL('smclab_bg.wasm', import.meta.url)|undefined /* the page passes the module in */|" www/pkg/smclab.js
if [ -x node_modules/.bin/wasm-opt ]; then
  node_modules/.bin/wasm-opt -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue www/pkg/smclab_bg.wasm -o www/pkg/smclab_bg.opt.wasm
  mv www/pkg/smclab_bg.opt.wasm www/pkg/smclab_bg.wasm
fi
echo "build-wasm: www/pkg/smclab_bg.wasm $(wc -c < www/pkg/smclab_bg.wasm) bytes"
