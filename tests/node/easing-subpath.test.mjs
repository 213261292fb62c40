// SPDX-License-Identifier: MIT
// The subpath 'inbetween/easing': the eases with their own WebAssembly module
// (dist/inbetween-easing.wasm). Its API is the one its .d.ts declares (read with the
// TypeScript checker), the easing part of the full package's; the same calls give the same
// bits, the same errors and the same names as the full package; it is a separate module
// instance whose objects are its own.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import * as easing from 'inbetween/easing';
import * as full from 'inbetween';
import { ib } from './helpers.mjs';

const sub = await easing.load();
const ENTRY_DTS = fileURLToPath(new URL('../../wasm/js/easing-entry.d.ts', import.meta.url));

test("'inbetween/easing' resolves to dist/js/easing.js and its own .wasm, far smaller than the full one", () => {
  assert.equal(import.meta.resolve('inbetween/easing'), new URL('../../dist/js/easing.js', import.meta.url).href);
  const own = readFileSync(new URL('../../dist/inbetween-easing.wasm', import.meta.url)).length;
  const all = readFileSync(new URL('../../dist/inbetween.wasm', import.meta.url)).length;
  assert.ok(own < all / 3, `inbetween-easing.wasm ${own} B against inbetween.wasm ${all} B`);
});

test('the API object and the exports are the ones easing-entry.d.ts declares, all present in the full package', () => {
  const program = ts.createProgram([ENTRY_DTS], { strict: true, noEmit: true, target: ts.ScriptTarget.ES2022,
    module: ts.ModuleKind.NodeNext, moduleResolution: ts.ModuleResolutionKind.NodeNext, lib: ['lib.esnext.d.ts'] });
  const checker = program.getTypeChecker();
  const moduleSymbol = checker.getSymbolAtLocation(program.getSourceFile(ENTRY_DTS));
  const exported = checker.getExportsOfModule(moduleSymbol);
  const valueExports = exported.filter((s) => {
    const target = s.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(s) : s;
    return target.flags & ts.SymbolFlags.Value;
  }).map((s) => s.getName());
  assert.deepEqual(Object.keys(easing).sort(), valueExports.sort(), 'runtime exports vs declared');
  const api = exported.find((s) => s.getName() === 'InbetweenEasing');
  const declared = checker.getDeclaredTypeOfSymbol(api).getProperties().map((p) => p.getName());
  assert.deepEqual(Object.keys(sub).sort(), declared.sort(), 'API keys vs InbetweenEasing');
  for (const k of Object.keys(sub)) assert.equal(typeof ib[k], 'function', `the full package has ${k} too`);
  for (const k of Object.keys(easing)) assert.ok(k in full, `the full package exports ${k} too`);
  assert.ok(Object.isFrozen(sub));
});

test('the same calls give the same bits, names, CSS and errors as the full package', () => {
  const ts01 = Float64Array.from({ length: 257 }, (_, i) => i / 256);
  const makers = [
    (x) => x.cubicBezierEase(0.25, 0.1, 0.25, 1),
    (x) => x.cubicBezierEase(0, 1.4, 0.6, -0.5),
    (x) => x.penner('easeInOutCubic'),
    (x) => x.steps(5, 'jump-both'),
    (x) => x.easeSineConstant({ k1: 0.2, k2: 0.7 }),
    (x) => x.distanceTimeFromKeys([[0, 0], [0.3, 0.6], [1, 1]]),
  ];
  for (const make of makers) {
    const a = make(sub), b = make(ib);
    try {
      assert.equal(a.name, b.name);
      assert.deepEqual(a.sample(ts01), b.sample(ts01), a.name);
      assert.equal(a.velocity(0.4), b.velocity(0.4), a.name);
      assert.deepEqual(a.toCssLinear(), b.toCssLinear(), a.name);
      assert.equal(a.toCssCubicBezier(), b.toCssCubicBezier(), a.name);
    } finally {
      a.dispose();
      b.dispose();
    }
  }
  for (const bad of [(x) => x.cubicBezierEase(1.5, 0, 0.5, 1), (x) => x.penner('nope'), (x) => x.steps(0)]) {
    let expected;
    try {
      bad(ib);
    } catch (e) {
      expected = e;
    }
    assert.ok(expected instanceof Error);
    assert.throws(() => bad(sub), (e) => e.constructor === expected.constructor && e.message === expected.message);
  }
});

test('a separate module instance: its own classes, heap and live count', () => {
  const before = sub.liveInstances(), fullBefore = ib.liveInstances();
  const e = sub.easeSine();
  assert.ok(e instanceof easing.Ease && !(e instanceof full.Ease));
  assert.equal(sub.liveInstances(), before + 1);
  assert.equal(ib.liveInstances(), fullBefore);
  const ts3 = sub.float64Buffer([0, 0.25, 0.5]);
  const out = sub.float64Buffer(3);
  try {
    assert.ok(ts3 instanceof easing.Float64Buffer);
    assert.deepEqual(Array.from(e.sample(ts3, out).array), Array.from(e.sample([0, 0.25, 0.5])));
    // A buffer of the full package is not this module's.
    const foreign = ib.float64Buffer([0, 0.5]);
    try {
      assert.throws(() => e.sample(foreign), TypeError);
    } finally {
      foreign.dispose();
    }
  } finally {
    ts3.dispose();
    out.dispose();
    e.dispose();
  }
  assert.equal(sub.liveInstances(), before);
});
