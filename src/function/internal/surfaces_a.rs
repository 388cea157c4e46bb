//! Internal functions 0 to 37 of `functions.inc` (those not in the parent module).

/// How many arguments internal function `id` takes (x, y, z included), or `None` if
/// rayscene does not have it.
pub(super) fn arity(id: u16) -> Option<usize> {
    let _ = id;
    None
}

/// Evaluates internal function `id`; `a` has `arity(id)` values.
pub(super) fn call(id: u16, a: &[f64]) -> f64 {
    let _ = (id, a);
    0.0
}
