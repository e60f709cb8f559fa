//! The URDF document as plain data: links, joints, origins, inertials and shapes, with every
//! number checked.

use std::collections::HashSet;

use roxmltree::{Document, Node};

use crate::algebra::{Inertia, Matrix3, SE3, Vector3};
use crate::model::{GeometryRole, JointLimits, Shape};
use crate::{Error, Result};

pub(super) struct RobotSpec {
    pub name: String,
    pub links: Vec<LinkSpec>,
    pub joints: Vec<JointSpec>,
}

pub(super) struct LinkSpec {
    pub name: String,
    /// In the link frame.
    pub inertia: Inertia,
    pub geometries: Vec<GeometrySpec>,
}

pub(super) struct GeometrySpec {
    pub role: GeometryRole,
    pub origin: SE3,
    pub shape: Shape,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum JointType {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

pub(super) struct JointSpec {
    pub name: String,
    pub kind: JointType,
    pub parent: String,
    pub child: String,
    pub origin: SE3,
    pub axis: Vector3,
    pub limits: JointLimits,
    pub damping: f64,
    pub friction: f64,
}

/// Parses the `<robot>` document.
pub(super) fn robot(xml: &str) -> Result<RobotSpec> {
    let doc = Document::parse(xml).map_err(|e| Error::Urdf(format!("malformed XML: {e}")))?;
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(Error::Urdf(format!(
            "the root element is <{}>, not <robot>",
            root.tag_name().name()
        )));
    }
    let mut robot = RobotSpec {
        name: root.attribute("name").unwrap_or("").to_string(),
        links: Vec::new(),
        joints: Vec::new(),
    };
    let (mut link_names, mut joint_names) = (HashSet::new(), HashSet::new());
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "link" => {
                let link = link(node)?;
                if !link_names.insert(link.name.clone()) {
                    return Err(Error::Urdf(format!("two links are named '{}'", link.name)));
                }
                robot.links.push(link);
            }
            "joint" => {
                let joint = joint(node)?;
                if !joint_names.insert(joint.name.clone()) {
                    return Err(Error::Urdf(format!("two joints are named '{}'", joint.name)));
                }
                robot.joints.push(joint);
            }
            _ => {}
        }
    }
    if robot.links.is_empty() {
        return Err(Error::Urdf("the robot has no links".into()));
    }
    Ok(robot)
}

fn link(node: Node) -> Result<LinkSpec> {
    let name = required(node, "name", "link")?.to_string();
    let what = format!("link '{name}'");
    let inertia = match child(node, "inertial") {
        Some(inertial) => {
            let origin = origin(inertial, &what)?;
            let mass_node = child(inertial, "mass")
                .ok_or_else(|| Error::Urdf(format!("{what}: <inertial> has no <mass>")))?;
            let mass = number(mass_node, "value", &what)?;
            let rotational = match child(inertial, "inertia") {
                Some(i) => {
                    let n = |a| number(i, a, &what);
                    let (xx, xy, xz, yy, yz, zz) =
                        (n("ixx")?, n("ixy")?, n("ixz")?, n("iyy")?, n("iyz")?, n("izz")?);
                    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
                }
                None => Matrix3::zeros(),
            };
            origin.act_inertia(&Inertia::new(mass, Vector3::zeros(), rotational))
        }
        None => Inertia::zero(),
    };
    let mut geometries = Vec::new();
    for (tag, role) in [("visual", GeometryRole::Visual), ("collision", GeometryRole::Collision)] {
        for g in node.children().filter(|c| c.has_tag_name(tag)) {
            let origin = origin(g, &what)?;
            let shape_parent = child(g, "geometry")
                .ok_or_else(|| Error::Urdf(format!("{what}: <{tag}> has no <geometry>")))?;
            geometries.push(GeometrySpec { role, origin, shape: shape(shape_parent, &what)? });
        }
    }
    Ok(LinkSpec { name, inertia, geometries })
}

fn shape(geometry: Node, what: &str) -> Result<Shape> {
    let node = geometry
        .children()
        .find(Node::is_element)
        .ok_or_else(|| Error::Urdf(format!("{what}: <geometry> is empty")))?;
    Ok(match node.tag_name().name() {
        "box" => Shape::Box {
            size: vector(node, "size", what)?.ok_or_else(|| missing("size", "box", what))?,
        },
        "cylinder" => Shape::Cylinder {
            radius: number(node, "radius", what)?,
            length: number(node, "length", what)?,
        },
        "sphere" => Shape::Sphere { radius: number(node, "radius", what)? },
        "mesh" => Shape::Mesh {
            filename: required(node, "filename", what)?.to_string(),
            scale: vector(node, "scale", what)?.unwrap_or(Vector3::new(1.0, 1.0, 1.0)),
        },
        other => return Err(Error::Urdf(format!("{what}: unknown geometry <{other}>"))),
    })
}

