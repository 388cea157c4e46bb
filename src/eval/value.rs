//! Values of the scene language and POV-Ray's promotion rules.
//!
//! Vectors have 2 to 5 components; a float used where a vector is wanted fills every
//! component; a shorter vector is padded with zeros. Colours are five channels
//! (rgb, filter, transmit); a bare float fills all five, which is POV-Ray's famous
//! `color 0.5` trap (it is semi-transparent).

use std::rc::Rc;
use std::sync::Arc;

use glam::{DAffine3, DVec3};

use crate::scene::graph::{CameraSpec, Colour, Finish, Interior, MapOf, ObjectNode, Pigment, SlopeMap, Texture};
use crate::syntax::ast::MacroDef;

#[derive(Clone, Debug)]
pub enum Value {
    Float(f64),
    Vector(Vector),
    Colour([f64; 5]),
    Str(Arc<str>),
    Object(Rc<ObjectNode>),
    Pigment(Rc<Pigment>),
    Normal(Rc<crate::scene::graph::Normal>),
    /// `material { texture { } interior { } }`.
    Material(Rc<Material>),
    /// A declared `color_map`, `pigment_map`, `normal_map`, `texture_map` or `slope_map`.
    Map(Rc<MapValue>),
    Finish(Rc<Finish>),
    Texture(Rc<Texture>),
    Interior(Rc<Interior>),
    Transform(Rc<DAffine3>),
    Camera(Rc<CameraSpec>),
    /// A declared `sky_sphere`: its pigments, innermost first.
    SkySphere(Rc<Vec<crate::scene::graph::Pigment>>),
    Rainbow(Rc<crate::scene::graph::Rainbow>),
    Macro(Arc<MacroDef>),
    /// More than five numbers in one `< >`: the coefficients of `matrix`, `cubic`,
    /// `quartic` or `poly`, which no arithmetic applies to.
    Coefficients(Rc<[f64]>),
    Array(Rc<super::arrays::Array>),
    Function(Arc<crate::function::Function>),
    Spline(Rc<super::splines::Spline>),
    /// A file opened by `#fopen`: its handle in the evaluator's table of open files.
    File(usize),
    /// Stands in for a value whose computation failed and was already reported, so that
    /// later uses stay silent instead of cascading into more errors.
    Poison,
}

/// A material: a texture (with its layers) and an interior, either of them optional.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Material {
    pub texture: Option<Texture>,
    pub interior: Option<Interior>,
}

/// The entries of a declared map.
#[derive(Clone, Debug, PartialEq)]
pub enum MapValue {
    /// `color_map` (solid pigments) and `pigment_map`.
    Pigments(MapOf<Pigment>),
    Normals(MapOf<crate::scene::graph::Normal>),
    Textures(MapOf<Rc<Texture>>),
    Slopes(SlopeMap),
}

impl MapValue {
    pub fn name(&self) -> &'static str {
        match self {
            MapValue::Pigments(_) => "a colour or pigment map",
            MapValue::Normals(_) => "a normal map",
            MapValue::Textures(_) => "a texture map",
            MapValue::Slopes(_) => "a slope map",
        }
    }

    /// The entries' values, in the order written.
    pub fn values(&self) -> Vec<f64> {
        fn of<T>(m: &[(f64, T)]) -> Vec<f64> {
            m.iter().map(|(v, _)| *v).collect()
        }
        match self {
            MapValue::Pigments(m) => of(m),
            MapValue::Normals(m) => of(m),
            MapValue::Textures(m) => of(m),
            MapValue::Slopes(m) => of(m),
        }
    }
}

/// A vector of 2 to 5 components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vector {
    pub len: u8,
    pub v: [f64; 5],
}

impl Vector {
    pub fn new(components: &[f64]) -> Vector {
        let mut v = [0.0; 5];
        v[..components.len()].copy_from_slice(components);
        Vector { len: components.len() as u8, v }
    }

    pub fn from_vec3(p: DVec3) -> Vector {
        Vector::new(&[p.x, p.y, p.z])
    }

    pub fn components(&self) -> &[f64] {
        &self.v[..self.len as usize]
    }

    pub fn vec3(&self) -> DVec3 {
        DVec3::new(self.v[0], self.v[1], self.v[2])
    }
}

