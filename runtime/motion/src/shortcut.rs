//! Path shortcutting (Geraerts & Overmars 2007's partial shortcuts, as OMPL's simplifier does):
//! join two random points along the path by a straight edge when it is valid and shorter (and
//! the cut pieces of the edges it leaves are valid as edges of their own), then drop waypoints
//! whose neighbours see each other.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use crate::error::MotionError;
use crate::path::path_length;
use crate::space::{edge_is_valid, Conf, ConfigurationSpace};

/// The point a distance `s` along the path, and the index of the segment it lies on.
fn point_along<S: ConfigurationSpace + ?Sized>(space: &S, path: &[Conf], mut s: f64) -> (usize, Conf) {
    for (i, w) in path.windows(2).enumerate() {
        let length = space.distance(&w[0], &w[1]);
        if s <= length || i + 2 == path.len() {
            let t = if length > 0.0 { (s / length).clamp(0.0, 1.0) } else { 0.0 };
            return (i, space.interpolate(&w[0], &w[1], t));
        }
        s -= length;
    }
    (0, path.first().cloned().unwrap_or_default())
}

/// A shorter valid path with the same ends, after `iterations` shortcut attempts.
pub fn shortcut<S: ConfigurationSpace + ?Sized>(
    space: &S,
    path: &[Conf],
    iterations: usize,
    rng: &mut ChaCha8Rng,
) -> Result<Vec<Conf>, MotionError> {
    let mut path = path.to_vec();
    for _ in 0..iterations {
        if path.len() < 3 {
            break;
        }
        let total = path_length(space, &path);
        let (s1, s2) = (rng.random_range(0.0..=total), rng.random_range(0.0..=total));
        let (s1, s2) = if s1 <= s2 { (s1, s2) } else { (s2, s1) };
        let (i1, a) = point_along(space, &path, s1);
        let (i2, b) = point_along(space, &path, s2);
        if i1 == i2 {
            continue;
        }
        let old: f64 = space.distance(&a, &path[i1 + 1])
            + path_length(space, &path[i1 + 1..=i2])
            + space.distance(&path[i2], &b);
        if space.distance(&a, &b) >= old || !edge_is_valid(space, &a, &b)? {
            continue;
        }
        // The pieces of the two edges the shortcut cuts are edges of their own now: a stepped
        // check samples them at other points than it sampled the whole edges, so check them
        // again (an exact check, as on SE(2), always passes them).
        if !edge_is_valid(space, &path[i1], &a)? || !edge_is_valid(space, &b, &path[i2 + 1])? {
            continue;
        }
        let mut shorter = path[..=i1].to_vec();
        shorter.push(a);
        shorter.push(b);
        shorter.extend_from_slice(&path[i2 + 1..]);
        path = shorter;
    }
    reduce_vertices(space, path)
}

/// Drops each waypoint whose neighbours are joined by a valid edge.
fn reduce_vertices<S: ConfigurationSpace + ?Sized>(
    space: &S,
    mut path: Vec<Conf>,
) -> Result<Vec<Conf>, MotionError> {
    let mut i = 1;
    while i + 1 < path.len() {
        if edge_is_valid(space, &path[i - 1], &path[i + 1])? {
            path.remove(i);
        } else {
            i += 1;
        }
    }
    Ok(path)
}
