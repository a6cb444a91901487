//! What the Q-learning lesson keeps in `localStorage`: the finished (or paused) run's table and
//! returns, tagged with the settings that made it, so a reload shows the same run.

use serde::{Deserialize, Serialize};

use crate::settings::Settings;

/// The storage key.
pub const KEY: &str = "icepole.qlearning.v1";

/// A stored run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SavedRun {
    /// [`run_key`] of the settings that made it.
    pub key: String,
    /// The Q-table, row-major, four actions per state.
    pub q: Vec<f64>,
    /// Each finished episode's return.
    pub returns: Vec<f64>,
}

/// Everything a run depends on, as text: map, slipperiness, hyperparameters and seed.
pub fn run_key(settings: &Settings, map_text: &str) -> String {
    format!(
        "{map_text}|{}|{}|{}|{}|{}",
        settings.slippery, settings.alpha, settings.gamma, settings.episodes, settings.seed
    )
}

impl SavedRun {
    /// The stored JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads stored JSON; `None` if it is damaged or made by other settings.
    pub fn from_json(text: &str, key: &str, cells: usize) -> Option<SavedRun> {
        Self::read(text, key, cells).ok().flatten()
    }

    /// Reads stored JSON: the run if it was made by the settings `key` names, `Ok(None)` if by
    /// other settings (nothing wrong: the learner changed a setting), and an error saying what
    /// is damaged otherwise, so the page can report it and leave the item as it is.
    pub fn read(text: &str, key: &str, cells: usize) -> Result<Option<SavedRun>, String> {
        let run: SavedRun =
            serde_json::from_str(text).map_err(|e| format!("it is not a saved run ({e})"))?;
        if run.key != key {
            return Ok(None);
        }
        if run.q.len() != cells * 4 {
            return Err(format!(
                "its table has {} values for a lake of {cells} cells",
                run.q.len()
            ));
        }
        if !run.q.iter().chain(&run.returns).all(|v| v.is_finite()) {
            return Err("it holds a value that is not a finite number".into());
        }
        Ok(Some(run))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_saved_run_comes_back_only_for_the_same_settings() {
        let s = Settings::default();
        let key = run_key(&s, "SFFF,FHFH,FFFH,HFFG");
        let run = SavedRun {
            key: key.clone(),
            q: vec![0.5; 64],
            returns: vec![0.0, 0.9],
        };
        let text = run.to_json();
        assert_eq!(SavedRun::from_json(&text, &key, 16), Some(run));
        let other = run_key(&Settings { seed: 9, ..s }, "SFFF,FHFH,FFFH,HFFG");
        assert_eq!(SavedRun::from_json(&text, &other, 16), None);
        assert_eq!(SavedRun::from_json("{", &key, 16), None);
        assert_eq!(SavedRun::from_json(&text, &key, 64), None);
    }

    #[test]
    fn damage_is_reported_and_other_settings_are_not_damage() {
        let s = Settings::default();
        let key = run_key(&s, "SFFF,FHFH,FFFH,HFFG");
        let run = SavedRun {
            key: key.clone(),
            q: vec![0.5; 64],
            returns: vec![0.0],
        };
        let other = run_key(&Settings { seed: 9, ..s }, "SFFF,FHFH,FFFH,HFFG");
        assert_eq!(SavedRun::read(&run.to_json(), &other, 16), Ok(None));
        assert!(
            SavedRun::read("{\"key\":", &key, 16)
                .unwrap_err()
                .contains("not a saved run")
        );
        assert!(
            SavedRun::read(&run.to_json(), &key, 64)
                .unwrap_err()
                .contains("64 values for a lake of 64 cells")
        );
        let nan = run.to_json().replace("0.5,", "null,");
        assert!(SavedRun::read(&nan, &key, 16).is_err());
    }
}
