//! The one fall rule: when a robot in the loop has fallen.

use sim::{Plant, PointKind};

/// A tilt of the torso's up axis from the vertical past this is a fall (rad): 45 degrees.
pub const MAX_TILT: f64 = std::f64::consts::FRAC_PI_4;

/// A torso whose origin comes lower above the ground than this fraction of its standing
/// height has fallen.
pub const MIN_HEIGHT_FRACTION: f64 = 0.5;

/// Why the robot on `plant` has fallen, if it has: a point of the torso (a corner of one of
/// its collision boxes) touched the ground, its up axis tilted past [`MAX_TILT`], or its
/// origin came below [`MIN_HEIGHT_FRACTION`] of `standing_height` above the ground.
pub fn fall(plant: &Plant, standing_height: f64) -> Option<String> {
    let torso = plant
        .contact_points()
        .iter()
        .zip(plant.ground_contacts())
        .find(|(p, r)| p.joint == 0 && p.kind == PointKind::BoxCorner && r.in_contact);
    if let Some((_, report)) = torso {
        return Some(format!("the torso touched the ground ({})", report.name));
    }
    let q = plant.q();
    // The torso's up axis in the world: the third column of R(q), whose z is 1 - 2(x^2 + y^2).
    let up_z = 1.0 - 2.0 * (q[3] * q[3] + q[4] * q[4]);
    let tilt = up_z.clamp(-1.0, 1.0).acos();
    if tilt > MAX_TILT {
        return Some(format!("the torso tipped {:.0} degrees", tilt.to_degrees()));
    }
    let height = plant.base_height()?;
    let lowest = MIN_HEIGHT_FRACTION * standing_height;
    (height < lowest).then(|| {
        format!("the torso came down to {height:.3} m above the ground (below half its standing {standing_height:.3} m)")
    })
}
