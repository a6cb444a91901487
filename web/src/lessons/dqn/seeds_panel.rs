//! "Ten seeds of each recipe": the learner picks how many seeds (ten by default), and the
//! lesson's recipe and the improved one train that many seeds each, from the lesson's seed on,
//! spread over the workers the browser allows. Small multiples of the survival curves fill in
//! live, each seed's result shows as it lands, and the tally says how each recipe did. Pause,
//! resume and cancel at any moment; new settings, or leaving the lesson, cancel. Its code
//! panel, the PyTorch script for these seeds, lights each seed as it lands.
//!
//! A hook and a view of the DQN lesson rather than a component of its own: a component costs
//! the page's first download another copy of Yew's lifecycle code.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::limits::PAGE_SEEDS;
use icepole_lessons::animation::Throttle;
use icepole_lessons::counted::counted;
use icepole_lessons::dqn::params::Recipe;
use icepole_lessons::dqn::report::SeedEnd;
use icepole_lessons::dqn::seeds::{DEFAULT_SEEDS, RunState, SeedRuns};
use icepole_lessons::dqn::seeds_prediction;
use icepole_lessons::jobs::report::{JobReport, dqn_message};
use icepole_lessons::jobs::request::JobRequest;
use icepole_lessons::python::dqn_seeds;
use icepole_lessons::python::templates::DQN_SEEDS;
use icepole_lessons::settings::Settings;
use web_sys::{HtmlCanvasElement, HtmlInputElement};
use yew::prelude::*;

use super::seed_charts::{
    LAYOUT_WIDTH, SeedScales, canvas_height, columns_for, draw_seed_grid, key,
};
use crate::draw::chart_style::ChartStyle;
use crate::draw::plot::Plot;
use crate::platform::clock::now_ms;
use crate::platform::media;
use crate::platform::workers::backend;
use crate::platform::workers::pool::{Pool, RunList};
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::draft::Draft;
use crate::widgets::lesson_text::LessonText;
use crate::widgets::prediction::prediction_view;
use crate::widgets::run_controls::{
    CountField, RunAction, RunPhase, pause_or_resume, run_controls,
};

/// The charts and the text are redrawn at most this often while the seeds train (ms).
const REDRAW_MS: f64 = 250.0;

impl RunList for SeedRuns {
    fn next_request(&mut self) -> Option<(usize, JobRequest)> {
        SeedRuns::next_request(self)
    }

    fn apply(&mut self, index: usize, report: JobReport) -> Result<(), String> {
        match report {
            JobReport::DqnSeed(r) => SeedRuns::apply(self, index, r),
            _ => Err("a seed's worker sent another kind of report".into()),
        }
    }

    fn fail(&mut self, index: usize, why: String) {
        SeedRuns::fail(self, index, why);
    }
}

/// Everything the panel keeps between renders.
pub struct Seeds {
    count: u64,
    /// The count as typed, until it is committed.
    count_typed: Draft,
    /// The learner's prediction of how many of the lesson's seeds solve.
    guess: Option<usize>,
    /// Why the count typed last was refused, if it was.
    count_error: Option<String>,
    /// Why the seeds could not start, if they could not.
    error: Option<String>,
    runs: Option<Rc<RefCell<SeedRuns>>>,
    pool: Option<Pool>,
    phase: RunPhase,
    started_at: f64,
    took_ms: f64,
    redraws: Throttle,
}

impl Default for Seeds {
    fn default() -> Self {
        Seeds {
            count: DEFAULT_SEEDS,
            count_typed: Draft::default(),
            guess: None,
            count_error: None,
            error: None,
            runs: None,
            pool: None,
            phase: RunPhase::Idle,
            started_at: 0.0,
            took_ms: 0.0,
            redraws: Throttle::new(REDRAW_MS),
        }
    }
}

/// The panel's state and a handle to redraw it.
#[derive(Clone)]
pub struct SeedsHandle {
    seeds: Rc<RefCell<Seeds>>,
    refresh: UseForceUpdateHandle,
}

/// The panel's state: new settings (and leaving the lesson) cancel the seeds and forget them,
/// since their results belong to another experiment.
#[hook]
pub fn use_seeds(settings: &Settings) -> SeedsHandle {
    let seeds = use_mut_ref(Seeds::default);
    let refresh = use_force_update();
    {
        let seeds = seeds.clone();
        use_effect_with(settings.clone(), move |_| {
            let (count, guess) = (seeds.borrow().count, seeds.borrow().guess);
            *seeds.borrow_mut() = Seeds {
                count,
                guess,
                ..Seeds::default()
            };
            move || seeds.borrow_mut().pool = None
        });
    }
    SeedsHandle { seeds, refresh }
}

