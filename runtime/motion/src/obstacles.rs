//! Which bodies of a world a motion must avoid.

use atamp_geometry::{Body, BodyId, Dimension};

/// The bodies that count as obstacles for a motion.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Obstacles {
    /// Whether movable bodies count; `false` plans "ignoring movable bodies".
    pub movable: bool,
    /// Bodies never counted: the robot's own body, a held item, the target being approached.
    pub ignored: Vec<BodyId>,
}

impl Obstacles {
    /// Every body counts.
    pub fn all() -> Obstacles {
        Obstacles { movable: true, ignored: Vec::new() }
    }

    /// Only fixed bodies count.
    pub fn fixed_only() -> Obstacles {
        Obstacles { movable: false, ignored: Vec::new() }
    }

    /// The same, also ignoring `body`.
    pub fn ignoring(mut self, body: BodyId) -> Obstacles {
        self.ignored.push(body);
        self
    }

    /// Whether `body` counts.
    pub fn counts<D: Dimension>(&self, id: BodyId, body: &Body<D>) -> bool {
        (self.movable || !body.is_movable()) && !self.ignored.contains(&id)
    }
}
