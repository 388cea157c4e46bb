//! The built-in functions that `functions.inc` names as `internal(N)`, written from
//! POV-Ray's documented definitions. Each takes x, y, z and then its own parameters;
//! the surface is where the value is 0, the inside where it is negative.

mod surfaces_a;
mod surfaces_b;

use crate::pattern::noise::{NoiseGenerator, noise};

/// How many arguments internal function `id` takes (x, y, z included), or `None` if
/// rayscene does not have it.
pub fn arity(id: u16) -> Option<usize> {
    Some(match id {
        // f_ph, f_r, f_th: the point's latitude angle, distance and longitude angle.
        47 | 57 | 69 => 3,
        // f_noise3d: solid noise with the default generator.
        76 => 3,
        // f_noise_generator: solid noise with the generator given.
        78 => 4,
        // f_rounded_box: radius of curvature, then the box's half sizes.
        60 => 7,
        // f_sphere: radius.
        61 => 4,
        // f_torus: major and minor radius.
        70 => 5,
        0..=37 => return surfaces_a::arity(id),
        38..=75 => return surfaces_b::arity(id),
        _ => return None,
    })
}

/// The name `functions.inc` gives internal function `id`, for messages.
pub fn name(id: u16) -> Option<&'static str> {
    Some(match id {
        0 => "f_algbr_cyl1",
        1 => "f_algbr_cyl2",
        2 => "f_algbr_cyl3",
        3 => "f_algbr_cyl4",
        4 => "f_bicorn",
        5 => "f_bifolia",
        6 => "f_blob",
        7 => "f_blob2",
        8 => "f_boy_surface",
        9 => "f_comma",
        10 => "f_cross_ellipsoids",
        11 => "f_crossed_trough",
        12 => "f_cubic_saddle",
        13 => "f_cushion",
        14 => "f_devils_curve",
        15 => "f_devils_curve_2d",
        16 => "f_dupin_cyclid",
        17 => "f_ellipsoid",
        18 => "f_enneper",
        19 => "f_flange_cover",
        20 => "f_folium_surface",
        21 => "f_folium_surface_2d",
        22 => "f_glob",
        23 => "f_heart",
        24 => "f_helical_torus",
        25 => "f_helix1",
        26 => "f_helix2",
        27 => "f_hex_x",
        28 => "f_hex_y",
        29 => "f_hetero_mf",
        30 => "f_hunt_surface",
        31 => "f_hyperbolic_torus",
        32 => "f_isect_ellipsoids",
        33 => "f_kampyle_of_eudoxus",
        34 => "f_kampyle_of_eudoxus_2d",
        35 => "f_klein_bottle",
        36 => "f_kummer_surface_v1",
        37 => "f_kummer_surface_v2",
        38 => "f_lemniscate_of_gerono",
        39 => "f_lemniscate_of_gerono_2d",
        40 => "f_mesh1",
        41 => "f_mitre",
        42 => "f_nodal_cubic",
        43 => "f_odd",
        44 => "f_ovals_of_cassini",
        45 => "f_paraboloid",
        46 => "f_parabolic_torus",
        47 => "f_ph",
        48 => "f_pillow",
        49 => "f_piriform",
        50 => "f_piriform_2d",
        51 => "f_poly4",
        52 => "f_polytubes",
        53 => "f_quantum",
        54 => "f_quartic_paraboloid",
        55 => "f_quartic_saddle",
        56 => "f_quartic_cylinder",
        57 => "f_r",
        58 => "f_ridge",
        59 => "f_ridged_mf",
        60 => "f_rounded_box",
        61 => "f_sphere",
        62 => "f_spikes",
        63 => "f_spikes_2d",
        64 => "f_spiral",
        65 => "f_steiners_roman",
        66 => "f_strophoid",
        67 => "f_strophoid_2d",
        68 => "f_superellipsoid",
        69 => "f_th",
        70 => "f_torus",
        71 => "f_torus2",
        72 => "f_torus_gumdrop",
        73 => "f_umbrella",
        74 => "f_witch_of_agnesi",
        75 => "f_witch_of_agnesi_2d",
        76 => "f_noise3d",
        78 => "f_noise_generator",
        _ => return None,
    })
}

/// The internal functions rayscene has, for help lines.
pub const AVAILABLE: &str = "every function `functions.inc` names: `internal(0)` to `internal(76)` and `internal(78)`";

/// Evaluates internal function `id`; `a` has `arity(id)` values.
pub fn call(id: u16, a: &[f64]) -> f64 {
    let (x, y, z) = (a[0], a[1], a[2]);
    match id {
        // The angle from the +y axis, 0 to pi, as POV-Ray gives it (f_ph(1, 1, 0) is pi/4).
        47 => (x * x + z * z).sqrt().atan2(y),
        57 => (x * x + y * y + z * z).sqrt(),
        // The angle about y from +z towards +x (f_th(1, 0, 0) is pi/2).
        69 => x.atan2(z),
        76 => noise(glam::DVec3::new(x, y, z), NoiseGenerator::default()),
        78 => noise(glam::DVec3::new(x, y, z), surfaces_b::generator(a[3])),
        60 => rounded_box(x, y, z, a[3], a[4], a[5], a[6]),
        61 => (x * x + y * y + z * z).sqrt() - a[3],
        70 => {
            let ring = (x * x + z * z).sqrt() - a[3];
            (ring * ring + y * y).sqrt() - a[4]
        }
        0..=37 => surfaces_a::call(id, a),
        38..=75 => surfaces_b::call(id, a),
        _ => 0.0,
    }
}

/// A box of half sizes `sx, sy, sz` with edges rounded to radius `r`: the distance to
/// the box shrunk by `r`, minus `r`.
fn rounded_box(x: f64, y: f64, z: f64, r: f64, sx: f64, sy: f64, sz: f64) -> f64 {
    let dx = (x.abs() - (sx - r)).max(0.0);
    let dy = (y.abs() - (sy - r)).max(0.0);
    let dz = (z.abs() - (sz - r)).max(0.0);
    (dx * dx + dy * dy + dz * dz).sqrt() - r
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    /// The values POV-Ray 3.7 prints for the same calls.
    #[test]
    fn angles_and_radius_match_pov_ray() {
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(close(call(69, &[1.0, 0.0, 0.0]), FRAC_PI_2));
        assert!(close(call(69, &[0.0, 0.0, 1.0]), 0.0));
        assert!(close(call(69, &[-1.0, 0.0, 0.0]), -FRAC_PI_2));
        assert!(close(call(69, &[0.0, 5.0, -1.0]), PI));
        assert!(close(call(47, &[0.0, 1.0, 0.0]), 0.0));
        assert!(close(call(47, &[1.0, 1.0, 0.0]), FRAC_PI_4));
        assert!(close(call(47, &[0.0, -1.0, 0.0]), PI));
        assert!(close(call(57, &[1.0, 2.0, 2.0]), 3.0));
    }

    #[test]
    fn noise_functions_use_their_generator() {
        let p = [0.3, 0.7, 1.1];
        let n = call(76, &p);
        assert!((0.0..=1.0).contains(&n));
        assert_eq!(n, call(78, &[0.3, 0.7, 1.1, 2.0]), "f_noise3d is generator 2, the default");
        assert_ne!(call(78, &[0.3, 0.7, 1.1, 1.0]), call(78, &[0.3, 0.7, 1.1, 3.0]));
        for id in [47, 57, 69, 76, 78] {
            assert!(arity(id).is_some() && name(id).is_some(), "{id}");
        }
    }
}
