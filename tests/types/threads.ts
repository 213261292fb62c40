// SPDX-License-Identifier: MIT
// Type usage of load({ threads }) (checked by tsc --strict).
import { load, loadWorker, type Inbetween, type LoadOptions } from 'inbetween';

const options: LoadOptions = { threads: 2 };
const ib: Inbetween = await load(options);
const count: number = ib.threads;
const ready: Promise<void> = ib.threadsStarted();
await ready;
// @ts-expect-error threads is read-only
ib.threads = 4;
// @ts-expect-error threads is a number
await load({ threads: '2' });
const w = await loadWorker({ threads: 2 });
// @ts-expect-error a worker's API has no threads field (its pool size is the option)
export const remoteCount: number = w.threads;
await w.threadsStarted();
export const summary: number = count;
await w.close();
