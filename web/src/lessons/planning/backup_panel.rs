//! One state's Bellman backup worked out in numbers: a row per action with each outcome's
//! `p x (r + gamma x V(s'))` written out, their sum `q(s, a)`, and what the next step does
//! with them. The numbers and their text are the model's ([`backup_view`]).
//!
//! [`backup_view`]: icepole_lessons::planning::backup::backup_view

use icepole_lessons::planning::backup::{BackupView, value_text};
use yew::prelude::*;

/// The panel for `backup` (`None` when there is nothing to back up), with the discount
/// `gamma` as the terms print it. A plain function, not a component: it keeps no state, and
/// each component type costs the bundle its own copy of Yew's machinery.
pub fn backup_panel(backup: Option<&BackupView>, gamma: f64) -> Html {
    let Some(b) = backup else {
        return html! {
            <section class="backup" id="plan-backup" aria-label="Bellman backup">
                <p class="note">{ "No backup to show: the core refused these settings." }</p>
            </section>
        };
    };
    let rows = b.actions.iter().map(|a| {
        let mark = match (a.best, a.followed) {
            (true, true) => "largest; the policy's",
            (true, false) => "largest",
            (false, true) => "the policy's",
            (false, false) => "",
        };
        html! {
            <tr class={classes!(a.best.then_some("best"), a.followed.then_some("followed"))}
                data-q={a.q.to_string()} data-action={a.action.clone()}>
                <th scope="row">{ a.action.clone() }<small>{ mark }</small></th>
                <td class="terms">{ for a.terms.iter().map(|t| html! {
                    <span>{ t.arithmetic(gamma) }<small>{ format!(" -> {}", t.destination()) }</small></span>
                }) }</td>
                <td>{ value_text(a.q) }</td>
            </tr>
        }
    });
    html! {
        <section class="backup" id="plan-backup" aria-labelledby="plan-backup-title">
            <h3 id="plan-backup-title">{ format!("Backup: {}", b.heading) }</h3>
            <table class="backup-table">
                <caption>{ "q(s, a) = sum over outcomes of p x (r + gamma x V(s')); an outcome that ends the episode adds p x r only" }</caption>
                <thead><tr><th scope="col">{ "action" }</th><th scope="col">{ "outcomes" }</th><th scope="col">{ "q(s, a)" }</th></tr></thead>
                <tbody>{ for rows }</tbody>
            </table>
            <p id="plan-backup-result">{ b.result.clone() }</p>
        </section>
    }
}
