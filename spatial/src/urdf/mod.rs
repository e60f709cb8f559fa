//! URDF text to [`Model`], the way Pinocchio reads it.
//!
//! - Joint order: depth first from the root link, the child joints of each link taken in byte
//!   order of their names (urdfdom keeps them in a sorted map).
//! - With [`Root::FreeFlyer`] a free-flyer joint called `root_joint` carries the root link;
//!   with [`Root::Fixed`] the root link is welded to the world and its inertia takes no part in
//!   dynamics.
//! - A `fixed` joint is merged: its child's inertia joins the parent body and the joint and the
//!   child link become frames.
//! - `continuous` is an unbounded revolute joint (q = `(cos, sin)`); `floating` is a
//!   free-flyer; `planar` is refused. A `<mimic>` tag is ignored: the joint is independent, as
//!   in Pinocchio's default loading.
//! - Visual and collision shapes are kept in [`Model::geometries`].

mod parse;

use std::collections::{HashMap, HashSet};
use std::path::Path;

use crate::algebra::SE3;
use crate::model::{FrameKind, Geometry, InertiaCheck, JointKind, JointLimits, ModelBuilder};
use crate::{Error, Model, Result};
use parse::{JointSpec, JointType, LinkSpec, RobotSpec};

/// How the URDF's root link is attached to the world.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Root {
    /// Welded to the world.
    Fixed,
    /// Free to move: a free-flyer joint `root_joint` is added.
    FreeFlyer,
}

/// Reads a model from URDF text. A link whose inertia is not physical loads, and is named in
/// [`Model::warnings`], as Pinocchio loads it; [`from_str_with`] can refuse it instead.
pub fn from_str(xml: &str, root: Root) -> Result<Model> {
    from_str_with(xml, root, InertiaCheck::Warn)
}

/// Reads a model from URDF text, with a choice of what to do with a link whose inertia is not
/// physical.
pub fn from_str_with(xml: &str, root: Root, inertia_check: InertiaCheck) -> Result<Model> {
    let robot = parse::robot(xml)?;
    build(&robot, root, inertia_check)
}

/// Reads a model from a URDF file, warning of links whose inertia is not physical (see
/// [`from_str`]).
pub fn from_path(path: impl AsRef<Path>, root: Root) -> Result<Model> {
    from_path_with(path, root, InertiaCheck::Warn)
}

/// Reads a model from a URDF file, with a choice of what to do with a link whose inertia is
/// not physical.
pub fn from_path_with(
    path: impl AsRef<Path>,
    root: Root,
    inertia_check: InertiaCheck,
) -> Result<Model> {
    let path = path.as_ref();
    let xml = std::fs::read_to_string(path)
        .map_err(|e| Error::Urdf(format!("cannot read {}: {e}", path.display())))?;
    from_str_with(&xml, root, inertia_check)
}

