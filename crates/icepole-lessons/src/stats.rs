//! Summaries the charts plot: the Q-learning lesson's 50-episode moving average and, over
//! several seeds, the mean and a one-standard-deviation band; the DQN lesson's trailing mean
//! of survival times. Pure arithmetic.

/// The lesson's moving-average window.
pub const WINDOW: usize = 50;

/// The lesson's sliding mean, `(cumsum[w:] - cumsum[:-w]) / w`: one value per full window,
/// so `returns.len() - window + 1` values (none when there are fewer returns than `window`).
pub fn moving_average(returns: &[f64], window: usize) -> Vec<f64> {
    if window == 0 || returns.len() < window {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(returns.len() - window + 1);
    let mut sum: f64 = returns[..window].iter().sum();
    out.push(sum / window as f64);
    for i in window..returns.len() {
        sum += returns[i] - returns[i - window];
        out.push(sum / window as f64);
    }
    out
}

/// Point-wise mean and mean -/+ one (population) standard deviation of equally long series,
/// the band kept within the lowest and highest series there: a skewed spread (most seeds at
/// the optimum, one far below) would otherwise draw the band above a return no run reached.
/// The shortest series sets the length.
pub fn mean_band(series: &[Vec<f64>]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let len = series.iter().map(Vec::len).min().unwrap_or(0);
    let n = series.len().max(1) as f64;
    let (mut mean, mut low, mut high) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..len {
        let at = || series.iter().map(|s| s[i]);
        let m = at().sum::<f64>() / n;
        let var = at().map(|v| (v - m).powi(2)).sum::<f64>() / n;
        let sd = var.sqrt();
        mean.push(m);
        low.push((m - sd).max(at().fold(f64::INFINITY, f64::min)));
        high.push((m + sd).min(at().fold(f64::NEG_INFINITY, f64::max)));
    }
    (mean, low, high)
}

/// The mean of each window of the last (up to) `window` values, one per value: what the
/// DQN lesson's survival chart draws under the 195-step line.
pub fn trailing_mean(values: &[u32], window: usize) -> Vec<f64> {
    let mut sum = 0u64;
    let mut out = Vec::with_capacity(values.len());
    for (i, &v) in values.iter().enumerate() {
        sum += u64::from(v);
        if i >= window {
            sum -= u64::from(values[i - window]);
        }
        out.push(sum as f64 / (i + 1).min(window) as f64);
    }
    out
}

/// The returns as CSV: `episode,return,moving_average_50` (empty average before a full window).
pub fn returns_csv(returns: &[f64]) -> String {
    let ma = moving_average(returns, WINDOW);
    let mut out = String::from("episode,return,moving_average_50\n");
    for (i, r) in returns.iter().enumerate() {
        let avg = (i + 1).checked_sub(WINDOW).and_then(|j| ma.get(j));
        match avg {
            Some(a) => out.push_str(&format!("{i},{r},{a}\n")),
            None => out.push_str(&format!("{i},{r},\n")),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_average_matches_the_lessons_cumsum_formula() {
        let r = [1.0, 0.0, 0.0, 1.0, 1.0];
        assert_eq!(moving_average(&r, 2), vec![0.5, 0.0, 0.5, 1.0]);
        assert!(moving_average(&r, 6).is_empty());
        assert_eq!(moving_average(&r, 5), vec![0.6]);
    }

    #[test]
    fn band_is_mean_plus_minus_one_deviation_within_the_series() {
        let (m, lo, hi) = mean_band(&[vec![0.0, 2.0], vec![2.0, 2.0]]);
        assert_eq!(m, vec![1.0, 2.0]);
        assert_eq!(lo, vec![0.0, 2.0]);
        assert_eq!(hi, vec![2.0, 2.0]);
        // Three seeds at 1 and one at 0: mean 0.75, deviation 0.43, the band's top held at 1.
        let skewed: Vec<Vec<f64>> = [1.0, 1.0, 1.0, 0.0].iter().map(|&v| vec![v]).collect();
        let (m, lo, hi) = mean_band(&skewed);
        assert_eq!(m, vec![0.75]);
        assert!((lo[0] - (0.75 - 0.1875_f64.sqrt())).abs() < 1e-12);
        assert_eq!(hi, vec![1.0]);
    }

    #[test]
    fn trailing_mean_averages_what_there_is_then_slides() {
        assert_eq!(trailing_mean(&[10, 20, 30], 2), [10.0, 15.0, 25.0]);
        assert_eq!(trailing_mean(&[], 100), Vec::<f64>::new());
        let ones: Vec<u32> = (0..250).map(|e| if e < 150 { 0 } else { 200 }).collect();
        assert_eq!(trailing_mean(&ones, 100)[249], 200.0);
        assert_eq!(trailing_mean(&ones, 100)[199], 100.0);
    }

    #[test]
    fn csv_has_a_header_and_the_average_from_the_fiftieth_episode() {
        let returns: Vec<f64> = (0..51)
            .map(|i| if i % 2 == 0 { 1.0 } else { 0.0 })
            .collect();
        let csv = returns_csv(&returns);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "episode,return,moving_average_50");
        assert_eq!(lines[1], "0,1,");
        assert_eq!(lines[50], "49,0,0.5");
        assert_eq!(lines[51], "50,1,0.5");
        assert_eq!(lines.len(), 52);
    }
}
