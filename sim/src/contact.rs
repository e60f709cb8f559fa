//! Compliant contact: a Hunt-Crossley normal force that never pulls, and Coulomb friction with
//! a regularised stick phase (a tangential spring-damper to an anchor point, capped by
//! `mu f_n`, the anchor dragged along when the cap is reached).
//!
//! Contacts are points on bodies, each with a radius (a sphere; zero for a box corner) and a
//! deepest penetration its geometry allows, checked against the terrain's planes
//! ([`GroundContacts`]) or against the torso's top face (the payload module).

use serde::{Deserialize, Serialize};
use spatial::Vector3;

use crate::error::{Result, SimError, invalid};
use crate::integrator::Articulation;
use crate::terrain::{MAX_PLANES, Plane, Terrain};

/// The parameters of one pair of contacting materials.
///
/// Normal force `f_n = max(0, k d^p (1 + c d_dot))` for a penetration `d` growing at `d_dot`;
/// tangential force `f_t = -k_t s - b_t u_t`, with `s` the tangential displacement from the
/// anchor and `u_t` the sliding velocity, capped at `mu f_n` (then the anchor slides).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactParams {
    /// `k`, the stiffness (N/m^p).
    pub stiffness: f64,
    /// `p`, the exponent of the penetration (1.5: Hertz, a sphere on a plane).
    pub exponent: f64,
    /// `c`, the Hunt-Crossley damping (s/m): the damping force is `c` times the spring force
    /// per m/s of penetration rate, so it vanishes with the penetration.
    pub damping: f64,
    /// `mu`, the Coulomb friction coefficient.
    pub friction: f64,
    /// `k_t`, the stiffness of the stick spring (N/m).
    pub tangential_stiffness: f64,
    /// `b_t`, the damping of the stick spring (N s/m).
    pub tangential_damping: f64,
}

impl Default for ContactParams {
    /// The ground: see the crate documentation for the reasoning behind each number.
    fn default() -> Self {
        ContactParams {
            stiffness: 8.0e6,
            exponent: 1.5,
            damping: 2.0,
            friction: 0.8,
            tangential_stiffness: 5.0e5,
            tangential_damping: 1.0e3,
        }
    }
}

impl ContactParams {
    /// The load on the torso: the same compliance as the ground, less friction (a crate on a
    /// metal deck).
    pub fn load_default() -> Self {
        ContactParams { friction: 0.5, ..ContactParams::default() }
    }

    /// Checks every parameter, naming the field under `field`.
    pub(crate) fn validate(&self, field: &str) -> Result<()> {
        let checks = [
            ("stiffness", self.stiffness, self.stiffness > 0.0),
            ("exponent", self.exponent, self.exponent >= 1.0),
            ("damping", self.damping, self.damping >= 0.0),
            ("friction", self.friction, self.friction >= 0.0),
            ("tangential_stiffness", self.tangential_stiffness, self.tangential_stiffness > 0.0),
            ("tangential_damping", self.tangential_damping, self.tangential_damping >= 0.0),
        ];
        for (name, value, ok) in checks {
            if !(ok && value.is_finite()) {
                return Err(invalid(format!("{field}.{name}"), format!("{value} is out of range")));
            }
        }
        Ok(())
    }
}

/// The bounds [`ContactLaw::for_body`] keeps a light body's contact modes under, in the
/// stiffest mode's `a = k rate dt^2` and `b = b rate dt` (see there). Semi-implicit Euler on a
/// spring-damper mode is stable for `a + 2 b < 4` and `b < 2`. The stick spring and damper get
/// `a + 2 b <= 1`, the normal stiffness `a <= 0.5`, the Hunt-Crossley damping `b <= 1.5`. At
/// a point the normal and the stick gains act along orthogonal directions, so a mode's `a` and
/// `b` are at most the larger of the two parts', not their sum: every mode keeps
/// `a + 2 b <= 3.5` and `b <= 1.5`. (The Hunt-Crossley law's stiffening with the penetration
/// rate is left out of this count.)
const STICK_BOUND: f64 = 1.0;
const NORMAL_STIFFNESS_BOUND: f64 = 0.5;
const NORMAL_DAMPING_BOUND: f64 = 1.5;

