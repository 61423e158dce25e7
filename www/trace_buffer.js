// Growable copies of a simulation's trace columns, filled from the worker's chunks. Views
// handed to charts are `subarray`s of these, never of wasm memory.

export class TraceBuffer {
  constructor(names) {
    this.names = names;
    this.index = new Map(names.map((n, i) => [n, i]));
    this.length = 0;
    this.cols = names.map(() => new Float64Array(1024));
  }

  /** Appends the rows `from..rows` of a chunk (`columns`: name -> Float64Array). */
  append({ from, rows, columns }) {
    if (rows <= this.length || from > this.length) return 0;
    const skip = this.length - from;
    for (let i = 0; i < this.names.length; i++) {
      const add = columns[this.names[i]];
      if (!add) continue;
      if (this.cols[i].length < rows) {
        const bigger = new Float64Array(Math.max(rows, this.cols[i].length * 2));
        bigger.set(this.cols[i].subarray(0, this.length));
        this.cols[i] = bigger;
      }
      this.cols[i].set(add.subarray(skip), this.length);
    }
    const added = rows - this.length;
    this.length = rows;
    return added;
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
