//! Several seeds at once, slippery and firm ice side by side: the model's [`Comparison`] hands
//! its runs to a pool of workers (or, where there are none, to the main thread between
//! frames), with a progress bar, then each side's mean moving average is drawn inside its
//! one-deviation band. New settings or leaving the lesson cancel a comparison under way. Its
//! code panel lights the run the newest report was about, then the sides' means.

use std::cell::RefCell;
use std::rc::Rc;

use icepole_lessons::counted::counted;
use icepole_lessons::jobs::report::{JobReport, q_learning_message};
use icepole_lessons::jobs::request::JobRequest;
use icepole_lessons::python::q_learning_compare;
use icepole_lessons::python::templates::Q_LEARNING_COMPARE;
use icepole_lessons::q_learning::compare::{Comparison, SEEDS_PER_SIDE, SIDE_NAMES};
use icepole_lessons::settings::Settings;
use icepole_lessons::stats::mean_band;
use web_sys::{HtmlCanvasElement, HtmlInputElement};
use yew::prelude::*;

use crate::draw::charts::q_learning::draw_band;
use crate::platform::media;
use crate::platform::workers::backend;
use crate::platform::workers::pool::{Pool, RunList};
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::draft::use_draft;

impl RunList for Comparison {
    fn next_request(&mut self) -> Option<(usize, JobRequest)> {
        Comparison::next_request(self)
    }

    fn apply(&mut self, index: usize, report: JobReport) -> Result<(), String> {
        match report {
            JobReport::QLearningCompare(r) => Comparison::apply(self, index, r),
            _ => Err("a comparison's worker sent another kind of report".into()),
        }
    }

    fn fail(&mut self, index: usize, why: String) {
        Comparison::fail(self, index, why);
    }
}

/// Properties of [`CompareRuns`].
#[derive(Properties, PartialEq)]
pub struct CompareRunsProps {
    /// The settings (map, hyperparameters, first seed).
    pub settings: Settings,
}

/// What the panel keeps between renders: the comparison, its pool while it runs.
#[derive(Default)]
struct Work {
    job: Option<Rc<RefCell<Comparison>>>,
    pool: Option<Pool>,
    version: u64,
}

