//! Time-parameterisation of paths: each straight segment is driven rest to rest on a trapezoidal
//! speed profile (triangular where it is too short to reach full speed), every coordinate moving
//! in step, the coordinate nearest its limit setting the segment's duration.
//!
//! Rest to rest at every waypoint is conservative (a real controller blends through them), but it
//! never exceeds a limit, whatever the angle between two segments, and it gives a plan an
//! execution time that depends on nothing but the path and the limits.

use crate::space::angle_difference;

/// How fast a path's coordinates may move.
#[derive(Clone, Debug, PartialEq)]
pub enum Limits {
    /// Each coordinate alone: a joint's velocity (its URDF `velocity`) and acceleration limits,
    /// and whether it wraps (a continuous joint, taken the shorter way round).
    Joints { velocity: Vec<f64>, acceleration: Vec<f64>, wraps: Vec<bool> },
    /// A mobile base's `(x, y, yaw)`: the speed along the floor and the turn rate, each with its
    /// acceleration; yaw wraps.
    Base { speed: f64, acceleration: f64, turn_rate: f64, turn_acceleration: f64 },
}

/// A point of a timed path: when the path passes it, where, and how fast each coordinate moves.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedPoint {
    /// Seconds from the path's start.
    pub time: f64,
    /// The coordinates; wrapping ones are unwrapped, so that consecutive points never jump by a
    /// full turn (they may leave [-π, π]).
    pub positions: Vec<f64>,
    /// Each coordinate's rate of change (per second).
    pub velocities: Vec<f64>,
}

/// Why a path cannot be timed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TimingError {
    /// A limit is not a positive finite number.
    #[error("limit {which} is {value}, not a positive number")]
    BadLimit { which: String, value: f64 },
    /// A waypoint has a different number of coordinates from the limits.
    #[error("waypoint {index} has {found} coordinates where the limits have {expected}")]
    Dimension { index: usize, found: usize, expected: usize },
}

impl Limits {
    /// How many coordinates the limits cover.
    fn dimension(&self) -> usize {
        match self {
            Limits::Joints { velocity, .. } => velocity.len(),
            Limits::Base { .. } => 3,
        }
    }

    /// Every limit, named, for checking.
    fn all(&self) -> Vec<(String, f64)> {
        match self {
            Limits::Joints { velocity, acceleration, .. } => velocity
                .iter()
                .enumerate()
                .map(|(i, v)| (format!("velocity {i}"), *v))
                .chain(acceleration.iter().enumerate().map(|(i, a)| (format!("acceleration {i}"), *a)))
                .collect(),
            Limits::Base { speed, acceleration, turn_rate, turn_acceleration } => vec![
                ("speed".to_string(), *speed),
                ("acceleration".to_string(), *acceleration),
                ("turn rate".to_string(), *turn_rate),
                ("turn acceleration".to_string(), *turn_acceleration),
            ],
        }
    }

    /// Whether coordinate `i` wraps.
    fn wraps(&self, i: usize) -> bool {
        match self {
            Limits::Joints { wraps, .. } => wraps.get(i).copied().unwrap_or(false),
            Limits::Base { .. } => i == 2,
        }
    }

    /// The fastest rate and acceleration of the path parameter s ∈ [0, 1] along a segment of
    /// coordinate change `delta`, each coordinate within its limits; infinite where nothing moves.
    fn parameter_limits(&self, delta: &[f64]) -> (f64, f64) {
        let ratio = |limit: f64, change: f64| if change > 0.0 { limit / change } else { f64::INFINITY };
        match self {
            Limits::Joints { velocity, acceleration, .. } => {
                delta.iter().enumerate().fold((f64::INFINITY, f64::INFINITY), |(rate, accel), (i, d)| {
                    (rate.min(ratio(velocity[i], d.abs())), accel.min(ratio(acceleration[i], d.abs())))
                })
            }
            Limits::Base { speed, acceleration, turn_rate, turn_acceleration } => {
                let (distance, turn) = (delta[0].hypot(delta[1]), delta[2].abs());
                (
                    ratio(*speed, distance).min(ratio(*turn_rate, turn)),
                    ratio(*acceleration, distance).min(ratio(*turn_acceleration, turn)),
                )
            }
        }
    }
}