/// The tree walk that turns parsed links and joints into a model.
fn build(robot: &RobotSpec, root: Root, inertia_check: InertiaCheck) -> Result<Model> {
    let links: HashMap<&str, &LinkSpec> =
        robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
    let mut children: HashMap<&str, Vec<&JointSpec>> = HashMap::new();
    let mut parent_of: HashMap<&str, &JointSpec> = HashMap::new();
    for joint in &robot.joints {
        for link in [&joint.parent, &joint.child] {
            if !links.contains_key(link.as_str()) {
                return Err(Error::Urdf(format!(
                    "joint '{}' names link '{link}', which does not exist",
                    joint.name
                )));
            }
        }
        if let Some(first) = parent_of.insert(&joint.child, joint) {
            return Err(Error::Urdf(format!(
                "link '{}' has two parent joints, '{}' and '{}'",
                joint.child, first.name, joint.name
            )));
        }
        children.entry(joint.parent.as_str()).or_default().push(joint);
    }
    for list in children.values_mut() {
        list.sort_by(|a, b| a.name.cmp(&b.name));
    }
    let roots: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|l| !parent_of.contains_key(l))
        .collect();
    let root_link = match roots.as_slice() {
        [one] => *one,
        [] => {
            return Err(Error::Urdf(format!(
                "every link has a parent: the joints form a cycle through links {}",
                cycle(&robot.links[0].name, &parent_of).join(", ")
            )));
        }
        many => return Err(Error::Urdf(format!("several root links: {}", many.join(", ")))),
    };

    let mut builder = ModelBuilder::new(&robot.name);
    builder.inertia_check(inertia_check);
    let root_joint = match root {
        Root::FreeFlyer => Some(builder.add_joint(
            None,
            "root_joint",
            JointKind::FreeFlyer,
            SE3::identity(),
            JointLimits::default(),
        )?),
        Root::Fixed => None,
    };
    let mut reached = HashSet::new();
    // Depth first, children in name order: a link pushes its child joints in reverse so that
    // the first pops first, and each joint, once added, pushes its child link.
    let mut stack = vec![Pending::Link(root_link, root_joint, SE3::identity())];
    while let Some(pending) = stack.pop() {
        match pending {
            Pending::Link(name, joint, placement) => {
                reached.insert(name);
                let link = links[name];
                let frame = builder.add_body(joint, name, placement, link.inertia)?;
                for g in &link.geometries {
                    let geometry = Geometry {
                        link: name.to_string(),
                        frame,
                        placement: g.origin,
                        shape: g.shape.clone(),
                        role: g.role,
                    };
                    builder.add_geometry(geometry)?;
                }
                for child in children.get(name).into_iter().flatten().rev() {
                    stack.push(Pending::Joint(child, joint, placement));
                }
            }
            Pending::Joint(spec, parent, parent_placement) => {
                let at = parent_placement * spec.origin;
                stack.push(match joint_kind(spec)? {
                    Some(kind) => {
                        let index = builder.add_joint(parent, &spec.name, kind, at, spec.limits)?;
                        builder.set_joint_dynamics(index, spec.damping, spec.friction)?;
                        Pending::Link(&spec.child, Some(index), SE3::identity())
                    }
                    None => {
                        builder.add_frame(&spec.name, FrameKind::FixedJoint, parent, at)?;
                        Pending::Link(&spec.child, parent, at)
                    }
                });
            }
        }
    }
    if reached.len() != robot.links.len() {
        let unreached: Vec<&str> =
            robot.links.iter().map(|l| l.name.as_str()).filter(|l| !reached.contains(l)).collect();
        return Err(Error::Urdf(format!(
            "links {} are not connected to the root link '{root_link}' (a cycle among them)",
            unreached.join(", ")
        )));
    }
    builder.build()
}

/// The links of the cycle reached by going up from `start` when every link has a parent
/// joint, in parent-to-child order from the first link met twice.
fn cycle<'a>(start: &'a str, parent_of: &HashMap<&str, &'a JointSpec>) -> Vec<&'a str> {
    let mut path = vec![start];
    loop {
        let up = parent_of[path[path.len() - 1]].parent.as_str();
        if let Some(k) = path.iter().position(|l| *l == up) {
            let mut cycle = path.split_off(k);
            cycle[1..].reverse();
            return cycle;
        }
        path.push(up);
    }
}

/// Work left in the tree walk: a link to attach to a joint (with its placement in the joint's
/// frame), or a joint to add under a parent joint (with its parent link's placement there).
enum Pending<'a> {
    Link(&'a str, Option<usize>, SE3),
    Joint(&'a JointSpec, Option<usize>, SE3),
}

/// The joint kind of a URDF joint; `None` for a fixed joint.
fn joint_kind(joint: &JointSpec) -> Result<Option<JointKind>> {
    let axis = joint.axis;
    Ok(Some(match joint.kind {
        JointType::Fixed => return Ok(None),
        JointType::Revolute => JointKind::Revolute { axis },
        JointType::Continuous => JointKind::RevoluteUnbounded { axis },
        JointType::Prismatic => JointKind::Prismatic { axis },
        JointType::Floating => JointKind::FreeFlyer,
        JointType::Planar => {
            return Err(Error::Urdf(format!(
                "joint '{}' is planar, which this library does not support",
                joint.name
            )));
        }
    }))
}
