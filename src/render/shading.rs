//! POV-Ray 3.7's lighting equation for one surface point (POV_REFERENCE §3).
//!
//! With pigment colour C, filter f and transmit t, opacity `a = 1 - f - t`:
//!
//! ```text
//! colour = a*C*ambient*ambient_light + a*C*emission
//!        + for each light L with colour Lc (faded, filtered by shadows):
//!            a * diffuse * (N.L)^brilliance * C * Lc            only if N.L > 0
//!          + phong * (R.L)^phong_size * Hc                     R: mirrored view ray
//!          + specular * (N.H)^(1/roughness) * Hc               H: half vector
//! ```
//!
//! Highlights take the light's colour `Hc` (tinted towards C by `metallic`) and are
//! not reduced by opacity; `shadowless` lights give diffuse light only. Reflection and
//! transmission are added by the tracer.

use glam::DVec3;

use super::lights::{self, Incidence, power};
use super::pigment::Sample;
use crate::pattern::turbulence::Turbulence;
use crate::scene::flat::{Finish, GlobalSettings, Reflection};
use crate::scene::flat::{Light, LightGroup, lights_group};

/// A surface point ready to be lit: `dir` is the unit incoming ray direction and
/// `normal` the unit normal turned to face it.
pub struct Surface<'a> {
    pub point: DVec3,
    pub dir: DVec3,
    pub normal: DVec3,
    pub pigment: Sample,
    pub finish: &'a Finish,
    /// The object's `double_illuminate`: a light behind the surface lights it as one in
    /// front would, by the cosine's size, highlights included (POV-Ray's rule).
    pub double_illuminate: bool,
}

/// The scene's lights, and the `light_group` of the surface being lit, which decides
/// which of them light it.
pub struct Lights<'a> {
    pub all: &'a [Light],
    pub groups: &'a [LightGroup],
    /// [`crate::scene::flat::NONE`] for a surface in no group.
    pub group: u32,
}

/// Ambient, emission, and the diffuse and highlight terms of every light that lights
/// the surface.
/// `visible(i, incidence)` returns the fraction of light `i` that reaches the point
/// (its shadow, sampled over the light's area when `incidence.area` says so).
pub fn local_light(
    s: &Surface<'_>,
    settings: &GlobalSettings,
    lights: &Lights<'_>,
    mut visible: impl FnMut(usize, &Incidence) -> DVec3,
) -> DVec3 {
    let f = s.finish;
    let c = s.pigment.rgb;
    let opacity = 1.0 - s.pigment.filter - s.pigment.transmit;
    let mut colour = opacity * c * (f.ambient * settings.ambient_light) + opacity * c * f.emission;
    let grouped = !lights.groups.is_empty();
    for (i, light) in lights.all.iter().enumerate() {
        if grouped && !lights_group(light, lights.group, lights.groups) {
            continue;
        }
        match light.area {
            Some(area) if area.illumination => {
                let Some((l, dist)) = lights::direction(light, light.location, s.point) else { continue };
                let centre = Incidence { l, dist, colour: light.colour, area: true };
                // As in POV-Ray: every grid point shades as a point light of its share
                // of the colour, all of them dimmed by the shadow sampled as usual.
                let share = 1.0 / f64::from(area.size1 * area.size2);
                let mut shadow = None;
                for v in 0..area.size2 {
                    for u in 0..area.size1 {
                        let from = lights::area_point(light, &area, s.point, u, v, lights::jitter(s.point, i, u, v));
                        if let Some(mut inc) = lights::incidence_from(light, from, s.point) {
                            inc.colour *= share;
                            colour +=
                                lit_by(s, settings, light, &inc, || *shadow.get_or_insert_with(|| visible(i, &centre)));
                        }
                    }
                }
            }
            _ => {
                if let Some(inc) = lights::incidence(light, s.point) {
                    colour += lit_by(s, settings, light, &inc, || visible(i, &inc));
                }
            }
        }
    }
    colour
}

