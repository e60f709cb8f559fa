//! The ground: none, a flat plane, an inclined plane, or a flat run followed by a slope.
//!
//! Every terrain is made of at most two half-spaces. A slope that rises from the flat run
//! (a valley at the kink) is their union: a point may press into both, and each pushes it out
//! along its own normal, so a foot in the corner is held by both faces. A slope that falls
//! away (a ridge) is their intersection: a point is inside only when below both, and the
//! shallower face pushes it out, which is the nearest way out of a convex solid.

use serde::{Deserialize, Serialize};
use spatial::Vector3;

use crate::error::{Result, invalid};

/// The shape of the ground. Angles are in radians; a slope rises along +x.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Terrain {
    /// No ground at all (free fall, tests without contact).
    None,
    /// The horizontal plane `z = height`.
    Flat {
        /// Height of the plane (m).
        #[serde(default)]
        height: f64,
    },
    /// The plane through the origin rising along +x at `angle`: `z = x tan(angle)`.
    Incline {
        /// Slope angle (rad), in (-pi/2, pi/2).
        angle: f64,
    },
    /// Flat (`z = 0`) for `x < start`, then a plane rising at `angle` (falling if negative):
    /// the climbing experiment.
    FlatThenSlope {
        /// Where the slope begins (m along x).
        start: f64,
        /// Slope angle (rad), non-zero, in (-pi/2, pi/2).
        angle: f64,
    },
}

impl Default for Terrain {
    fn default() -> Self {
        Terrain::Flat { height: 0.0 }
    }
}

/// A half-space `n . p <= offset` with unit outward normal `n`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Plane {
    pub normal: Vector3,
    pub offset: f64,
}

impl Plane {
    /// How far the point is above the plane, along its normal (negative: inside).
    fn height_of(&self, p: &Vector3) -> f64 {
        self.normal.dot(p) - self.offset
    }

    /// The plane through `point` rising along +x at `angle`.
    fn rising(angle: f64, point: Vector3) -> Plane {
        let normal = Vector3::new(-angle.sin(), 0.0, angle.cos());
        Plane { normal, offset: normal.dot(&point) }
    }
}

/// At most two planes, combined as a union (valley) or an intersection (ridge).
pub(crate) const MAX_PLANES: usize = 2;

impl Terrain {
    /// Checks the parameters, naming the field under `field` (e.g. `terrain`).
    pub(crate) fn validate(&self, field: &str) -> Result<()> {
        let angle_ok = |a: f64| a.is_finite() && a.abs() < std::f64::consts::FRAC_PI_2;
        match *self {
            Terrain::None => Ok(()),
            Terrain::Flat { height } if !height.is_finite() => {
                Err(invalid(format!("{field}.height"), "must be finite"))
            }
            Terrain::Flat { .. } => Ok(()),
            Terrain::Incline { angle } if !angle_ok(angle) => Err(invalid(
                format!("{field}.angle"),
                format!("{angle} rad is not in (-pi/2, pi/2)"),
            )),
            Terrain::Incline { .. } => Ok(()),
            Terrain::FlatThenSlope { start, .. } if !start.is_finite() => {
                Err(invalid(format!("{field}.start"), "must be finite"))
            }
            Terrain::FlatThenSlope { angle, .. } if !angle_ok(angle) || angle == 0.0 => {
                Err(invalid(
                    format!("{field}.angle"),
                    format!("{angle} rad must be non-zero (use `flat`) and in (-pi/2, pi/2)"),
                ))
            }
            Terrain::FlatThenSlope { .. } => Ok(()),
        }
    }

    /// The planes the terrain is made of (unused slots are `None`).
    pub(crate) fn planes(&self) -> [Option<Plane>; MAX_PLANES] {
        let flat = |height: f64| Plane { normal: Vector3::z(), offset: height };
        match *self {
            Terrain::None => [None, None],
            Terrain::Flat { height } => [Some(flat(height)), None],
            Terrain::Incline { angle } => [Some(Plane::rising(angle, Vector3::zeros())), None],
            Terrain::FlatThenSlope { start, angle } => {
                [Some(flat(0.0)), Some(Plane::rising(angle, Vector3::new(start, 0.0, 0.0)))]
            }
        }
    }