fn joint(node: Node) -> Result<JointSpec> {
    let name = required(node, "name", "joint")?.to_string();
    let what = format!("joint '{name}'");
    let kind = match required(node, "type", &what)? {
        "revolute" => JointType::Revolute,
        "continuous" => JointType::Continuous,
        "prismatic" => JointType::Prismatic,
        "fixed" => JointType::Fixed,
        "floating" => JointType::Floating,
        "planar" => JointType::Planar,
        other => return Err(Error::Urdf(format!("{what} has unknown type '{other}'"))),
    };
    let link_of = |tag: &str| -> Result<String> {
        let n = child(node, tag).ok_or_else(|| Error::Urdf(format!("{what} has no <{tag}>")))?;
        Ok(required(n, "link", &what)?.to_string())
    };
    let (parent, child_link) = (link_of("parent")?, link_of("child")?);
    let axis = match child(node, "axis") {
        Some(a) => vector(a, "xyz", &what)?.unwrap_or(Vector3::x()),
        None => Vector3::x(),
    };
    let mut limits = JointLimits::default();
    if let Some(l) = child(node, "limit") {
        let optional = |a: &str| -> Result<Option<f64>> {
            l.attribute(a).map(|_| number(l, a, &what)).transpose()
        };
        if kind != JointType::Continuous {
            limits.lower = optional("lower")?.unwrap_or(0.0);
            limits.upper = optional("upper")?.unwrap_or(0.0);
        }
        limits.effort = optional("effort")?.unwrap_or(f64::INFINITY);
        limits.velocity = optional("velocity")?.unwrap_or(f64::INFINITY);
    }
    let (mut damping, mut friction) = (0.0, 0.0);
    if let Some(d) = child(node, "dynamics") {
        let optional = |a: &str| -> Result<f64> {
            Ok(d.attribute(a).map(|_| number(d, a, &what)).transpose()?.unwrap_or(0.0))
        };
        damping = optional("damping")?;
        friction = optional("friction")?;
    }
    Ok(JointSpec {
        name,
        kind,
        parent,
        child: child_link,
        origin: origin(node, &what)?,
        axis,
        limits,
        damping,
        friction,
    })
}

/// The `<origin xyz rpy>` child of `node`; the identity when absent.
fn origin(node: Node, what: &str) -> Result<SE3> {
    match child(node, "origin") {
        Some(o) => {
            let xyz = vector(o, "xyz", what)?.unwrap_or_default();
            let rpy = vector(o, "rpy", what)?.unwrap_or_default();
            Ok(SE3::from_rpy(xyz, rpy.x, rpy.y, rpy.z))
        }
        None => Ok(SE3::identity()),
    }
}

fn child<'a, 'i>(node: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    node.children().find(|c| c.has_tag_name(tag))
}

fn required<'a>(node: Node<'a, '_>, attribute: &str, what: &str) -> Result<&'a str> {
    node.attribute(attribute).ok_or_else(|| missing(attribute, node.tag_name().name(), what))
}

fn missing(attribute: &str, tag: &str, what: &str) -> Error {
    Error::Urdf(format!("{what}: <{tag}> has no '{attribute}' attribute"))
}

fn parse_finite(text: &str, attribute: &str, tag: &str, what: &str) -> Result<f64> {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(Error::Urdf(format!(
            "{what}: <{tag} {attribute}=\"{text}\"> is not a finite number"
        ))),
    }
}

/// A required finite number attribute.
fn number(node: Node, attribute: &str, what: &str) -> Result<f64> {
    let tag = node.tag_name().name();
    parse_finite(required(node, attribute, what)?.trim(), attribute, tag, what)
}

/// An optional attribute of three finite numbers.
fn vector(node: Node, attribute: &str, what: &str) -> Result<Option<Vector3>> {
    let Some(text) = node.attribute(attribute) else { return Ok(None) };
    let tag = node.tag_name().name();
    let values: Vec<f64> = text
        .split_whitespace()
        .map(|t| parse_finite(t, attribute, tag, what))
        .collect::<Result<_>>()?;
    match values.as_slice() {
        [x, y, z] => Ok(Some(Vector3::new(*x, *y, *z))),
        _ => {
            Err(Error::Urdf(format!("{what}: <{tag} {attribute}=\"{text}\"> needs three numbers")))
        }
    }
}
