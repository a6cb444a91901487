//! The "try this" panel: for each agent, which way will its greedy path go? Radio buttons
//! while the guesses are open; the run's answers once every run is over.

use icepole::agents::TdAlgorithm;
use icepole_lessons::cliff_walking::path_kind::PathKind;
use yew::prelude::*;

/// The panel: `guesses` per agent, frozen when `locked`; `on_guess` gets `(agent index,
/// kind)`; `answers` once every run is over. A plain function, not a component: it keeps no
/// state, and each component type costs the bundle its own copy of Yew's machinery.
pub fn guesses(
    guesses: [Option<PathKind>; 3],
    locked: bool,
    on_guess: &Callback<(usize, PathKind)>,
    answers: Option<&[String]>,
) -> Html {
    let groups = TdAlgorithm::ALL.into_iter().enumerate().map(|(index, algorithm)| {
        let name = algorithm.name();
        let options = PathKind::ALL.into_iter().map(|kind| {
            let id = format!("guess-{index}-{}", kind.id());
            let onchange = {
                let on_guess = on_guess.clone();
                Callback::from(move |_: Event| on_guess.emit((index, kind)))
            };
            html! {
                <div class="field inline">
                    <input type="radio" id={id.clone()} name={format!("guess-{index}")} value={kind.id()}
                        checked={guesses[index] == Some(kind)} {onchange} />
                    <label for={id}>{ kind.describe() }</label>
                </div>
            }
        });
        html! {
            <fieldset class="guess" disabled={locked}>
                <legend>{ format!("{name}'s greedy path will go") }</legend>
                { for options }
            </fieldset>
        }
    });
    html! {
        <section class="widget cliff-try" aria-labelledby="cliff-try-title">
            <h3 id="cliff-try-title">{ "Try this: guess before you train" }</h3>
            <div class="guesses">{ for groups }</div>
            <div id="cliff-answers" role="status">
                if let Some(answers) = answers {
                    { for answers.iter().enumerate().map(|(i, a)| html! { <p data-agent={i.to_string()}>{ a.clone() }</p> }) }
                } else if locked {
                    <p class="note">{ "The answers appear when every run has finished." }</p>
                }
            </div>
        </section>
    }
}
