//! The arm's description, read from a URDF file and checked: a serial chain of revolute joints
//! from a fixed base, each child link with a positive mass and a positive-definite inertia, each
//! joint with an axis, limits, an effort and (optionally) a viscous damping. Both the rapier
//! simulation and the rigid-body model are built from this one description.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// One revolute joint, in URDF conventions: the joint frame is the child link's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmJoint {
    /// Joint name.
    pub name: String,
    /// Pose of the joint (= child link) frame in the parent link frame at q = 0.
    pub origin: Isometry3<f64>,
    /// Unit rotation axis in the joint frame.
    pub axis: Vector3<f64>,
    /// Lower position limit, rad.
    pub lower: f64,
    /// Upper position limit, rad.
    pub upper: f64,
    /// Effort (torque) limit, N m.
    pub effort: f64,
    /// Viscous damping, N m s / rad.
    pub damping: f64,
    /// Reflected rotor inertia of the joint's actuator, kg m^2 (URDF has no such tag: 0 unless
    /// a plant config sets it). It adds to the diagonal of M(q).
    pub armature: f64,
}

/// A collision primitive of the URDF (`<collision><geometry>`), in its link's frame; in a
/// config (an obstacle's `geometry`) written as URDF writes it, e.g. `{ box = { size = [...] } }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Primitive {
    /// `<box size>`: full edge lengths, m.
    Box {
        /// Edge lengths along the shape frame's x, y, z.
        size: [f64; 3],
    },
    /// `<cylinder>` along the shape frame's z.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length along z, m.
        length: f64,
    },
    /// `<capsule>` along the shape frame's z (a cylinder of `length` with hemispherical caps).
    Capsule {
        /// Radius, m.
        radius: f64,
        /// Length of the cylindrical part along z, m.
        length: f64,
    },
    /// `<sphere>`.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// `<mesh>`: an STL file, read only when contacts are on (as its convex hull).
    Mesh {
        /// The file: as the URDF names it, or resolved against the URDF file's directory when
        /// the description was read from a file (`ArmDescription::from_urdf_file`).
        filename: String,
        /// The factors on the mesh's x, y, z (URDF's `scale`, 1 when absent).
        #[serde(default = "unit_scale")]
        scale: [f64; 3],
    },
}

fn unit_scale() -> [f64; 3] {
    [1.0; 3]
}

/// One `<collision>` element: a primitive at a pose in its link's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Collision {
    /// Pose of the shape frame in the link frame.
    pub origin: Isometry3<f64>,
    /// The shape.
    pub primitive: Primitive,
}

/// The inertial data of one moving link, in its own frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmLink {
    /// Link name.
    pub name: String,
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in link-frame axes, kg m^2.
    pub inertia: Matrix3<f64>,
    /// Its collision shapes.
    pub collisions: Vec<Collision>,
}

/// A checked serial arm: `joints[i]` moves `links[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmDescription {
    /// Robot name.
    pub name: String,
    /// The fixed base link's name.
    pub base: String,
    /// The base's collision shapes.
    pub base_collisions: Vec<Collision>,
    /// Joints from the base outwards.
    pub joints: Vec<ArmJoint>,
    /// The moving links, `links[i]` the child of `joints[i]`.
    pub links: Vec<ArmLink>,
}

/// The URDF of the benchmark arm, compiled in.
pub const ARM5DOF_URDF: &str = include_str!("../../../urdf/arm5dof.urdf");

/// The pose of a URDF `<origin xyz rpy>`.
pub fn urdf_pose(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    let [x, y, z] = xyz;
    let [roll, pitch, yaw] = rpy;
    // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll), as nalgebra's from_euler_angles.
    let rotation =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_euler_angles(roll, pitch, yaw));
    Isometry3::from_parts(Translation3::new(x, y, z), rotation)
}

fn pose(p: &urdf_rs::Pose) -> Isometry3<f64> {
    urdf_pose(p.xyz.0, p.rpy.0)
}

impl Primitive {
    /// Whether every dimension is positive and finite (a mesh's scale finite and not zero).
    pub fn has_positive_dimensions(&self) -> bool {
        let positive = |values: &[f64]| values.iter().all(|v| v.is_finite() && *v > 0.0);
        match self {
            Self::Box { size } => positive(size),
            Self::Cylinder { radius, length } | Self::Capsule { radius, length } => {
                positive(&[*radius, *length])
            }
            Self::Sphere { radius } => positive(&[*radius]),
            Self::Mesh { scale, .. } => scale.iter().all(|v| v.is_finite() && *v != 0.0),
        }
    }
}