/// The inverse effective masses (1/kg) a contact law is made stable for: `n^T G n` along the
/// surface's normal `n` and the largest across it, `G = J M^-1 J^T` at the point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rates {
    /// Along the normal.
    pub normal: f64,
    /// Across the normal (the stick spring's directions).
    pub tangential: f64,
}

impl Rates {
    /// The same rate in every direction.
    pub fn uniform(rate: f64) -> Self {
        Rates { normal: rate, tangential: rate }
    }
}

/// A contact law as one body's points use it: the scenario's [`ContactParams`], with the gains
/// that are too stiff for a light body at the sub-step lowered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ContactLaw {
    params: ContactParams,
    /// `k_t` and `b_t` as used.
    stick_stiffness: f64,
    stick_damping: f64,
    /// The depth from which the normal force grows linearly, at the largest stiffness
    /// `d f_n / d d` used (N/m), from the force it has there (N).
    linear_from: f64,
    max_normal_stiffness: f64,
    force_at_linear: f64,
    /// The largest normal damping coefficient `c f_n` used (N s/m).
    max_normal_damping: f64,
    /// Whether the stick gains are scaled down from the scenario's.
    stick_scaled: bool,
}

impl ContactLaw {
    /// The parameters as they are, nothing lowered.
    #[cfg(test)]
    pub fn new(params: ContactParams) -> Self {
        ContactLaw {
            params,
            stick_stiffness: params.tangential_stiffness,
            stick_damping: params.tangential_damping,
            linear_from: f64::INFINITY,
            max_normal_stiffness: f64::INFINITY,
            force_at_linear: f64::INFINITY,
            max_normal_damping: f64::INFINITY,
            stick_scaled: false,
        }
    }

    /// The parameters for points stepped at `dt` whose effective masses give `rates` (1/kg):
    /// along the surface's normal for the normal force, across it for the stick spring.
    ///
    /// A stiffness `k` and damping `b` on a point of rate `r` give the mode `a = k r dt^2` and
    /// `b r dt`. Where the stick spring and damper have `a + 2 b` above [`STICK_BOUND`] at the
    /// tangential rate, both are scaled down in proportion to meet it. At the normal rate, the
    /// normal force's stiffness `p k d^(p-1)` grows with the depth: from the depth where it
    /// reaches [`NORMAL_STIFFNESS_BOUND`]` / (r dt^2)` the force grows linearly at that
    /// stiffness; the Hunt-Crossley damping `c f_n` is capped at
    /// [`NORMAL_DAMPING_BOUND`]` / (r dt)`.
    ///
    /// A free body (the load) whose points touch at once takes for both rates the largest
    /// eigenvalue of `M^-1 sum_p J_p^T J_p`, the inverse of the smallest effective mass its
    /// points move together. A 0.6 x 0.3 x 0.2 m box on the 3 x 3 grid of its bottom face has
    /// 25.3 / m (its stiffest mode rolls it about its long axis); at the 0.5 ms sub-step it
    /// keeps the stick gains from 29 kg up (at 1 kg they would make `a + 2 b` = 28.5 and
    /// diverge); its normal force turns linear at a depth of `0.043 m^2` mm (m in kg) and its
    /// damping is capped above `c f_n` = 118 m N s/m, neither of which a box of 30 kg or more
    /// reached in drops from 10 and 50 cm onto the standing vehicle (sim/tests/faults.rs drops
    /// 10 g to 80 kg). A robot's point takes its own rates (see the crate documentation).
    pub fn for_body(params: ContactParams, rates: Rates, dt: f64) -> Self {
        let sum = (params.tangential_stiffness * dt * dt + 2.0 * params.tangential_damping * dt)
            * rates.tangential;
        let scale = (STICK_BOUND / sum).min(1.0);
        let max_normal_stiffness = NORMAL_STIFFNESS_BOUND / (rates.normal * dt * dt);
        let (k, p) = (params.stiffness, params.exponent);
        let linear_from = if p == 1.0 {
            if k <= max_normal_stiffness { f64::INFINITY } else { 0.0 }
        } else {
            (max_normal_stiffness / (p * k)).powf(1.0 / (p - 1.0))
        };
        ContactLaw {
            params,
            stick_stiffness: scale * params.tangential_stiffness,
            stick_damping: scale * params.tangential_damping,
            linear_from,
            max_normal_stiffness,
            force_at_linear: k * linear_from.powf(p),
            max_normal_damping: NORMAL_DAMPING_BOUND / (rates.normal * dt),
            stick_scaled: scale < 1.0,
        }
    }