    /// Whether a point must be inside every plane to be inside the ground (a ridge).
    fn is_intersection(&self) -> bool {
        matches!(*self, Terrain::FlatThenSlope { angle, .. } if angle < 0.0)
    }

    /// For a sphere of `radius` centred at `center`, the penetration depth into each plane
    /// slot that pushes it (`None`: no contact through that slot).
    pub(crate) fn penetrations(
        &self,
        planes: &[Option<Plane>; MAX_PLANES],
        center: &Vector3,
        radius: f64,
    ) -> [Option<f64>; MAX_PLANES] {
        let mut depth = [None; MAX_PLANES];
        for (d, plane) in depth.iter_mut().zip(planes) {
            *d = plane.map(|p| radius - p.height_of(center)).filter(|d| *d > 0.0);
        }
        if self.is_intersection() {
            // Inside a ridge only when inside both faces; the shallower one pushes.
            match depth {
                [Some(a), Some(b)] if a <= b => depth[1] = None,
                [Some(_), Some(_)] => depth[0] = None,
                _ => depth = [None; MAX_PLANES],
            }
        }
        depth
    }

    /// The height of the ground surface below `(x, y)` (m); 0 where there is no ground.
    pub fn height_at(&self, x: f64, _y: f64) -> f64 {
        match *self {
            Terrain::None => 0.0,
            Terrain::Flat { height } => height,
            Terrain::Incline { angle } => x * angle.tan(),
            Terrain::FlatThenSlope { start, angle } => {
                let slope = (x - start) * angle.tan();
                if angle > 0.0 { slope.max(0.0) } else { slope.min(0.0) }
            }
        }
    }

    /// The slope of the face below `x` (rad, rising along +x): the incline's angle, the
    /// slope's angle from its start on, and 0 on flat ground.
    pub fn slope_at(&self, x: f64) -> f64 {
        match *self {
            Terrain::Incline { angle } => angle,
            Terrain::FlatThenSlope { start, angle } if x >= start => angle,
            _ => 0.0,
        }
    }

    /// The plane through the ground `half_base` ahead of and behind `(x, y)` along the heading
    /// `yaw` (rad): its height midway and its slope (rad, positive rising ahead). It is what a
    /// robot that measures the ground below its front and rear hips takes the terrain to be
    /// (for the vehicle, whose hips are 0.95 m apart, `half_base` is 0.475 m).
    pub fn plane_between(&self, x: f64, y: f64, yaw: f64, half_base: f64) -> (f64, f64) {
        let (c, s) = (yaw.cos(), yaw.sin());
        let front = self.height_at(x + half_base * c, y + half_base * s);
        let rear = self.height_at(x - half_base * c, y - half_base * s);
        (0.5 * (front + rear), ((front - rear) / (2.0 * half_base)).atan())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_valley_pushes_a_foot_in_its_corner_with_both_faces_and_a_ridge_with_one() {
        let valley = Terrain::FlatThenSlope { start: 1.0, angle: 0.3 };
        let planes = valley.planes();
        let corner = Vector3::new(1.0, 0.0, 0.01);
        let d = valley.penetrations(&planes, &corner, 0.03);
        assert!(d[0].is_some() && d[1].is_some(), "{d:?}");
        let ridge = Terrain::FlatThenSlope { start: 1.0, angle: -0.3 };
        let planes = ridge.planes();
        let d = ridge.penetrations(&planes, &Vector3::new(1.0, 0.0, 0.01), 0.03);
        assert_eq!(d.iter().filter(|x| x.is_some()).count(), 1, "{d:?}");
        // Above the flat run, beyond the edge of the falling slope: no contact.
        let d = ridge.penetrations(&planes, &Vector3::new(1.5, 0.0, 0.0), 0.03);
        assert!(d.iter().all(Option::is_none), "{d:?}");
    }

    #[test]
    fn the_height_follows_the_profile() {
        let t = Terrain::FlatThenSlope { start: 2.0, angle: 0.1 };
        assert_eq!(t.height_at(1.0, 0.0), 0.0);
        assert!((t.height_at(3.0, 0.0) - 0.1f64.tan()).abs() < 1e-15);
    }
}
