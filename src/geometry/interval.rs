/// The open range of ray distances a hit may lie in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub min: f64,
    pub max: f64,
}

impl Interval {
    /// Hits closer than this to a ray's origin are the surface the ray is leaving: a
    /// hit point is never exact, so a ray starting on a surface may find it again.
    pub const EPSILON: f64 = 0.001;

    /// Nothing farther than this is ever hit, as in POV-Ray (`MAX_DISTANCE`).
    pub const MAX_DISTANCE: f64 = 1e7;

    /// The range for every traced ray: from the epsilon out to the maximum distance.
    pub const RAY: Interval = Interval { min: Self::EPSILON, max: Self::MAX_DISTANCE };

    /// The range for a ray leaving the camera, which starts on no surface: only the
    /// shapes' own depth tolerance (POV-Ray's 1e-6), so that an object around the eye
    /// (a tiny sphere used as a lens) is met.
    pub const FROM_CAMERA: Interval = Interval { min: 1e-6, max: Self::MAX_DISTANCE };

    pub const fn new(min: f64, max: f64) -> Interval {
        Interval { min, max }
    }

    /// Strictly inside: the ends themselves are not hits.
    pub fn surrounds(&self, t: f64) -> bool {
        self.min < t && t < self.max
    }
}
