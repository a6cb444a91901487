//! Where the MDP diagram's parts go: states as large circles, each state's actions as small
//! ones, a curved arrow from every action to each state it can lead to, and each arrow's
//! label (its probability and its reward) placed where it touches no other label, no arrow,
//! no arrowhead and no circle. Pure geometry in the SVG's user units, so a test can check
//! the whole layout without a browser.

use icepole::mdp::Mdp;

/// A point in user units (y grows downwards).
pub type Point = (f64, f64);

/// The radius of a state's circle.
pub const STATE_R: f64 = 38.0;
/// The radius of an action's circle.
pub const ACTION_R: f64 = 16.0;
/// An arrowhead's length (it is drawn in user units, whatever the stroke's width).
pub const HEAD: f64 = 10.0;
/// A character's width as a share of the font size: a generous average for digits, signs and
/// the point in a sans-serif font, so the estimated box holds the real text.
const CHAR_EM: f64 = 0.62;

/// Where the states and actions of the lesson's MDP sit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arrangement {
    /// The view box's width and height.
    pub view: (f64, f64),
    /// The states' centres.
    pub states: [Point; 3],
    /// Each state's actions' centres, `[state][action]`.
    pub actions: [[Point; 2]; 3],
    /// The labels' font size.
    pub font: f64,
}

/// The arrangement for a wide screen: s0 and s1 side by side above s2.
pub const WIDE: Arrangement = Arrangement {
    view: (760.0, 540.0),
    states: [(150.0, 150.0), (610.0, 150.0), (380.0, 430.0)],
    actions: [
        [(95.0, 310.0), (300.0, 255.0)],
        [(400.0, 95.0), (690.0, 315.0)],
        [(215.0, 470.0), (555.0, 390.0)],
    ],
    font: 14.0,
};

/// The arrangement for a narrow screen (a phone): the states down a zigzag, so the diagram
/// can be drawn larger in the same width.
pub const TALL: Arrangement = Arrangement {
    view: (420.0, 640.0),
    states: [(110.0, 95.0), (110.0, 545.0), (315.0, 320.0)],
    actions: [
        [(235.0, 50.0), (150.0, 240.0)],
        [(40.0, 400.0), (290.0, 530.0)],
        [(340.0, 170.0), (200.0, 400.0)],
    ],
    // Larger, since a phone shows the diagram at about three quarters of its size.
    font: 17.0,
};

/// A text's box: its centre and half its width and height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LabelBox {
    /// The centre.
    pub centre: Point,
    /// Half the width and half the height.
    pub half: (f64, f64),
}

impl LabelBox {
    fn overlaps(&self, other: &LabelBox, gap: f64) -> bool {
        (self.centre.0 - other.centre.0).abs() < self.half.0 + other.half.0 + gap
            && (self.centre.1 - other.centre.1).abs() < self.half.1 + other.half.1 + gap
    }

    fn hits_circle(&self, centre: Point, r: f64) -> bool {
        let dx = (centre.0 - self.centre.0).abs() - self.half.0;
        let dy = (centre.1 - self.centre.1).abs() - self.half.1;
        dx.max(0.0).hypot(dy.max(0.0)) < r
    }

    /// Whether the segment `a -> b`, `width` wide, crosses the box (Liang-Barsky clipping
    /// against the box grown by half the width).
    fn hits_segment(&self, a: Point, b: Point, width: f64) -> bool {
        let (hx, hy) = (self.half.0 + width / 2.0, self.half.1 + width / 2.0);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let edges = [
            (-dx, a.0 - (self.centre.0 - hx)),
            (dx, self.centre.0 + hx - a.0),
            (-dy, a.1 - (self.centre.1 - hy)),
            (dy, self.centre.1 + hy - a.1),
        ];
        for (p, q) in edges {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else if p < 0.0 {
                t0 = t0.max(q / p);
            } else {
                t1 = t1.min(q / p);
            }
        }
        t0 <= t1
    }
}

