// Growable copies of a simulation's trace columns, filled from the worker's chunks. Views
// handed to charts are `subarray`s of these, never of wasm memory.

/** The column of a buffer with no rows yet (never written: any append replaces it). */
const NONE = new Float64Array(0);

export class TraceBuffer {
  constructor(names) {
    this.names = names;
    this.index = new Map(names.map((n, i) => [n, i]));
    this.length = 0;
    this.cols = names.map(() => NONE);
  }

  /** Appends the rows `from..rows` of a chunk (`columns`: name -> Float64Array). The first
   * chunk's arrays, when they hold exactly its rows, are kept as they are, not copied (the
   * worker transfers them: the buffer is then their only owner); a later chunk grows a copy. */
  append({ from, rows, columns }) {
    if (rows <= this.length || from > this.length) return 0;
    const skip = this.length - from;
    for (let i = 0; i < this.names.length; i++) {
      const add = columns[this.names[i]];
      if (!add) continue;
      if (this.length === 0 && skip === 0 && add.length === rows) {
        this.cols[i] = add;
        continue;
      }
      if (this.cols[i].length < rows) {
        const bigger = new Float64Array(Math.max(rows, this.cols[i].length * 2, 1024));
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