    /// The depth from which the normal force is linear (m) and the largest normal damping
    /// coefficient (N s/m).
    #[cfg(test)]
    pub fn normal_caps(&self) -> (f64, f64) {
        (self.linear_from, self.max_normal_damping)
    }

    /// Whether the stick gains are scaled down from the scenario's.
    #[cfg(test)]
    pub fn stick_scaled(&self) -> bool {
        self.stick_scaled
    }

    /// The normal spring force at depth `d`: `k d^p`, linear beyond `linear_from`.
    fn spring(&self, d: f64) -> f64 {
        let p = &self.params;
        if d > self.linear_from {
            return self.force_at_linear + self.max_normal_stiffness * (d - self.linear_from);
        }
        // The Hertz exponent without `powf`, which costs as much as the rest of the law.
        p.stiffness * if p.exponent == 1.5 { d * d.sqrt() } else { d.powf(p.exponent) }
    }

    /// The force on the body at one touching point (world frame), and whether a gain lowered
    /// for the sub-step acted in it (the stick gains scaled, the normal force past its linear
    /// depth, or the normal damping at its cap). `anchor` is the stick point on the surface,
    /// `None` at first touch; it is updated when the contact slips.
    pub(crate) fn force(&self, touch: &Touch, anchor: &mut Option<Vector3>) -> (Vector3, bool) {
        let n = touch.normal;
        let separating = touch.velocity.dot(&n);
        let p = &self.params;
        let spring = self.spring(touch.depth);
        let capped = p.damping * spring > self.max_normal_damping;
        // Clamped at zero: when the surfaces separate fast enough, damping would pull.
        let normal = if capped {
            spring - self.max_normal_damping * separating
        } else {
            spring * (1.0 - p.damping * separating)
        }
        .max(0.0);
        let sliding = touch.velocity - n * separating;
        let from_anchor = touch.point - *anchor.get_or_insert(touch.point);
        let displacement = from_anchor - n * from_anchor.dot(&n);
        let trial = -displacement * self.stick_stiffness - sliding * self.stick_damping;
        let cap = p.friction * normal;
        let tangential = if trial.norm_squared() <= cap * cap {
            trial
        } else {
            // Slip: the force sits on the cone, and the anchor is dragged to where the spring
            // alone would carry it, so that sticking resumes smoothly when sliding stops.
            let on_cone = trial * (cap / trial.norm());
            *anchor = Some(touch.point + on_cone / self.stick_stiffness);
            on_cone
        };
        let lowered = capped || touch.depth > self.linear_from || self.stick_scaled;
        (n * normal + tangential, lowered)
    }
}

/// The geometry of one touching point, in the world frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Touch {
    /// Penetration depth (m, > 0).
    pub depth: f64,
    /// Unit normal of the surface pushed against, pointing out of it.
    pub normal: Vector3,
    /// Where the force acts: the deepest point of the body's geometry.
    pub point: Vector3,
    /// Velocity of the body's material point there, relative to the surface.
    pub velocity: Vector3,
}

