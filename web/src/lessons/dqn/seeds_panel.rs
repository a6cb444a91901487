//! "Ten seeds of each recipe": the learner picks how many seeds (ten by default), and the
//! lesson's recipe and the improved one train that many seeds each, from the lesson's seed on,
//! spread over the workers the browser allows. Small multiples of the survival curves fill in
//! live, each seed's result shows as it lands, and the tally says how each recipe did. Pause,
//! resume and cancel at any moment; a new seed or setting, or leaving the lesson, cancels.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::limits::PAGE_SEEDS;
use icepole_lessons::dqn::params::Recipe;
use icepole_lessons::dqn::report::SeedEnd;
use icepole_lessons::dqn::seeds::{DEFAULT_SEEDS, RunState, SeedRuns};
use icepole_lessons::jobs::report::JobReport;
use icepole_lessons::jobs::request::JobRequest;
use icepole_lessons::settings::Settings;
use web_sys::{HtmlCanvasElement, HtmlInputElement};
use yew::prelude::*;

use super::seed_charts::{canvas_height, draw_seed_grid};
use crate::platform::canvas::context_of;
use crate::platform::clock::now_ms;
use crate::platform::media;
use crate::platform::workers::backend;
use crate::platform::workers::pool::{Pool, RunList};
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};
use crate::widgets::lesson_text::LessonText;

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

/// Where the seeds' training is, as the `data-phase` attribute names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum Phase {
    #[default]
    Idle,
    Running,
    Paused,
    Done,
    Cancelled,
}

/// Everything the panel keeps between renders.
#[derive(Default)]
struct Work {
    runs: Option<Rc<RefCell<SeedRuns>>>,
    pool: Option<Pool>,
    phase: Phase,
    started_at: f64,
    took_ms: f64,
    drawn_at: f64,
    version: u64,
}

/// Properties of [`SeedsPanel`].
#[derive(Properties, PartialEq)]
pub struct SeedsPanelProps {
    /// The settings: the first seed, the learner's changes to the recipes, workers or not.
    pub settings: Settings,
}

