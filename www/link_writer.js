// The page's link, written after the frame that draws the change it records rather than
// before it: history.pushState and replaceState take 1 to 3 ms each in Chromium, on the way
// from an edit to its drawing. The page calls `flush()` at the end of each frame; a timer
// writes it within `delayMs` when no frame comes (a hidden tab). A push waiting takes a replace
// that follows it (a drag's later moves), and anything waiting is written before a new push,
// so every push is its own history entry, as when each was written at once.

/** `history` has pushState/replaceState; `current()` is the written query (`location.search`). */
export function createLinkWriter({ history, current, timer = globalThis, delayMs = 100 }) {
  let due = null; // {push, query}
  let handle = 0;
  function flush() {
    if (!due) return;
    const { push, query } = due;
    due = null;
    timer.clearTimeout(handle);
    if (push) history.pushState(null, '', query);
    else history.replaceState(null, '', query);
  }
  function later(push, query) {
    if (push) flush();
    due = { push: push || (due?.push ?? false), query };
    timer.clearTimeout(handle);
    handle = timer.setTimeout(flush, delayMs);
  }
  return {
    /** The link as it will be: the query waiting, or the one written. */
    search: () => due?.query ?? current(),
    replace: (query) => later(false, query),
    push: (query) => later(true, query),
    flush,
    /** Forgets what waits (Back went to another entry, which holds its own state). */
    drop() {
      due = null;
      timer.clearTimeout(handle);
    },
  };
}