/// The checked `<collision>` elements of `link`.
fn collisions(link: &urdf_rs::Link) -> Result<Vec<Collision>> {
    link.collision
        .iter()
        .map(|c| {
            let bad = |what: &str| {
                Err(Error::Urdf(format!(
                    "link '{}': a <collision> {what}",
                    link.name
                )))
            };
            if !finite(&c.origin.xyz.0) || !finite(&c.origin.rpy.0) {
                return bad("has a non-finite origin");
            }
            let primitive = match &c.geometry {
                urdf_rs::Geometry::Box { size } => Primitive::Box { size: size.0 },
                urdf_rs::Geometry::Cylinder { radius, length } => Primitive::Cylinder {
                    radius: *radius,
                    length: *length,
                },
                urdf_rs::Geometry::Capsule { radius, length } => Primitive::Capsule {
                    radius: *radius,
                    length: *length,
                },
                urdf_rs::Geometry::Sphere { radius } => Primitive::Sphere { radius: *radius },
                urdf_rs::Geometry::Mesh { filename, scale } => Primitive::Mesh {
                    filename: filename.clone(),
                    scale: scale.as_ref().map_or(unit_scale(), |s| s.0),
                },
            };
            if !primitive.has_positive_dimensions() {
                return bad("needs positive, finite dimensions");
            }
            Ok(Collision {
                origin: pose(&c.origin),
                primitive,
            })
        })
        .collect()
}

/// Where the mesh `name` of the URDF file `urdf` lies: a `file://` URL's path; a
/// `package://PKG/REST` URL's REST under the URDF's nearest ancestor directory named PKG (ROS's
/// layout, `PKG/urdf/robot.urdf` beside `PKG/meshes/`) or, without one, under the URDF's own
/// directory; any other name relative to the URDF's directory.
fn mesh_path(urdf: &std::path::Path, name: &str) -> Result<std::path::PathBuf> {
    // Canonical, so that a relative --config path still has its ancestors.
    let urdf = urdf.canonicalize().unwrap_or_else(|_| urdf.to_path_buf());
    let dir = urdf.parent().unwrap_or(std::path::Path::new("."));
    if let Some(path) = name.strip_prefix("file://") {
        return Ok(path.into());
    }
    let Some(url) = name.strip_prefix("package://") else {
        return Ok(dir.join(name));
    };
    let (package, rest) = url.split_once('/').ok_or_else(|| {
        Error::Urdf(format!(
            "mesh '{name}': a package:// URL needs PACKAGE/PATH"
        ))
    })?;
    let in_package = dir
        .ancestors()
        .find(|a| a.file_name().is_some_and(|n| n == package))
        .map(|root| root.join(rest));
    match in_package {
        Some(path) => Ok(path),
        None if dir.join(rest).exists() => Ok(dir.join(rest)),
        None => Err(Error::Urdf(format!(
            "mesh '{name}': no directory named '{package}' holds the URDF ({}), and {} does not \
             exist",
            urdf.display(),
            dir.join(rest).display()
        ))),
    }
}

fn finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

impl ArmDescription {
    /// Parses and checks a URDF document.
    pub fn from_urdf_str(text: &str) -> Result<Self> {
        let robot = urdf_rs::read_from_string(text).map_err(|e| Error::Urdf(e.to_string()))?;
        Self::from_robot(&robot)
    }

