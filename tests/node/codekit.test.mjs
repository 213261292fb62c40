// SPDX-License-Identifier: MIT
// web/kit/code.js's number and literal writers: num() keeps the digits a value needs (the
// shortest decimal within 1e-12 relative), lit() writes literals that evaluate back to the value.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { num, lit, program } from '../../web/kit/code.js';

test('num: short values stay as typed, float noise goes, the rest keeps 1e-12', () => {
  assert.equal(num(0.1 + 0.2), '0.3');
  assert.equal(num(18.25), '18.25');
  assert.equal(num(-3), '-3');
  assert.equal(num(-0), '0');
  assert.equal(num(1e-20), '1e-20');
  for (const x of [1 / 3, Math.PI * 1e7, -Math.E / 1e5, 123456.789012345]) {
    const back = Number(num(x));
    assert.ok(Math.abs(back - x) <= 1e-12 * Math.abs(x), `${x} -> ${num(x)}`);
    assert.ok(num(x).replace(/[-.]|e.*$/g, '').replace(/^0+/, '').length <= 13, `${num(x)} has at most 13 digits`);
  }
  assert.throws(() => num('1'), TypeError);
});

test('lit: evaluates back to the value, long arrays wrap within the width', () => {
  const pts = Array.from({ length: 40 }, (_, i) => [i * 1.5, 100 - i / 3]);
  const value = { points: pts, closed: false, name: "it's", nested: { a: [1, 2, 3], 'b-c': null } };
  const text = lit(value);
  const back = new Function(`return (${text});`)();
  assert.deepEqual(Object.keys(back), Object.keys(value));
  back.points.forEach((p, i) => p.forEach((c, k) => assert.ok(Math.abs(c - pts[i][k]) <= 1e-12 * Math.max(1, Math.abs(c)))));
  assert.equal(back.name, "it's");
  assert.deepEqual(back.nested, value.nested);
  for (const line of text.split('\n')) assert.ok(line.length <= 84, `line too long: ${line}`);
  assert.equal(lit([1, 2]), '[1, 2]');
  assert.equal(lit({ alpha: 0.5 }), '{ alpha: 0.5 }');
  assert.throws(() => lit(() => 1), TypeError);
});

test('program: the import and load() header, then the lines', () => {
  assert.equal(program(['const x = 1;']), "import { load } from 'inbetween';\n\nconst ib = await load();\nconst x = 1;\n");
});