impl Value {
    /// The type as a user would name it, for "expected a float, found a vector".
    pub fn type_name(&self) -> String {
        match self {
            Value::Float(_) => "a float".into(),
            Value::Vector(v) => format!("a {}-component vector", v.len),
            Value::Colour(_) => "a colour".into(),
            Value::Str(_) => "a string".into(),
            Value::Object(o) => match o.kind {
                crate::scene::graph::ObjectKind::Light(_) => "a light source".into(),
                _ => "an object".into(),
            },
            Value::Pigment(_) => "a pigment".into(),
            Value::Normal(_) => "a normal".into(),
            Value::Material(_) => "a material".into(),
            Value::Map(m) => m.name().into(),
            Value::Finish(_) => "a finish".into(),
            Value::Texture(_) => "a texture".into(),
            Value::Interior(_) => "an interior".into(),
            Value::Transform(_) => "a transform".into(),
            Value::Camera(_) => "a camera".into(),
            Value::SkySphere(_) => "a sky_sphere".into(),
            Value::Rainbow(_) => "a rainbow".into(),
            Value::Macro(_) => "a macro".into(),
            Value::Coefficients(c) => format!("a list of {} numbers", c.len()),
            Value::Function(_) => "a function".into(),
            Value::Spline(_) => "a spline".into(),
            Value::Array(a) => {
                format!("an array of {} element{}", a.elems.len(), if a.elems.len() == 1 { "" } else { "s" })
            }
            Value::File(_) => "a file".into(),
            Value::Poison => "an invalid value".into(),
        }
    }

    /// Whether `other` is this very value: equal bit for bit, the same text, or the same
    /// shared object. (Two objects written alike are not the same object.)
    pub fn same_as(&self, other: &Value) -> bool {
        let bits =
            |a: &[f64], b: &[f64]| a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        match (self, other) {
            (Value::Float(a), Value::Float(b)) => a.to_bits() == b.to_bits(),
            (Value::Vector(a), Value::Vector(b)) => bits(a.components(), b.components()),
            (Value::Colour(a), Value::Colour(b)) => bits(a, b),
            (Value::Str(a), Value::Str(b)) => a == b,
            (Value::Object(a), Value::Object(b)) => Rc::ptr_eq(a, b),
            (Value::Pigment(a), Value::Pigment(b)) => Rc::ptr_eq(a, b),
            (Value::Finish(a), Value::Finish(b)) => Rc::ptr_eq(a, b),
            (Value::Texture(a), Value::Texture(b)) => Rc::ptr_eq(a, b),
            (Value::Interior(a), Value::Interior(b)) => Rc::ptr_eq(a, b),
            (Value::Transform(a), Value::Transform(b)) => Rc::ptr_eq(a, b),
            (Value::Camera(a), Value::Camera(b)) => Rc::ptr_eq(a, b),
            (Value::SkySphere(a), Value::SkySphere(b)) => Rc::ptr_eq(a, b),
            (Value::Rainbow(a), Value::Rainbow(b)) => Rc::ptr_eq(a, b),
            (Value::Macro(a), Value::Macro(b)) => Arc::ptr_eq(a, b),
            (Value::File(a), Value::File(b)) => a == b,
            _ => false,
        }
    }

    /// Float, vector or colour: the values arithmetic applies to.
    pub fn is_numeric(&self) -> bool {
        matches!(self, Value::Float(_) | Value::Vector(_) | Value::Colour(_))
    }

    /// `float`, vector or colour as up to five components, with their count (a float
    /// reports 1).
    pub fn components(&self) -> Option<([f64; 5], usize)> {
        match self {
            Value::Float(f) => Some(([*f; 5], 1)),
            Value::Vector(v) => Some((v.v, v.len as usize)),
            Value::Colour(c) => Some((*c, 5)),
            _ => None,
        }
    }

    /// POV-Ray's colour promotion: a float fills all five channels, a vector is padded
    /// with zeros (3 components: rgb; 4: rgbf; 5: rgbft).
    pub fn to_colour(&self) -> Option<Colour> {
        match self {
            Value::Float(f) => Some(Colour::from_array([*f; 5])),
            Value::Vector(v) => Some(Colour::from_array(v.v)),
            Value::Colour(c) => Some(Colour::from_array(*c)),
            _ => None,
        }
    }
}