    /// Reads, parses and checks a URDF file; its meshes' file names are resolved (not read).
    pub fn from_urdf_file(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Urdf(format!("cannot read {}: {e}", path.display())))?;
        let in_file = |e: Error| Error::Urdf(format!("{}: {e}", path.display()));
        let mut arm = Self::from_urdf_str(&text).map_err(in_file)?;
        let links = std::iter::once(&mut arm.base_collisions)
            .chain(arm.links.iter_mut().map(|l| &mut l.collisions));
        for collision in links.flatten() {
            if let Primitive::Mesh { filename, .. } = &mut collision.primitive {
                *filename = mesh_path(path, filename)
                    .map_err(in_file)?
                    .display()
                    .to_string();
            }
        }
        Ok(arm)
    }

    fn from_robot(robot: &urdf_rs::Robot) -> Result<Self> {
        let bad = |msg: String| Err(Error::Urdf(msg));
        if robot.joints.is_empty() {
            return bad("no joints".into());
        }
        let link = |name: &str| robot.links.iter().find(|l| l.name == name);
        for joint in &robot.joints {
            for (role, name) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
                if link(name).is_none() {
                    return bad(format!(
                        "joint '{}' names {role} link '{name}', which does not exist",
                        joint.name
                    ));
                }
            }
        }
        // The base is the one link that is no joint's child.
        let roots: Vec<&str> = robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|n| !robot.joints.iter().any(|j| j.child.link == *n))
            .collect();
        let [base] = roots[..] else {
            return bad(format!("expected exactly one root link, found {roots:?}"));
        };
        let mut joints = Vec::new();
        let mut links = Vec::new();
        let mut parent = base.to_string();
        while let Some(joint) = robot.joints.iter().find(|j| j.parent.link == parent) {
            let siblings = robot
                .joints
                .iter()
                .filter(|j| j.parent.link == parent)
                .count();
            if siblings > 1 {
                return bad(format!(
                    "link '{parent}' has {siblings} child joints: only serial chains are supported"
                ));
            }
            let name = &joint.name;
            if !matches!(joint.joint_type, urdf_rs::JointType::Revolute) {
                return bad(format!(
                    "joint '{name}' is {:?}; only revolute joints are supported",
                    joint.joint_type
                ));
            }
            let axis = Vector3::from(joint.axis.xyz.0);
            if !finite(axis.as_slice()) || axis.norm() < 1e-9 {
                return bad(format!("joint '{name}' has no usable axis"));
            }
            let limit = &joint.limit;
            if !(finite(&[limit.lower, limit.upper]) && limit.lower < limit.upper) {
                return bad(format!(
                    "joint '{name}' needs limits with lower < upper (got {} .. {})",
                    limit.lower, limit.upper
                ));
            }
            if !(limit.effort.is_finite() && limit.effort > 0.0) {
                return bad(format!(
                    "joint '{name}' needs a positive effort limit (got {})",
                    limit.effort
                ));
            }
            let damping = joint.dynamics.as_ref().map_or(0.0, |d| d.damping);
            if !(damping.is_finite() && damping >= 0.0) {
                return bad(format!(
                    "joint '{name}' has a negative or non-finite damping"
                ));
            }
            if !finite(&joint.origin.xyz.0) || !finite(&joint.origin.rpy.0) {
                return bad(format!("joint '{name}' has a non-finite origin"));
            }
            let child_name = &joint.child.link;
            let Some(child) = link(child_name) else {
                return bad(format!(
                    "joint '{name}' names child link '{child_name}', which does not exist"
                ));
            };
            let inertial = &child.inertial;
            let i = &inertial.inertia;
            let inertia_local = Matrix3::new(
                i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
            );
            let mass = inertial.mass.value;
            if !(mass.is_finite() && mass > 0.0) {
                return bad(format!(
                    "link '{child_name}' needs a positive mass (got {mass}); is its <inertial> missing?"
                ));
            }
            if !finite(inertia_local.as_slice()) || inertia_local.cholesky().is_none() {
                return bad(format!(
                    "link '{child_name}' has an inertia tensor that is not positive definite"
                ));
            }
            let frame = pose(&inertial.origin);
            let rotation = frame.rotation.to_rotation_matrix();
            joints.push(ArmJoint {
                name: name.clone(),
                origin: pose(&joint.origin),
                axis: axis.normalize(),
                lower: limit.lower,
                upper: limit.upper,
                effort: limit.effort,
                damping,
                armature: 0.0,
            });
            links.push(ArmLink {
                name: child_name.clone(),
                mass,
                com: frame.translation.vector,
                inertia: rotation.matrix() * inertia_local * rotation.matrix().transpose(),
                collisions: collisions(child)?,
            });
            parent = child_name.clone();
            if joints.len() > robot.joints.len() {
                return bad("the joints form a cycle".into());
            }
        }
        if joints.len() != robot.joints.len() {
            return bad(format!(
                "{} joints are not on the chain from '{base}'",
                robot.joints.len() - joints.len()
            ));
        }
        let base_link = link(base).expect("the base is one of the links");
        Ok(Self {
            name: robot.name.clone(),
            base: base.to_string(),
            base_collisions: collisions(base_link)?,
            joints,
            links,
        })
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_benchmark_arm_parses() {
        let arm = ArmDescription::from_urdf_str(ARM5DOF_URDF).unwrap();
        assert_eq!(arm.dof(), 5);
        assert_eq!(arm.base, "base_link");
        let names: Vec<_> = arm.joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "base_yaw",
                "shoulder_pitch",
                "elbow_pitch",
                "wrist_pitch",
                "wrist_roll"
            ]
        );
        let moving: f64 = arm.links.iter().map(|l| l.mass).sum();
        assert!((moving - 7.2).abs() < 1e-12);
    }

    fn broken(from: &str, to: &str) -> String {
        let text = ARM5DOF_URDF.replacen(from, to, 1);
        assert_ne!(text, ARM5DOF_URDF, "the replacement must apply");
        ArmDescription::from_urdf_str(&text)
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn bad_urdfs_are_refused_with_what_is_wrong() {
        assert!(broken("<robot", "<robbot").contains("bad URDF"));
        assert!(
            broken(r#"<mass value="1.5"/>"#, r#"<mass value="0"/>"#)
                .contains("link 'turret' needs a positive mass")
        );
        assert!(
            broken(r#"ixx="0.04375""#, r#"ixx="-1""#)
                .contains("'upper_arm' has an inertia tensor that is not positive definite")
        );
        assert!(
            broken(
                r#"type="revolute">
    <parent link="turret"/>"#,
                r#"type="prismatic">
    <parent link="turret"/>"#
            )
            .contains("only revolute")
        );
        assert!(
            broken(r#"<child link="forearm"/>"#, r#"<child link="fore_arm"/>"#)
                .contains("does not exist")
        );
        assert!(
            broken(
                r#"lower="-3.0" upper="3.0" effort="150""#,
                r#"lower="3.0" upper="-3.0" effort="150""#
            )
            .contains("lower < upper")
        );
        assert!(
            broken(
                r#"effort="80" velocity="6.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="turret">"#,
                r#"effort="0" velocity="6.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="turret">"#
            )
            .contains("positive effort")
        );
        assert!(
            broken(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 0"/>"#).contains("no usable axis")
        );
    }
}