/// What a contact point is, for reports and sensor flags.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointKind {
    /// A collision sphere of the model (the feet of the vehicle).
    Sphere,
    /// A sphere added by the scenario or the description's `contact_spheres` (the knees of the
    /// vehicle).
    ExtraSphere,
    /// A sphere added at a leg's foot frame with the description's `foot_radius`, where the
    /// URDF has no collision sphere there (Solo12's feet are meshes).
    Foot,
    /// A corner of a collision box (the torso).
    BoxCorner,
}

/// A point of a body that can touch the ground.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactPoint {
    /// A name for reports: the link name, with the corner number for box corners; the foot
    /// frame's name for a [`PointKind::Foot`].
    pub name: String,
    /// What the point is.
    pub kind: PointKind,
    /// The leg whose foot it is (index in [`models::LEG_NAMES`]: FL, FR, RL, RR), if it is a
    /// described robot's foot.
    pub leg: Option<usize>,
    /// The joint whose body carries it.
    pub joint: usize,
    /// The centre in that joint's frame (m).
    pub local: Vector3,
    /// The sphere's radius (m); 0 for a corner.
    pub radius: f64,
    /// The deepest penetration the geometry allows (m): beyond it the run stops.
    pub max_depth: f64,
}

/// One ground contact point's result over the last control period.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactReport {
    /// The point's name.
    pub name: String,
    /// What the point is.
    pub kind: PointKind,
    /// The leg whose foot it is, as in [`ContactPoint::leg`].
    pub leg: Option<usize>,
    /// The ground's force on the body, averaged over the control period's sub-steps (N,
    /// world frame).
    pub force: Vector3,
    /// Whether the point touched the ground at the end of the period.
    pub in_contact: bool,
    /// Whether a gain lowered for the sub-step acted on the point during the period (its law
    /// is the scenario's made stable for its effective mass; see the crate documentation).
    pub lowered: bool,
}

/// The contact points of one body against the terrain, their laws, stick anchors and reports.
#[derive(Clone, Debug)]
pub(crate) struct GroundContacts {
    points: Vec<ContactPoint>,
    laws: Vec<ContactLaw>,
    anchors: Vec<[Option<Vector3>; MAX_PLANES]>,
    reports: Vec<ContactReport>,
    /// The point with the largest force in the last sub-step, its force squared (N^2) and
    /// depth (m).
    strongest: Option<(usize, f64, f64)>,
}

impl GroundContacts {
    /// `laws[k]` is the law of `points[k]`.
    pub fn new(points: Vec<ContactPoint>, laws: Vec<ContactLaw>) -> Self {
        debug_assert_eq!(points.len(), laws.len());
        let reports = points
            .iter()
            .map(|p| ContactReport {
                name: p.name.clone(),
                kind: p.kind,
                leg: p.leg,
                force: Vector3::zeros(),
                in_contact: false,
                lowered: false,
            })
            .collect();
        GroundContacts {
            anchors: vec![[None; MAX_PLANES]; points.len()],
            points,
            laws,
            reports,
            strongest: None,
        }
    }

    pub fn points(&self) -> &[ContactPoint] {
        &self.points
    }

    pub fn reports(&self) -> &[ContactReport] {
        &self.reports
    }

    /// The law of point `k`.
    #[cfg(test)]
    pub fn law(&self, k: usize) -> &ContactLaw {
        &self.laws[k]
    }

    /// The point that pushed hardest in the last sub-step: its name, force (N) and depth (m).
    pub fn strongest(&self) -> Option<(&str, f64, f64)> {
        self.strongest.map(|(k, f, d)| (self.points[k].name.as_str(), f.sqrt(), d))
    }

    /// Starts a control period: the averaged forces restart from zero.
    pub fn begin_period(&mut self) {
        for r in &mut self.reports {
            r.force = Vector3::zeros();
            r.lowered = false;
        }
    }