/// One outcome's arrow: a quadratic curve from an action to a state, and its label.
#[derive(Debug, Clone, PartialEq)]
pub struct Arrow {
    /// The state and action it starts from.
    pub from: (usize, usize),
    /// The state it leads to.
    pub to: usize,
    /// The curve's start, control point and end (where the arrowhead's tip is).
    pub curve: [Point; 3],
    /// The probability as written ("0.95").
    pub probability: String,
    /// The reward as written ("+5"), if the outcome pays one.
    pub reward: Option<String>,
    /// Where the label goes.
    pub label: LabelBox,
}

impl Arrow {
    /// The curve as an SVG path.
    pub fn path(&self) -> String {
        let [s, c, e] = self.curve;
        format!(
            "M {:.1} {:.1} Q {:.1} {:.1} {:.1} {:.1}",
            s.0, s.1, c.0, c.1, e.0, e.1
        )
    }
}

/// The whole diagram.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Where the states and actions sit.
    pub arrangement: Arrangement,
    /// Every outcome's arrow, in the MDP's order.
    pub arrows: Vec<Arrow>,
}

fn toward(a: Point, b: Point, dist: f64) -> Point {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy).max(1e-9);
    (a.0 + dx / len * dist, a.1 + dy / len * dist)
}

/// The point at `t` on the quadratic curve, and the unit normal there (to the curve's left).
fn at([s, c, e]: [Point; 3], t: f64) -> (Point, Point) {
    let u = 1.0 - t;
    let p = (
        u * u * s.0 + 2.0 * u * t * c.0 + t * t * e.0,
        u * u * s.1 + 2.0 * u * t * c.1 + t * t * e.1,
    );
    let d = (
        2.0 * u * (c.0 - s.0) + 2.0 * t * (e.0 - c.0),
        2.0 * u * (c.1 - s.1) + 2.0 * t * (e.1 - c.1),
    );
    let len = d.0.hypot(d.1).max(1e-9);
    (p, (d.1 / len, -d.0 / len))
}

/// The curve as a polyline of `n` segments.
pub fn polyline(curve: [Point; 3], n: usize) -> Vec<Point> {
    (0..=n).map(|i| at(curve, i as f64 / n as f64).0).collect()
}

/// Where the arrowhead lies: a circle around its middle that holds the whole triangle.
pub fn head_circle([_, c, e]: [Point; 3]) -> (Point, f64) {
    (toward(e, c, HEAD / 2.0), HEAD * 0.75)
}

/// A curved arrow from an action node to a state, bent to one side (more for an arrow back
/// to the action's own state, which would otherwise run along the action's own line).
pub fn curve(from: Point, to: Point, self_loop: bool) -> [Point; 3] {
    let mid = ((from.0 + to.0) / 2.0, (from.1 + to.1) / 2.0);
    let (dx, dy) = (to.0 - from.0, to.1 - from.1);
    let len = dx.hypot(dy).max(1e-9);
    let bend = if self_loop { 70.0 } else { 28.0 };
    let control = (mid.0 - dy / len * bend, mid.1 + dx / len * bend);
    let start = toward(from, control, ACTION_R);
    let end = toward(to, control, STATE_R + 4.0);
    [start, control, end]
}

/// The box a label of `chars` characters in a `font`-sized font takes, centred on `centre`.
pub fn label_box(centre: Point, chars: usize, font: f64) -> LabelBox {
    LabelBox {
        centre,
        half: (chars as f64 * CHAR_EM * font / 2.0 + 2.0, font * 0.65),
    }
}

/// Everything a label must keep clear of, apart from the other labels.
struct Obstacles {
    circles: Vec<(Point, f64)>,
    segments: Vec<(Point, Point, f64)>,
    view: (f64, f64),
}

