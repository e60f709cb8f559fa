//! A quadruped as the closed loop needs to know it: its URDF, its four legs, how it stands,
//! where a load lands on it, and the parameters the controller and the plant take from it.
//!
//! A description is data (JSON, unknown keys refused), written by hand, printed by
//! [`Description::derive`] from a bare URDF for a user to edit, or one of the
//! [built-in robots](BUILTIN).

use std::borrow::Cow;

use serde::{Deserialize, Serialize};
use spatial::{JointLimits, Model, urdf};

use crate::{Error, Result};

/// The legs in the order of every per-leg array: front left, front right, rear left, rear
/// right.
pub const LEG_NAMES: [&str; 4] = ["FL", "FR", "RL", "RR"];

/// Everything the loop needs to know about a quadruped.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Description {
    /// A short name for tables and file names (`vehicle`, `go1`, ...).
    pub name: String,
    /// Where the URDF is.
    pub urdf: UrdfSource,
    /// The legs, in [`LEG_NAMES`] order.
    pub legs: [Leg; 4],
    /// Height of the torso frame's origin above flat ground with every leg at its standing
    /// posture and the torso level (m).
    pub standing_height: f64,
    /// Where a load lands on the torso.
    pub top_face: TopFace,
    /// Contact spheres besides the feet (the vehicle's knees). Default none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub contact_spheres: Vec<Sphere>,
    /// The body whose inertia the controller's torso model takes. Default
    /// [`TorsoModel::WholeBody`].
    #[serde(default)]
    pub torso_model: TorsoModel,
    /// Values of the controller's parameters (`controller::Params`, in its JSON layout) that
    /// replace the ones its rules derive from this description. Default none.
    #[serde(default, skip_serializing_if = "serde_json::Map::is_empty")]
    pub controller: serde_json::Map<String, serde_json::Value>,
}

/// A URDF: one of the built-in robots' (`{"builtin": "go1"}`), a file (`{"path": ...}`,
/// relative paths from the working directory), or the text itself (`{"text": ...}`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum UrdfSource {
    /// A built-in robot's URDF, by its name in [`BUILTIN`].
    Builtin(String),
    /// A URDF file.
    Path(String),
    /// URDF text.
    Text(String),
}

/// One leg: three moving joints from the torso down, ending at a foot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Leg {
    /// The leg's name in [`LEG_NAMES`] (`FL`, `FR`, `RL` or `RR`), whatever the URDF calls it.
    pub name: String,
    /// The URDF names of its three joints, from the torso down (hip abduction, hip flexion,
    /// knee on the usual leg).
    pub joints: [String; 3],
    /// The frame at the centre of the foot's contact sphere.
    pub foot: String,
    /// The foot sphere's radius (m).
    pub foot_radius: f64,
    /// The joint positions it stands at (rad, or m for a prismatic joint), in `joints` order.
    pub standing: [f64; 3],
    /// Effort limits of the three joints (N m), replacing the URDF's; absent: the URDF's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effort: Option<[f64; 3]>,
    /// Position limits `[lower, upper]` of the three joints, replacing the URDF's; absent: the
    /// URDF's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range: Option<[[f64; 2]; 3]>,
}

/// A contact sphere on a frame of the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sphere {
    /// The frame (a link or joint name).
    pub frame: String,
    /// The centre in the frame (m). Default the frame's origin.
    #[serde(default)]
    pub offset: [f64; 3],
    /// Radius (m).
    pub radius: f64,
}

/// The torso's top face, where a load lands: a rectangle in the torso (base) frame whose
/// outward normal is the torso's z axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TopFace {
    /// The face's centre in the torso frame (m).
    pub center: [f64; 3],
    /// Its side lengths along the torso's x and y (m).
    pub size: [f64; 2],
    /// How deep below the face the torso extends (m): the deepest a load can press into it.
    pub depth: f64,
    /// The side lengths of the load box that lands on it (m); absent: by
    /// [`TopFace::load_size`]'s rule.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load: Option<[f64; 3]>,
}

impl TopFace {
    /// The load box's side lengths along the torso's x, y, z (m): `load` if given, else a box
    /// covering 55 % of the face's length and 85 % of its width, 0.6 times as tall as the
    /// face's shorter side (the proportions of the paper's 0.6 x 0.3 x 0.2 m load on its
    /// vehicle's 1.1 x 0.35 m face).
    pub fn load_size(&self) -> [f64; 3] {
        let [x, y] = self.size;
        self.load.unwrap_or([0.55 * x, 0.85 * y, 0.6 * x.min(y)])
    }
}

/// The rigid body of the controller's centroidal model (`centroidal::TorsoModel`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TorsoModel {
    /// The base body alone: the paper's "legs neglected" model.
    Base,
    /// The whole robot's composite inertia about its centre of mass at the standing posture,
    /// so that the controller balances the centre of mass the legs move.
    #[default]
    WholeBody,
}

