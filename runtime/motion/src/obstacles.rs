//! Which bodies of a world a motion must avoid.

use atamp_geometry::{Body, BodyId, Dimension};

/// The bodies that count as obstacles for a motion.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Obstacles {
    /// Whether movable bodies count; `false` plans "ignoring movable bodies".
    pub movable: bool,
    /// Bodies never counted: the robot's own body, a held item.
    pub ignored: Vec<BodyId>,
    /// Movable bodies counted even when movable bodies are not: the target being approached,
    /// which a route may not pass through though others may be moved out of it.
    pub included: Vec<BodyId>,
}

impl Obstacles {
    /// Every body counts.
    pub fn all() -> Obstacles {
        Obstacles { movable: true, ignored: Vec::new(), included: Vec::new() }
    }

    /// Only fixed bodies count.
    pub fn fixed_only() -> Obstacles {
        Obstacles { movable: false, ignored: Vec::new(), included: Vec::new() }
    }

    /// The same, also ignoring `body`.
    pub fn ignoring(mut self, body: BodyId) -> Obstacles {
        self.ignored.push(body);
        self
    }

    /// The same, also counting `body` though it is movable.
    pub fn including(mut self, body: BodyId) -> Obstacles {
        self.included.push(body);
        self
    }

    /// Whether `body` counts.
    pub fn counts<D: Dimension>(&self, id: BodyId, body: &Body<D>) -> bool {
        (self.movable || !body.is_movable() || self.included.contains(&id)) && !self.ignored.contains(&id)
    }

    /// Whether `body` is a movable body a motion ignoring movable bodies passes through: one
    /// neither ignored nor included.
    pub fn passes_through<D: Dimension>(&self, id: BodyId, body: &Body<D>) -> bool {
        body.is_movable() && !self.ignored.contains(&id) && !self.included.contains(&id)
    }
}