impl Obstacles {
    fn of(arrangement: &Arrangement, curves: &[[Point; 3]]) -> Obstacles {
        let mut circles: Vec<(Point, f64)> = arrangement
            .states
            .iter()
            .map(|&c| (c, STATE_R + 3.0))
            .collect();
        circles.extend(
            arrangement
                .actions
                .iter()
                .flatten()
                .map(|&c| (c, ACTION_R + 3.0)),
        );
        circles.extend(curves.iter().map(|&c| head_circle(c)));
        let mut segments = Vec::new();
        for &c in curves {
            let points = polyline(c, 24);
            segments.extend(points.windows(2).map(|w| (w[0], w[1], 5.0)));
        }
        for (s, actions) in arrangement.actions.iter().enumerate() {
            for &a in actions {
                // The line from a state to its action, up to 4 units wide when it is greedy.
                segments.push((arrangement.states[s], a, 8.0));
            }
        }
        Obstacles {
            circles,
            segments,
            view: arrangement.view,
        }
    }

    /// How many obstacles `b` touches (0 for a free place).
    fn hits(&self, b: &LabelBox, placed: &[LabelBox]) -> usize {
        let outside = b.centre.0 - b.half.0 < 2.0
            || b.centre.1 - b.half.1 < 2.0
            || b.centre.0 + b.half.0 > self.view.0 - 2.0
            || b.centre.1 + b.half.1 > self.view.1 - 2.0;
        usize::from(outside)
            + self
                .circles
                .iter()
                .filter(|(c, r)| b.hits_circle(*c, *r))
                .count()
            + self
                .segments
                .iter()
                .filter(|(p, q, w)| b.hits_segment(*p, *q, *w))
                .count()
            + placed.iter().filter(|o| b.overlaps(o, 3.0)).count()
    }
}