/// The built-in robots: the paper's vehicle (`models/vehicle.urdf`, the default) and five
/// quadrupeds of example-robot-data 6.0.0 (`models/urdf/README.md` gives their sources and
/// licences).
pub const BUILTIN: [&str; 6] = ["vehicle", "go1", "a1", "solo12", "anymal_c", "hyq"];

/// The URDF text of built-in robot `name`.
pub fn builtin_urdf(name: &str) -> Result<&'static str> {
    Ok(match name {
        "vehicle" => crate::vehicle::URDF,
        "go1" => include_str!("../urdf/go1.urdf"),
        "a1" => include_str!("../urdf/a1.urdf"),
        "solo12" => include_str!("../urdf/solo12.urdf"),
        "anymal_c" => include_str!("../urdf/anymal_c.urdf"),
        "hyq" => include_str!("../urdf/hyq.urdf"),
        _ => return Err(unknown_robot(name)),
    })
}

fn unknown_robot(name: &str) -> Error {
    Error::UnknownRobot { name: name.to_string(), known: BUILTIN.join(", ") }
}

impl Description {
    /// Built-in robot `name` ([`BUILTIN`]): the vehicle's own description
    /// (`models/robots/vehicle.json`), the others derived from their URDFs.
    pub fn builtin(name: &str) -> Result<Description> {
        if name == "vehicle" {
            return Description::from_json(include_str!("../robots/vehicle.json"));
        }
        let text = builtin_urdf(name)?;
        let model = urdf::from_str(text, urdf::Root::FreeFlyer)?;
        crate::derive::derive(name, UrdfSource::Builtin(name.to_string()), &model)
    }

    /// A description derived from the URDF at `source`, named `name`, by the rules of
    /// `models/README.md` ("Deriving a description from a bare URDF"); an error names what
    /// the URDF lacks.
    pub fn derive(name: &str, source: UrdfSource) -> Result<Description> {
        let model = load(&source)?;
        crate::derive::derive(name, source, &model)
    }

    /// A description from JSON; an error names the key or the value at fault. The URDF is
    /// not read here: [`Description::model`] reads and checks it.
    pub fn from_json(text: &str) -> Result<Description> {
        let description: Description = serde_json::from_str(text).map_err(|e| {
            let line = text.lines().nth(e.line().saturating_sub(1)).unwrap_or("").trim();
            Error::Parse(if line.is_empty() { e.to_string() } else { format!("{e}: `{line}`") })
        })?;
        description.check_values()?;
        Ok(description)
    }

