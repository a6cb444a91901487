//! What a learner has typed into a field and not committed yet (with Enter, or by leaving the
//! field). Yew sets an input's value to the rendered one at every render, so a field rendered
//! from its committed value loses a half-typed number whenever anything else redraws (a window
//! resize, a training frame). Such a field shows its draft instead, while there is one.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::limits::Limit;
use web_sys::HtmlInputElement;
use yew::prelude::*;

/// A field's typed text, kept across renders until [`Draft::clear`].
#[derive(Clone, Default)]
pub struct Draft(Rc<RefCell<Option<String>>>);

impl Draft {
    /// The value the field renders: what was typed since the last commit, else `committed`.
    pub fn shown(&self, committed: u64) -> String {
        self.0
            .borrow()
            .clone()
            .unwrap_or_else(|| committed.to_string())
    }

    /// The field's `oninput`: keeps what it holds now. It redraws nothing, since the field
    /// already shows it.
    pub fn oninput(&self) -> Callback<InputEvent> {
        let typed = self.0.clone();
        Callback::from(move |e: InputEvent| {
            *typed.borrow_mut() = Some(e.target_unchecked_into::<HtmlInputElement>().value());
        })
    }

    /// Forgets the typed text, once it is committed: the field shows the committed value. (A
    /// rejected value is not cleared, so the learner sees what the message is about.)
    pub fn clear(&self) {
        *self.0.borrow_mut() = None;
    }

    /// Commits `text`, a count the field labelled `label` holds within `limit`: the count, and
    /// the draft forgotten; or the message that says the limit, and the draft kept beside it.
    pub fn commit(&self, text: &str, limit: &Limit, label: &str) -> Result<u64, String> {
        let count = limit
            .parse(text)
            .map_err(|why| format!("{label}: {why}."))?;
        self.clear();
        Ok(count)
    }
}

/// A [`Draft`] kept for the life of a component.
#[hook]
pub fn use_draft() -> Draft {
    (*use_memo((), |()| Draft::default())).clone()
}
