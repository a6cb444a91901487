//! Several seeds at once, slippery and firm ice side by side: the model's [`Comparison`] hands
//! its runs to a pool of workers (or, where there are none, to the main thread between
//! frames), with a progress bar, and each side's mean moving average is drawn inside its
//! one-deviation band, over the runs finished so far, as they land. Pause, resume and cancel
//! at any moment (a cancelled comparison keeps the runs that had finished); new settings or
//! leaving the lesson cancel it too. Its code panel lights the run the newest report was
//! about, then the sides' means.

use std::cell::RefCell;
use std::rc::Rc;

use icepole_lessons::counted::counted;
use icepole_lessons::jobs::report::{JobReport, q_learning_message};
use icepole_lessons::jobs::request::JobRequest;
use icepole_lessons::python::q_learning_compare;
use icepole_lessons::python::templates::Q_LEARNING_COMPARE;
use icepole_lessons::q_learning::compare::{Comparison, SEEDS_PER_SIDE, SIDE_NAMES, Side};
use icepole_lessons::settings::Settings;
use web_sys::{HtmlCanvasElement, HtmlInputElement};
use yew::prelude::*;

use crate::draw::charts::q_learning::draw_band;
use crate::platform::clock::now_ms;
use crate::platform::media;
use crate::platform::workers::backend;
use crate::platform::workers::pool::{Pool, RunList};
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::draft::use_draft;
use crate::widgets::run_controls::{
    CountField, RunAction, RunPhase, pause_or_resume, run_controls,
};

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

/// What the panel keeps between renders: the comparison, its pool while it runs, where it is.
#[derive(Default)]
struct Work {
    job: Option<Rc<RefCell<Comparison>>>,
    pool: Option<Pool>,
    version: u64,
    phase: RunPhase,
    started_at: f64,
    took_ms: f64,
    /// Both sides' finished runs, and how many runs had finished when they were taken: taken
    /// again only when another run finishes, not at every report.
    sides: Rc<[Side; 2]>,
    sides_of: usize,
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
    let on_start = {
        let (s, seeds, work, refresh) = (
            props.settings.clone(),
            *seeds,
            work.clone(),
            refresh.clone(),
        );
        move || {
            let (map, _) = s.map.build_or_default(s.seed);
            let job = Rc::new(RefCell::new(Comparison::new(&map, &s, seeds)));
            let on_change: Rc<dyn Fn()> = {
                let (work, refresh, job) = (work.clone(), refresh.clone(), job.clone());
                Rc::new(move || {
                    let mut w = work.borrow_mut();
                    let job = job.borrow();
                    // The charts fill in as the runs land: each finished run redraws them once.
                    let (landed, _) = job.finished_runs();
                    if landed != w.sides_of {
                        (w.sides, w.sides_of) = (Rc::new(job.sides()), landed);
                        w.version += 1;
                    }
                    if job.is_finished() && w.phase.busy() {
                        // Every worker has ended its last run: release the pool.
                        (w.pool, w.phase) = (None, RunPhase::Done);
                        (w.took_ms, w.version) = (now_ms() - w.started_at, w.version + 1);
                    }
                    drop((w, job));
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
            (w.phase, w.started_at) = (RunPhase::Running, now_ms());
            (w.sides, w.sides_of) = (Rc::default(), 0);
            // The empty charts say that the runs are training.
            w.version += 1;
        }
    };
    let act = |action: RunAction| {
        let (work, refresh, on_start) = (work.clone(), refresh.clone(), on_start.clone());
        Callback::from(move |_: MouseEvent| {
            match action {
                RunAction::Start => on_start(),
                RunAction::PauseOrResume => {
                    let mut w = work.borrow_mut();
                    w.phase = pause_or_resume(w.phase, w.pool.as_ref());
                }
                RunAction::Cancel => {
                    let mut w = work.borrow_mut();
                    // Dropping the pool terminates its workers at once.
                    (w.pool, w.phase, w.version) = (None, RunPhase::Cancelled, w.version + 1);
                    w.job.iter().for_each(|j| j.borrow_mut().cancel());
                }
            }
            refresh.force_update();
        })
    };

    let w = work.borrow();
    let job = w.job.as_ref().map(|j| j.borrow());
    let progress = job.as_ref().map_or(0.0, |j| j.progress());
    let error = job.as_ref().and_then(|j| j.error().map(str::to_string));
    let result = w.sides.clone();
    let (active, live) = job.as_ref().map_or((None, Vec::new()), |j| {
        q_learning_compare::lit(j, props.settings.episodes)
    });
    let (finished, runs) = job.as_ref().map_or((0, 0), |j| j.finished_runs());
    let status = match w.phase {
        RunPhase::Idle => String::new(),
        RunPhase::Running => format!("Comparing: {finished} of {runs} runs done."),
        RunPhase::Paused => {
            format!("Paused after {finished} of {runs} runs: press Resume to go on.")
        }
        RunPhase::Done => format!("Every run has finished, in {:.1} s.", w.took_ms / 1000.0),
        RunPhase::Cancelled => {
            format!("Cancelled: {finished} of {runs} runs had finished, and the charts show those.")
        }
    };
    let dark = media::prefers_dark();
    let episodes = props.settings.episodes as usize;
    let (map, _) = props.settings.map.build_or_default(props.settings.seed);
    let empty = match w.phase {
        RunPhase::Idle | RunPhase::Done => "Press Compare to train the seeds.",
        RunPhase::Running | RunPhase::Paused => "No run of this side has finished yet.",
        RunPhase::Cancelled => "None of this side's runs finished before Cancel.",
    };
    let chart = |index: usize| {
        let title = SIDE_NAMES[index];
        let caption = match result[index].averages.len() {
            0 => title.to_string(),
            n => format!("{title}: mean of {}", counted(n as u64, "seed")),
        };
        let label = result[index].describe(title);
        let sides = result.clone();
        let draw: DrawChart = Rc::new(move |c: &HtmlCanvasElement| {
            let side = &sides[index];
            draw_band(
                c,
                &caption,
                &side.averages,
                side.optimum,
                episodes,
                dark,
                empty,
            )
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
        // data-own-shortcuts: P presses this panel's Compare and Pause while the focus is in it.
        <section class="widget compare" aria-labelledby="compare-title" data-phase={w.phase.id()}
            data-own-shortcuts="">
            <h3 id="compare-title">{ "Several seeds, slippery and firm ice side by side" }</h3>
            { run_controls(
                CountField {
                    id: "compare-seeds",
                    label: "Seeds per side",
                    typed: &seeds_typed,
                    value: u64::from(*seeds),
                    max: SEEDS_PER_SIDE.max,
                    error: seeds_error.as_deref(),
                    onchange: on_seeds,
                },
                format!("Compare {} of each", counted(u64::from(*seeds), "seed")),
                w.phase,
                act,
            ) }
            <label for="compare-progress" class="progress-label">{ "Comparison progress" }</label>
            <progress id="compare-progress" max="1" value={progress.to_string()} />
            <p class="status" id="compare-status" role="status">{ status }</p>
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
