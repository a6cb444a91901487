//! "Predict, then run": the learner picks an answer, the run button computes the answer with
//! the core, and the reveal compares the two with the run's own numbers. The answer is not
//! computed until asked for, so nothing is spent on a question the learner skips.
//!
//! [`Prediction`] keeps its own state; [`prediction_view`] is the same prompt for a lesson
//! that keeps the state itself (the second bundle's one prompt, which is then spared a copy of
//! the component's lifecycle code).

use icepole_lessons::prediction::{Outcome, Question};
use yew::prelude::*;

/// Properties of [`Prediction`].
#[derive(Properties, PartialEq)]
pub struct PredictionProps {
    /// The question.
    pub question: Question,
    /// Computes the answer (a whole run): called once, when the learner asks.
    pub run: Callback<(), Result<Outcome, String>>,
}

/// The prompt. Give it a `key` that changes with the question, so a new seed asks afresh.
#[function_component(Prediction)]
pub fn prediction(props: &PredictionProps) -> Html {
    let guess = use_state(|| None::<usize>);
    let outcome = use_state(|| None::<Result<Outcome, String>>);
    let on_guess = {
        let guess = guess.clone();
        Callback::from(move |i: usize| guess.set(Some(i)))
    };
    let on_run = {
        let (run, outcome) = (props.run.clone(), outcome.clone());
        Callback::from(move |()| outcome.set(Some(run.emit(()))))
    };
    prediction_view(
        &props.question,
        *guess,
        outcome.as_ref(),
        &on_guess,
        &on_run,
        false,
    )
}

/// The prompt drawn from its state: the `guess` so far and the run's `outcome`, if it ran;
/// `running` while a run that takes a while (many seeds) is under way, which its own
/// controls show: the prompt's run button is then disabled.
pub fn prediction_view(
    q: &Question,
    guess: Option<usize>,
    outcome: Option<&Result<Outcome, String>>,
    on_guess: &Callback<usize>,
    on_run: &Callback<()>,
    running: bool,
) -> Html {
    let id = q.id;
    let revealed = outcome.is_some();
    let choices = q.choices.iter().enumerate().map(|(i, text)| {
        let input_id = format!("{id}-choice-{i}");
        html! {
            <div class="choice">
                <input type="radio" id={input_id.clone()} name={format!("{id}-choices")}
                    checked={guess == Some(i)} disabled={revealed}
                    onchange={on_guess.reform(move |_: Event| i)} />
                <label for={input_id}>{ text.clone() }</label>
            </div>
        }
    });
    let reveal = match outcome {
        Some(Ok(o)) => html! {
            <p class="prompt-answer" id={format!("{id}-answer")} role="status">{ o.verdict(q, guess) }</p>
        },
        Some(Err(why)) => html! {
            <p class="error" id={format!("{id}-answer")} role="alert">{ format!("The run could not be made: {why}.") }</p>
        },
        None => html! {},
    };
    html! {
        <section class="prompt" id={format!("{id}-prompt")} aria-labelledby={format!("{id}-title")}>
            <h3 id={format!("{id}-title")}>{ "Predict, then run" }</h3>
            <fieldset>
                <legend>{ q.text.clone() }</legend>
                { for choices }
            </fieldset>
            if !revealed {
                <button type="button" id={format!("{id}-run")} onclick={on_run.reform(|_: MouseEvent| ())}
                    disabled={guess.is_none() || running} aria-describedby={format!("{id}-hint")}>{ q.run_label.clone() }</button>
                <p class="note" id={format!("{id}-hint")}>{ match (guess.is_none(), running) {
                    (_, true) => "Running: the answer comes when the run is over.",
                    (true, false) => "Pick the answer you expect first.",
                    (false, false) => "Now run it and see.",
                } }</p>
            }
            { reveal }
        </section>
    }
}
