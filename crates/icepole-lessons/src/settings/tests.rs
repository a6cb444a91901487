//! Reading and writing the URL query.
use super::query::{FRESH_SEED, NoticeReason, parse};
use super::*;
use crate::dqn::params::DqnParam;

fn pairs(q: &[(&str, &str)]) -> Vec<(String, String)> {
    q.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn empty_query_gives_the_lessons_defaults_and_asks_for_a_seed() {
    let p = parse(&[]);
    assert_eq!(p.settings, Settings::default());
    assert!(!p.has_seed);
    assert!(p.notices.is_empty());
}

#[test]
fn every_setting_round_trips_through_the_query() {
    let s = Settings {
        lesson: Lesson::QLearning,
        seed: 18_446_744_073_709_551_615,
        map: MapChoice::Rows("SFF,FHF,FFG".into()),
        slippery: false,
        alpha: 0.25,
        gamma: 0.9,
        episodes: 500,
        speed: 60,
        embed: true,
        workers: false,
        ..Settings::default()
    };
    let q: Vec<(String, String)> = s
        .to_pairs()
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    let p = parse(&q);
    assert_eq!(p.settings, s);
    assert!(p.has_seed);
    assert!(p.notices.is_empty());
}

#[test]
fn bad_values_fall_back_to_defaults_with_a_notice_naming_both() {
    let p = parse(&pairs(&[
        ("lesson", "chess"),
        ("alpha", "2"),
        ("gamma", "NaN"),
        ("episodes", "-3"),
        ("speed", "0"),
        ("slippery", "maybe"),
        ("map", "SFXG"),
        ("seed", "abc"),
    ]));
    assert_eq!(p.settings, Settings::default());
    assert!(!p.has_seed);
    let names: Vec<&str> = p.notices.iter().map(|n| n.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "lesson", "alpha", "gamma", "episodes", "speed", "slippery", "map", "seed"
        ]
    );
    assert_eq!(
        p.notices[1].to_string(),
        "alpha=\"2\" is not valid; using alpha=0.1"
    );
    assert_eq!(p.notices[0].used, "mdp");
    assert_eq!(p.notices[6].used, "4x4");
}

#[test]
fn alpha_must_be_positive_and_gamma_may_be_zero() {
    assert_eq!(parse(&pairs(&[("alpha", "0")])).notices.len(), 1);
    assert_eq!(parse(&pairs(&[("gamma", "0")])).settings.gamma, 0.0);
    assert_eq!(parse(&pairs(&[("gamma", "1")])).settings.gamma, 1.0);
    assert_eq!(parse(&pairs(&[("gamma", "1.01")])).notices.len(), 1);
}

#[test]
fn named_maps_and_unknown_names() {
    let p = parse(&pairs(&[
        ("map", "8x8"),
        ("utm_source", "x"),
        ("embed", "1"),
    ]));
    assert_eq!(p.settings.map, MapChoice::EightByEight);
    assert!(p.settings.embed);
    assert!(p.notices.is_empty());
    assert_eq!(
        parse(&pairs(&[("map", "random")])).settings.map,
        MapChoice::Random
    );
}

#[test]
fn embed_is_written_only_when_set() {
    let names: Vec<&str> = Settings::default()
        .to_pairs()
        .iter()
        .map(|(k, _)| *k)
        .collect();
    assert!(!names.contains(&"embed"));
    assert!(!names.contains(&"workers"), "workers only when off");
    let p = parse(&pairs(&[("workers", "maybe")]));
    assert!(p.settings.workers);
    assert_eq!(
        p.notices[0].to_string(),
        "workers=\"maybe\" is not valid; using workers=1"
    );
}

#[test]
fn a_repeated_name_uses_its_last_good_value_and_the_notice_says_which() {
    let p = parse(&pairs(&[("alpha", "0.5"), ("alpha", "2")]));
    assert_eq!(p.settings.alpha, 0.5);
    assert_eq!(p.notices.len(), 1);
    assert_eq!(
        p.notices[0].to_string(),
        "alpha=\"2\" is not valid; using alpha=0.5"
    );
    let p = parse(&pairs(&[("alpha", "0.5"), ("alpha", "0.25")]));
    assert_eq!(p.settings.alpha, 0.25);
    assert_eq!(p.notices[0].reason, NoticeReason::Repeated);
    assert_eq!(p.notices[0].value, "0.5");
    assert_eq!(p.notices[0].used, "0.25");
}

#[test]
fn a_bad_second_seed_does_not_hide_the_good_first_one() {
    let p = parse(&pairs(&[("seed", "5"), ("seed", "x")]));
    assert!(p.has_seed);
    assert_eq!(p.settings.seed, 5);
    assert_eq!(
        p.notices[0].to_string(),
        "seed=\"x\" is not valid; using seed=5"
    );
    let p = parse(&pairs(&[("seed", "x")]));
    assert_eq!(p.notices[0].used, FRESH_SEED);
}

