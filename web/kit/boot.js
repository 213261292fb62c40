// SPDX-License-Identifier: MIT
// kit/boot.js: the start-up sequence of a page and the "ready" marks the browser tests wait for.
//
// boot({ status, load, setup, needs, api }) -> Promise<{ ib, views } | null>
//   1. setup() (optional) makes the page's WebGL views (setupView3d ...) and returns them as
//      `views`; if it throws, the page says that WebGL2 is not available.
//   2. ib = await load() (the package's load, passed in: kit files import nothing).
//   3. every name in needs must be a function of ib, else the page says that this build has
//      no `${api} API` yet (a dist/ older than the page).
//   Any failure is shown with status.error, sets document.body.dataset.ready = 'error' and
//   resolves to null, so that the tests see the page fail instead of waiting for it.
//
// markReady(hook): document.body.dataset.ready = 'true' and window[hook] = true, once, after
//   the page's first frame; a page already marked (ready or 'error') is left as it is.
import { describeError } from './status.js';

function fail(status, message) {
  status.error(message);
  document.body.dataset.ready = 'error';
  return null;
}

export async function boot({ status, load, setup = null, needs = [], api = '' }) {
  let views = null;
  if (setup) {
    try {
      views = setup();
    } catch (err) {
      return fail(status, `WebGL2 is not available: ${describeError(err)}`);
    }
  }
  let ib;
  try {
    ib = await load();
  } catch (err) {
    return fail(status, `Could not load the inbetween library: ${describeError(err)}`);
  }
  if (needs.some((name) => typeof ib[name] !== 'function')) {
    return fail(status, `This build of the inbetween package has no ${api} API yet (rebuild dist/ with npm run build).`);
  }
  return { ib, views };
}

export function markReady(hook) {
  if (document.body.dataset.ready) return;
  document.body.dataset.ready = 'true';
  if (hook) window[hook] = true;
}