/// The comparison panel.
#[function_component(CompareRuns)]
pub fn compare_runs(props: &CompareRunsProps) -> Html {
    let seeds = use_state(|| 5u32);
    let seeds_typed = use_draft();
    let seeds_error = use_state(|| None::<String>);
    let work = use_mut_ref(Work::default);
    let refresh = use_force_update();

    // New settings make a comparison under way another one's: cancel it (and on leaving).
    {
        let work = work.clone();
        use_effect_with(props.settings.clone(), move |_| {
            *work.borrow_mut() = Work::default();
            move || *work.borrow_mut() = Work::default()
        });
    }

    // A count out of range keeps what was typed, says the range, and Compare keeps the last
    // good count until it is fixed.
    let on_seeds = {
        let (seeds, typed, error) = (seeds.clone(), seeds_typed.clone(), seeds_error.clone());
        Callback::from(move |e: Event| {
            let v = e.target_unchecked_into::<HtmlInputElement>().value();
            match typed.commit(&v, &SEEDS_PER_SIDE, "Seeds per side") {
                Ok(n) => {
                    error.set(None);
                    seeds.set(n as u32);
                }
                Err(message) => error.set(Some(message)),
            }
        })
    };
    let on_run = {
        let (s, seeds, work, refresh) = (
            props.settings.clone(),
            *seeds,
            work.clone(),
            refresh.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            let (map, _) = s.map.build_or_default(s.seed);
            let job = Rc::new(RefCell::new(Comparison::new(&map, &s, seeds)));
            let on_change: Rc<dyn Fn()> = {
                let (work, refresh) = (work.clone(), refresh.clone());
                Rc::new(move || {
                    let mut w = work.borrow_mut();
                    if w.job.as_ref().is_some_and(|j| j.borrow().is_finished()) {
                        // Every worker has ended its last run: release the pool.
                        w.pool = None;
                        w.version += 1;
                    }
                    drop(w);
                    refresh.force_update();
                })
            };
            let pool = Pool::start(
                &backend::choose(s.workers),
                q_learning_message,
                job.clone(),
                on_change,
            );
            let mut w = work.borrow_mut();
            (w.job, w.pool) = (Some(job), Some(pool));
            drop(w);
            refresh.force_update();
        })
    };

    let w = work.borrow();
    let job = w.job.as_ref().map(|j| j.borrow());
    let running = w.pool.is_some();
    let progress = job.as_ref().map_or(0.0, |j| j.progress());
    let error = job.as_ref().and_then(|j| j.error().map(str::to_string));
    let result = job
        .as_ref()
        .filter(|j| j.is_finished())
        .map(|j| j.sides())
        .unwrap_or_default();
    let (active, live) = job.as_ref().map_or((None, Vec::new()), |j| {
        q_learning_compare::lit(j, props.settings.episodes)
    });
    let dark = media::prefers_dark();
    let episodes = props.settings.episodes as usize;
    let (map, _) = props.settings.map.build_or_default(props.settings.seed);
    let chart = |index: usize| {
        let title = SIDE_NAMES[index];
        let side = result[index].clone();
        let caption = match side.averages.len() {
            0 => title.to_string(),
            n => format!("{title}: mean of {}", counted(n as u64, "seed")),
        };
        let label = side.describe(title);
        let draw: DrawChart = Rc::new(move |c: &HtmlCanvasElement| {
            let (m, lo, hi) = mean_band(&side.averages);
            draw_band(c, &caption, (&m, &lo, &hi), side.optimum, episodes, dark)
        });
        html! {
            <figure>
                <ChartCanvas id={if index == 0 { "band-slippery" } else { "band-firm" }} version={w.version}
                    draw={draw} width={460} height={280} label={label.clone()} />
                <figcaption>{ label }</figcaption>
            </figure>
        }
    };
    html! {
        <section class="widget compare" aria-labelledby="compare-title">
            <h3 id="compare-title">{ "Several seeds, slippery and firm ice side by side" }</h3>
            <div class="copy-row">
                <label for="compare-seeds">{ "Seeds per side" }</label>
                <input id="compare-seeds" type="number" min="1" max={SEEDS_PER_SIDE.max.to_string()}
                    value={seeds_typed.shown(u64::from(*seeds))} oninput={seeds_typed.oninput()}
                    onchange={on_seeds} disabled={running}
                    aria-invalid={seeds_error.is_some().then_some("true")}
                    aria-describedby={seeds_error.is_some().then_some("compare-seeds-error")} />
                <button type="button" onclick={on_run} disabled={running}>
                    { format!("Compare {} of each", counted(u64::from(*seeds), "seed")) }</button>
            </div>
            if let Some(message) = (*seeds_error).clone() {
                <p class="error" id="compare-seeds-error" role="alert">{ message }</p>
            }
            <label for="compare-progress" class="progress-label">{ "Comparison progress" }</label>
            <progress id="compare-progress" max="1" value={progress.to_string()} />
            if let Some(e) = error {
                <p class="error" role="alert">{ format!("A run could not finish: {e}") }</p>
            }
            <div class="side-by-side">
                { chart(0) }
                { chart(1) }
            </div>
            <p class="note">{ format!("An episode's return is discounted: reaching the goal in n \
                steps pays the discount gamma to the power n - 1, never reaching it 0. So a line \
                (the seeds' mean of the 50-episode moving average, in a band of one deviation) \
                rises as the runs reach the goal more often and sooner, up to the flat line, \
                value iteration's optimum. The captions count goals in each run's last {} \
                episodes.", props.settings.episodes / 10) }</p>
            { code_panel(CodePanelProps {
                id: "compare-code".into(),
                template: Q_LEARNING_COMPARE.into(),
                values: q_learning_compare::values(&map, &props.settings, *seeds),
                active,
                live,
                idle: Some("Press Compare to see each run's line as its seed trains.".into()),
                file_name: q_learning_compare::file_name(&props.settings, *seeds).into(),
            }) }
        </section>
    }
}
