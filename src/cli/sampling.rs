//! The seed and the candidate count that `run` and `datagen` share (`--seed N`, `--candidates
//! N`), flattened into each command's arguments. `datagen` labels with more candidates by
//! default, and says so by overriding the default where it flattens them.

/// How a command samples plans.
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct SamplingArguments {
    /// Seed of every random choice: samplers, the motion planner and task draws (for `datagen`,
    /// state i's scene and planner seeds derive from it and i).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Sample this many candidate plans per task and keep the cheapest (at least 1).
    #[arg(long, default_value_t = 1, value_parser = super::values::count)]
    pub candidates: usize,
}
