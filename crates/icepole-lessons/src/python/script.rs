//! A Python script as tagged lines.

/// What a line of a script does, for the code panel to light it while the widget does it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Tag {
    /// `env.reset(...)`: a new episode begins.
    Reset,
    /// The agent picks its action.
    Choose,
    /// `env.step(a)`: the environment answers.
    Step,
    /// The learning rule updates its table or network.
    Update,
    /// The episode's return is added up.
    Return,
    /// The summary is printed.
    Summary,
    /// A planner's sweep: every state backed up once, from the values before it.
    Sweep,
    /// One state's Bellman backup: the `q` of each of its actions.
    Backup,
    /// One sweep of policy evaluation.
    Evaluate,
    /// Policy improvement: the greedy policy for the evaluated values.
    Improve,
    /// Q-learning's target: the best value of the next state.
    QLearningTarget,
    /// SARSA's target: the value of the action it takes next.
    SarsaTarget,
    /// Expected SARSA's target: the next state's mean value under the epsilon-greedy policy.
    ExpectedSarsaTarget,
    /// One whole run of several, from its seed to its last episode.
    Run,
}

/// One line of a script.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Line {
    /// The text, indentation included.
    pub text: String,
    /// What it does, if the panel should follow it.
    pub tag: Option<Tag>,
}

/// A script: its lines in order.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Script {
    /// The lines.
    pub lines: Vec<Line>,
}

impl Script {
    /// The script `template` makes with `values`: every `{{KEY}}` is replaced by its value,
    /// and a trailing `  # @tag` marks a line with its [`Tag`] (the marker is not kept). An
    /// error names a placeholder without a value, an unknown tag, or a value not used.
    pub fn fill(template: &str, values: &[(&str, String)]) -> Result<Script, String> {
        let mut text = template.to_string();
        for (key, value) in values {
            let placeholder = format!("{{{{{key}}}}}");
            if !text.contains(&placeholder) {
                return Err(format!("the template has no {placeholder}"));
            }
            text = text.replace(&placeholder, value);
        }
        if let Some(start) = text.find("{{") {
            let rest = &text[start..];
            let end = rest.find("}}").map_or(rest.len(), |e| e + 2);
            return Err(format!("no value for {}", &rest[..end]));
        }
        let mut lines = Vec::new();
        for line in text.lines() {
            let (code, tag) = match line.rsplit_once("  # @") {
                Some((code, name)) => (
                    code,
                    Some(Tag::named(name).ok_or(format!("no tag {name:?}"))?),
                ),
                None => (line, None),
            };
            lines.push(Line {
                text: code.to_string(),
                tag,
            });
        }
        Ok(Script { lines })
    }

    /// The whole script, each line ending in a newline.
    pub fn text(&self) -> String {
        let mut out = String::new();
        for line in &self.lines {
            out.push_str(&line.text);
            out.push('\n');
        }
        out
    }

    /// The index of the first line tagged `tag`.
    pub fn line_of(&self, tag: Tag) -> Option<usize> {
        self.lines.iter().position(|l| l.tag == Some(tag))
    }
}

impl Tag {
    /// The tag a template marks with `# @name`.
    pub fn named(name: &str) -> Option<Tag> {
        Some(match name {
            "reset" => Tag::Reset,
            "choose" => Tag::Choose,
            "step" => Tag::Step,
            "update" => Tag::Update,
            "return" => Tag::Return,
            "summary" => Tag::Summary,
            "sweep" => Tag::Sweep,
            "backup" => Tag::Backup,
            "evaluate" => Tag::Evaluate,
            "improve" => Tag::Improve,
            "q_learning_target" => Tag::QLearningTarget,
            "sarsa_target" => Tag::SarsaTarget,
            "expected_sarsa_target" => Tag::ExpectedSarsaTarget,
            "run" => Tag::Run,
            _ => return None,
        })
    }
}

/// A Python string literal for `text` (the maps and names scripts quote are plain ASCII).
pub fn quoted(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            c if c.is_ascii_graphic() || c == ' ' => out.push(c),
            c => out.push_str(&format!("\\u{:04x}", u32::from(c))),
        }
    }
    out.push('"');
    out
}

/// A float as Python source that reads back as the same double: `0.1`, `1.0`, `0.95`
/// (Rust's shortest round-trip text, with `.0` on whole numbers).
pub fn float(x: f64) -> String {
    if x.is_finite() && x == x.trunc() && x.abs() < 1e16 {
        format!("{x:.1}")
    } else {
        x.to_string()
    }
}

/// A reward as Gymnasium's FrozenLake returns it (a Python int) prints.
pub fn python_number(x: f64) -> String {
    if x == x.trunc() {
        format!("{}", x as i64)
    } else {
        x.to_string()
    }
}

/// `True` or `False`.
pub fn python_bool(b: bool) -> &'static str {
    if b { "True" } else { "False" }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placeholders_are_filled_and_markers_become_tags() {
        let template =
            "SEED = {{SEED}}\ns1, r, terminated, truncated, info = env.step(a)  # @step\n";
        let s = Script::fill(template, &[("SEED", "7".into())]).unwrap();
        assert_eq!(
            s.text(),
            "SEED = 7\ns1, r, terminated, truncated, info = env.step(a)\n"
        );
        assert_eq!(s.line_of(Tag::Step), Some(1));
        assert_eq!(s.line_of(Tag::Reset), None);
    }

    #[test]
    fn a_missing_or_unused_value_or_an_unknown_tag_is_an_error() {
        assert!(
            Script::fill("{{A}} {{B}}", &[("A", "1".into())])
                .unwrap_err()
                .contains("{{B}}")
        );
        assert!(
            Script::fill("x", &[("A", "1".into())])
                .unwrap_err()
                .contains("{{A}}")
        );
        assert!(
            Script::fill("x  # @jump", &[])
                .unwrap_err()
                .contains("jump")
        );
    }

    #[test]
    fn literals_read_back_in_python() {
        assert_eq!(quoted("SFFF"), "\"SFFF\"");
        assert_eq!(quoted("a\"b\\"), "\"a\\\"b\\\\\"");
        assert_eq!(float(0.1), "0.1");
        assert_eq!(float(1.0), "1.0");
        assert_eq!(float(0.95), "0.95");
        assert_eq!(float(1e-5), "0.00001");
    }
}
