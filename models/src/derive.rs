//! A [`Description`] derived from a bare URDF, by the rules of `models/README.md` ("Deriving a
//! description from a bare URDF"). Nothing here reads a joint's name or relies on the joints'
//! order: the legs, their names and their postures come from the tree's shape and geometry.
//! Each refusal names what it found and what is missing.

use nalgebra::{Matrix2, Matrix3x2, Matrix6xX};
use roxmltree::Document;
use spatial::{
    Data, FrameKind, GeometryRole, JointKind, Model, ReferenceFrame, SE3, Shape, Vector3,
};

use crate::{Description, Error, LEG_NAMES, Leg, Result, TopFace, TorsoModel, UrdfSource};

/// How deep a derived standing posture puts each foot below its hip-flexion joint, at least, as
/// a fraction of the straight leg's reach (hip-flexion axis to knee axis plus knee axis to
/// foot).
///
/// 0.75 bends a leg of equal thigh and shank by 83 degrees at the knee (hip 0.72 rad, knee
/// 1.45 rad). The robots built in stand between 0.70 (Solo12 at 0.8 / -1.6 rad), 0.73 (Go1
/// and A1 at 0.8 / -1.5, HyQ at 0.75 / -1.5) and 0.80-0.85 (ANYmal C at 0.5 / -1.0 to
/// 0.4 / -0.8), and a bent knee leaves the controller room to raise and lower the torso. Where
/// the joints are too weak for that crouch ([`STANDING_EFFORT`]), the legs straighten.
pub const STANDING_REACH: f64 = 0.75;

/// The straightest a derived standing posture goes, as a fraction of the reach.
pub const MAX_STANDING_REACH: f64 = 0.95;

/// The strength a derived posture asks of the legs: a foot carrying `.0` times the robot's
/// weight (a diagonal pair holding it with a load of 30 % of its mass) may need at most `.1` of
/// each of its leg's joints' effort limits, leaving the rest for the trot's dynamics. From
/// [`STANDING_REACH`] up to [`MAX_STANDING_REACH`], the posture straightens in steps of 0.01 of
/// the reach until it does; where no posture does (a joint whose load the bend does not
/// change, as ANYmal C's abduction under its outboard feet), it keeps [`STANDING_REACH`]'s
/// crouch, since straightening would buy nothing. HyQ, whose 150 N m knees carry 87 kg, stands
/// at 0.85; the other built-in robots at 0.75.
pub const STANDING_EFFORT: (f64, f64) = (0.65, 0.7);

/// A collision sphere whose centre is this close to the foot frame is the foot (m).
const FOOT_AT_FRAME: f64 = 1e-3;
/// The last resort for the foot radius: this fraction of the shank (knee to foot).
const FOOT_RADIUS_PER_SHANK: f64 = 0.1;
/// The standing posture must put the foot this close to its target (m).
const TARGET_TOLERANCE: f64 = 1e-9;
/// Damping of the least-squares steps (m): small beside a leg's Jacobian, whose singular
/// values are tenths of a metre per radian away from a straight knee.
const DAMPING: f64 = 1e-4;
/// The longest step of one iteration (rad).
const MAX_STEP: f64 = 0.5;
const MAX_ITERATIONS: usize = 200;

/// A leg as the tree shows it: the model indices of its three joints, from the torso down,
/// and of its foot frame.
#[derive(Clone, Copy, Debug)]
struct Chain {
    joints: [usize; 3],
    foot: usize,
}

/// The description of the URDF `source`, loaded as `model` with a free-flyer, named `name`.
pub(crate) fn derive(name: &str, source: UrdfSource, model: &Model) -> Result<Description> {
    let chains = name_by_position(model, find_chains(model)?)?;
    let radii = {
        let text = crate::description::urdf_text(&source)?;
        let document =
            Document::parse(&text).map_err(|e| Error::Urdf(spatial::Error::Urdf(e.to_string())))?;
        let kin = Kinematics::neutral(model)?;
        let mut radii = [0.0; 4];
        for (radius, chain) in radii.iter_mut().zip(&chains) {
            *radius = foot_radius(&kin, &document, chain)?;
        }
        radii
    };
    let (standing, standing_height) = stand(model, &chains, &radii)?;
    let legs = std::array::from_fn(|k| Leg {
        name: LEG_NAMES[k].to_string(),
        joints: chains[k].joints.map(|j| model.joints()[j].name.clone()),
        foot: model.frames()[chains[k].foot].name.clone(),
        foot_radius: radii[k],
        standing: standing[k],
        effort: None,
        range: None,
    });
    Ok(Description {
        name: name.to_string(),
        urdf: source,
        legs,
        standing_height,
        top_face: top_face(model)?,
        contact_spheres: Vec::new(),
        torso_model: TorsoModel::WholeBody,
        controller: serde_json::Map::new(),
    })
}