impl SeedsHandle {
    /// Starts, pauses or resumes, or cancels the seeds.
    fn act(&self, s: &Settings, action: RunAction) {
        let mut w = self.seeds.borrow_mut();
        match action {
            RunAction::Start => match SeedRuns::new(s.seed, w.count, &s.dqn) {
                Err(why) => w.error = Some(format!("Cannot train these seeds: {why}.")),
                Ok(runs) => {
                    let runs = Rc::new(RefCell::new(runs));
                    let backend = backend::choose(s.workers);
                    let pool = Pool::start(&backend, dqn_message, runs.clone(), self.on_change());
                    (w.error, w.runs, w.pool) = (None, Some(runs), Some(pool));
                    (w.phase, w.started_at) = (RunPhase::Running, now_ms());
                }
            },
            RunAction::PauseOrResume => w.phase = pause_or_resume(w.phase, w.pool.as_ref()),
            RunAction::Cancel => {
                (w.pool, w.phase) = (None, RunPhase::Cancelled);
                w.runs.iter().for_each(|r| r.borrow_mut().cancel());
            }
        }
        drop(w);
        self.refresh.force_update();
    }

    /// What the pool calls after every report: redraws at most every [`REDRAW_MS`], and once
    /// every seed is over, notes the time taken and lets the pool go (its workers are done).
    fn on_change(&self) -> Rc<dyn Fn()> {
        let this = self.clone();
        Rc::new(move || {
            let now = now_ms();
            let mut w = this.seeds.borrow_mut();
            let finished = w.runs.as_ref().is_some_and(|r| r.borrow().is_finished());
            if !w.redraws.take(now, finished) {
                return;
            }
            if finished && w.phase != RunPhase::Done {
                (w.phase, w.took_ms, w.pool) = (RunPhase::Done, now - w.started_at, None);
            }
            drop(w);
            this.refresh.force_update();
        })
    }

    /// The panel, laid out for a window `window_width` CSS pixels wide.
    pub fn view(&self, s: &Settings, window_width: u32) -> Html {
        let columns = columns_for(window_width);
        let w = self.seeds.borrow();
        let runs = w.runs.as_ref().map(|r| r.borrow());
        let runs = runs.as_deref();
        let busy = w.phase.busy();
        let scales = shared_scales(s);
        let act = |action: RunAction| {
            let (this, s) = (self.clone(), s.clone());
            Callback::from(move |_: MouseEvent| this.act(&s, action))
        };
        let on_count = {
            let this = self.clone();
            Callback::from(move |e: Event| {
                let text = e.target_unchecked_into::<HtmlInputElement>().value();
                let mut w = this.seeds.borrow_mut();
                match w
                    .count_typed
                    .commit(&text, &PAGE_SEEDS, "Seeds of each recipe")
                {
                    Ok(n) => (w.count, w.count_error) = (n, None),
                    Err(message) => w.count_error = Some(message),
                }
                drop(w);
                this.refresh.force_update();
            })
        };
        let on_guess = {
            let this = self.clone();
            Callback::from(move |i: usize| {
                this.seeds.borrow_mut().guess = Some(i);
                this.refresh.force_update();
            })
        };
        let on_predict = {
            let (this, s) = (self.clone(), s.clone());
            Callback::from(move |()| this.act(&s, RunAction::Start))
        };
        let lesson_config = s.dqn.apply_to(Recipe::Lesson);
        let question = seeds_prediction::question(
            s.seed,
            w.count,
            lesson_config.episodes,
            lesson_config.solve_mean,
            lesson_config.solve_window,
        );
        let outcome = runs.and_then(seeds_prediction::outcome).map(Ok);
        let status = match w.phase {
            RunPhase::Idle => String::new(),
            RunPhase::Running => "Training the seeds. ".into(),
            RunPhase::Paused => "Paused: press Resume to go on. ".into(),
            RunPhase::Done => format!("Every seed has finished, in {:.1} s. ", w.took_ms / 1000.0),
            RunPhase::Cancelled => "Cancelled: no seed trains any more. ".into(),
        } + &runs.map(SeedRuns::tally_sentence).unwrap_or_default();
        let (active, live) = runs.map_or((None, Vec::new()), dqn_seeds::lit);
        html! {
            // data-own-shortcuts: P presses this panel's Train and Pause while the focus is in it.
            <section class="widget dqn-seeds" aria-labelledby="seeds-title" data-phase={w.phase.id()}
                data-own-shortcuts=""
                data-results={runs.map(results_attribute).unwrap_or_default()}>
                <h3 id="seeds-title">{ "Many seeds of each recipe" }</h3>
                if !s.embed {
                    <LessonText part="dqn/seeds" />
                }
                { prediction_view(&question, w.guess, outcome.as_ref(), &on_guess, &on_predict, busy) }
                { run_controls(
                    CountField {
                        id: "seeds-count",
                        label: "Seeds of each recipe",
                        typed: &w.count_typed,
                        value: w.count,
                        max: PAGE_SEEDS.max,
                        error: w.count_error.as_deref(),
                        onchange: on_count,
                    },
                    format!("Train {} of each recipe", counted(w.count, "seed")),
                    w.phase,
                    act,
                ) }
                if let Some(message) = w.error.clone() {
                    <p class="error" role="alert">{ message }</p>
                }
                <label class="progress-label">{ "Seeds finished" }
                    <progress max="1" value={runs.map_or(0.0, SeedRuns::progress).to_string()} />
                </label>
                <p class="status" id="seeds-status" role="status">{ status }</p>
                { key(scales, media::prefers_dark()) }
                { grid(runs, Recipe::Lesson, w.started_at, columns, scales) }
                { grid(runs, Recipe::Improved, w.started_at, columns, scales) }
                { code_panel(CodePanelProps {
                    id: "seeds-code".into(),
                    template: DQN_SEEDS.into(),
                    values: dqn_seeds::values(&s.dqn, s.seed, w.count),
                    active,
                    live,
                    idle: Some("Train the seeds to see each one's line as it lands.".into()),
                    file_name: dqn_seeds::file_name(s.seed, w.count).into(),
                }) }
            </section>
        }
    }
}