/// The distance from `p` to the polyline `line`.
fn distance(p: Point, line: &[Point]) -> f64 {
    line.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let len2 = (dx * dx + dy * dy).max(1e-12);
            let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0);
            (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The places a label may go, best first: near the middle of its curve, then further out,
/// on either side, a little or further away from the line.
fn candidates(curve: [Point; 3], half: (f64, f64)) -> impl Iterator<Item = Point> {
    const TS: [f64; 13] = [
        0.5, 0.42, 0.58, 0.34, 0.66, 0.27, 0.73, 0.2, 0.8, 0.13, 0.87, 0.08, 0.92,
    ];
    TS.into_iter().flat_map(move |t| {
        let (p, n) = at(curve, t);
        // The label's extent along the normal, so it clears the line by the same gap anywhere.
        let reach = n.0.abs() * half.0 + n.1.abs() * half.1;
        [1.0, -1.0].into_iter().flat_map(move |side| {
            [6.0, 14.0, 24.0].into_iter().map(move |gap| {
                let d = side * (reach + gap);
                (p.0 + n.0 * d, p.1 + n.1 * d)
            })
        })
    })
}

/// Lays out the lesson's MDP (or any MDP with three states and two actions) in `arrangement`.
pub fn layout(mdp: &Mdp, arrangement: Arrangement) -> Layout {
    let mut arrows = Vec::new();
    for s in 0..3 {
        for (a, &node) in arrangement.actions[s].iter().enumerate() {
            for t in mdp.outcomes(s, a) {
                let to = t.next_state.min(2);
                arrows.push(Arrow {
                    from: (s, a),
                    to,
                    curve: curve(node, arrangement.states[to], to == s),
                    probability: format!("{}", t.probability),
                    reward: (t.reward != 0.0).then(|| format!("{:+}", t.reward)),
                    label: label_box(node, 0, arrangement.font),
                });
            }
        }
    }
    let curves: Vec<[Point; 3]> = arrows.iter().map(|a| a.curve).collect();
    let obstacles = Obstacles::of(&arrangement, &curves);
    let lines: Vec<Vec<Point>> = curves.iter().map(|&c| polyline(c, 24)).collect();
    let mut placed: Vec<LabelBox> = Vec::new();
    for (i, arrow) in arrows.iter_mut().enumerate() {
        let chars = arrow.probability.len() + arrow.reward.as_ref().map_or(0, |r| r.len() + 1);
        let half = label_box((0.0, 0.0), chars, arrangement.font).half;
        // Of the free places, the one nearest its own arrow compared with any other, so each
        // label is read as its arrow's; with no free place, the one that touches the fewest.
        let mut best = (
            usize::MAX,
            f64::NEG_INFINITY,
            label_box(at(arrow.curve, 0.5).0, chars, arrangement.font),
        );
        for centre in candidates(arrow.curve, half) {
            let b = label_box(centre, chars, arrangement.font);
            let hits = obstacles.hits(&b, &placed);
            if hits > best.0 {
                continue;
            }
            let own = distance(centre, &lines[i]);
            let other = lines
                .iter()
                .enumerate()
                .filter(|(j, _)| *j != i)
                .map(|(_, l)| distance(centre, l))
                .fold(f64::INFINITY, f64::min);
            let score = other - own;
            if hits < best.0 || (hits == best.0 && score > best.1) {
                best = (hits, score, b);
            }
        }
        arrow.label = best.2;
        placed.push(best.2);
    }
    Layout {
        arrangement,
        arrows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every way a label can be in the way, named, for the lesson's MDP in `arrangement`.
    fn collisions(layout: &Layout) -> Vec<String> {
        let curves: Vec<[Point; 3]> = layout.arrows.iter().map(|a| a.curve).collect();
        let obstacles = Obstacles::of(&layout.arrangement, &curves);
        let mut found = Vec::new();
        for (i, arrow) in layout.arrows.iter().enumerate() {
            let others: Vec<LabelBox> = layout
                .arrows
                .iter()
                .enumerate()
                .filter(|(j, _)| *j != i)
                .map(|(_, a)| a.label)
                .collect();
            let hits = obstacles.hits(&arrow.label, &others);
            if hits > 0 {
                found.push(format!(
                    "s{} a{} -> s{} label {:?}: {hits} collisions",
                    arrow.from.0, arrow.from.1, arrow.to, arrow.label
                ));
            }
        }
        found
    }

    #[test]
    fn no_label_touches_another_label_an_arrow_an_arrowhead_or_a_circle() {
        for arrangement in [WIDE, TALL] {
            let layout = layout(&Mdp::lesson(), arrangement);
            assert_eq!(layout.arrows.len(), 13);
            assert_eq!(collisions(&layout), Vec::<String>::new(), "{arrangement:?}");
        }
    }

    #[test]
    fn the_check_finds_a_label_put_on_an_arrowhead() {
        // The failure the layout fixes: a label on top of s2's incoming arrowheads.
        let mut layout = layout(&Mdp::lesson(), WIDE);
        let (head, _) = head_circle(layout.arrows[1].curve);
        layout.arrows[0].label = label_box(head, 4, WIDE.font);
        assert!(!collisions(&layout).is_empty());
    }

    #[test]
    fn labels_carry_the_outcomes_probability_and_reward() {
        let layout = layout(&Mdp::lesson(), WIDE);
        let rewarded: Vec<(String, Option<String>)> = layout
            .arrows
            .iter()
            .filter(|a| a.reward.is_some())
            .map(|a| (a.probability.clone(), a.reward.clone()))
            .collect();
        assert_eq!(
            rewarded,
            [
                ("0.7".to_string(), Some("+5".to_string())),
                ("0.3".to_string(), Some("-1".to_string()))
            ]
        );
        assert!(layout.arrows[0].path().starts_with("M "));
    }

    #[test]
    fn arrows_start_at_the_action_and_stop_short_of_the_state() {
        let [start, _, end] = curve((0.0, 0.0), (100.0, 0.0), false);
        assert!((start.0.hypot(start.1) - ACTION_R).abs() < 1e-9);
        assert!(((end.0 - 100.0).hypot(end.1) - (STATE_R + 4.0)).abs() < 1e-9);
        let b = label_box((50.0, 0.0), 3, 14.0);
        assert!(b.hits_segment((0.0, 0.0), (100.0, 0.0), 1.0));
        assert!(!b.hits_segment((0.0, 30.0), (100.0, 30.0), 1.0));
    }
}
