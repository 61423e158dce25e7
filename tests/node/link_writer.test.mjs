// Unit tests of the page's deferred link (www/link_writer.js): what the history holds after
// pushes and replaces that wait for a frame, as if each had been written at once.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createLinkWriter } from '../../www/link_writer.js';

/** A history of entries with a current index, and a timer run by hand. */
function fake(start = '?a') {
  const h = { entries: [start], at: 0, calls: 0 };
  h.pushState = (_, __, q) => { h.calls += 1; h.entries.splice(h.at + 1); h.entries.push(q); h.at += 1; };
  h.replaceState = (_, __, q) => { h.calls += 1; h.entries[h.at] = q; };
  const timers = new Map();
  let next = 1;
  const timer = {
    setTimeout: (f) => { timers.set(next, f); return next++; },
    clearTimeout: (id) => timers.delete(id),
    fire: () => { const fs = [...timers.values()]; timers.clear(); fs.forEach((f) => f()); },
  };
  const link = createLinkWriter({ history: h, current: () => h.entries[h.at], timer });
  return { h, timer, link };
}

test('nothing is written until the frame, and the link reads as it will be', () => {
  const { h, link } = fake();
  link.push('?b');
  assert.equal(h.calls, 0);
  assert.equal(link.search(), '?b');
  link.flush();
  assert.deepEqual(h.entries, ['?a', '?b']);
  link.flush();
  assert.equal(h.calls, 1);
});

test('each push is its own entry and a replace rides on the push before it', () => {
  const { h, link } = fake();
  link.push('?b');
  link.push('?c');
  link.replace('?c2');
  link.flush();
  assert.deepEqual(h.entries, ['?a', '?b', '?c2']);
  // A replace alone changes the entry in place.
  link.replace('?d');
  link.replace('?e');
  link.flush();
  assert.deepEqual(h.entries, ['?a', '?b', '?e']);
  // A replace waiting, then a push: the replace first, then a new entry.
  link.replace('?f');
  link.push('?g');
  link.flush();
  assert.deepEqual(h.entries, ['?a', '?b', '?f', '?g']);
});

test('without a frame the timer writes it, and a dropped link is never written', () => {
  const { h, timer, link } = fake();
  link.push('?b');
  timer.fire();
  assert.deepEqual(h.entries, ['?a', '?b']);
  link.push('?c');
  link.drop();
  timer.fire();
  link.flush();
  assert.deepEqual(h.entries, ['?a', '?b']);
  assert.equal(link.search(), '?b');
});
