// The page of each lab, one line each; the list of labs itself comes from the wasm module
// (its schemas, in the registry's order), and a lab is one folder: `www/<lab>/lab.js` with its
// views and `www/<lab>/theory.js` with its equations.
export { trackingLab } from './tracking/lab.js';
export { absLab } from './abs/lab.js';
export { vssLab } from './vss/lab.js';
export { vehicleLab } from './vehicle/lab.js';
