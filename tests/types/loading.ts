// SPDX-License-Identifier: MIT
// Type test: every source load({ wasm }) accepts. (lib.dom's WebAssembly.Module is an empty
// interface, so TypeScript cannot refuse a wrong value there; load() does, with a TypeError.)
import { load } from 'inbetween';

declare const bytes: Uint8Array;
declare const buffer: ArrayBuffer;
declare const compiled: WebAssembly.Module;

await load({ wasm: new URL('https://cdn.example/inbetween.wasm') });
await load({ wasm: '/assets/inbetween.wasm' });
await load({ wasm: fetch('/assets/inbetween.wasm') });
await load({ wasm: await fetch('/assets/inbetween.wasm') });
await load({ wasm: bytes });
await load({ wasm: buffer });
await load({ wasm: compiled, print: (s: string) => { void s; } });
// @ts-expect-error unknown option
await load({ wasmUrl: '/x.wasm' });
