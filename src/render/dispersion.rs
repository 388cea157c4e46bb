//! Dispersion (`interior { dispersion D dispersion_samples N }`), as POV-Ray 3.7 renders
//! it: a white ray refracting into or out of a dispersive object splits into N rays, one
//! per band of the visible spectrum from 380 to 730 nm; band i has the index of
//! refraction `ior * D^((555 - w) / 350)` at its centre wavelength w (violet bends most)
//! and carries its share of the spectrum's colour. The split rays are monochromatic:
//! they refract with their band's index and do not split again.
//!
//! The colours are the integral of a spectrum over each band. The integral is a table
//! measured from POV-Ray 3.7's renders (64 bands of a dispersive slab in front of a sharp
//! edge, read back as 16-bit linear values), interpolated linearly between its nodes;
//! it reproduces POV-Ray's band colours for 2, 3 and 7 bands within 0.0013.

use glam::DVec3;

/// The visible spectrum, in nanometres.
const VIOLET: f64 = 380.0;
const RED: f64 = 730.0;
const CENTRE: f64 = (VIOLET + RED) / 2.0;

/// One band of `count` (`index` 0 is violet).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Band {
    pub index: u16,
    pub count: u16,
}

impl Band {
    fn edges(&self) -> (f64, f64) {
        let width = (RED - VIOLET) / f64::from(self.count);
        (VIOLET + width * f64::from(self.index), VIOLET + width * f64::from(self.index + 1))
    }

    /// The band's index of refraction in a material of index `ior` and dispersion `d`.
    pub fn ior(&self, ior: f64, d: f64) -> f64 {
        let (a, b) = self.edges();
        ior * d.powf((CENTRE - (a + b) / 2.0) / (RED - VIOLET))
    }

    /// The share of white light the band carries; the shares of all bands sum to about
    /// white (POV-Ray's own total is <0.9938, 1, 0.9962>).
    pub fn colour(&self) -> DVec3 {
        let (a, b) = self.edges();
        cumulative(b) - cumulative(a)
    }
}

/// The spectrum's colour from violet up to wavelength `w`, from the measured table.
fn cumulative(w: f64) -> DVec3 {
    let x = ((w - VIOLET) / (RED - VIOLET)).clamp(0.0, 1.0) * (CUMULATIVE.len() - 1) as f64;
    let i = (x.floor() as usize).min(CUMULATIVE.len() - 2);
    let t = x - i as f64;
    DVec3::from_array(CUMULATIVE[i]).lerp(DVec3::from_array(CUMULATIVE[i + 1]), t)
}