    /// Computes the ground's force on every point of `body` (whose kinematics must be
    /// current), applies it, and adds `weight` times it to the period's average.
    pub fn apply(
        &mut self,
        body: &mut Articulation,
        terrain: &Terrain,
        weight: f64,
        time: f64,
    ) -> Result<()> {
        self.strongest = None;
        for (k, (((point, law), anchors), report)) in self
            .points
            .iter()
            .zip(&self.laws)
            .zip(&mut self.anchors)
            .zip(&mut self.reports)
            .enumerate()
        {
            let center = body.placement(point.joint).act_point(&point.local);
            let touches = terrain.touches(&center, point.radius);
            report.in_contact = false;
            for (touch, anchor) in touches.iter().zip(anchors.iter_mut()) {
                let Some((plane, depth)) = touch else {
                    *anchor = None;
                    continue;
                };
                if *depth > point.max_depth {
                    return Err(too_deep(&point.name, *depth, point.max_depth, time));
                }
                let touch = ground_touch(body, point, &center, *depth, plane);
                let (force, lowered) = law.force(&touch, anchor);
                body.apply_force(point.joint, &touch.point, &force);
                report.force += force * weight;
                report.in_contact = true;
                report.lowered |= lowered;
                let size = force.norm_squared();
                if self.strongest.is_none_or(|(_, f, _)| size > f) {
                    self.strongest = Some((k, size, *depth));
                }
            }
        }
        Ok(())
    }
}

/// The touch of a point's sphere on a plane: the force acts at the sphere's deepest point.
fn ground_touch(
    body: &Articulation,
    point: &ContactPoint,
    center: &Vector3,
    depth: f64,
    plane: &Plane,
) -> Touch {
    let at = center - plane.normal * point.radius;
    Touch {
        depth,
        normal: plane.normal,
        point: at,
        velocity: body.point_velocity(point.joint, &at),
    }
}

