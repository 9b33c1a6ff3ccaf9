//! `(pose3 X Y Z ROLL PITCH YAW)` in an expression is a 3-D pose the interpreter builds itself
//! (no builtin of that name answers it), and its coordinates read back as written.

mod support;

use support::{fixed_start, model, Result, NAMO, OPEN};

use atamp_compiler::ir::Expression;
use atamp_stdlib::Value;
use atamp_tamp::interpret::{coordinates, Interpreter};
use rand::SeedableRng;

#[test]
fn a_pose3_is_built_and_read_back_as_written() -> Result {
    let model = model(NAMO, OPEN)?;
    let situation = fixed_start(&model)?;
    let written = [0.4, 0.9, 1.05, 0.0, 0.0, 2.5];
    let call = Expression::Call("pose3".into(), written.iter().map(|&x| Expression::Number(x)).collect());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let value = Interpreter::new(&model).evaluate(&call, &[], &situation, &mut rng, None)?;
    assert!(matches!(value, Value::Pose3(_)), "{value:?}");
    let read = coordinates(&value).ok_or("a pose3 has coordinates")?;
    assert!(read.iter().zip(written).all(|(a, b)| (a - b).abs() < 1e-12), "{read:?}");
    Ok(())
}
