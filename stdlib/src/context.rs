//! What a builtin call sees, in a module of its own so that the registry and the builtins both
//! import it and neither imports the other.

use rand_chacha::ChaCha8Rng;

use crate::scene::Scene;
use crate::value::Motion;

/// What a builtin call sees: the scene, the call's random stream, and the motion the action
/// being refined has planned (for `std/path-length`).
pub struct Context<'a> {
    /// The scene.
    pub scene: &'a Scene,
    /// Every random choice of the call.
    pub rng: &'a mut ChaCha8Rng,
    /// The action's planned motion, if any.
    pub motion: Option<&'a Motion>,
}