#[test]
fn dqn_keys_are_typed_and_their_notices_name_the_value_in_use() {
    let p = parse(&pairs(&[
        ("recipe", "improved"),
        ("lr", "0.005"),
        ("eps_steps", "-1"),
    ]));
    assert_eq!(p.settings.dqn.get(DqnParam::LearningRate), Some(0.005));
    assert_eq!(p.notices.len(), 1);
    assert_eq!(p.notices[0].used, "5000");
    assert_eq!(
        parse(&pairs(&[("recipe", "best")])).notices[0].used,
        "lesson"
    );
}

#[test]
fn other_lessons_links_keep_their_keys_and_order() {
    for lesson in [
        Lesson::Mdp,
        Lesson::FrozenLake,
        Lesson::QLearning,
        Lesson::CartPole,
    ] {
        let s = Settings {
            lesson,
            ..Settings::default()
        };
        let names: Vec<&str> = s.to_pairs().iter().map(|(k, _)| *k).collect();
        assert_eq!(
            names,
            [
                "lesson", "seed", "map", "slippery", "alpha", "gamma", "episodes", "speed"
            ],
            "{lesson:?}"
        );
    }
}

#[test]
fn a_cliff_link_without_learning_values_opens_example_6_6() {
    let p = parse(&pairs(&[("lesson", "cliffwalking"), ("alpha", "0.2")]));
    let s = &p.settings;
    assert_eq!(s.lesson, Lesson::CliffWalking);
    assert_eq!(
        (s.alpha, s.gamma, s.episodes, s.slippery),
        (0.2, 1.0, 500, false)
    );
    assert_eq!((s.epsilon, s.seeds), (0.1, 20));
    let names: Vec<&str> = s.to_pairs().iter().map(|(k, _)| *k).collect();
    assert!(names.ends_with(&["epsilon", "seeds"]), "{names:?}");
    // A bad value's notice names the lesson's own default.
    let p = parse(&pairs(&[("lesson", "cliffwalking"), ("gamma", "2")]));
    assert_eq!(
        p.notices[0].to_string(),
        "gamma=\"2\" is not valid; using gamma=1"
    );
}

#[test]
fn cliff_and_planning_keys_round_trip_and_are_checked() {
    let s = Settings {
        lesson: Lesson::Planning,
        epsilon: 0.05,
        seeds: 7,
        method: PlanMethod::Policy,
        problem: PlanProblem::Mdp,
        gamma: 1.0,
        ..Settings::default()
    };
    let q: Vec<(String, String)> = s
        .to_pairs()
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    assert_eq!(parse(&q).settings, s);
    assert!(parse(&q).notices.is_empty());
    let p = parse(&pairs(&[
        ("epsilon", "0.6"),
        ("seeds", "0"),
        ("method", "monte-carlo"),
        ("problem", "chess"),
        ("epsilon", "-0.1"),
    ]));
    assert_eq!(p.settings, Settings::default());
    let used: Vec<(&str, &str)> = p
        .notices
        .iter()
        .map(|n| (n.name.as_str(), n.used.as_str()))
        .collect();
    assert_eq!(
        used,
        [
            ("epsilon", "0.1"),
            ("seeds", "20"),
            ("method", "value"),
            ("problem", "lake"),
            ("epsilon", "0.1")
        ]
    );
    assert_eq!(parse(&pairs(&[("epsilon", "0")])).settings.epsilon, 0.0);
    assert_eq!(parse(&pairs(&[("epsilon", "0.5")])).settings.epsilon, 0.5);
    assert_eq!(parse(&pairs(&[("seeds", "100")])).settings.seeds, 100);
    assert_eq!(parse(&pairs(&[("seeds", "101")])).notices.len(), 1);
}

#[test]
fn one_widget_can_be_embedded_alone_and_an_unknown_one_gets_a_notice() {
    let p = parse(&pairs(&[("widget", "diagram"), ("lesson", "mdp")]));
    assert_eq!(p.settings.widget, Some("diagram"));
    assert!(p.settings.is_embedded() && p.settings.shows("diagram") && !p.settings.shows("return"));
    let back: Vec<(String, String)> = p
        .settings
        .to_pairs()
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    assert_eq!(parse(&back).settings, p.settings);
    let p = parse(&pairs(&[("lesson", "frozenlake"), ("widget", "diagram")]));
    assert_eq!(p.settings.widget, None);
    assert_eq!(
        p.notices[0].to_string(),
        "widget=\"diagram\" is not valid; using widget=none: the whole lesson"
    );
    assert!(parse(&pairs(&[("present", "1")])).settings.present);
}
