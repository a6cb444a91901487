// See focus_keeper.rs. Kept short: this file is part of the page's first download.
export function keepFocus() {
  const d = document;
  let held = null;
  d.addEventListener('focusin', (e) => { held = e.target; });
  // The learner moved the focus; unless the control was disabled: that is the browser dropping it.
  d.addEventListener('focusout', (e) => { if (!e.target.disabled) held = null; });
  new MutationObserver(() => {
    const lost = held, active = d.activeElement;
    if (!lost?.disabled || (active && active !== d.body && active !== lost)) return;
    for (const scope of [lost.parentElement, lost.closest('section'), lost.closest('#lesson')]) {
      const on = [...(scope?.querySelectorAll('button,input,select') ?? [])].filter((c) => !c.disabled);
      const next = on.find((c) => lost.compareDocumentPosition(c) & Node.DOCUMENT_POSITION_FOLLOWING) ?? on.pop();
      if (next) return next.focus();
    }
  }).observe(d, { subtree: true, attributeFilter: ['disabled'] });
}