/// The spectrum's cumulative colour at 65 evenly spaced wavelengths from 380 to 730 nm,
/// measured from POV-Ray 3.7 (see the module's comment).
#[rustfmt::skip]
const CUMULATIVE: [[f64; 3]; 65] = [
    [0.00000, 0.00000, 0.00000], [0.00227, 0.00000, 0.00851], [0.00557, 0.00000, 0.02104],
    [0.00966, 0.00000, 0.03731], [0.01421, 0.00000, 0.05710], [0.01901, 0.00000, 0.08019],
    [0.02388, 0.00000, 0.10626], [0.02849, 0.00000, 0.13506], [0.03259, 0.00000, 0.16637],
    [0.03603, 0.00000, 0.19986], [0.03838, 0.00000, 0.23536], [0.03951, 0.00000, 0.27260],
    [0.03951, 0.00000, 0.31135], [0.03951, 0.00000, 0.35131], [0.03951, 0.00000, 0.39211],
    [0.03951, 0.00000, 0.43359], [0.03951, 0.00000, 0.47539], [0.03951, 0.00000, 0.51740],
    [0.03951, 0.00000, 0.55926], [0.03951, 0.00000, 0.60073], [0.03951, 0.00000, 0.64155],
    [0.03951, 0.00000, 0.68147], [0.03951, 0.00504, 0.72013], [0.03951, 0.01506, 0.75732],
    [0.03951, 0.02962, 0.79280], [0.03951, 0.04840, 0.82631], [0.03951, 0.07114, 0.85759],
    [0.03951, 0.09751, 0.88638], [0.03951, 0.12718, 0.91244], [0.03951, 0.15979, 0.93545],
    [0.03951, 0.19513, 0.95523], [0.03951, 0.23275, 0.97156], [0.03951, 0.27240, 0.98399],
    [0.03951, 0.31386, 0.99219], [0.03951, 0.35668, 0.99596], [0.04021, 0.40052, 0.99620],
    [0.04474, 0.44508, 0.99620], [0.05483, 0.49001, 0.99620], [0.07010, 0.53501, 0.99620],
    [0.09017, 0.57971, 0.99620], [0.11470, 0.62393, 0.99620], [0.14321, 0.66715, 0.99620],
    [0.17534, 0.70930, 0.99620], [0.21070, 0.74981, 0.99620], [0.24912, 0.78831, 0.99620],
    [0.28986, 0.82472, 0.99620], [0.33263, 0.85852, 0.99620], [0.37697, 0.88949, 0.99620],
    [0.42260, 0.91736, 0.99620], [0.46905, 0.94165, 0.99620], [0.51589, 0.96220, 0.99620],
    [0.56281, 0.97864, 0.99620], [0.60929, 0.99063, 0.99620], [0.65510, 0.99791, 0.99620],
    [0.69976, 1.00000, 0.99620], [0.74272, 1.00000, 0.99620], [0.78370, 1.00000, 0.99620],
    [0.82232, 1.00000, 0.99620], [0.85820, 1.00000, 0.99620], [0.89094, 1.00000, 0.99620],
    [0.92018, 1.00000, 0.99620], [0.94543, 1.00000, 0.99620], [0.96638, 1.00000, 0.99620],
    [0.98267, 1.00000, 0.99620], [0.99380, 1.00000, 0.99620],
];

#[cfg(test)]
mod tests {
    use super::*;

    /// POV-Ray 3.7's band colours for 2 and 3 bands, read from its 16-bit linear render.
    #[test]
    fn band_colours_match_pov_ray() {
        let close = |a: DVec3, b: [f64; 3]| (a - DVec3::from_array(b)).abs().max_element() < 0.0025;
        assert!(close(Band { index: 0, count: 2 }.colour(), [0.0395, 0.2724, 0.984]));
        assert!(close(Band { index: 1, count: 2 }.colour(), [0.9543, 0.7276, 0.0122]));
        assert!(close(Band { index: 0, count: 3 }.colour(), [0.0395, 0.0015, 0.6944]));
        assert!(close(Band { index: 1, count: 3 }.colour(), [0.1593, 0.7349, 0.3018]));
        assert!(close(Band { index: 2, count: 3 }.colour(), [0.795, 0.2636, 0.0]));
        let total: DVec3 = (0..7).map(|index| Band { index, count: 7 }.colour()).sum();
        assert!(close(total, [0.9938, 1.0, 0.9962]));
    }

    /// Violet bends most; the dispersion is the ratio of the spectrum's two ends.
    #[test]
    fn band_indices_spread_by_the_dispersion() {
        let (violet, red) = (Band { index: 0, count: 1000 }, Band { index: 999, count: 1000 });
        assert!(violet.ior(1.5, 1.1) > 1.5 && red.ior(1.5, 1.1) < 1.5);
        assert!((violet.ior(1.5, 1.1) / red.ior(1.5, 1.1) - 1.1).abs() < 1e-3);
        // Two bands sit a quarter of the way from the centre: 1.5 * 1.5^(+-0.25).
        assert!((Band { index: 0, count: 2 }.ior(1.5, 1.5) - 1.5 * 1.5f64.powf(0.25)).abs() < 1e-12);
    }
}
