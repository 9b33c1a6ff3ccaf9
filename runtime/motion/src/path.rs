//! Paths through a configuration space: their length (the motion's cost) and their dense
//! discretisation, for re-checking and for the obstruction query.

use crate::space::{Conf, ConfigurationSpace};

/// A path: configurations joined by the space's straight interpolation.
pub type Path = Vec<Conf>;

/// The path's length in the space's metric.
pub fn path_length<S: ConfigurationSpace + ?Sized>(space: &S, path: &[Conf]) -> f64 {
    path.windows(2).map(|w| space.distance(&w[0], &w[1])).sum()
}

/// Every configuration the planner checks along the path: the waypoints and the edge steps
/// between them, so that no point of the robot moves more than the space's resolution between
/// two consecutive ones.
pub fn discretise<S: ConfigurationSpace + ?Sized>(space: &S, path: &[Conf]) -> Vec<Conf> {
    let mut dense: Vec<Conf> = path.first().cloned().into_iter().collect();
    for w in path.windows(2) {
        let steps = space.edge_steps(&w[0], &w[1]).max(1);
        for k in 1..=steps {
            dense.push(space.interpolate(&w[0], &w[1], k as f64 / steps as f64));
        }
    }
    dense
}