// ---------------------------------------------------------------------------------------------
// Rule 1: the legs are the chains hanging from the free-flyer's body.

/// The four legs, in the model's order, each checked: a chain of three joints of one
/// coordinate each, ending at a foot.
fn find_chains(model: &Model) -> Result<Vec<Chain>> {
    if !model.has_floating_base() {
        return Err(Error::Model("the model has no free-flyer".into()));
    }
    let joints = model.joints();
    if let Some(j) = joints.iter().skip(1).find(|j| j.kind == JointKind::FreeFlyer) {
        return Err(Error::Model(format!(
            "joint '{}' is a floating joint below '{}': two floating bases, and a leg's joints \
             each move one coordinate",
            j.name, joints[0].name
        )));
    }
    let children = children(model);
    let mut chains = Vec::new();
    for &first in &children[0] {
        chains.push(leg_of_chain(model, &walk(model, &children, first)?)?);
    }
    if chains.len() != 4 {
        let firsts: Vec<String> =
            chains.iter().map(|c| format!("'{}'", joints[c.joints[0]].name)).collect();
        return Err(Error::Model(format!(
            "found {} legs (chains of three moving joints from the torso), starting at {}: a \
             quadruped needs four",
            chains.len(),
            if firsts.is_empty() { "none".to_string() } else { firsts.join(", ") }
        )));
    }
    Ok(chains)
}

/// The child joints of each joint.
fn children(model: &Model) -> Vec<Vec<usize>> {
    let mut children = vec![Vec::new(); model.joints().len()];
    for (k, joint) in model.joints().iter().enumerate() {
        if let Some(parent) = joint.parent {
            children[parent].push(k);
        }
    }
    children
}

/// The joints from `first` down to the end of its subtree, refused where the subtree
/// branches.
fn walk(model: &Model, children: &[Vec<usize>], first: usize) -> Result<Vec<usize>> {
    let mut chain = vec![first];
    loop {
        let last = chain[chain.len() - 1];
        match children[last].as_slice() {
            [] => return Ok(chain),
            [next] => chain.push(*next),
            many => {
                return Err(Error::Model(format!(
                    "the chain from '{}' branches at '{}' into {}: a leg is a chain",
                    model.joints()[first].name,
                    model.joints()[last].name,
                    names(model, many)
                )));
            }
        }
    }
}

/// The leg that the chain `joints` makes, or why it makes none.
fn leg_of_chain(model: &Model, joints: &[usize]) -> Result<Chain> {
    let first = &model.joints()[joints[0]].name;
    let listed = names(model, joints);
    match joints.len() {
        1 => Err(Error::Model(format!(
            "joint '{first}' moves but belongs to no leg (it is a chain of one moving joint; a \
             leg has three): the loop drives the twelve leg joints alone"
        ))),
        2 => Err(Error::Model(format!(
            "'{first}' starts a chain of 2 moving joints ({listed}): a leg needs three"
        ))),
        3 => {
            if let Some(&j) = joints.iter().find(|&&j| model.joints()[j].nq() != 1) {
                let joint = &model.joints()[j];
                return Err(Error::Model(format!(
                    "joint '{}' of the leg {listed} is a {} joint moving {} coordinates: a \
                     leg's joints each move one",
                    joint.name,
                    joint.kind.name(),
                    joint.nq()
                )));
            }
            let joints = [joints[0], joints[1], joints[2]];
            Ok(Chain { joints, foot: foot(model, &joints)? })
        }
        n => Err(Error::Model(format!(
            "'{first}' starts a chain of {n} moving joints ({listed}): the controller drives \
             three per leg"
        ))),
    }
}

