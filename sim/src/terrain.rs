//! The ground: none, a flat plane, an inclined plane, a flat run followed by a slope, steps
//! across the path, or a seeded rough field.
//!
//! A point touches the ground through at most two faces, each a plane at the point (the
//! face itself, or the tangent plane of a curved one). A slope that rises from the flat run
//! (a valley at the kink) is the union of two half-spaces: a point may press into both, and
//! each pushes it out along its own normal, so a foot in the corner is held by both faces. A
//! slope that falls away (a ridge) is their intersection: a point is inside only when below
//! both, and the shallower face pushes it out, which is the nearest way out of a convex solid.
//! Steps are the union of the floor and one quarter-space per step (its riser and its tread);
//! a rough field is one curved face, met through its tangent plane below the point.

use serde::{Deserialize, Serialize};
use spatial::Vector3;

use crate::error::{Result, invalid};

/// The shape of the ground. Angles are in radians; a slope rises along +x.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
    /// Flat (`z = 0`) with steps across the path (along y): each raises the ground by its
    /// height from its `x` on, so that several make a staircase.
    Steps {
        /// The steps, in increasing `x`.
        steps: Vec<Step>,
    },
    /// Flat (`z = 0`) for `x < start`, then a seeded field of bumps of at most `amplitude`
    /// either way: heights drawn at the corners of square cells and blended smoothly
    /// between them, faded in over the first cell.
    Rough {
        /// Largest height either way (m), at least 0.
        amplitude: f64,
        /// The cells' side (m), more than 0.
        cell: f64,
        /// Where the field begins (m along x).
        start: f64,
        /// The heights' seed: the same seed gives the same field.
        seed: u64,
    },
}

