//! The Q-learning widget's "as the agent holds it" view: the Q-table as a plain table of
//! numbers, one row per observation and one column per action number, the agent's row and the
//! value the last update changed marked, and what the last step told the agent in words.
//! (A plain function, not a component: the lesson keeps the switch.)

use icepole_lessons::q_learning::agent_table::AgentTable;
use yew::prelude::*;

/// The agent's table.
pub fn agent_table_view(table: &AgentTable) -> Html {
    let row = |r: &icepole_lessons::q_learning::agent_table::AgentRow| {
        let cells = r.values.iter().enumerate().map(|(a, v)| {
            let updated = r.updated == Some(a);
            html! { <td class={classes!(updated.then_some("updated"))}>{ v.clone() }</td> }
        });
        html! {
            <tr class={classes!(r.current.then_some("current"))}
                aria-current={r.current.then_some("true")}>
                <th scope="row">{ r.state }</th>
                { for cells }
            </tr>
        }
    };
    html! {
        <div class="agent-view q-agent-view" id="q-agent-view" role="group"
            aria-label="The Q-table as the agent holds it">
            <p class="agent-readout" id="q-agent-readout" role="status" aria-live="polite">{ table.readout.clone() }</p>
            <div class="q-agent-scroll" tabindex="0" role="region" aria-label="Q-table by observation">
                <table id="q-agent-table">
                    <caption>{ "Q(observation, action)" }</caption>
                    <thead>
                        <tr>
                            <th scope="col" rowspan="2">{ "observation" }</th>
                            <th scope="colgroup" colspan="4">{ "action" }</th>
                        </tr>
                        <tr>{ for (0..4).map(|a| html! { <th scope="col">{ a }</th> }) }</tr>
                    </thead>
                    <tbody>{ for table.rows.iter().map(row) }</tbody>
                </table>
            </div>
            <p class="note">{ "No tiles, no directions: the agent's knowledge is these numbers, one per observation and action number. They stay 0 until a step pays a reward; from then on the update carries value back, one step at a time, to the observations before it." }</p>
        </div>
    }
}