/// The diffuse and highlight terms of one light arriving as `inc`, `shadow()` giving
/// how much of it gets through.
fn lit_by(
    s: &Surface<'_>,
    settings: &GlobalSettings,
    light: &Light,
    inc: &Incidence,
    shadow: impl FnOnce() -> DVec3,
) -> DVec3 {
    let (f, c, l) = (s.finish, s.pigment.rgb, inc.l);
    let opacity = 1.0 - s.pigment.filter - s.pigment.transmit;
    let n_dot_l = s.normal.dot(l);
    // The side facing away from a light gets none of it (unless the finish has a
    // backside diffuse value), not even highlights.
    let back = n_dot_l < 1e-10 && !s.double_illuminate;
    if back && f.diffuse_back == 0.0 {
        return DVec3::ZERO;
    }
    let mut lc = inc.colour;
    if !light.shadowless {
        lc *= shadow();
    }
    if lc == DVec3::ZERO {
        return DVec3::ZERO;
    }
    let (k, cos) = if back { (f.diffuse_back, -n_dot_l) } else { (f.diffuse, n_dot_l.abs()) };
    let shaded = if f.brilliance == 1.0 { cos } else { power(cos, f.brilliance) };
    let film = if f.irid.amount != 0.0 { iridescence(s, settings, cos) } else { DVec3::ONE };
    let mut colour = opacity * k * shaded * c * lc * film;
    if light.shadowless || back {
        return colour;
    }
    let hc = metallic_tint(lc, c, f.metallic, n_dot_l) * film;
    if f.phong > 0.0 {
        let r = s.dir - 2.0 * s.dir.dot(s.normal) * s.normal;
        let r_dot_l = r.dot(l);
        if r_dot_l > 0.0 {
            colour += f.phong * power(r_dot_l, f.phong_size) * hc;
        }
    }
    if f.specular > 0.0 {
        let h = (l - s.dir).normalize();
        let n_dot_h = s.normal.dot(h);
        if n_dot_h > 0.0 {
            colour += f.specular * power(n_dot_h, 1.0 / f.roughness) * hc;
        }
    }
    colour
}

/// The thin-film factor on a light's diffuse term (see [`crate::scene::graph::Irid`]),
/// per channel; `cos_light` is the cosine between the normal and the light.
fn iridescence(s: &Surface<'_>, settings: &GlobalSettings, cos_light: f64) -> DVec3 {
    let irid = &s.finish.irid;
    let cos_eye = -s.dir.dot(s.normal);
    let thickness = if irid.turbulence == 0.0 {
        irid.thickness
    } else {
        // As in POV-Ray, the film thickens by `turbulence` times the scalar turbulence
        // (default octaves, omega and lambda) at the point.
        irid.thickness + irid.turbulence * Turbulence::default().scalar(s.point, settings.noise_generator)
    };
    interference(irid.amount, thickness, cos_light + cos_eye, settings.irid_wavelength)
}

/// `1 + amount * cos(2 pi * thickness * cos_sum / w)` for each wavelength `w`.
fn interference(amount: f64, thickness: f64, cos_sum: f64, wavelength: DVec3) -> DVec3 {
    let phase = std::f64::consts::TAU * thickness * cos_sum;
    let wave = |w: f64| 1.0 + amount * (phase / w).cos();
    DVec3::new(wave(wavelength.x), wave(wavelength.y), wave(wavelength.z))
}

/// The approximate metal Fresnel term POV-Ray uses to tint highlights and reflections:
/// at normal incidence a metallic surface tints fully by its pigment.
fn metallic_fresnel(cos: f64) -> f64 {
    let x = cos.clamp(-1.0, 1.0).acos() / std::f64::consts::FRAC_PI_2;
    (0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903).clamp(0.0, 1.0)
}

/// `colour` tinted towards the pigment `c` by `metallic`, most strongly at normal
/// incidence (`cos` 1); used for both highlights and reflections.
fn metallic_tint(colour: DVec3, c: DVec3, metallic: f64, cos: f64) -> DVec3 {
    if metallic == 0.0 {
        return colour;
    }
    let f = metallic_fresnel(cos);
    colour * (DVec3::ONE + metallic * (1.0 - f) * (c - DVec3::ONE))
}

/// How strongly the surface mirrors, per channel. `cos_i` is the cosine between the
/// view ray and the normal, `n` the relative index of refraction (inside / outside).
pub fn reflectivity(r: &Reflection, cos_i: f64, n: f64, pigment: DVec3) -> DVec3 {
    let frac = if r.fresnel {
        fresnel(cos_i, n)
    } else if r.min == r.max {
        0.0
    } else {
        (1.0 - cos_i).max(0.0).powf(r.falloff)
    };
    let refl = frac * r.max + (1.0 - frac) * r.min;
    metallic_tint(refl, pigment, r.metallic, cos_i)
}

/// Fresnel reflectance of unpolarised light for relative index `n`; 1 under total
/// internal reflection.
pub fn fresnel(c: f64, n: f64) -> f64 {
    let g2 = n * n + c * c - 1.0;
    if g2 <= 0.0 {
        return 1.0;
    }
    let g = g2.sqrt();
    let a = (g - c) / (g + c);
    let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    0.5 * a * a * (1.0 + b * b)
}

/// Snell refraction of the unit direction `d` at the normal `n` facing it, with
/// `eta = n_from / n_to`; `None` under total internal reflection.
pub fn refract(d: DVec3, n: DVec3, cos_i: f64, eta: f64) -> Option<DVec3> {
    let k = 1.0 + eta * eta * (cos_i * cos_i - 1.0);
    if k < 0.0 {
        return None;
    }
    Some((eta * d + (eta * cos_i - k.sqrt()) * n).normalize())
}