/// The scales both recipes' small multiples share, the most episodes and the longest episode
/// limit of the two, so that the two grids compare as well as the seeds in each; and the
/// solved line's mean (CartPole-v0's 195 in both recipes; no setting changes it).
fn shared_scales(s: &Settings) -> SeedScales {
    let [lesson, improved] = [Recipe::Lesson, Recipe::Improved].map(|r| s.dqn.apply_to(r));
    SeedScales {
        episodes: lesson.episodes.max(improved.episodes),
        max_steps: lesson.max_episode_steps.max(improved.max_episode_steps),
        solved_at: lesson.solve_mean,
    }
}

/// One recipe's small multiples in rows of `columns`, drawn to the shared `scales`, their seeds'
/// results in the canvas's accessible name. `started_at` tells one training of the seeds from
/// the next.
fn grid(
    runs: Option<&SeedRuns>,
    recipe: Recipe,
    started_at: f64,
    columns: usize,
    scales: SeedScales,
) -> Html {
    let mine = runs.map(|r| r.of(recipe)).unwrap_or_default();
    // Fewer seeds than a row holds: one row of them, each chart wider, no empty columns.
    let columns = if mine.is_empty() {
        columns
    } else {
        columns.min(mine.len())
    };
    // Redrawn only when this recipe's runs moved on: the lesson's recipe is over long before
    // the improved one, and its grid then stays as drawn.
    let moved = runs.map_or(0, |r| r.changes_of(recipe));
    let version = started_at.to_bits().wrapping_add(moved);
    // Before any seed runs, room for the empty chart's caption and message.
    let height = canvas_height(
        if mine.is_empty() {
            2 * columns
        } else {
            mine.len()
        },
        columns,
    );
    let name = if recipe == Recipe::Lesson {
        "The lesson's recipe"
    } else {
        "The improved recipe"
    };
    let mut label = format!("{name}: the survival per episode of each seed.");
    for r in &mine {
        label.push_str(&format!(" Seed {}: {}.", r.seed, r.verdict()));
    }
    let dark = media::prefers_dark();
    let draw: DrawChart = Rc::new(move |c: &HtmlCanvasElement| {
        if mine.is_empty() {
            let st = ChartStyle::fit(c, dark);
            return Plot::empty(c, &st, name, "No seeds have run yet.");
        }
        draw_seed_grid(c, &mine, scales, columns, dark);
        Ok(())
    });
    html! {
        <figure class="seed-grid">
            <ChartCanvas id={format!("seeds-{}", recipe.id())} version={version} draw={draw}
                width={LAYOUT_WIDTH} height={height} label={label} />
            <figcaption>{ name }</figcaption>
        </figure>
    }
}

/// Every finished seed as `recipe:seed:solved-after:episodes:steps`, each followed by a space
/// (`none` where it did not solve, `failed:0:0` where it stopped): what the end-to-end tests
/// compare with the command line's `--json` lines.
fn results_attribute(runs: &SeedRuns) -> String {
    let mut out = String::new();
    for run in runs.runs() {
        let RunState::Done(end) = &run.state else {
            continue;
        };
        let (after, episodes, steps) = match end {
            SeedEnd::Solved {
                after,
                episodes,
                env_steps,
            } => (after.to_string(), *episodes, *env_steps),
            SeedEnd::Unsolved {
                episodes,
                env_steps,
            } => ("none".into(), *episodes, *env_steps),
            SeedEnd::Failed { .. } => ("failed".into(), 0, 0),
        };
        let (recipe, seed) = (run.recipe.id(), run.seed);
        out.push_str(&format!("{recipe}:{seed}:{after}:{episodes}:{steps} "));
    }
    out
}