/// The divergence error of a contact pressed deeper than its geometry allows.
pub(crate) fn too_deep(name: &str, depth: f64, max: f64, time: f64) -> SimError {
    SimError::Divergence {
        time,
        reason: format!(
            "contact '{name}' penetrates {depth:.4} m, deeper than the {max:.4} m its geometry allows"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn touch(depth: f64, velocity: Vector3, point: Vector3) -> Touch {
        Touch { depth, normal: Vector3::z(), point, velocity }
    }

    #[test]
    fn the_normal_force_never_pulls() {
        let p = ContactParams::default();
        let law = ContactLaw::new(p);
        let mut anchor = None;
        let f =
            law.force(&touch(1e-3, Vector3::new(0.0, 0.0, 10.0), Vector3::zeros()), &mut anchor).0;
        assert_eq!(f.z, 0.0);
        let f = law.force(&touch(1e-3, Vector3::zeros(), Vector3::zeros()), &mut anchor).0;
        assert!((f.z - p.stiffness * 1e-3f64.powf(1.5)).abs() < 1e-9);
    }

    #[test]
    fn friction_sticks_below_the_cap_and_drags_the_anchor_above_it() {
        let p = ContactParams::default();
        let law = ContactLaw::new(p);
        let mut anchor = Some(Vector3::zeros());
        let normal = p.stiffness * 1e-3f64.powf(1.5);
        let small = Vector3::new(0.1 * p.friction * normal / p.tangential_stiffness, 0.0, 0.0);
        let f = law.force(&touch(1e-3, Vector3::zeros(), small), &mut anchor).0;
        assert!((f.x + 0.1 * p.friction * normal).abs() < 1e-9 && anchor == Some(Vector3::zeros()));
        let f = law.force(&touch(1e-3, Vector3::zeros(), small * 100.0), &mut anchor).0;
        assert!((f.x + p.friction * normal).abs() < 1e-9, "{f:?}");
        let moved = anchor.unwrap();
        assert!(
            (small.x * 100.0 - moved.x - p.friction * normal / p.tangential_stiffness).abs()
                < 1e-12
        );
    }

    #[test]
    fn a_light_body_gets_stable_gains_and_a_heavy_one_keeps_the_law() {
        let (params, dt) = (ContactParams::load_default(), 5e-4);
        for mass in [0.01, 0.1, 1.0, 5.0, 10.0, 28.0, 30.0, 60.0] {
            // The rate of a 0.6 x 0.3 x 0.2 m box on its bottom-face grid (payload.rs).
            let rate = 25.344 / mass;
            let law = ContactLaw::for_body(params, Rates::uniform(rate), dt);
            let stick = (law.stick_stiffness * dt * dt + 2.0 * law.stick_damping * dt) * rate;
            assert!(stick <= STICK_BOUND * (1.0 + 1e-12), "{mass} kg: a + 2 b = {stick}");
            assert!(
                (law.max_normal_damping * rate * dt - NORMAL_DAMPING_BOUND).abs() < 1e-12,
                "{mass} kg"
            );
            // Both stick gains scale together, and only they and the normal damping's cap change.
            let scale = law.stick_stiffness / params.tangential_stiffness;
            assert!(
                (law.stick_damping / params.tangential_damping - scale).abs() < 1e-12,
                "{mass} kg"
            );
            assert_eq!(law.params, params);
            assert_eq!(scale == 1.0, mass >= 30.0, "{mass} kg: stick gains scaled by {scale}");
        }
    }

    #[test]
    fn beyond_its_stiffness_bound_the_normal_force_grows_linearly_and_continuously() {
        let (params, dt, rate) = (ContactParams::load_default(), 5e-4, 25.344 / 0.1);
        let law = ContactLaw::for_body(params, Rates::uniform(rate), dt);
        let d = law.linear_from;
        assert!(d > 0.0 && d < 1e-3, "a 100 g box turns linear at {d} m");
        // At the bound the Hertz stiffness p k d^(p-1) equals the linear one, and the force is
        // continuous.
        let hertz = |d: f64| params.stiffness * d.powf(params.exponent);
        assert!(
            (params.exponent * params.stiffness * d.sqrt() - law.max_normal_stiffness).abs()
                < 1e-6 * law.max_normal_stiffness
        );
        assert!((law.spring(d) - hertz(d)).abs() < 1e-9 * hertz(d));
        assert!((law.spring(d * (1.0 + 1e-9)) - hertz(d)).abs() < 1e-6 * hertz(d));
        // Beyond it, the force grows at that stiffness, below Hertz's.
        let deeper = 3.0 * d;
        assert!(
            (law.spring(deeper) - (hertz(d) + law.max_normal_stiffness * 2.0 * d)).abs()
                < 1e-9 * hertz(deeper)
        );
        assert!(law.spring(deeper) < hertz(deeper));
        // Below it, and for the robot's unchanged law everywhere, Hertz.
        assert!((law.spring(0.5 * d) - hertz(0.5 * d)).abs() < 1e-12 * hertz(0.5 * d));
        assert!(
            (ContactLaw::new(params).spring(deeper) - hertz(deeper)).abs() < 1e-12 * hertz(deeper)
        );
    }

    #[test]
    fn the_normal_damping_cap_lowers_only_the_damping() {
        let params = ContactParams::default();
        let law = ContactLaw { max_normal_damping: 10.0, ..ContactLaw::new(params) };
        let (depth, approach): (f64, _) = (1e-3, Vector3::new(0.0, 0.0, -1.0));
        let spring = params.stiffness * depth.powf(1.5);
        let f = law.force(&touch(depth, approach, Vector3::zeros()), &mut None).0;
        assert!((f.z - (spring + 10.0)).abs() < 1e-9, "{f:?}");
        let f =
            ContactLaw::new(params).force(&touch(depth, approach, Vector3::zeros()), &mut None).0;
        assert!((f.z - spring * (1.0 + params.damping)).abs() < 1e-9, "{f:?}");
    }
}
