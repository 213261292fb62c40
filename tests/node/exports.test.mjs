// SPDX-License-Identifier: MIT
// The runtime API equals what the .d.ts files declare: the package's exports, the keys of the
// API object (and of its namespace objects such as ib.quaternion), and the methods of every
// exported class. The declarations are read with the TypeScript compiler's type checker
// (inherited interfaces and classes resolved), not with patterns over the text.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import * as pkg from 'inbetween';
import { ib } from './helpers.mjs';

const INDEX = fileURLToPath(new URL('../../wasm/js/index.d.ts', import.meta.url));
const program = ts.createProgram([INDEX], { strict: true, noEmit: true, target: ts.ScriptTarget.ES2022,
  module: ts.ModuleKind.NodeNext, moduleResolution: ts.ModuleResolutionKind.NodeNext, lib: ['lib.esnext.d.ts'] });
const checker = program.getTypeChecker();
const moduleSymbol = checker.getSymbolAtLocation(program.getSourceFile(INDEX));
const declaredExports = checker.getExportsOfModule(moduleSymbol);

// Property names of a type; members keyed by a symbol ([Symbol.dispose]) are left out.
const names = (type) => type.getProperties().map((p) => p.getName()).filter((n) => !n.startsWith('__@'));
const isMethod = (p) => (p.getDeclarations() ?? []).some((d) => ts.isMethodDeclaration(d) || ts.isMethodSignature(d));
const sorted = (xs) => [...new Set(xs)].sort();

function exportedType(name) {
  const s = declaredExports.find((e) => e.getName() === name);
  assert.ok(s, `index.d.ts exports ${name}`);
  return s.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(s) : s;
}

// Methods (functions on the prototype chain) and accessors of a runtime class.
function runtimeMembers(cls) {
  const methods = [], accessors = [];
  for (let p = cls.prototype; p && p !== Object.prototype; p = Object.getPrototypeOf(p))
    for (const key of Object.getOwnPropertyNames(p)) {
      if (key === 'constructor') continue;
      const d = Object.getOwnPropertyDescriptor(p, key);
      (typeof d.value === 'function' ? methods : accessors).push(key);
    }
  return { methods: sorted(methods), accessors: sorted(accessors) };
}

// The value exports of index.d.ts: `export { A, B } from ...` (not `export type`) and exported
// function / class declarations, read from its syntax tree.
function valueExports(file) {
  const out = [];
  for (const st of program.getSourceFile(file).statements) {
    const exported = ts.getModifiers?.(st)?.some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
    if (ts.isExportDeclaration(st) && !st.isTypeOnly && st.exportClause && ts.isNamedExports(st.exportClause))
      for (const e of st.exportClause.elements) if (!e.isTypeOnly) out.push(e.name.text);
    if ((ts.isFunctionDeclaration(st) || ts.isClassDeclaration(st)) && exported && st.name) out.push(st.name.text);
  }
  return out;
}

test('the package exports what index.d.ts declares (values: load and the classes)', () => {
  const values = valueExports(INDEX);
  assert.ok(values.includes('load') && values.includes('Curve'));
  assert.deepEqual(sorted(Object.keys(pkg)), sorted(values));
});

test('Object.keys(ib) equals the members of the Inbetween interface; namespace objects too', () => {
  const api = checker.getDeclaredTypeOfSymbol(exportedType('Inbetween'));
  assert.deepEqual(sorted(Object.keys(ib)), sorted(names(api)));
  let namespaces = 0;
  for (const p of api.getProperties()) {
    const value = ib[p.getName()];
    if (typeof value === 'function') {
      assert.ok(isMethod(p) || checker.getSignaturesOfType(checker.getTypeOfSymbol(p), ts.SignatureKind.Call).length > 0,
        `ib.${p.getName()} is a function in the runtime and callable in the .d.ts`);
      continue;
    }
    if (typeof value === 'number') {  // ib.threads
      assert.ok(checker.getTypeOfSymbol(p).flags & ts.TypeFlags.Number, `ib.${p.getName()} is a number in the .d.ts`);
      continue;
    }
    namespaces++;
    const declared = names(checker.getTypeOfSymbolAtLocation(p, p.valueDeclaration));
    assert.deepEqual(sorted(Object.keys(value)), sorted(declared), `ib.${p.getName()}`);
  }
  assert.ok(namespaces >= 1, 'ib.quaternion (at least) is a namespace object');
});

test("every exported class's methods equal the declared ones; its accessors are declared", () => {
  const classes = Object.entries(pkg).filter(([, v]) => typeof v === 'function' && /^class\b/.test(Function.prototype.toString.call(v)));
  assert.ok(classes.length >= 20, `the classes are exported (${classes.length})`);
  for (const [name, cls] of classes) {
    const declared = checker.getDeclaredTypeOfSymbol(exportedType(name));
    const props = declared.getProperties().filter((p) => !p.getName().startsWith('__@'));
    const { methods, accessors } = runtimeMembers(cls);
    assert.deepEqual(methods, sorted(props.filter(isMethod).map((p) => p.getName())), `${name}: methods`);
    const properties = props.filter((p) => !isMethod(p)).map((p) => p.getName());
    for (const a of accessors) assert.ok(properties.includes(a), `${name}.${a} (an accessor) is declared`);
  }
});

test('instance properties of objects made by the factories are declared', () => {
  const curve = ib.catmullRom([[0, 0], [1, 1], [2, 0]]);
  const table = curve.arcLength();
  const ease = ib.easeSine();
  const lattice = ib.lattice();
  const mesh = ib.cube();
  const b64 = ib.float64Buffer(2), b32 = ib.float32Buffer(2);
  try {
    for (const [name, obj] of [['Curve', curve], ['ArcLengthTable', table], ['Ease', ease], ['Lattice', lattice],
      ['Mesh', mesh], ['Float64Buffer', b64], ['Float32Buffer', b32]]) {
      const declared = names(checker.getDeclaredTypeOfSymbol(exportedType(name)));
      for (const key of Object.keys(obj)) assert.ok(declared.includes(key), `${name}.${key} is declared`);
    }
  } finally {
    [b32, b64, mesh, lattice, ease, table, curve].forEach((o) => o.dispose());
  }
});