/// Rule 2, the foot: of the frames the leg's last joint carries (its links and merged fixed
/// joints), the farthest from that joint's origin; a link wins a tie with the fixed joint
/// that places it.
fn foot(model: &Model, joints: &[usize; 3]) -> Result<usize> {
    let last = joints[2];
    let distance = |k: usize| model.frames()[k].placement.translation.norm();
    let rank = |k: usize| (distance(k), model.frames()[k].kind == FrameKind::Body);
    let carried = model.frames().iter().enumerate().filter(|(_, f)| {
        f.parent_joint == Some(last) && matches!(f.kind, FrameKind::Body | FrameKind::FixedJoint)
    });
    let mut best: Option<usize> = None;
    for (k, _) in carried {
        let better = best.is_none_or(|b| {
            let ((d, body), (db, body_b)) = (rank(k), rank(b));
            d > db + 1e-12 || ((d - db).abs() <= 1e-12 && body && !body_b)
        });
        if better {
            best = Some(k);
        }
    }
    match best {
        Some(k) if distance(k) > 1e-9 => Ok(k),
        _ => Err(Error::Model(format!(
            "the leg of {} has no leaf: no frame beyond its last joint '{}' (its foot is the \
             frame that joint carries farthest from its origin)",
            names(model, joints),
            model.joints()[last].name
        ))),
    }
}

// ---------------------------------------------------------------------------------------------
// Rule 3: names by position.

/// The chains in [`LEG_NAMES`] order: at the neutral configuration a foot with x > 0 in the
/// base frame is a front foot, one with y > 0 a left foot, one leg to each quadrant.
fn name_by_position(model: &Model, chains: Vec<Chain>) -> Result<[Chain; 4]> {
    let kin = Kinematics::neutral(model)?;
    let mut slots: [Option<Chain>; 4] = [None; 4];
    let mut positions = Vec::new();
    for chain in &chains {
        let p = kin.frame(chain.foot)?;
        let (foot, first) =
            (&model.frames()[chain.foot].name, &model.joints()[chain.joints[0]].name);
        positions.push(format!("'{foot}' (of '{first}') at {}", xyz(&p)));
        let quadrant = match (p.x.partial_cmp(&0.0), p.y.partial_cmp(&0.0)) {
            (Some(x), Some(y)) if x.is_ne() && y.is_ne() => {
                Some(usize::from(x.is_lt()) * 2 + usize::from(y.is_lt()))
            }
            _ => None,
        };
        match quadrant {
            Some(q) if slots[q].is_none() => slots[q] = Some(*chain),
            _ => slots = [None; 4],
        }
    }
    match slots {
        [Some(fl), Some(fr), Some(rl), Some(rr)] => Ok([fl, fr, rl, rr]),
        _ => Err(Error::Model(format!(
            "the feet are not one to each quadrant of the base frame (x > 0 front, y > 0 left) at \
             the neutral configuration: {}",
            positions.join(", ")
        ))),
    }
}

// ---------------------------------------------------------------------------------------------
// Rule 4 and 5: the standing posture and height.

/// Each leg's standing posture and the torso's standing height: abduction at 0 (or nearest
/// inside its limits), each foot directly below its hip-flexion joint with its lateral offset
/// from it kept, and the foot spheres' bottoms on one level, as low as the leg that reaches
/// least reaches at [`STANDING_REACH`], or higher where the legs need it ([`STANDING_EFFORT`]).
fn stand(model: &Model, chains: &[Chain; 4], radii: &[f64; 4]) -> Result<([[f64; 3]; 4], f64)> {
    let mut kin = Kinematics::neutral(model)?;
    for chain in chains {
        let abduction = &model.joints()[chain.joints[0]];
        kin.set(chain.joints[0], 0.0_f64.clamp(abduction.limits.lower, abduction.limits.upper));
    }
    kin.update()?;
    let start = kin.q.clone();
    let steps = ((MAX_STANDING_REACH - STANDING_REACH) / 0.01).round() as usize;
    for step in 0..=steps {
        let fraction = STANDING_REACH + 0.01 * step as f64;
        let found = stand_at(&mut kin, &start, chains, radii, fraction)?;
        if strong_enough(&mut kin, chains, &found.0)? {
            return Ok(found);
        }
    }
    stand_at(&mut kin, &start, chains, radii, STANDING_REACH)
}

