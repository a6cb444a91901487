// See focus_keeper.rs. The release build strips its comments and indentation.
export function keepFocus() {
  const d = document;
  let held = null, parked = null;
  d.addEventListener('focusin', (e) => { held = e.target; });
  // The learner moved the focus; unless the control was disabled: that is the browser dropping it.
  d.addEventListener('focusout', (e) => {
    if (!e.target.disabled) held = null;
    if (e.target === parked?.closest('section')) parked = null;
  });
  new MutationObserver(() => {
    const lost = held, active = d.activeElement, section = lost?.closest('section');
    // Back to the control whose section held the focus while it was disabled.
    if (parked && !parked.disabled && active === parked.closest('section')) return parked.focus();
    if (!lost?.disabled || (active && active !== d.body && active !== lost)) return;
    for (const scope of [lost.parentElement, section]) {
      const on = [...(scope?.querySelectorAll('button,input,select') ?? [])]
        .filter((c) => !c.disabled && c.checkVisibility?.() !== false);
      const next = on.find((c) => lost.compareDocumentPosition(c) & Node.DOCUMENT_POSITION_FOLLOWING) ?? on.pop();
      if (next) return next.focus();
    }
    // Nothing near is enabled: the section holds the focus until the control is enabled again.
    if (section) {
      section.tabIndex = -1;
      section.focus({ preventScroll: true });
      parked = lost;
    }
  }).observe(d, { subtree: true, attributeFilter: ['disabled'] });
}
