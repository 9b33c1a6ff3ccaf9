//! Value parsers for arguments whose type admits values that mean nothing: a count of 0, a time
//! limit that is not a positive number of seconds, a drawing in a format atamp does not write.
//! Each refuses them as a usage error (clap's exit 2) instead of a silent fallback later.

use std::fmt;
use std::path::PathBuf;
use std::time::Duration;

/// A count of at least 1 (`--candidates`, `--sequence`, `--skeletons`, `--samples-per-step`,
/// `--route-variants`).
pub fn count(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(0) => Err("must be at least 1".to_string()),
        Ok(count) => Ok(count),
        Err(_) => Err(format!("`{text}` is not a whole number of at least 1")),
    }
}

/// The longest time limit kept as a limit, in seconds (about 31 years); longer ones, and `inf`,
/// mean none.
pub const MAX_TIME_LIMIT_SECONDS: f64 = 1e9;

/// A time limit in seconds, or none (`inf`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeLimit {
    /// The seconds as given; `None` for no limit.
    seconds: Option<f64>,
}

impl TimeLimit {
    /// A limit of `seconds`, which must be positive and finite.
    pub fn seconds(seconds: f64) -> TimeLimit {
        TimeLimit { seconds: Some(seconds) }
    }

    /// The limit as a duration; no limit is [`MAX_TIME_LIMIT_SECONDS`], which no run reaches and
    /// which an `Instant` can always be advanced by.
    pub fn duration(self) -> Duration {
        Duration::from_secs_f64(self.seconds.unwrap_or(MAX_TIME_LIMIT_SECONDS))
    }
}

impl fmt::Display for TimeLimit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.seconds {
            Some(seconds) => write!(f, "{seconds}"),
            None => write!(f, "inf"),
        }
    }
}

/// `--time-limit SECONDS`: a positive number of seconds; `inf` (or more than
/// [`MAX_TIME_LIMIT_SECONDS`]) for none.
pub fn time_limit(text: &str) -> Result<TimeLimit, String> {
    let seconds: f64 =
        text.trim().parse().map_err(|_| format!("`{text}` is not a number of seconds (or `inf`)"))?;
    if seconds.is_nan() {
        return Err("give a positive number of seconds, or `inf` for no limit".to_string());
    }
    if seconds < 0.0 {
        return Err(
            "a time limit cannot be negative: give a positive number of seconds, or `inf`".to_string()
        );
    }
    if seconds == 0.0 {
        return Err(
            "a limit of 0 s ends every run at once: give a positive number of seconds, or `inf`".to_string()
        );
    }
    if seconds > MAX_TIME_LIMIT_SECONDS {
        return Ok(TimeLimit { seconds: None });
    }
    Ok(TimeLimit::seconds(seconds))
}

/// `--trajectory FILE.json`: a path ending in `.json`.
pub fn json_path(text: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(text);
    match path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).as_deref() {
        Some("json") => Ok(path),
        _ => Err("trajectories are written as JSON: give a path ending in `.json`, such as `plan.json`"
            .to_string()),
    }
}

/// `--render FILE.svg` of `atamp prepare`: a path ending in `.svg`, the scene drawn from above
/// before and after (a preparation has no motions for the 3-D viewer to play).
pub fn svg_path(text: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(text);
    match extension(&path).as_deref() {
        Some("svg") => Ok(path),
        Some("html") => Err("a preparation is drawn from above, not played: give a path ending in `.svg`, \
             such as `prepared.svg` (`atamp run --render FILE.html` plays plans in 3-D)"
            .to_string()),
        Some(other) => Err(format!(
            "atamp prepare draws only SVG, not `.{other}`: give a path ending in `.svg`, such as `prepared.svg`"
        )),
        None => Err("give a path ending in `.svg`, such as `prepared.svg`".to_string()),
    }
}

/// What `atamp run --render` writes: a top view, or the 3-D viewer's page.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Render {
    /// `FILE.svg`: the scene from above before and after, and the robot's path.
    TopView(PathBuf),
    /// `FILE.html`: one self-contained page that plays the plans in 3-D.
    Viewer(PathBuf),
}

/// `--render FILE.svg|FILE.html` of `atamp run`, told apart by the extension.
pub fn render_path(text: &str) -> Result<Render, String> {
    let path = PathBuf::from(text);
    match extension(&path).as_deref() {
        Some("svg") => Ok(Render::TopView(path)),
        Some("html") => Ok(Render::Viewer(path)),
        Some(other) => Err(format!(
            "atamp draws SVG (from above) or an HTML page (in 3-D), not `.{other}`: give a path ending in \
             `.svg` or `.html`, such as `plan.html`"
        )),
        None => Err("give a path ending in `.svg` or `.html`, such as `plan.html`".to_string()),
    }
}

fn extension(path: &std::path::Path) -> Option<String> {
    path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_start_at_one() {
        assert_eq!(count("3"), Ok(3));
        assert!(count("0").is_err());
        assert!(count("-1").is_err());
        assert!(count("x").is_err());
    }

    #[test]
    fn time_limits_are_positive_and_inf_means_none() {
        assert_eq!(time_limit("2.5").map(TimeLimit::duration), Ok(Duration::from_millis(2500)));
        for none in ["inf", "infinity", "1e20", "1e300"] {
            let limit = time_limit(none).unwrap();
            assert_eq!(limit.to_string(), "inf", "{none}");
            assert_eq!(limit.duration(), Duration::from_secs(1_000_000_000));
        }
        for bad in ["0", "-1", "-0", "NaN", "-inf", "ten", ""] {
            assert!(time_limit(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn only_svg_is_drawn() {
        assert!(svg_path("out/plan.svg").is_ok());
        assert!(svg_path("plan.SVG").is_ok());
        for bad in ["plan.png", "plan.html", "plan", "svg"] {
            assert!(svg_path(bad).is_err(), "{bad}");
        }
    }
}
