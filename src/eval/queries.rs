//! The scene language's questions about an object: `trace`, `inside`, `min_extent`
//! and `max_extent`, answered on the object flattened on its own.

use std::rc::Rc;

use glam::DVec3;

use super::builtins::vec3;
use super::value::Value;
use super::{EvalResult, Evaluator, error};
use crate::diag::Span;
use crate::scene::graph::ObjectNode;
use crate::scene::probe::Probe;
use crate::syntax::ast::{Expr, ExprKind};
use crate::syntax::keywords::Builtin;

impl Evaluator<'_> {
    /// `trace(Object, A, B [, Normal])`, `inside(Object, P)`, `min_extent(Object)` and
    /// `max_extent(Object)`: questions about an object, answered on the object
    /// flattened on its own.
    pub(crate) fn object_query(&mut self, f: Builtin, args: &[Expr], span: Span) -> EvalResult<Value> {
        use Builtin as B;
        let (min, max) = match f {
            B::Trace => (3, 4),
            B::Inside => (2, 2),
            _ => (1, 1),
        };
        if args.len() < min || args.len() > max {
            let expected = if min == max { format!("{min}") } else { format!("{min} or {max}") };
            return error(
                format!(
                    "`{}` takes {expected} argument{}, found {}",
                    f.text(),
                    if max == 1 { "" } else { "s" },
                    args.len()
                ),
                span,
                "wrong number of arguments",
            );
        }
        let node = match self.eval(&args[0])? {
            Value::Object(o) => o,
            other => {
                return error(
                    format!("`{}` takes an object first, found {}", f.text(), other.type_name()),
                    args[0].span,
                    "not an object",
                )
                .map_err(|e| e.with_help("declare the object first: `#declare Ground = plane { y, 0 }`"));
            }
        };
        let probe = self.probe(&node)?;
        match f {
            B::Trace => {
                let origin = self.eval_vec3(&args[1], "the ray's origin")?;
                let dir = self.eval_vec3(&args[2], "the ray's direction")?;
                if dir.length_squared() == 0.0 {
                    return error("`trace` needs a direction that is not zero", args[2].span, "a zero direction");
                }
                let (point, normal) = probe.trace(origin, dir).unwrap_or((DVec3::ZERO, DVec3::ZERO));
                if let Some(n) = args.get(3) {
                    let ExprKind::Ident(sym) = n.kind else {
                        return error(
                            "`trace`'s fourth argument names the variable to set to the normal",
                            n.span,
                            "not a name",
                        );
                    };
                    let value = vec3(normal);
                    match self.scopes.find(sym) {
                        Some(loc) => self.scopes.set_at(loc, sym, value),
                        None => self.scopes.declare(sym, value),
                    }
                }
                Ok(vec3(point))
            }
            B::Inside => {
                let p = self.eval_vec3(&args[1], "a point")?;
                Ok(Value::Float(if probe.inside(p) { 1.0 } else { 0.0 }))
            }
            B::MinExtent => Ok(vec3(probe.extent().0)),
            _ => Ok(vec3(probe.extent().1)),
        }
    }
}

impl Evaluator<'_> {
    /// `node` flattened on its own, once per object however often it is asked about
    /// (`trace` in a loop placing things on a terrain).
    fn probe(&mut self, node: &Rc<ObjectNode>) -> EvalResult<Rc<Probe>> {
        let key = Rc::as_ptr(node) as usize;
        if let Some((_, probe)) = self.probes.get(&key) {
            return Ok(probe.clone());
        }
        let probe = Rc::new(Probe::new(node, &self.memory)?);
        self.probes.insert(key, (node.clone(), probe.clone()));
        Ok(probe)
    }
}