    /// The description as pretty JSON, for a user to edit.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a description holds only finite numbers")
    }

    /// The URDF text.
    pub fn urdf_text(&self) -> Result<Cow<'_, str>> {
        urdf_text(&self.urdf)
    }

    /// The model of the URDF with a free-flyer, with the description's limits in place of the
    /// URDF's, checked against the description: every joint and frame it names exists, the
    /// legs' joints are the model's only moving joints besides the free-flyer, each moves one
    /// coordinate, and the standing posture is inside the limits.
    pub fn model(&self) -> Result<Model> {
        let mut model = load(&self.urdf)?;
        for leg in &self.legs {
            for (k, joint) in leg.joints.iter().enumerate() {
                let index = model.joint_index(joint).map_err(|_| Error::UnknownName {
                    key: format!("legs[{}].joints[{k}]", leg.name),
                    what: "joint",
                    name: joint.clone(),
                })?;
                let mut limits: JointLimits = model.joints()[index].limits;
                if let Some(effort) = leg.effort {
                    limits.effort = effort[k];
                }
                if let Some(range) = leg.range {
                    [limits.lower, limits.upper] = range[k];
                }
                model = model.with_joint_limits(joint, limits)?;
            }
        }
        self.check_against(&model)?;
        Ok(model)
    }

    /// Index in the model's joints of each leg's three joints, legs in [`LEG_NAMES`] order.
    pub fn leg_joints(&self, model: &Model) -> Result<[[usize; 3]; 4]> {
        let mut out = [[0; 3]; 4];
        for (leg, indices) in self.legs.iter().zip(&mut out) {
            for (k, (joint, index)) in leg.joints.iter().zip(indices.iter_mut()).enumerate() {
                *index = model.joint_index(joint).map_err(|_| Error::UnknownName {
                    key: format!("legs[{}].joints[{k}]", leg.name),
                    what: "joint",
                    name: joint.clone(),
                })?;
            }
        }
        Ok(out)
    }

    /// The standing configuration: Pinocchio's `q` with the torso level at
    /// [`Description::standing_height`] above the origin and every leg at its posture.
    pub fn standing_configuration(&self, model: &Model) -> Result<Vec<f64>> {
        let mut q = vec![0.0; model.nq()];
        spatial::neutral(model, &mut q)?;
        q[2] = self.standing_height;
        for (leg, indices) in self.legs.iter().zip(self.leg_joints(model)?) {
            for (&index, &value) in indices.iter().zip(&leg.standing) {
                q[model.joints()[index].idx_q] = value;
            }
        }
        Ok(q)
    }

    /// Ranges of the numbers, before any URDF is read.
    fn check_values(&self) -> Result<()> {
        for (leg, expected) in self.legs.iter().zip(LEG_NAMES) {
            if leg.name != expected {
                return Err(Error::Value {
                    key: format!("legs[{expected}].name"),
                    message: format!(
                        "is '{}': the legs come in the order {}",
                        leg.name,
                        LEG_NAMES.join(", ")
                    ),
                });
            }
            positive(&format!("legs[{}].foot_radius", leg.name), leg.foot_radius)?;
            finite(&format!("legs[{}].standing", leg.name), &leg.standing)?;
        }
        positive("standing_height", self.standing_height)?;
        finite("top_face.center", &self.top_face.center)?;
        positive("top_face.size[0]", self.top_face.size[0])?;
        positive("top_face.size[1]", self.top_face.size[1])?;
        positive("top_face.depth", self.top_face.depth)?;
        for (k, &side) in self.top_face.load.iter().flatten().enumerate() {
            positive(&format!("top_face.load[{k}]"), side)?;
        }
        for (k, s) in self.contact_spheres.iter().enumerate() {
            positive(&format!("contact_spheres[{k}].radius"), s.radius)?;
            finite(&format!("contact_spheres[{k}].offset"), &s.offset)?;
        }
        Ok(())
    }

    /// The checks of [`Description::model`] on a model already loaded.
    fn check_against(&self, model: &Model) -> Result<()> {
        if !model.has_floating_base() {
            return Err(Error::Model("the model has no free-flyer".into()));
        }
        let legs = self.leg_joints(model)?;
        for (leg, indices) in self.legs.iter().zip(&legs) {
            let foot_key = format!("legs[{}].foot", leg.name);
            model.frame_index(&leg.foot).map_err(|_| Error::UnknownName {
                key: foot_key,
                what: "frame",
                name: leg.foot.clone(),
            })?;
            for (k, &index) in indices.iter().enumerate() {
                let joint = &model.joints()[index];
                if joint.nq() != 1 || joint.nv() != 1 {
                    return Err(Error::Value {
                        key: format!("legs[{}].joints[{k}]", leg.name),
                        message: format!(
                            "'{}' is a {} joint; a leg's joints each move one coordinate",
                            joint.name,
                            joint.kind.name()
                        ),
                    });
                }
                let (value, l) = (leg.standing[k], joint.limits);
                if !(l.lower..=l.upper).contains(&value) {
                    return Err(Error::Value {
                        key: format!("legs[{}].standing[{k}]", leg.name),
                        message: format!(
                            "{value} is outside joint '{}''s limits [{}, {}]",
                            joint.name, l.lower, l.upper
                        ),
                    });
                }
            }
        }
        let named: Vec<usize> = legs.iter().flatten().copied().collect();
        if let Some(j) = model.joints().iter().enumerate().skip(1).find(|(k, _)| !named.contains(k))
        {
            return Err(Error::Model(format!(
                "joint '{}' moves but belongs to no leg: the loop drives the twelve leg joints alone",
                j.1.name
            )));
        }
        if let Some(dup) = named.iter().enumerate().find(|(k, j)| named[..*k].contains(j)) {
            return Err(Error::Model(format!(
                "joint '{}' is named by two legs",
                model.joints()[*dup.1].name
            )));
        }
        for (k, s) in self.contact_spheres.iter().enumerate() {
            model.frame_index(&s.frame).map_err(|_| Error::UnknownName {
                key: format!("contact_spheres[{k}].frame"),
                what: "frame",
                name: s.frame.clone(),
            })?;
        }
        Ok(())
    }
}

/// The URDF text of `source`.
pub(crate) fn urdf_text(source: &UrdfSource) -> Result<Cow<'_, str>> {
    Ok(match source {
        UrdfSource::Builtin(name) => Cow::Borrowed(builtin_urdf(name)?),
        UrdfSource::Text(text) => Cow::Borrowed(text.as_str()),
        UrdfSource::Path(path) => Cow::Owned(
            std::fs::read_to_string(path)
                .map_err(|e| Error::Io { path: path.clone(), message: e.to_string() })?,
        ),
    })
}

/// The model of `source` with a free-flyer.
fn load(source: &UrdfSource) -> Result<Model> {
    Ok(urdf::from_str(&urdf_text(source)?, urdf::Root::FreeFlyer)?)
}

fn positive(key: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::Value { key: key.to_string(), message: format!("{value} must be positive") })
    }
}

fn finite(key: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(k) => {
            Err(Error::Value { key: format!("{key}[{k}]"), message: "must be finite".into() })
        }
        None => Ok(()),
    }
}