/// The "many seeds" panel.
#[function_component(SeedsPanel)]
pub fn seeds_panel(props: &SeedsPanelProps) -> Html {
    let s = &props.settings;
    let count = use_state(|| DEFAULT_SEEDS as u32);
    let error = use_state(|| None::<String>);
    let work = use_mut_ref(Work::default);
    let refresh = use_force_update();

    // New settings make the old results another experiment's: cancel and forget them.
    // Leaving the lesson cancels too.
    {
        let work = work.clone();
        use_effect_with(s.clone(), move |_| {
            *work.borrow_mut() = Work::default();
            move || *work.borrow_mut() = Work::default()
        });
    }

    let on_count = {
        let (count, error) = (count.clone(), error.clone());
        Callback::from(move |e: Event| {
            let text = e.target_unchecked_into::<HtmlInputElement>().value();
            match PAGE_SEEDS.parse(&text) {
                Ok(n) => {
                    count.set(n as u32);
                    error.set(None);
                }
                Err(why) => error.set(Some(format!("Seeds of each recipe: {why}."))),
            }
        })
    };
    // Start, pause or resume, and cancel: one callback, told which.
    let act = |which: u8| {
        let (s, count, error, work, refresh) = (
            s.clone(),
            *count,
            error.clone(),
            work.clone(),
            refresh.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            let mut w = work.borrow_mut();
            match (which, w.phase) {
                (0, _) => match SeedRuns::new(s.seed, u64::from(count), &s.dqn) {
                    Err(why) => error.set(Some(format!("Cannot train these seeds: {why}."))),
                    Ok(runs) => {
                        error.set(None);
                        let runs = Rc::new(RefCell::new(runs));
                        let on_change = on_change(work.clone(), refresh.clone());
                        w.pool = Some(Pool::start(
                            &backend::choose(s.workers),
                            runs.clone(),
                            on_change,
                        ));
                        (w.runs, w.phase, w.started_at) = (Some(runs), Phase::Running, now_ms());
                    }
                },
                (1, Phase::Running) => {
                    w.pool.iter().for_each(Pool::pause);
                    w.phase = Phase::Paused;
                }
                (1, Phase::Paused) => {
                    w.pool.iter().for_each(Pool::resume);
                    w.phase = Phase::Running;
                }
                (2, _) => (w.pool, w.phase) = (None, Phase::Cancelled),
                _ => {}
            }
            drop(w);
            refresh.force_update();
        })
    };

    let w = work.borrow();
    let runs = w.runs.as_ref().map(|r| r.borrow());
    let runs = runs.as_deref();
    let busy = matches!(w.phase, Phase::Running | Phase::Paused);
    let dark = media::prefers_dark();
    let grid = |recipe: Recipe| {
        let mine = runs.map(|r| r.of(recipe)).unwrap_or_default();
        let height = canvas_height(mine.len());
        let mut verdicts = String::new();
        for r in &mine {
            verdicts.push_str(&format!(" Seed {}: {}.", r.seed, r.verdict()));
        }
        let name = if recipe == Recipe::Lesson {
            "The lesson's recipe"
        } else {
            "The improved recipe"
        };
        let config = s.dqn.apply_to(recipe);
        let draw: DrawChart = Rc::new(move |c: &HtmlCanvasElement| {
            if let Some(ctx) = context_of(c).filter(|_| !mine.is_empty()) {
                let width = f64::from(c.width());
                draw_seed_grid(&ctx, width, &mine, config.episodes, config.solve_mean, dark);
            }
            Ok(())
        });
        html! {
            <figure class="seed-grid">
                <ChartCanvas id={format!("seeds-{}", recipe.id())} version={w.version} draw={draw}
                    width={640} height={height}
                    label={format!("{name}: the survival per episode of each seed.{verdicts}")} />
                <figcaption>{ name }</figcaption>
            </figure>
        }
    };
    let phase_text = match w.phase {
        Phase::Idle => String::new(),
        Phase::Running => "Training the seeds.".into(),
        Phase::Paused => "Paused: press Resume to go on.".into(),
        Phase::Done => format!("Every seed has finished, in {:.1} s.", w.took_ms / 1000.0),
        Phase::Cancelled => "Cancelled: no seed trains any more.".into(),
    };
    let phase_id = ["idle", "running", "paused", "done", "cancelled"][w.phase as usize];
    html! {
        <section class="widget dqn-seeds" aria-labelledby="seeds-title" data-phase={phase_id}
            data-results={runs.map(results_attribute).unwrap_or_default()}>
            <h3 id="seeds-title">{ "Many seeds of each recipe" }</h3>
            if !s.embed {
                <LessonText part="dqn/seeds" />
            }
            <div class="copy-row">
                <label for="seeds-count">{ "Seeds of each recipe" }</label>
                <input id="seeds-count" type="number" min="1" max={PAGE_SEEDS.max.to_string()}
                    value={count.to_string()} onchange={on_count} disabled={busy} />
                <button type="button" onclick={act(0)} disabled={busy}>
                    { format!("Train {} seeds of each recipe", *count) }</button>
                <button type="button" onclick={act(1)} disabled={!busy}>
                    { if w.phase == Phase::Paused { "Resume" } else { "Pause" } }</button>
                <button type="button" onclick={act(2)} disabled={!busy}>{ "Cancel" }</button>
            </div>
            if let Some(message) = (*error).clone() {
                <p class="form-error" role="alert">{ message }</p>
            }
            <label class="progress-label">{ "Seeds finished" }
                <progress max="1" value={runs.map_or(0.0, SeedRuns::progress).to_string()} />
            </label>
            <p class="status" id="seeds-phase" role="status">{ phase_text }</p>
            <p class="status" id="seeds-tally">{ runs.map(SeedRuns::tally_sentence).unwrap_or_default() }</p>
            { grid(Recipe::Lesson) }
            { grid(Recipe::Improved) }
        </section>
    }
}

/// What the pool calls after every report: redraws at most every [`REDRAW_MS`], and once
/// every seed is over, notes the time taken and lets the pool go (its workers are done).
fn on_change(work: Rc<RefCell<Work>>, refresh: UseForceUpdateHandle) -> Rc<dyn Fn()> {
    Rc::new(move || {
        let now = now_ms();
        let mut w = work.borrow_mut();
        let finished = w.runs.as_ref().is_some_and(|r| r.borrow().is_finished());
        if !finished && now - w.drawn_at < REDRAW_MS {
            return;
        }
        w.drawn_at = now;
        w.version += 1;
        if finished && w.phase != Phase::Done {
            (w.phase, w.took_ms) = (Phase::Done, now - w.started_at);
            w.pool = None;
        }
        drop(w);
        refresh.force_update();
    })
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