/// One step of [`Terrain::Steps`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// Where its riser stands (m along x).
    pub x: f64,
    /// How much it raises the ground (m), more than 0.
    pub height: f64,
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

    /// The level plane `z = height`.
    fn level(height: f64) -> Plane {
        Plane { normal: Vector3::z(), offset: height }
    }

    /// The plane at `center` of the quarter-space `x >= riser, z <= top` (a step seen from
    /// across the path): its tread above it, its riser before it, else the edge's tangent
    /// plane towards it. Inside, the nearer of tread and riser.
    fn off_step(riser: f64, top: f64, center: &Vector3) -> Plane {
        let (ahead, above) = (center.x - riser, center.z - top);
        let normal = if ahead >= 0.0 && (above >= 0.0 || -above < ahead) {
            Vector3::z()
        } else if above <= 0.0 {
            -Vector3::x()
        } else {
            Vector3::new(ahead, 0.0, above).normalize()
        };
        Plane { normal, offset: normal.dot(&Vector3::new(riser, center.y, top)) }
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
            Terrain::Steps { ref steps } => validate_steps(field, steps),
            Terrain::Rough { amplitude, cell, start, .. } => {
                if !(amplitude.is_finite() && amplitude >= 0.0) {
                    return Err(invalid(
                        format!("{field}.amplitude"),
                        "must be finite and at least 0",
                    ));
                }
                if !(cell.is_finite() && cell > 0.0) {
                    return Err(invalid(format!("{field}.cell"), "must be finite and more than 0"));
                }
                if !start.is_finite() {
                    return Err(invalid(format!("{field}.start"), "must be finite"));
                }
                Ok(())
            }
        }
    }

    /// The planes a terrain of planes is made of (unused slots are `None`); steps and a rough
    /// field have no fixed planes.
    fn planes(&self) -> [Option<Plane>; MAX_PLANES] {
        match *self {
            Terrain::None | Terrain::Steps { .. } | Terrain::Rough { .. } => [None, None],
            Terrain::Flat { height } => [Some(Plane::level(height)), None],
            Terrain::Incline { angle } => [Some(Plane::rising(angle, Vector3::zeros())), None],
            Terrain::FlatThenSlope { start, angle } => {
                [Some(Plane::level(0.0)), Some(Plane::rising(angle, Vector3::new(start, 0.0, 0.0)))]
            }
        }
    }

    /// The normals of the faces a point may touch: those a contact law must be stable for.
    pub(crate) fn face_normals(&self) -> Vec<Vector3> {
        match self {
            Terrain::Steps { .. } => vec![Vector3::z(), -Vector3::x()],
            Terrain::Rough { .. } => vec![Vector3::z()],
            _ => self.planes().iter().flatten().map(|p| p.normal).collect(),
        }
    }

    /// For a sphere of `radius` centred at `center`, each face slot that pushes it: the plane
    /// of the face at the sphere and the penetration depth into it.
    pub(crate) fn touches(
        &self,
        center: &Vector3,
        radius: f64,
    ) -> [Option<(Plane, f64)>; MAX_PLANES] {
        let pressed = |plane: Plane| {
            let depth = radius - plane.height_of(center);
            (depth > 0.0).then_some((plane, depth))
        };
        match self {
            Terrain::Steps { steps } => {
                // The deepest level face (the floor or a tread) and the deepest riser or edge:
                // in a corner of the staircase both push, as the two faces of a valley.
                let deepest = |a: Option<(Plane, f64)>, b: (Plane, f64)| match a {
                    Some(a) if a.1 >= b.1 => Some(a),
                    _ => Some(b),
                };
                let (mut level, mut upright) = (pressed(Plane::level(0.0)), None);
                for (x, top) in risen(steps) {
                    if let Some(touch) = pressed(Plane::off_step(x, top, center)) {
                        if touch.0.normal == Vector3::z() {
                            level = deepest(level, touch);
                        } else {
                            upright = deepest(upright, touch);
                        }
                    }
                }
                [level, upright]
            }
            Terrain::Rough { .. } => {
                let (h, slope) = self.field(center.x, center.y);
                let normal = Vector3::new(-slope.x, -slope.y, 1.0).normalize();
                let plane =
                    Plane { normal, offset: normal.dot(&Vector3::new(center.x, center.y, h)) };
                [pressed(plane), None]
            }
            _ => {
                let planes = self.planes();
                let depths = self.penetrations(&planes, center, radius);
                std::array::from_fn(|k| planes[k].zip(depths[k]))
            }
        }
    }

    /// Whether a point must be inside every plane to be inside the ground (a ridge).
    fn is_intersection(&self) -> bool {
        matches!(*self, Terrain::FlatThenSlope { angle, .. } if angle < 0.0)
    }

    /// For a sphere of `radius` centred at `center`, the penetration depth into each plane
    /// slot that pushes it (`None`: no contact through that slot).
    fn penetrations(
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
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        match *self {
            Terrain::None => 0.0,
            Terrain::Flat { height } => height,
            Terrain::Incline { angle } => x * angle.tan(),
            Terrain::FlatThenSlope { start, angle } => {
                let slope = (x - start) * angle.tan();
                if angle > 0.0 { slope.max(0.0) } else { slope.min(0.0) }
            }
            Terrain::Steps { ref steps } => {
                risen(steps).take_while(|&(at, _)| x >= at).last().map_or(0.0, |(_, top)| top)
            }
            Terrain::Rough { .. } => self.field(x, y).0,
        }
    }

    /// A rough field's height at `(x, y)` and its gradient (dz/dx, dz/dy); zero elsewhere.
    fn field(&self, x: f64, y: f64) -> (f64, nalgebra::Vector2<f64>) {
        let Terrain::Rough { amplitude, cell, start, seed } = *self else {
            return (0.0, nalgebra::Vector2::zeros());
        };
        let (u, v) = ((x - start) / cell, y / cell);
        if u <= 0.0 {
            return (0.0, nalgebra::Vector2::zeros());
        }
        let (i, j) = (u.floor(), v.floor());
        let (fu, fv) = (u - i, v - j);
        let corner = |di: f64, dj: f64| amplitude * corner_height(seed, i + di, j + dj);
        let (h00, h10, h01, h11) =
            (corner(0.0, 0.0), corner(1.0, 0.0), corner(0.0, 1.0), corner(1.0, 1.0));
        let (su, sv) = (smoothstep(fu), smoothstep(fv));
        let (du, dv) = (smoothstep_slope(fu) / cell, smoothstep_slope(fv) / cell);
        let along = |a: f64, b: f64, s: f64| a + (b - a) * s;
        let bumps = along(along(h00, h10, su), along(h01, h11, su), sv);
        let d_x = along(h10 - h00, h11 - h01, sv) * du;
        let d_y = (along(h01, h11, su) - along(h00, h10, su)) * dv;
        // Faded in over the first cell so that the run-up stays level.
        let fade = smoothstep(u.min(1.0));
        let d_fade = if u < 1.0 { smoothstep_slope(u) / cell } else { 0.0 };
        (fade * bumps, nalgebra::Vector2::new(fade * d_x + d_fade * bumps, fade * d_y))
    }

    /// The slope of the face below `(x, y)` along the heading `yaw` (rad, positive rising
    /// ahead): the incline's or the slope's angle along it, a rough field's gradient along it,
    /// and 0 on flat ground and on a step's tread (a riser is no face to stand on).
    pub fn slope_along(&self, x: f64, y: f64, yaw: f64) -> f64 {
        let along_x = |angle: f64| (angle.tan() * yaw.cos()).atan();
        match *self {
            Terrain::Incline { angle } => along_x(angle),
            Terrain::FlatThenSlope { start, angle } if x >= start => along_x(angle),
            Terrain::Rough { .. } => {
                let (_, gradient) = self.field(x, y);
                (gradient.x * yaw.cos() + gradient.y * yaw.sin()).atan()
            }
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

/// The steps as (riser's x, height of the ground from there on), in increasing x.
fn risen(steps: &[Step]) -> impl Iterator<Item = (f64, f64)> + '_ {
    steps.iter().scan(0.0, |top, s| {
        *top += s.height;
        Some((s.x, *top))
    })
}

fn validate_steps(field: &str, steps: &[Step]) -> Result<()> {
    for (k, s) in steps.iter().enumerate() {
        if !s.x.is_finite() {
            return Err(invalid(format!("{field}.steps[{k}].x"), "must be finite"));
        }
        if !(s.height.is_finite() && s.height > 0.0) {
            return Err(invalid(
                format!("{field}.steps[{k}].height"),
                format!("{} m must be finite and more than 0", s.height),
            ));
        }
        if k > 0 && s.x <= steps[k - 1].x {
            return Err(invalid(
                format!("{field}.steps[{k}].x"),
                "the steps must be in increasing x",
            ));
        }
    }
    Ok(())
}

/// A corner's height of a rough field, in [-1, 1], from its seed and cell indices
/// (SplitMix64 of the three).
fn corner_height(seed: u64, i: f64, j: f64) -> f64 {
    let mut z = seed
        ^ (i as i64 as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (j as i64 as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    2.0 * (z >> 11) as f64 / (1u64 << 53) as f64 - 1.0
}

fn smoothstep(t: f64) -> f64 {
    t * t * (3.0 - 2.0 * t)
}

fn smoothstep_slope(t: f64) -> f64 {
    6.0 * t * (1.0 - t)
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

    #[test]
    fn a_step_pushes_back_from_its_riser_and_up_from_its_tread() {
        let steps = Terrain::Steps { steps: vec![Step { x: 2.0, height: 0.08 }] };
        let r = 0.03;
        // Against the riser, above the floor: pushed back along -x only.
        let t = steps.touches(&Vector3::new(1.98, 0.0, 0.05), r);
        let (plane, depth) = t[1].expect("the riser pushes");
        assert!(t[0].is_none());
        assert_eq!(plane.normal, -Vector3::x());
        assert!((depth - 0.01).abs() < 1e-12, "{depth}");
        // On the tread: pushed up.
        let (plane, depth) = steps.touches(&Vector3::new(2.2, 0.0, 0.105), r)[0].unwrap();
        assert_eq!(plane.normal, Vector3::z());
        assert!((depth - 0.005).abs() < 1e-12, "{depth}");
        // On the edge: along the line from the edge to the centre.
        let (plane, _) = steps.touches(&Vector3::new(1.99, 0.0, 0.09), r)[1].unwrap();
        let expected = Vector3::new(-1.0, 0.0, 1.0).normalize();
        assert!((plane.normal - expected).norm() < 1e-12, "{:?}", plane.normal);
        // In the corner at the riser's foot: the floor and the riser both push.
        let t = steps.touches(&Vector3::new(1.98, 0.0, 0.02), r);
        assert!(t[0].is_some() && t[1].is_some(), "{t:?}");
        assert!((steps.height_at(1.9, 0.0), steps.height_at(2.1, 0.0)) == (0.0, 0.08));
    }

    #[test]
    fn in_a_corner_of_the_staircase_the_tread_and_the_next_riser_both_push() {
        let steps = Terrain::Steps {
            steps: vec![Step { x: 1.0, height: 0.1 }, Step { x: 1.5, height: 0.1 }],
        };
        let t = steps.touches(&Vector3::new(1.48, 0.0, 0.12), 0.03);
        let (tread, riser) = (t[0].expect("the tread pushes"), t[1].expect("the riser pushes"));
        assert_eq!((tread.0.normal, riser.0.normal), (Vector3::z(), -Vector3::x()));
        assert!((tread.1 - 0.01).abs() < 1e-12 && (riser.1 - 0.01).abs() < 1e-12, "{t:?}");
    }

    #[test]
    fn steps_stack_into_a_staircase() {
        let steps = Terrain::Steps {
            steps: vec![Step { x: 1.0, height: 0.1 }, Step { x: 1.5, height: 0.05 }],
        };
        assert_eq!(steps.height_at(1.2, 0.0), 0.1);
        assert!((steps.height_at(1.6, 0.0) - 0.15).abs() < 1e-15);
        // A foot on the second tread is pushed by it, not by the first step below it.
        let (plane, depth) = steps.touches(&Vector3::new(1.7, 0.0, 0.17), 0.03)[0].unwrap();
        assert_eq!(plane.normal, Vector3::z());
        assert!((depth - 0.01).abs() < 1e-12);
    }

    #[test]
    fn a_rough_field_stays_within_its_amplitude_and_its_slope_is_its_gradient() {
        let rough = Terrain::Rough { amplitude: 0.03, cell: 0.5, start: 2.0, seed: 7 };
        assert_eq!(rough.height_at(1.99, 0.3), 0.0, "level before the start");
        let (mut lowest, mut highest) = (0.0f64, 0.0f64);
        for k in 0..4000 {
            let (x, y) = (2.0 + 0.0037 * k as f64, -1.0 + 0.00053 * k as f64);
            let h = rough.height_at(x, y);
            (lowest, highest) = (lowest.min(h), highest.max(h));
            let (_, slope) = rough.field(x, y);
            let e = 1e-6;
            let dx = (rough.height_at(x + e, y) - rough.height_at(x - e, y)) / (2.0 * e);
            let dy = (rough.height_at(x, y + e) - rough.height_at(x, y - e)) / (2.0 * e);
            assert!((slope.x - dx).abs() < 1e-6 && (slope.y - dy).abs() < 1e-6, "at ({x}, {y})");
        }
        assert!(lowest >= -0.03 && highest <= 0.03, "{lowest} {highest}");
        assert!(highest - lowest > 0.03, "a field with bumps: {lowest} to {highest}");
        let other = Terrain::Rough { amplitude: 0.03, cell: 0.5, start: 2.0, seed: 8 };
        assert_eq!(rough.height_at(4.3, 0.2), rough.clone().height_at(4.3, 0.2));
        assert_ne!(rough.height_at(4.3, 0.2), other.height_at(4.3, 0.2));
    }

    #[test]
    fn the_slope_along_a_heading_is_that_of_the_face_below() {
        let incline = Terrain::Incline { angle: 0.2 };
        assert!((incline.slope_along(1.0, 0.0, 0.0) - 0.2).abs() < 1e-15);
        assert!(incline.slope_along(1.0, 0.0, std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let steps = Terrain::Steps { steps: vec![Step { x: 2.0, height: 0.08 }] };
        assert_eq!(steps.slope_along(2.0, 0.0, 0.0), 0.0, "at the riser the tread is level");
        let rough = Terrain::Rough { amplitude: 0.03, cell: 0.5, start: 0.0, seed: 3 };
        let (x, y, yaw, e) = (1.3, 0.4, 0.7f64, 1e-6);
        let (c, s) = (yaw.cos(), yaw.sin());
        let rise = rough.height_at(x + e * c, y + e * s) - rough.height_at(x - e * c, y - e * s);
        assert!((rough.slope_along(x, y, yaw) - (rise / (2.0 * e)).atan()).abs() < 1e-8);
    }

    #[test]
    fn bad_steps_and_fields_are_refused_by_name() {
        let down = Terrain::Steps { steps: vec![Step { x: 2.0, height: -0.1 }] };
        let e = down.validate("terrain").unwrap_err().to_string();
        assert!(e.contains("terrain.steps[0].height"), "{e}");
        let nan = Terrain::Rough { amplitude: f64::NAN, cell: 0.5, start: 0.0, seed: 0 };
        let e = nan.validate("terrain").unwrap_err().to_string();
        assert!(e.contains("terrain.amplitude"), "{e}");
        let order = Terrain::Steps {
            steps: vec![Step { x: 2.0, height: 0.1 }, Step { x: 1.0, height: 0.1 }],
        };
        assert!(order.validate("t").unwrap_err().to_string().contains("t.steps[1].x"));
    }
}