/// [`stand`] at one fraction of the reach, from the configuration `start`.
fn stand_at(
    kin: &mut Kinematics,
    start: &[f64],
    chains: &[Chain; 4],
    radii: &[f64; 4],
    fraction: f64,
) -> Result<([[f64; 3]; 4], f64)> {
    kin.q.copy_from_slice(start);
    kin.update()?;
    let mut height = f64::INFINITY;
    for (chain, radius) in chains.iter().zip(radii) {
        let hip = kin.origin(chain.joints[1]);
        height = height.min(-hip.z + fraction * reach(kin, chain)? + radius);
    }
    let mut postures = [[0.0; 3]; 4];
    for (k, chain) in chains.iter().enumerate() {
        kin.q.copy_from_slice(start);
        kin.update()?;
        let (hip, foot) = (kin.origin(chain.joints[1]), kin.frame(chain.foot)?);
        let target = Vector3::new(hip.x, foot.y, radii[k] - height);
        postures[k] = solve_leg(kin, start, LEG_NAMES[k], chain, &target)?;
    }
    Ok((postures, height))
}

/// Whether every leg at `postures` holds its share of the weight within the effort it may use
/// ([`STANDING_EFFORT`]): the static torques `J^T f` of a vertical foot force.
fn strong_enough(
    kin: &mut Kinematics,
    chains: &[Chain; 4],
    postures: &[[f64; 3]; 4],
) -> Result<bool> {
    let (share, effort) = STANDING_EFFORT;
    let force = share * kin.model.total_mass() * kin.model.gravity().norm();
    for (chain, posture) in chains.iter().zip(postures) {
        for (&j, &value) in chain.joints.iter().zip(posture) {
            kin.set(j, value);
        }
    }
    kin.update()?;
    for chain in chains {
        kin.foot_jacobian(chain)?;
        for &j in &chain.joints {
            let joint = &kin.model.joints()[j];
            let torque = force * kin.jacobian[(2, joint.idx_v)];
            if torque.abs() > effort * joint.limits.effort {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// The straight leg's reach: hip-flexion axis to knee axis plus knee axis to foot, measured
/// across the hip-flexion axis (offsets along it, sideways, do not lengthen the leg).
fn reach(kin: &Kinematics, chain: &Chain) -> Result<f64> {
    let [_, hip, knee] = chain.joints;
    let (h, k, f) = (kin.origin(hip), kin.origin(knee), kin.frame(chain.foot)?);
    let across = |d: Vector3| match kin.axis(hip) {
        Some(n) => (d - n * n.dot(&d)).norm(),
        None => d.norm(),
    };
    Ok(across(k - h) + across(f - k))
}

/// The posture that puts the foot of `chain` at `target`, from `start` (abduction set): the
/// knee towards the torso's centre (front knees behind the hip-foot line, rear knees in front
/// of it), or the other way where the limits forbid that.
fn solve_leg(
    kin: &mut Kinematics,
    start: &[f64],
    leg: &str,
    chain: &Chain,
    target: &Vector3,
) -> Result<[f64; 3]> {
    let front = leg.starts_with('F'); // FL or FR
    // A solution for each bend, `behind` first: its posture and the joint outside its limits.
    let mut found: [Option<([f64; 3], Option<usize>)>; 2] = [None, None];
    let mut closest = f64::INFINITY;
    for seed in [[0.0, 1.5], [0.0, -1.5], [0.8, -1.6], [-0.8, 1.6], [1.6, 1.0], [-1.6, -1.0]] {
        kin.q.copy_from_slice(start);
        kin.set(chain.joints[1], seed[0]);
        kin.set(chain.joints[2], seed[1]);
        descend(kin, chain, target)?;
        for &j in &chain.joints[1..] {
            kin.set(j, into_limits(kin.model, j, kin.get(j)));
        }
        kin.update()?;
        let miss = (kin.frame(chain.foot)? - target).norm();
        closest = closest.min(miss);
        if miss > TARGET_TOLERANCE {
            continue;
        }
        let side = usize::from(!knee_behind(kin, chain)?);
        let posture = chain.joints.map(|j| kin.get(j));
        let outside = chain.joints.into_iter().find(|&j| !inside(kin.model, j, kin.get(j)));
        if found[side].is_none_or(|(_, o)| o.is_some() && outside.is_none()) {
            found[side] = Some((posture, outside));
        }
    }
    let preferred = if front { [0, 1] } else { [1, 0] };
    for side in preferred {
        if let Some((posture, None)) = found[side] {
            return Ok(posture);
        }
    }
    Err(no_posture(kin.model, leg, chain, target, &found, closest))
}

/// Why no posture of `found` (per bend, knee behind first) will do.
fn no_posture(
    model: &Model,
    leg: &str,
    chain: &Chain,
    target: &Vector3,
    found: &[Option<([f64; 3], Option<usize>)>; 2],
    closest: f64,
) -> Error {
    let joints = names(model, &chain.joints);
    let mut why = Vec::new();
    for (side, bend) in found.iter().zip(["knee behind", "knee in front"]) {
        if let Some((posture, Some(j))) = side {
            let k = chain.joints.iter().position(|x| x == j).unwrap_or(0);
            let l = model.joints()[*j].limits;
            why.push(format!(
                "with the {bend} it needs '{}' = {:.4}, outside its limits [{}, {}]",
                model.joints()[*j].name,
                posture[k],
                l.lower,
                l.upper
            ));
        }
    }
    Error::Model(if why.is_empty() {
        format!(
            "leg {leg} ({joints}) cannot put its foot at its standing target {} in the base \
             frame: the closest it comes is {closest:.3e} m",
            xyz(target)
        )
    } else {
        format!(
            "leg {leg} ({joints}) has no standing posture inside its limits: {}",
            why.join("; ")
        )
    })
}

/// Damped least squares on the foot's position over the leg's hip-flexion and knee joints,
/// from the configuration in `kin`, until the foot is within a picometre of `target` or the
/// iterations run out.
fn descend(kin: &mut Kinematics, chain: &Chain, target: &Vector3) -> Result<()> {
    let [_, hip, knee] = chain.joints;
    let columns = [hip, knee].map(|j| kin.model.joints()[j].idx_v);
    for _ in 0..MAX_ITERATIONS {
        kin.foot_jacobian(chain)?;
        let error =
            target - spatial::frame_placement(kin.model, &kin.data, chain.foot)?.translation;
        if error.norm() < 1e-12 {
            break;
        }
        let j = Matrix3x2::from_fn(|r, c| kin.jacobian[(r, columns[c])]);
        let normal = j.transpose() * j + Matrix2::identity() * DAMPING.powi(2);
        let step = normal.cholesky().map(|c| c.solve(&(j.transpose() * error))).unwrap_or_default();
        let step = step * (MAX_STEP / step.norm()).min(1.0);
        kin.set(hip, kin.get(hip) + step[0]);
        kin.set(knee, kin.get(knee) + step[1]);
    }
    Ok(())
}

/// Whether the knee joint's origin is behind (x smaller than) the line from the hip-flexion
/// joint's origin to the foot, at the configuration in `kin` (updated).
fn knee_behind(kin: &Kinematics, chain: &Chain) -> Result<bool> {
    let (h, k, f) =
        (kin.origin(chain.joints[1]), kin.origin(chain.joints[2]), kin.frame(chain.foot)?);
    let t = if (f.z - h.z).abs() > 1e-12 { (k.z - h.z) / (f.z - h.z) } else { 0.0 };
    Ok(k.x < h.x + t * (f.x - h.x))
}

/// A revolute joint's angle moved by whole turns into its limits, nearest 0 (the angle wrapped
/// into (-pi, pi] where no turn fits); other joints' values as they are.
fn into_limits(model: &Model, joint: usize, value: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if !matches!(model.joints()[joint].kind, JointKind::Revolute { .. }) {
        return value;
    }
    let wrapped = value - TAU * ((value - PI) / TAU).ceil();
    let turns = (-3..=3).map(|n| wrapped + TAU * f64::from(n));
    turns
        .filter(|&v| inside(model, joint, v))
        .min_by(|a, b| a.abs().total_cmp(&b.abs()))
        .unwrap_or(wrapped)
}

fn inside(model: &Model, joint: usize, value: f64) -> bool {
    let l = model.joints()[joint].limits;
    (l.lower..=l.upper).contains(&value)
}

// ---------------------------------------------------------------------------------------------
// Rule 6: the foot radius.

/// The foot's radius: a collision sphere of the foot's body centred at the foot frame; or the
/// sphere about the foot frame inscribed in a collision sphere that holds the frame off its
/// centre; or the solid sphere of the foot link's own mass and inertia (from the URDF text,
/// since the model merges the link into the shank); or a tenth of the shank.
fn foot_radius(kin: &Kinematics, urdf: &Document, chain: &Chain) -> Result<f64> {
    let model = kin.model;
    let last = chain.joints[2];
    let foot = model.frames()[chain.foot].placement.translation;
    let spheres = model.geometries().iter().filter_map(|g| {
        let frame = &model.frames()[g.frame];
        match g.shape {
            Shape::Sphere { radius }
                if g.role == GeometryRole::Collision && frame.parent_joint == Some(last) =>
            {
                Some((((frame.placement * g.placement).translation - foot).norm(), radius))
            }
            _ => None,
        }
    });
    if let Some((offset, radius)) = spheres.min_by(|a, b| a.0.total_cmp(&b.0)) {
        if offset <= FOOT_AT_FRAME {
            return Ok(radius);
        }
        if offset < radius {
            return Ok(radius - offset);
        }
    }
    if let Some(radius) = inertial_sphere(urdf, &model.frames()[chain.foot].name) {
        return Ok(radius);
    }
    let shank = (kin.frame(chain.foot)? - kin.origin(last)).norm();
    Ok(FOOT_RADIUS_PER_SHANK * shank)
}

/// The radius of the homogeneous solid sphere with the mass and mean principal moment of link
/// `link`'s `<inertial>` (`I = 2 m r^2 / 5`), if the link has one whose centre of mass is
/// within half that radius of the link's origin (a ball at the foot frame, not a shank).
fn inertial_sphere(urdf: &Document, link: &str) -> Option<f64> {
    let node = urdf
        .root_element()
        .children()
        .find(|n| n.has_tag_name("link") && n.attribute("name") == Some(link))?;
    let inertial = node.children().find(|n| n.has_tag_name("inertial"))?;
    let child = |tag: &str| inertial.children().find(|n| n.has_tag_name(tag));
    let number = |node: roxmltree::Node, key: &str| node.attribute(key)?.trim().parse::<f64>().ok();
    let mass = number(child("mass")?, "value")?;
    let inertia = child("inertia")?;
    let trace = ["ixx", "iyy", "izz"].iter().map(|k| number(inertia, k)).sum::<Option<f64>>()?;
    let com: Vec<f64> = match child("origin").and_then(|o| o.attribute("xyz")) {
        Some(xyz) => xyz.split_whitespace().map(|c| c.parse().ok()).collect::<Option<_>>()?,
        None => vec![0.0; 3],
    };
    let radius = (5.0 * trace / 3.0 / (2.0 * mass)).sqrt();
    let com_offset = com.iter().map(|c| c * c).sum::<f64>().sqrt();
    (mass > 0.0 && radius.is_finite() && radius > 0.0 && com_offset <= radius / 2.0)
        .then_some(radius)
}

// ---------------------------------------------------------------------------------------------
// Rule 7: the top face.

/// Where a load lands: the top face of the base body's collision box (axes along the base
/// frame's) with the largest top face; without one, of the homogeneous box with the base
/// body's mass and inertia, centred at its centre of mass.
fn top_face(model: &Model) -> Result<TopFace> {
    let mut best: Option<(Vector3, Vector3)> = None;
    for g in model.geometries() {
        let frame = &model.frames()[g.frame];
        let (Shape::Box { size }, GeometryRole::Collision, Some(0)) =
            (&g.shape, g.role, frame.parent_joint)
        else {
            continue;
        };
        let placement: SE3 = frame.placement * g.placement;
        let Some(extent) = aligned_extent(&placement, size) else { continue };
        if best.is_none_or(|(_, e)| extent.x * extent.y > e.x * e.y) {
            best = Some((placement.translation, extent));
        }
    }
    let (centre, extent) = match best {
        Some(found) => found,
        None => inertia_box(model)?,
    };
    Ok(TopFace {
        center: [centre.x, centre.y, centre.z + extent.z / 2.0],
        size: [extent.x, extent.y],
        depth: extent.z / 2.0,
        load: None,
    })
}

/// The extent along the base axes of a box of `size` at `placement`, if its axes lie along
/// the base axes (its rotation a signed permutation).
fn aligned_extent(placement: &SE3, size: &Vector3) -> Option<Vector3> {
    let r = placement.rotation.abs();
    let aligned = r.iter().all(|&v| v < 1e-9 || (v - 1.0).abs() < 1e-9);
    aligned.then(|| r * size)
}

/// The centre and side lengths of the homogeneous box with the base body's mass and the
/// diagonal of its rotational inertia about its centre of mass (base axes):
/// `Ixx = m (b^2 + c^2) / 12`, so `a^2 = 6 (Iyy + Izz - Ixx) / m` and so on.
fn inertia_box(model: &Model) -> Result<(Vector3, Vector3)> {
    let inertia = &model.joints()[0].inertia;
    let (m, i) = (inertia.mass(), inertia.rotational_at_com());
    let side = |a: usize, b: usize, c: usize| 6.0 * (i[(b, b)] + i[(c, c)] - i[(a, a)]) / m;
    let squares = Vector3::new(side(0, 1, 2), side(1, 2, 0), side(2, 0, 1));
    // A massless base makes them infinite or NaN.
    if !squares.iter().all(|&s| s.is_finite() && s > 0.0) {
        return Err(Error::Model(format!(
            "the base body has no collision box aligned with its axes, and its inertia (mass \
             {m} kg, diagonal {:?} kg m^2) is no box's: give the top face by hand",
            [i[(0, 0)], i[(1, 1)], i[(2, 2)]]
        )));
    }
    Ok((inertia.com(), squares.map(f64::sqrt)))
}

// ---------------------------------------------------------------------------------------------
// Helpers.

/// Forward kinematics of the model with the base at the origin, level, so that world
/// coordinates are base-frame coordinates.
struct Kinematics<'m> {
    model: &'m Model,
    data: Data,
    q: Vec<f64>,
    jacobian: Matrix6xX<f64>,
}

impl<'m> Kinematics<'m> {
    /// At the neutral configuration, updated.
    fn neutral(model: &'m Model) -> Result<Self> {
        let mut q = vec![0.0; model.nq()];
        spatial::neutral(model, &mut q)?;
        let jacobian = Matrix6xX::zeros(model.nv());
        let mut kin = Kinematics { model, data: Data::new(model), q, jacobian };
        kin.update()?;
        Ok(kin)
    }

    /// Sets the coordinate of one-coordinate joint `joint`; [`Kinematics::update`] follows.
    fn set(&mut self, joint: usize, value: f64) {
        self.q[self.model.joints()[joint].idx_q] = value;
    }

    fn get(&self, joint: usize) -> f64 {
        self.q[self.model.joints()[joint].idx_q]
    }

    fn update(&mut self) -> Result<()> {
        Ok(spatial::forward_kinematics(self.model, &mut self.data, &self.q)?)
    }

    /// The origin of joint `joint`'s frame.
    fn origin(&self, joint: usize) -> Vector3 {
        self.data.joint_placements()[joint].translation
    }

    /// The axis of revolute joint `joint`, in base axes.
    fn axis(&self, joint: usize) -> Option<Vector3> {
        match self.model.joints()[joint].kind {
            JointKind::Revolute { axis } => {
                Some(self.data.joint_placements()[joint].rotation * axis)
            }
            _ => None,
        }
    }

    /// Fills `jacobian` with the foot of `chain`'s frame Jacobian (LOCAL_WORLD_ALIGNED) at the
    /// current configuration.
    fn foot_jacobian(&mut self, chain: &Chain) -> Result<()> {
        let frame = ReferenceFrame::LocalWorldAligned;
        spatial::compute_frame_jacobian(
            self.model,
            &mut self.data,
            &self.q,
            chain.foot,
            frame,
            &mut self.jacobian,
        )?;
        Ok(())
    }

    /// The position of frame `frame`.
    fn frame(&self, frame: usize) -> Result<Vector3> {
        Ok(spatial::frame_placement(self.model, &self.data, frame)?.translation)
    }
}

/// The names of joints `joints`, quoted, separated by commas.
fn names(model: &Model, joints: &[usize]) -> String {
    let quoted: Vec<String> =
        joints.iter().map(|&j| format!("'{}'", model.joints()[j].name)).collect();
    quoted.join(", ")
}

fn xyz(p: &Vector3) -> String {
    format!("({:.4}, {:.4}, {:.4})", p.x, p.y, p.z)
}
