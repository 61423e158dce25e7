// Growable copies of a simulation's trace columns, filled from the wasm handle once per
// frame. Views handed to charts are `subarray`s of JS-owned memory, never of wasm memory.

export class TraceBuffer {
  constructor(names) {
    this.names = names;
    this.index = new Map(names.map((n, i) => [n, i]));
    this.length = 0;
    this.cols = names.map(() => new Float64Array(1024));
  }

  /** Copies the rows the simulation recorded since the last call; returns how many. */
  pull(sim) {
    const from = this.length;
    const rows = sim.rows();
    if (rows <= from) return 0;
    const need = rows;
    for (let i = 0; i < this.cols.length; i++) {
      if (this.cols[i].length < need) {
        const bigger = new Float64Array(Math.max(need, this.cols[i].length * 2));
        bigger.set(this.cols[i].subarray(0, from));
        this.cols[i] = bigger;
      }
      this.cols[i].set(sim.column(i, from), from);
    }
    this.length = rows;
    return rows - from;
  }

  has(name) {
    return this.index.has(name);
  }

  /** The recorded part of column `name`. */
  get(name) {
    const i = this.index.get(name);
    return i === undefined ? new Float64Array(0) : this.cols[i].subarray(0, this.length);
  }

  /** Names starting with `prefix`, in order. */
  matching(prefix) {
    return this.names.filter((n) => n.startsWith(prefix));
  }
}
