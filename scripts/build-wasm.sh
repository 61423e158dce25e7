#!/usr/bin/env bash
# Builds the wasm modules and their JS glue into www/pkg (ES module, `--target web`), each
# shrunk with binaryen's wasm-opt from npm (Debian's is too old for current rustc):
#   www/pkg/smclab_bg.wasm       every lab: node, the tests, the offline file, a link to no lab
#   www/pkg/labs/<lab>.wasm      one lab each (cargo feature = the lab's name): the served page
#                                loads the module of the lab it shows (issue 27, the size)
#   www/pkg/labs/index.js        those modules' URLs for Vite, in the registry's order
# Every module has the same exports, so they share one glue, www/pkg/smclab.js (checked here).
set -euo pipefail
cd "$(dirname "$0")/.."
WASM=target/wasm32-unknown-unknown/release/smclab.wasm

# $1: the output .wasm; the rest: cargo's feature arguments.
build_module() {
  local out=$1; shift
  cargo build --release --lib --target wasm32-unknown-unknown "$@"
  local tmp; tmp=$(mktemp -d)
  wasm-bindgen --target web --out-dir "$tmp" --out-name smclab "$WASM"
  # The page compiles the module itself and hands it to its workers, so the glue's default
  # URL (which would make Vite bundle the module a second time inside the worker) goes.
  sed -i "s|new URL('smclab_bg.wasm', import.meta.url)|undefined /* the page passes the module in */|" "$tmp/smclab.js"
  if [ "$out" = www/pkg/smclab_bg.wasm ]; then
    rm -rf www/pkg && mkdir -p www/pkg/labs
    cp "$tmp"/smclab.js "$tmp"/smclab.d.ts "$tmp"/smclab_bg.wasm.d.ts www/pkg/
  elif ! cmp -s "$tmp/smclab.js" www/pkg/smclab.js; then
    echo "build-wasm: the glue of $out differs from every lab's (www/pkg/smclab.js)" >&2
    exit 1
  fi
  if [ -x node_modules/.bin/wasm-opt ]; then
    node_modules/.bin/wasm-opt -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue "$tmp/smclab_bg.wasm" -o "$out"
  else
    cp "$tmp/smclab_bg.wasm" "$out"
  fi
  rm -rf "$tmp"
  echo "build-wasm: $out $(wc -c < "$out") bytes"
}

build_module www/pkg/smclab_bg.wasm
for lab in $(node scripts/lab-modules.mjs names); do
  build_module "www/pkg/labs/$lab.wasm" --no-default-features --features "$lab"
done
node scripts/lab-modules.mjs index
