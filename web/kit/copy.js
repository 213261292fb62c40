// SPDX-License-Identifier: MIT
// kit/copy.js: copy a read-only textarea's text, with a fallback where the async Clipboard
// API is missing or refused (insecure origin, headless browser, no permission).
//
// copyField(textarea, feedbackEl?) -> Promise<'copied' | 'selected'>: tries
// navigator.clipboard.writeText, then document.execCommand('copy') on the selected text;
// either way the text is left selected so that the user can press Ctrl+C. feedbackEl (if
// given) shows "copied" (or "selected: press Ctrl+C") for a moment.

export async function copyField(textarea, feedbackEl = null) {
  const text = textarea.value;
  let result = 'selected';
  try {
    if (navigator.clipboard && window.isSecureContext) {
      await navigator.clipboard.writeText(text);
      result = 'copied';
    }
  } catch {
    /* refused: fall back below */
  }
  textarea.focus({ preventScroll: true });
  textarea.select();
  textarea.setSelectionRange(0, text.length);
  if (result !== 'copied') {
    try {
      if (document.execCommand && document.execCommand('copy')) result = 'copied';
    } catch {
      /* not supported: the selection stays for the user */
    }
  }
  if (feedbackEl) {
    feedbackEl.textContent = result === 'copied' ? 'copied' : 'selected: press Ctrl+C';
    feedbackEl.dataset.result = result;
    clearTimeout(feedbackEl._copyTimer);
    feedbackEl._copyTimer = setTimeout(() => {
      feedbackEl.textContent = '';
    }, 1800);
  }
  return result;
}
