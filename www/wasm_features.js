// What the simulator's WebAssembly module needs of the browser beyond WebAssembly itself:
// SIMD (simd128), which the module is built with (.cargo/config.toml) and which every current
// browser has (Chrome and Edge 91, Firefox 89, Safari 16.4). Without it the module does not
// compile, and the page says why instead of a compiler's message.

// The smallest module that uses a SIMD instruction: () -> v128 { i8x16.popcnt(i8x16.splat(0)) }.
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, // "\0asm", version 1
  1, 5, 1, 96, 0, 1, 123, // type section: one function type, () -> v128
  3, 2, 1, 0, // function section: one function of type 0
  10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11, // code: i32.const 0, i8x16.splat, i8x16.popcnt, end
]);

/** Whether `wasm` (the browser's WebAssembly object) validates a module that uses SIMD. */
export function hasSimd(wasm = globalThis.WebAssembly) {
  try {
    return Boolean(wasm?.validate(SIMD_PROBE));
  } catch {
    return false;
  }
}

/** The page's message when the browser cannot run the module, or null when it can. */
export function missingFeature(wasm = globalThis.WebAssembly) {
  if (!wasm) return 'This browser has no WebAssembly, which the simulator runs on.';
  if (!hasSimd(wasm)) {
    return 'This browser has no WebAssembly SIMD, which the simulator is built with: use a current Chrome, Edge or Firefox, or Safari 16.4 or later.';
  }
  return null;
}
