//! "Labels or rewards": beside the supervised-learning recap, the labels a supervised learner
//! would need on the firm 4 x 4 lake (the right move in every square) against what the lake
//! gives an agent (its own steps, each paying 0 but the one onto the goal).

use icepole::env::frozen_lake::{Direction, FOUR_BY_FOUR};
use icepole_lessons::mdp::labels::{LabelWalk, first_goal, labels};
use yew::prelude::*;

/// Properties of [`LabelsWidget`].
#[derive(Properties, PartialEq)]
pub struct LabelsProps {
    /// The lesson's seed: the first walk's.
    pub seed: u64,
}

fn arrow(d: Direction) -> &'static str {
    match d {
        Direction::Left => "←",
        Direction::Down => "↓",
        Direction::Right => "→",
        Direction::Up => "↑",
    }
}

/// The 4 x 4 lake as a table, each square's letter and what `cell` writes in it.
fn lake_table(caption: &str, id: &'static str, cell: impl Fn(usize) -> String) -> Html {
    let rows = FOUR_BY_FOUR.iter().enumerate().map(|(r, row)| {
        let cells = row.chars().enumerate().map(|(c, tile)| {
            let s = r * 4 + c;
            html! { <td class={format!("tile-{tile}")}><span class="tile">{ tile }</span>{ cell(s) }</td> }
        });
        html! { <tr>{ for cells }</tr> }
    });
    html! {
        <table class="label-lake" {id}><caption>{ caption.to_string() }</caption><tbody>{ for rows }</tbody></table>
    }
}

/// The widget.
#[function_component(LabelsWidget)]
pub fn labels_widget(props: &LabelsProps) -> Html {
    let labels = use_memo((), |_| labels());
    // The walk shown, and the seed of the next one.
    let walk = use_state(|| None::<(LabelWalk, Option<u64>)>);
    let next = walk
        .as_ref()
        .map_or(props.seed, |(w, _)| w.seed.wrapping_add(1));
    let on_walk = {
        let walk = walk.clone();
        Callback::from(move |_: MouseEvent| walk.set(Some((LabelWalk::play(next), None))))
    };
    let on_goal = {
        let walk = walk.clone();
        Callback::from(move |_: MouseEvent| {
            if let Some((w, tries)) = first_goal(next) {
                walk.set(Some((w, Some(tries))));
            }
        })
    };
    let supervised = lake_table(
        "Supervised learning would need: the right move in every square",
        "labels-supervised",
        |s| labels[s].map(arrow).unwrap_or_default().to_string(),
    );
    let shown = walk.as_ref().map(|(w, _)| w);
    let visits = |s: usize| {
        shown.map_or(0, |w| {
            w.steps.iter().filter(|x| x.state == s).count()
                + usize::from(w.steps.last().is_some_and(|x| x.next == s))
        })
    };
    let given = lake_table(
        "The lake gives: the squares a walk visited (× times), no right move",
        "labels-given",
        |s| match visits(s) {
            0 => String::new(),
            n => format!("×{n}"),
        },
    );
    let steps = shown.map(|w| {
        w.steps
            .iter()
            .map(|x| {
                format!(
                    "s={} a={} r={:.0} s'={}",
                    x.state,
                    x.action.name(),
                    x.reward,
                    x.next
                )
            })
            .collect::<Vec<_>>()
            .join("; ")
    });
    let summary = walk.as_ref().map(|(w, tries)| match tries {
        Some(n) => format!(
            "The goal, at last, on walk {n} from seed {next_seed}. {}",
            w.summary(),
            next_seed = w.seed + 1 - n
        ),
        None => w.summary(),
    });
    html! {
        <div class="widget labels-widget">
            <div class="label-lakes">{ supervised }{ given }</div>
            <div class="button-row" role="group" aria-label="Walk the lake">
                <button type="button" onclick={on_walk}>{ "Walk at random" }</button>
                <button type="button" onclick={on_goal}>{ "Walk until one reaches the goal" }</button>
            </div>
            <p id="labels-summary" role="status">{ summary.unwrap_or_else(|| {
                "Press Walk: the steps the agent gets are its own, state, action, reward.".into()
            }) }</p>
            if let Some(steps) = steps {
                <p class="labels-steps" id="labels-steps" tabindex="0" aria-label="The walk's steps">{ steps }</p>
            }
        </div>
    }
}
