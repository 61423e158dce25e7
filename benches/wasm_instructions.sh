#!/usr/bin/env bash
# Instructions a run of a preset in a wasm module, a count that a busy machine does not move
# (docs/speed.md, eighth round): valgrind's callgrind under node with TurboFan alone, so that
# the same machine code runs every time; (instructions of 1 + K runs - those of 1 run) / K.
# The start-up cancels, but not quite (the glue's compilation, the collector): a few million
# instructions of noise, so a short run needs a larger K (RUNS=K, default 3; 20 for runs of a
# few million instructions, repeated counts then agree within about 1 %).
#   [RUNS=K] bash benches/wasm_instructions.sh module.wasm preset [method]
# e.g. bash benches/wasm_instructions.sh www/pkg/smclab_bg.wasm example2
# Needs valgrind (not installed by scripts/setup.sh; a developer's tool, not run by the tests).
set -euo pipefail
cd "$(dirname "$0")/.."
module=${1:?usage: wasm_instructions.sh module.wasm preset [method]}
preset=${2:?usage: wasm_instructions.sh module.wasm preset [method]}
method=${3:-}
count() {
  local out
  if ! out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null \
    node --no-liftoff --single-threaded benches/wasm_instructions_run.mjs "$module" "$preset" "$1" $method 2>&1); then
    echo "wasm_instructions: the runs of $preset failed:" >&2
    echo "$out" | grep -v '^==' | tail -3 >&2
    return 1
  fi
  echo "$out" | sed -n 's/.*refs: *//p' | tr -d ,
}
k=${RUNS:-3}
one=$(count 1)
more=$(count $((k + 1)))
echo "$preset ${method:-(its integrator)} in $module: $(( (more - one) / (k * 100000) ))e5 instructions a run ($k runs)"