/// The path timed under `limits`: its waypoints, and within each segment the points where the
/// profile stops accelerating and starts decelerating, with their velocities. A path of one
/// waypoint is one point at time 0; an empty path has no points.
pub fn time_path(path: &[Vec<f64>], limits: &Limits) -> Result<Vec<TimedPoint>, TimingError> {
    for (which, value) in limits.all() {
        if !(value.is_finite() && value > 0.0) {
            return Err(TimingError::BadLimit { which, value });
        }
    }
    let expected = limits.dimension();
    for (index, waypoint) in path.iter().enumerate() {
        if waypoint.len() != expected {
            return Err(TimingError::Dimension { index, found: waypoint.len(), expected });
        }
    }
    let Some(first) = path.first() else { return Ok(Vec::new()) };
    let still = vec![0.0; expected];
    let mut points = vec![TimedPoint { time: 0.0, positions: first.clone(), velocities: still.clone() }];
    let mut at = first.clone();
    for next in &path[1..] {
        let delta: Vec<f64> = (0..expected)
            .map(|i| if limits.wraps(i) { angle_difference(at[i], next[i]) } else { next[i] - at[i] })
            .collect();
        let (rate, accel) = limits.parameter_limits(&delta);
        let start = points.last().map_or(0.0, |p| p.time);
        let along = |s: f64| -> Vec<f64> { at.iter().zip(&delta).map(|(a, d)| a + s * d).collect() };
        let moving = |speed: f64| -> Vec<f64> { delta.iter().map(|d| d * speed).collect() };
        if rate.is_finite() {
            // Accelerating to the top speed takes rate / accel and covers rate² / (2 accel) of
            // the segment; a segment too short for both ramps peaks halfway.
            let ramp = rate / accel;
            let ramp_share = rate * ramp / 2.0;
            let (peak, ramp_time, cruise_time, reached) = if 2.0 * ramp_share <= 1.0 {
                (rate, ramp, (1.0 - 2.0 * ramp_share) / rate, ramp_share)
            } else {
                let ramp_time = (1.0 / accel).sqrt();
                (accel * ramp_time, ramp_time, 0.0, 0.5)
            };
            points.push(TimedPoint {
                time: start + ramp_time,
                positions: along(reached),
                velocities: moving(peak),
            });
            if cruise_time > 0.0 {
                points.push(TimedPoint {
                    time: start + ramp_time + cruise_time,
                    positions: along(1.0 - reached),
                    velocities: moving(peak),
                });
            }
            let end = start + 2.0 * ramp_time + cruise_time;
            at = along(1.0);
            points.push(TimedPoint { time: end, positions: at.clone(), velocities: still.clone() });
        }
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn joints(velocity: f64, acceleration: f64, n: usize) -> Limits {
        Limits::Joints {
            velocity: vec![velocity; n],
            acceleration: vec![acceleration; n],
            wraps: vec![false; n],
        }
    }

    #[test]
    fn a_long_move_cruises_at_the_limit_between_two_ramps() {
        // 2 rad at 1 rad/s, 2 rad/s²: 0.5 s up (0.25 rad), 1.5 s cruising, 0.5 s down.
        let points = time_path(&[vec![0.0], vec![2.0]], &joints(1.0, 2.0, 1)).unwrap();
        let times: Vec<f64> = points.iter().map(|p| p.time).collect();
        assert_eq!(times, [0.0, 0.5, 2.0, 2.5]);
        assert_eq!(points[1].positions, [0.25]);
        assert_eq!(points[2].positions, [1.75]);
        assert_eq!(points[1].velocities, [1.0]);
        assert_eq!(points[3].velocities, [0.0]);
    }

    #[test]
    fn a_short_move_peaks_halfway_below_the_limit() {
        // 0.5 rad at 2 m/s² peaks at 0.5 s, at 1 rad/s: under the 10 rad/s limit.
        let points = time_path(&[vec![0.0], vec![0.5]], &joints(10.0, 2.0, 1)).unwrap();
        assert_eq!(points.len(), 3);
        assert!((points[1].time - 0.5).abs() < 1e-12 && (points[2].time - 1.0).abs() < 1e-12);
        assert!((points[1].velocities[0] - 1.0).abs() < 1e-12);
        assert!((points[1].positions[0] - 0.25).abs() < 1e-12);
    }

    #[test]
    fn the_slowest_joint_sets_the_pace_and_every_joint_stays_within_its_limits() {
        let limits =
            Limits::Joints { velocity: vec![1.0, 0.1], acceleration: vec![1.0, 1.0], wraps: vec![false; 2] };
        let points = time_path(&[vec![0.0, 0.0], vec![1.0, 1.0], vec![1.0, 0.5]], &limits).unwrap();
        for point in &points {
            assert!(point.velocities[0].abs() <= 1.0 + 1e-12 && point.velocities[1].abs() <= 0.1 + 1e-12);
        }
        // The second joint's 1 m at 0.1 m/s takes over 10 s; the first moves with it in step.
        let first_segment_end = points.iter().find(|p| p.positions == [1.0, 1.0]).unwrap();
        assert!(first_segment_end.time > 10.0, "{}", first_segment_end.time);
        assert_eq!(points.last().unwrap().positions, [1.0, 0.5]);
        assert!(points.windows(2).all(|w| w[0].time < w[1].time));
    }

    #[test]
    fn a_continuous_joint_turns_the_short_way_and_is_unwrapped() {
        let limits = Limits::Joints { velocity: vec![1.0], acceleration: vec![1.0], wraps: vec![true] };
        let points = time_path(&[vec![3.0], vec![-3.0]], &limits).unwrap();
        let end = points.last().unwrap();
        // From 3 to -3 the short way is +0.28 rad through π: the end is written as 3.28.
        assert!((end.positions[0] - (2.0 * std::f64::consts::PI - 3.0)).abs() < 1e-9, "{:?}", end.positions);
        assert!(points.iter().all(|p| p.velocities[0] >= 0.0));
    }

    #[test]
    fn a_base_drives_at_its_speed_and_turns_at_its_rate() {
        let limits = Limits::Base { speed: 0.5, acceleration: 0.5, turn_rate: 1.0, turn_acceleration: 1.0 };
        // 2 m straight: 1 s ramps each way (0.25 m each), 3 s cruising the 1.5 m between.
        let points = time_path(&[vec![0.0, 0.0, 0.0], vec![2.0, 0.0, 0.0]], &limits).unwrap();
        assert!((points.last().unwrap().time - 5.0).abs() < 1e-12);
        // A turn on the spot of π/2 at 1 rad/s, 1 rad/s²: the ramps take 1 s and 0.5 rad each,
        // so it lasts π/2 + 1 s; a turn of 0.5 rad never reaches full rate: 2 √0.5 s.
        let quarter = std::f64::consts::FRAC_PI_2;
        let points = time_path(&[vec![0.0, 0.0, 0.0], vec![0.0, 0.0, quarter]], &limits).unwrap();
        assert!((points.last().unwrap().time - (quarter + 1.0)).abs() < 1e-12);
        let points = time_path(&[vec![0.0, 0.0, 0.0], vec![0.0, 0.0, 0.5]], &limits).unwrap();
        assert!((points.last().unwrap().time - 2.0 * 0.5f64.sqrt()).abs() < 1e-12);
        // A repeated waypoint takes no time.
        let points = time_path(&[vec![1.0, 1.0, 0.0], vec![1.0, 1.0, 0.0]], &limits).unwrap();
        assert_eq!(points.len(), 1);
    }

    #[test]
    fn bad_limits_and_mismatched_waypoints_are_errors() {
        assert!(matches!(time_path(&[vec![0.0]], &joints(0.0, 1.0, 1)), Err(TimingError::BadLimit { .. })));
        assert!(matches!(
            time_path(&[vec![0.0], vec![0.0, 1.0]], &joints(1.0, 1.0, 1)),
            Err(TimingError::Dimension { index: 1, found: 2, expected: 1 })
        ));
        assert_eq!(time_path(&[], &joints(1.0, 1.0, 1)), Ok(Vec::new()));
    }
}
