// SPDX-License-Identifier: MIT
// Lifetime: the live-instance count, dispose(), Symbol.dispose and the FinalizationRegistry net.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { load } from 'inbetween';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

const P = [[0, 0], [1, 2], [3, 3], [4, 1]];

test('load() instantiates once', async () => {
  assert.equal(await load(), ib);
  assert.equal(await load({}), ib);
  assert.ok(Object.isFrozen(ib));
});

test('a forgotten instance is counted until it is disposed', () => {
  const start = ib.liveInstances();
  const c = ib.catmullRom(P);
  assert.equal(ib.liveInstances(), start + 1);
  const t = c.arcLength();
  assert.equal(ib.liveInstances(), start + 2, 'the table is one more instance');
  c.dispose();
  assert.equal(ib.liveInstances(), start + 1);
  t[Symbol.dispose]();
  assert.equal(ib.liveInstances(), start);
});

test('Symbol.dispose is the engine symbol (or the one `using` downlevelling uses)', () => {
  const c = ib.bezier([[0, 0], [1, 1], [2, 1], [3, 0]]);
  const sym = Symbol.dispose ?? Symbol.for('Symbol.dispose');
  assert.equal(typeof c[sym], 'function');
  c[sym]();
  assert.equal(c.disposed, true);
});

test('the FinalizationRegistry frees curves that were never disposed', async () => {
  setFlagsFromString('--expose-gc');
  const gc = runInNewContext('gc');
  const start = ib.liveInstances();
  (() => {
    for (let i = 0; i < 10; i++) ib.catmullRom(P).arcLength();  // dropped on the floor
  })();
  assert.equal(ib.liveInstances(), start + 20);
  for (let i = 0; i < 50 && ib.liveInstances() > start; i++) {
    gc();
    await new Promise((resolve) => setTimeout(resolve, 10));
  }
  assert.equal(ib.liveInstances(), start);
});
