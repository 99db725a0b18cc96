//! The arm's description, read from a URDF file as robot makers publish it and checked: the
//! chain of joints from a root link to a tip link is actuated (revolute, continuous and prismatic
//! joints); every fixed joint on it, and every other branch of the tree (gripper fingers, sensors,
//! a `tool0` frame; their movable joints held at 0, or at the limit nearest 0), is welded to its
//! parent, its mass, centre of mass and inertia merged exactly into the parent body's and its
//! shapes moved onto it. Each moving body needs a positive mass and a positive-definite inertia,
//! each actuated joint an axis and an effort limit. Floating, planar and spherical joints, closed
//! loops and mimic joints on the actuated chain are refused, naming the joint.
//! Both the rapier simulation and the rigid-body model are built from this one description.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// How an actuated joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    /// A rotation about the axis within position limits, rad.
    Revolute,
    /// A rotation about the axis without position limits.
    Continuous,
    /// A translation along the axis within position limits, m.
    Prismatic,
}

impl JointKind {
    /// Whether the joint turns (its coordinate an angle, its effort a torque).
    pub fn is_rotary(self) -> bool {
        !matches!(self, Self::Prismatic)
    }
}

/// One actuated joint, in URDF conventions: the joint frame is the child body's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmJoint {
    /// Joint name.
    pub name: String,
    /// Revolute, continuous or prismatic.
    pub kind: JointKind,
    /// Pose of the joint (= child link) frame in the parent link frame at q = 0.
    pub origin: Isometry3<f64>,
    /// Unit axis (of rotation, or of translation) in the joint frame.
    pub axis: Vector3<f64>,
    /// Lower position limit, rad or m (-inf for a continuous joint).
    pub lower: f64,
    /// Upper position limit, rad or m (+inf for a continuous joint).
    pub upper: f64,
    /// Effort limit, N m or N.
    pub effort: f64,
    /// URDF's velocity limit, rad/s or m/s (0 where the URDF gives none).
    pub velocity: f64,
    /// Viscous damping, N m s / rad or N s / m.
    pub damping: f64,
    /// Coulomb (dry) friction, N m or N: the largest torque or force friction gives (URDF's
    /// `<dynamics friction>`), simulated by rapier, left out of the rigid-body model.
    pub friction: f64,
    /// Reflected rotor inertia of the joint's actuator, kg m^2 (URDF has no such tag: 0 unless
    /// a plant config sets it). It adds to the diagonal of M(q).
    pub armature: f64,
}

/// A collision primitive of the URDF (`<collision><geometry>`), in its link's frame; in a
/// config (an obstacle's `geometry`) written as URDF writes it, e.g. `{ box = { size = [...] } }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Primitive {
    /// `<box size>`: full edge lengths, m.
    Box {
        /// Edge lengths along the shape frame's x, y, z.
        #[schema(min_items = 3, max_items = 3)]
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
    /// `<mesh>`: an STL, OBJ or Collada file, read only when contacts are on (as its convex hull).
    Mesh {
        /// The file: as the URDF names it, or resolved against the URDF file's directory when
        /// the description was read from a file (`ArmDescription::from_urdf_file`).
        filename: String,
        /// The factors on the mesh's x, y, z (URDF's `scale`, 1 when absent).
        #[serde(default = "unit_scale")]
        #[schema(min_items = 3, max_items = 3)]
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
    /// The URDF link it belongs to (a welded link's own name; an obstacle's name).
    pub link: String,
}

/// The inertial data of one moving body (a link and the links welded to it), in the link's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmLink {
    /// Link name.
    pub name: String,
    /// The links welded to it (by fixed joints, or as branches off the chain), each with its
    /// pose in this link's frame.
    pub welded: Vec<(String, Isometry3<f64>)>,
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in link-frame axes, kg m^2.
    pub inertia: Matrix3<f64>,
    /// Its collision shapes, and those of the links welded to it.
    pub collisions: Vec<Collision>,
}

impl ArmLink {
    /// Fixes a body of `mass` with its centre at `com` (this link's frame) and inertia
    /// `inertia` about it to this link (the parallel-axis theorem, as welded links are merged).
    pub fn attach(&mut self, mass: f64, com: Vector3<f64>, inertia: Matrix3<f64>) {
        let own = Inertial {
            mass: self.mass,
            com: self.com,
            inertia: self.inertia,
        };
        let merged = own.merged(Inertial { mass, com, inertia });
        (self.mass, self.com, self.inertia) = (merged.mass, merged.com, merged.inertia);
    }
}

/// A checked serial arm: `joints[i]` moves `links[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmDescription {
    /// Robot name.
    pub name: String,
    /// The fixed base link's name (the chain's root; its frame is the world's).
    pub base: String,
    /// The links welded to the base, each with its pose in the base frame.
    pub base_welded: Vec<(String, Isometry3<f64>)>,
    /// The base's collision shapes, and those of the links welded to it.
    pub base_collisions: Vec<Collision>,
    /// The tip link's name (the chain's end).
    pub tip: String,
    /// The tip link's pose in the frame of the last moving body (identity unless the tip is
    /// welded to it, as a `tool0` frame is).
    pub tip_offset: Isometry3<f64>,
    /// Joints from the base outwards.
    pub joints: Vec<ArmJoint>,
    /// The moving links, `links[i]` the child of `joints[i]`.
    pub links: Vec<ArmLink>,
    /// Link pairs never checked for contact: a published SRDF's `disable_collisions` (empty
    /// without one).
    pub disabled_collisions: Vec<[String; 2]>,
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

/// The checked `<collision>` elements of `link`, in the frame of the body it is welded to at
/// `frame` (`None`: the link's own).
fn collisions(link: &urdf_rs::Link, frame: Option<&Isometry3<f64>>) -> Result<Vec<Collision>> {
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
            let origin = pose(&c.origin);
            Ok(Collision {
                origin: frame.map_or(origin, |f| f * origin),
                primitive,
                link: link.name.clone(),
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

/// Every mesh the URDF file `path` names (`<collision>` and `<visual>`, on any link), as written
/// and where it resolves, each once: what a server checks lies inside its URDF directory.
pub fn mesh_files(path: &std::path::Path) -> Result<Vec<(String, std::path::PathBuf)>> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::Urdf(format!("cannot read {}: {e}", path.display())))?;
    mesh_files_of(&text, path)
}

/// [`mesh_files`] of the URDF text of the file at `path` (not read).
pub fn mesh_files_of(
    text: &str,
    path: &std::path::Path,
) -> Result<Vec<(String, std::path::PathBuf)>> {
    let robot = urdf_rs::read_from_string(text)
        .map_err(|e| Error::Urdf(format!("{}: {e}", path.display())))?;
    let names: std::collections::BTreeSet<&String> = robot
        .links
        .iter()
        .flat_map(|l| {
            let collisions = l.collision.iter().map(|c| &c.geometry);
            collisions.chain(l.visual.iter().map(|v| &v.geometry))
        })
        .filter_map(|g| match g {
            urdf_rs::Geometry::Mesh { filename, .. } => Some(filename),
            _ => None,
        })
        .collect();
    names
        .into_iter()
        .map(|name| Ok((name.clone(), mesh_path(path, name)?)))
        .collect()
}

fn finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// Which chain of a URDF's tree is actuated: from `root` (default: the tree's root link) to
/// `tip` (default: the end of the chain from the root, where it branches into two or more
/// subtrees with movable joints, or where nothing below it moves).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Chain {
    /// The base link (fixed to the world); `None`: the tree's root.
    pub root: Option<String>,
    /// The last actuated body's link (or a link welded to it); `None`: the chain's end.
    pub tip: Option<String>,
}

/// A link's mass, centre of mass and inertia about it, in some body's frame.
struct Inertial {
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

impl Inertial {
    /// The inertial of `link` in its own frame.
    fn of(link: &urdf_rs::Link) -> Self {
        let i = &link.inertial.inertia;
        let local = Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        let frame = pose(&link.inertial.origin);
        let rotation = frame.rotation.to_rotation_matrix();
        Self {
            mass: link.inertial.mass.value,
            com: frame.translation.vector,
            inertia: rotation.matrix() * local * rotation.matrix().transpose(),
        }
    }

    /// This inertial, given in a frame at `pose` in the body's frame, in the body's frame.
    fn moved(&self, pose: &Isometry3<f64>) -> Self {
        let rotation = pose.rotation.to_rotation_matrix();
        Self {
            mass: self.mass,
            com: (pose * nalgebra::Point3::from(self.com)).coords,
            inertia: rotation.matrix() * self.inertia * rotation.matrix().transpose(),
        }
    }

    /// The inertial of two rigidly joined bodies (parallel-axis theorem about the joint centre
    /// of mass). A massless part changes nothing, bit for bit.
    fn merged(self, other: Self) -> Self {
        if other.mass == 0.0 {
            return self;
        }
        if self.mass == 0.0 {
            return other;
        }
        let mass = self.mass + other.mass;
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shifted = |part: &Self| {
            let d = part.com - com;
            part.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * part.mass
        };
        Self {
            inertia: shifted(&self) + shifted(&other),
            mass,
            com,
        }
    }
}

/// A body of the arm as it is assembled: the links welded into it so far.
struct Body {
    inertial: Inertial,
    welded: Vec<(String, Isometry3<f64>)>,
    collisions: Vec<Collision>,
}

impl Body {
    /// The body of link `own` alone.
    fn of(own: &urdf_rs::Link) -> Result<Self> {
        Ok(Self {
            inertial: Inertial::of(own),
            welded: Vec::new(),
            collisions: collisions(own, None)?,
        })
    }

    /// Welds link `own` into this body at `frame` (in the body's frame).
    fn weld(&mut self, own: &urdf_rs::Link, frame: Isometry3<f64>) -> Result<()> {
        let inertial = Inertial::of(own);
        check_member_inertial(&own.name, &inertial)?;
        let empty = Inertial {
            mass: 0.0,
            com: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        };
        self.inertial = std::mem::replace(&mut self.inertial, empty).merged(inertial.moved(&frame));
        self.welded.push((own.name.clone(), frame));
        self.collisions.extend(collisions(own, Some(&frame))?);
        Ok(())
    }

    /// The moving link `name` this body makes, its mass and inertia checked.
    fn into_link(self, name: &str) -> Result<ArmLink> {
        let Inertial { mass, com, inertia } = self.inertial;
        let with = if self.welded.is_empty() {
            String::new()
        } else {
            format!(
                " (with the links welded to it: {:?})",
                self.welded.iter().map(|w| w.0.as_str()).collect::<Vec<_>>()
            )
        };
        if !(mass.is_finite() && mass > 0.0) {
            return Err(Error::Urdf(format!(
                "link '{name}' needs a positive mass{with} (got {mass}); is its <inertial> \
                 missing?"
            )));
        }
        if !finite(inertia.as_slice()) || inertia.cholesky().is_none() {
            return Err(Error::Urdf(format!(
                "link '{name}' has an inertia tensor that is not positive definite{with}"
            )));
        }
        Ok(ArmLink {
            name: name.to_string(),
            welded: self.welded,
            mass,
            com,
            inertia,
            collisions: self.collisions,
        })
    }
}

/// Whether a joint moves (anything but `fixed`).
fn movable(joint: &urdf_rs::Joint) -> bool {
    !matches!(joint.joint_type, urdf_rs::JointType::Fixed)
}

/// A URDF's kinematic tree, checked: every joint names links that exist, and no link has two
/// parents.
struct Tree<'a> {
    robot: &'a urdf_rs::Robot,
}

impl<'a> Tree<'a> {
    fn new(robot: &'a urdf_rs::Robot) -> Result<Self> {
        let tree = Self { robot };
        if robot.joints.is_empty() {
            return Err(Error::Urdf("no joints".into()));
        }
        for joint in &robot.joints {
            for (role, name) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
                if tree.link(name).is_none() {
                    return Err(Error::Urdf(format!(
                        "joint '{}' names {role} link '{name}', which does not exist",
                        joint.name
                    )));
                }
            }
            let parents: Vec<&str> = robot
                .joints
                .iter()
                .filter(|j| j.child.link == joint.child.link)
                .map(|j| j.name.as_str())
                .collect();
            if parents.len() > 1 {
                return Err(Error::Urdf(format!(
                    "link '{}' is the child of joints {parents:?}: closed loops are not supported",
                    joint.child.link
                )));
            }
        }
        Ok(tree)
    }

    fn link(&self, name: &str) -> Option<&'a urdf_rs::Link> {
        self.robot.links.iter().find(|l| l.name == name)
    }

    fn children(&self, parent: &str) -> Vec<&'a urdf_rs::Joint> {
        self.robot
            .joints
            .iter()
            .filter(|j| j.parent.link == parent)
            .collect()
    }

    /// The chain's root: `root_link` when named, else the one link that is no joint's child.
    fn root(&self, named: Option<&str>) -> Result<&'a str> {
        if let Some(root) = named {
            return self.link(root).map(|l| l.name.as_str()).ok_or_else(|| {
                Error::Urdf(format!("root_link '{root}' is not a link of the URDF"))
            });
        }
        let roots: Vec<&str> = self
            .robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|n| !self.robot.joints.iter().any(|j| j.child.link == *n))
            .collect();
        match roots[..] {
            [root] => Ok(root),
            _ => Err(Error::Urdf(format!(
                "expected exactly one root link, found {roots:?} (a closed loop, or separate \
                 trees: name one as root_link)"
            ))),
        }
    }

    /// The joints below `root`, parents before children; a joint met twice closes a loop, and
    /// a floating, planar or spherical joint is refused by name.
    fn subtree(&self, root: &'a str) -> Result<Vec<&'a urdf_rs::Joint>> {
        let mut subtree: Vec<&urdf_rs::Joint> = Vec::new();
        let mut frontier = vec![root];
        while let Some(parent) = frontier.pop() {
            for joint in self.children(parent) {
                if subtree.len() > self.robot.joints.len() || joint.child.link == root {
                    return Err(Error::Urdf(format!("joint '{}' closes a loop", joint.name)));
                }
                subtree.push(joint);
                frontier.push(&joint.child.link);
            }
        }
        for joint in &subtree {
            use urdf_rs::JointType as T;
            if matches!(joint.joint_type, T::Floating | T::Planar | T::Spherical) {
                return Err(Error::Urdf(format!(
                    "joint '{}' is {:?}: only revolute, continuous, prismatic and fixed joints \
                     are supported",
                    joint.name, joint.joint_type
                )));
            }
        }
        Ok(subtree)
    }

    /// Whether any joint below `link` moves.
    fn moves_below(&self, link: &str) -> bool {
        let mut frontier = vec![link];
        while let Some(parent) = frontier.pop() {
            for joint in self.children(parent) {
                if movable(joint) {
                    return true;
                }
                frontier.push(&joint.child.link);
            }
        }
        false
    }

    /// The joints from `root` to `tip` (fixed ones included); without a tip, down while one
    /// child alone leads to motion (a gripper's fingers, two moving subtrees, end it).
    fn path(
        &self,
        root: &str,
        tip: Option<&str>,
        subtree: &[&'a urdf_rs::Joint],
    ) -> Result<Vec<&'a urdf_rs::Joint>> {
        let mut path = Vec::new();
        if let Some(tip) = tip {
            let mut at = tip;
            while at != root {
                let Some(joint) = subtree.iter().find(|j| j.child.link == at) else {
                    return Err(Error::Urdf(format!(
                        "tip_link '{tip}' is not a link below '{root}'"
                    )));
                };
                path.push(*joint);
                at = &joint.parent.link;
            }
            path.reverse();
            return Ok(path);
        }
        let mut at = root;
        loop {
            let onward: Vec<&urdf_rs::Joint> = self
                .children(at)
                .into_iter()
                .filter(|j| movable(j) || self.moves_below(&j.child.link))
                .collect();
            let [joint] = onward[..] else { break };
            path.push(joint);
            at = &joint.child.link;
        }
        Ok(path)
    }

    /// Every link of `subtree` joined to a body: the base (0), or the body of the actuated joint
    /// above it (k + 1), at the pose its fixed joints (and other joints at rest) compose; each
    /// actuated joint's origin set in its parent body's frame. Also the tip's pose in its body.
    fn weld(
        &self,
        root: &'a str,
        subtree: &[&'a urdf_rs::Joint],
        actuated: &[&urdf_rs::Joint],
        joints: &mut [ArmJoint],
        tip: &str,
    ) -> Result<(Vec<Body>, Isometry3<f64>)> {
        let link = |name: &str| self.link(name).expect("a checked link");
        let mut bodies: Vec<Body> = std::iter::once(root)
            .chain(actuated.iter().map(|j| j.child.link.as_str()))
            .map(|name| Body::of(link(name)))
            .collect::<Result<_>>()?;
        let mut placed: Vec<(&str, usize, Isometry3<f64>)> = vec![(root, 0, Isometry3::identity())];
        for joint in subtree {
            let &(_, body, at) = placed
                .iter()
                .find(|(name, ..)| *name == joint.parent.link)
                .expect("parents come first");
            let child = joint.child.link.as_str();
            if let Some(k) = actuated.iter().position(|j| j.name == joint.name) {
                joints[k].origin = at * pose(&joint.origin);
                placed.push((child, k + 1, Isometry3::identity()));
                continue;
            }
            let frame = at * pose(&joint.origin) * rest_motion(joint)?;
            bodies[body].weld(link(child), frame)?;
            placed.push((child, body, frame));
        }
        let tip_offset = placed
            .iter()
            .find(|(name, ..)| *name == tip)
            .map(|p| p.2)
            .expect("the tip is in the subtree");
        Ok((bodies, tip_offset))
    }
}

impl ArmDescription {
    /// Parses and checks a URDF document, actuating `chain`.
    pub fn from_urdf_str(text: &str, chain: &Chain) -> Result<Self> {
        let robot = urdf_rs::read_from_string(text).map_err(|e| Error::Urdf(e.to_string()))?;
        Self::from_robot(&robot, chain)
    }

    /// Reads, parses and checks a URDF file, actuating `chain`; its meshes' file names are
    /// resolved (not read).
    pub fn from_urdf_file(path: &std::path::Path, chain: &Chain) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Urdf(format!("cannot read {}: {e}", path.display())))?;
        Self::from_urdf_text_at(&text, path, chain)
    }

    /// Parses and checks the URDF text of the file at `path` (not read), actuating `chain`; its
    /// meshes' file names are resolved as that file's.
    pub fn from_urdf_text_at(text: &str, path: &std::path::Path, chain: &Chain) -> Result<Self> {
        let in_file = |e: Error| Error::Urdf(format!("{}: {e}", path.display()));
        let mut arm = Self::from_urdf_str(text, chain).map_err(in_file)?;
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

    /// The arm of a parsed URDF: the tree checked, the chain chosen, every other link of the
    /// subtree welded into the body it rides on.
    fn from_robot(robot: &urdf_rs::Robot, chain: &Chain) -> Result<Self> {
        let tree = Tree::new(robot)?;
        let root = tree.root(chain.root.as_deref())?;
        let subtree = tree.subtree(root)?;
        let path = tree.path(root, chain.tip.as_deref(), &subtree)?;
        let tip = path.last().map_or(root, |j| j.child.link.as_str());
        let actuated: Vec<&urdf_rs::Joint> = path.into_iter().filter(|j| movable(j)).collect();
        if actuated.is_empty() {
            return Err(Error::Urdf(format!(
                "no revolute, continuous or prismatic joint on the chain from '{root}' to '{tip}'"
            )));
        }
        let mut joints = actuated
            .iter()
            .map(|j| actuated_joint(j))
            .collect::<Result<Vec<_>>>()?;
        let (bodies, tip_offset) = tree.weld(root, &subtree, &actuated, &mut joints, tip)?;
        let mut bodies = bodies.into_iter();
        let base = bodies.next().expect("the base body");
        let links = actuated
            .iter()
            .zip(bodies)
            .map(|(joint, body)| body.into_link(&joint.child.link))
            .collect::<Result<_>>()?;
        Ok(Self {
            name: robot.name.clone(),
            base: root.to_string(),
            base_welded: base.welded,
            base_collisions: base.collisions,
            tip: tip.to_string(),
            tip_offset,
            joints,
            links,
            disabled_collisions: Vec::new(),
        })
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Every URDF link of the arm: the base, the moving links, and the links welded to them.
    pub fn link_names(&self) -> impl Iterator<Item = &str> {
        let bodies = std::iter::once((&self.base, &self.base_welded))
            .chain(self.links.iter().map(|l| (&l.name, &l.welded)));
        bodies.flat_map(|(name, welded)| {
            std::iter::once(name.as_str()).chain(welded.iter().map(|(w, _)| w.as_str()))
        })
    }

    /// Reads the `disable_collisions` pairs of an SRDF (MoveIt's semantic description) into
    /// [`ArmDescription::disabled_collisions`]; a pair naming a link the arm lacks is refused.
    pub fn disable_collisions_from_srdf(&mut self, srdf: &str) -> Result<()> {
        #[derive(serde::Deserialize)]
        struct Srdf {
            #[serde(default)]
            disable_collisions: Vec<Pair>,
        }
        #[derive(serde::Deserialize)]
        struct Pair {
            #[serde(rename = "@link1")]
            link1: String,
            #[serde(rename = "@link2")]
            link2: String,
        }
        let parsed: Srdf =
            quick_xml::de::from_str(srdf).map_err(|e| Error::Urdf(format!("SRDF: {e}")))?;
        let known: std::collections::BTreeSet<&str> = self.link_names().collect();
        let mut pairs = Vec::new();
        for pair in parsed.disable_collisions {
            for link in [&pair.link1, &pair.link2] {
                if !known.contains(link.as_str()) {
                    return Err(Error::Urdf(format!(
                        "SRDF: disable_collisions names '{link}', which is not a link of the arm"
                    )));
                }
            }
            pairs.push([pair.link1, pair.link2]);
        }
        self.disabled_collisions = pairs;
        Ok(())
    }
}

/// A welded link's own inertial must be physical (its body's sum is checked as a whole).
fn check_member_inertial(name: &str, inertial: &Inertial) -> Result<()> {
    let physical = inertial.mass.is_finite()
        && inertial.mass >= 0.0
        && finite(inertial.inertia.as_slice())
        && finite(inertial.com.as_slice());
    if !physical {
        return Err(Error::Urdf(format!(
            "link '{name}' needs a finite, non-negative mass and a finite inertia"
        )));
    }
    Ok(())
}

/// The checked actuated joint of a revolute, continuous or prismatic URDF joint (its origin in
/// its parent body's frame filled in by the caller).
fn actuated_joint(joint: &urdf_rs::Joint) -> Result<ArmJoint> {
    let name = &joint.name;
    let bad = |msg: String| Err(Error::Urdf(msg));
    if let Some(mimic) = &joint.mimic {
        return bad(format!(
            "joint '{name}' mimics '{}': a mimic joint on the actuated chain is not supported \
             (end the chain before it with tip_link)",
            mimic.joint
        ));
    }
    let kind = match &joint.joint_type {
        urdf_rs::JointType::Revolute => JointKind::Revolute,
        urdf_rs::JointType::Continuous => JointKind::Continuous,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        other => unreachable!("only movable joints are actuated, not {other:?}"),
    };
    let axis = Vector3::from(joint.axis.xyz.0);
    if !finite(axis.as_slice()) || axis.norm() < 1e-9 {
        return bad(format!("joint '{name}' has no usable axis"));
    }
    let limit = &joint.limit;
    let (lower, upper) = match kind {
        JointKind::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
        JointKind::Revolute | JointKind::Prismatic => {
            if !(finite(&[limit.lower, limit.upper]) && limit.lower < limit.upper) {
                return bad(format!(
                    "joint '{name}' needs limits with lower < upper (got {} .. {})",
                    limit.lower, limit.upper
                ));
            }
            (limit.lower, limit.upper)
        }
    };
    if !(limit.effort.is_finite() && limit.effort > 0.0) {
        return bad(format!(
            "joint '{name}' needs a positive effort limit (got {})",
            limit.effort
        ));
    }
    let velocity = if limit.velocity.is_finite() && limit.velocity > 0.0 {
        limit.velocity
    } else {
        0.0
    };
    let (damping, friction) = joint
        .dynamics
        .as_ref()
        .map_or((0.0, 0.0), |d| (d.damping, d.friction));
    if !(damping.is_finite() && damping >= 0.0) {
        return bad(format!(
            "joint '{name}' has a negative or non-finite damping"
        ));
    }
    if !(friction.is_finite() && friction >= 0.0) {
        return bad(format!(
            "joint '{name}' has a negative or non-finite friction"
        ));
    }
    if !finite(&joint.origin.xyz.0) || !finite(&joint.origin.rpy.0) {
        return bad(format!("joint '{name}' has a non-finite origin"));
    }
    Ok(ArmJoint {
        name: name.clone(),
        kind,
        origin: pose(&joint.origin),
        axis: axis.normalize(),
        lower,
        upper,
        effort: limit.effort,
        velocity,
        damping,
        friction,
        armature: 0.0,
    })
}

/// The motion of a joint off the actuated chain, welded where it rests: at 0, or at the limit
/// nearest 0 when 0 lies outside its limits.
fn rest_motion(joint: &urdf_rs::Joint) -> Result<Isometry3<f64>> {
    if !finite(&joint.origin.xyz.0) || !finite(&joint.origin.rpy.0) {
        return Err(Error::Urdf(format!(
            "joint '{}' has a non-finite origin",
            joint.name
        )));
    }
    let limit = &joint.limit;
    let rest = if limit.lower <= limit.upper && finite(&[limit.lower, limit.upper]) {
        0.0f64.clamp(limit.lower, limit.upper)
    } else {
        0.0
    };
    let axis = Vector3::from(joint.axis.xyz.0);
    if rest == 0.0 || axis.norm() < 1e-9 || !finite(axis.as_slice()) {
        return Ok(Isometry3::identity());
    }
    let axis = nalgebra::Unit::new_normalize(axis);
    Ok(match joint.joint_type {
        urdf_rs::JointType::Prismatic => {
            Isometry3::translation(axis.x * rest, axis.y * rest, axis.z * rest)
        }
        _ => Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_axis_angle(&axis, rest),
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_benchmark_arm_parses() {
        let arm = ArmDescription::from_urdf_str(ARM5DOF_URDF, &Chain::default()).unwrap();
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
        ArmDescription::from_urdf_str(&text, &Chain::default())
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
                r#"type="floating">
    <parent link="turret"/>"#
            )
            .contains("joint 'shoulder_pitch' is Floating: only revolute")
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

    fn parse(text: &str) -> ArmDescription {
        ArmDescription::from_urdf_str(text, &Chain::default()).unwrap()
    }

    /// The model's M(q) and bias at a few configurations, as bits.
    fn model_bits(arm: &ArmDescription) -> Vec<u64> {
        let model = crate::plant::arm::rigid_body::RigidBodyModel::new(arm, 9.81);
        let mut bits = Vec::new();
        for k in 0..7 {
            let q: Vec<f64> = (0..arm.dof())
                .map(|i| ((k * 5 + i) as f64 * 0.7).sin() * 2.5)
                .collect();
            let qd: Vec<f64> = (0..arm.dof())
                .map(|i| ((k + i) as f64 * 1.3).cos())
                .collect();
            bits.extend(model.mass_matrix(&q).unwrap().iter().map(|x| x.to_bits()));
            bits.extend(model.bias(&q, &qd).unwrap().iter().map(|x| x.to_bits()));
        }
        bits
    }

    fn same_dynamics(a: &ArmDescription, b: &ArmDescription) {
        for (x, y) in a.joints.iter().zip(&b.joints) {
            assert_eq!((x.origin, x.axis), (y.origin, y.axis), "joint {}", x.name);
        }
        for (x, y) in a.links.iter().zip(&b.links) {
            assert_eq!(
                (x.mass, x.com, x.inertia),
                (y.mass, y.com, y.inertia),
                "link {}",
                x.name
            );
        }
        assert_eq!(model_bits(a), model_bits(b));
    }

    #[test]
    fn massless_fixed_frames_and_branches_cost_nothing_bit_for_bit() {
        // A world link above the base, a tool0 frame on the hand, a camera mount off the upper
        // arm: the same model, bit for bit.
        let framed = ARM5DOF_URDF
            .replacen(
                r#"<link name="base_link">"#,
                r#"<link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="base_link"/>
  </joint>
  <link name="base_link">"#,
                1,
            )
            .replacen(
                "</robot>",
                r#"  <link name="tool0"/>
  <joint name="tool0_joint" type="fixed">
    <parent link="hand"/><child link="tool0"/>
    <origin xyz="0 0 0.12" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="camera"/>
  <joint name="camera_mount" type="fixed">
    <parent link="upper_arm"/><child link="camera"/>
    <origin xyz="0.05 0 0.2"/>
  </joint>
</robot>"#,
                1,
            );
        let (plain, framed) = (parse(ARM5DOF_URDF), parse(&framed));
        assert_eq!(
            (framed.base.as_str(), framed.tip.as_str()),
            ("world", "hand")
        );
        assert_eq!(framed.dof(), 5);
        same_dynamics(&plain, &framed);
        // The welded frames are kept by name, at their poses.
        assert_eq!(framed.base_welded[0].0, "base_link");
        assert_eq!(framed.links[1].welded[0].0, "camera");
        assert_eq!(framed.links[4].welded[0].0, "tool0");
        // Ending the chain at tool0 changes nothing but the tip's offset.
        let at_tool = ArmDescription::from_urdf_str(
            &ARM5DOF_URDF.replacen(
                "</robot>",
                r#"<link name="tool0"/><joint name="t" type="fixed"><parent link="hand"/><child link="tool0"/><origin xyz="0 0 0.12"/></joint></robot>"#,
                1,
            ),
            &Chain { root: None, tip: Some("tool0".into()) },
        )
        .unwrap();
        assert_eq!(at_tool.tip, "tool0");
        assert_eq!(
            at_tool.tip_offset.translation.vector,
            Vector3::new(0.0, 0.0, 0.12)
        );
        same_dynamics(&plain, &at_tool);
    }

    #[test]
    fn a_fixed_joint_merges_its_child_as_the_hand_merged_equivalent_bit_for_bit() {
        // The turret as two halves of 0.75 kg on a fixed joint; the halves' numbers are dyadic,
        // so the parallel-axis sum is exact and its hand-merged equivalent can be written out:
        // each half diag(0.125, 0.125, 0.0625) at z = +-0.25 from the joint centre z = 0.5;
        // shifted by 0.75 * 0.25^2 = 0.046875 about x and y: the sum diag(0.34375, 0.34375, 0.125).
        let turret = |inertial: &str, extra: &str| {
            ARM5DOF_URDF
                .replacen(
                    r#"<origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="1.5"/>
      <!-- cylinder r = 0.06, h = 0.15 -->
      <inertia ixx="0.0041625" ixy="0" ixz="0" iyy="0.0041625" iyz="0" izz="0.0027"/>"#,
                    inertial,
                    1,
                )
                .replacen("</robot>", &format!("{extra}</robot>"), 1)
        };
        let halves = turret(
            r#"<origin xyz="0 0 0.25"/><mass value="0.75"/>
      <inertia ixx="0.125" ixy="0" ixz="0" iyy="0.125" iyz="0" izz="0.0625"/>"#,
            r#"<link name="turret_top"><inertial><origin xyz="0 0 0.25"/><mass value="0.75"/>
      <inertia ixx="0.125" ixy="0" ixz="0" iyy="0.125" iyz="0" izz="0.0625"/></inertial></link>
  <joint name="turret_split" type="fixed"><parent link="turret"/><child link="turret_top"/>
    <origin xyz="0 0 0.5"/></joint>"#,
        );
        let merged = turret(
            r#"<origin xyz="0 0 0.5"/><mass value="1.5"/>
      <inertia ixx="0.34375" ixy="0" ixz="0" iyy="0.34375" iyz="0" izz="0.125"/>"#,
            "",
        );
        assert_ne!(halves, merged);
        let (halves, merged) = (parse(&halves), parse(&merged));
        assert_eq!(halves.links[0].welded[0].0, "turret_top");
        same_dynamics(&merged, &halves);
    }

    #[test]
    fn continuous_and_prismatic_joints_are_read_with_their_limits() {
        let text = ARM5DOF_URDF
            .replacen(
                r#"<joint name="base_yaw" type="revolute">"#,
                r#"<joint name="base_yaw" type="continuous">"#,
                1,
            )
            .replacen(
                r#"<joint name="wrist_roll" type="revolute">"#,
                r#"<joint name="wrist_roll" type="prismatic">"#,
                1,
            );
        let arm = parse(&text);
        assert_eq!(arm.joints[0].kind, JointKind::Continuous);
        assert_eq!(
            (arm.joints[0].lower, arm.joints[0].upper),
            (f64::NEG_INFINITY, f64::INFINITY)
        );
        assert_eq!(arm.joints[4].kind, JointKind::Prismatic);
        assert_eq!((arm.joints[4].lower, arm.joints[4].upper), (-3.0, 3.0));
        assert_eq!(arm.joints[4].velocity, 8.0);
    }

    #[test]
    fn the_chain_ends_where_the_tree_branches_into_moving_subtrees() {
        // Two fingers on prismatic joints (one a mimic) below the hand: the chain ends at the
        // hand, the fingers welded with their mass (closed, at 0).
        let finger = |name: &str, y: f64, mimic: &str| {
            format!(
                r#"<link name="{name}"><inertial><origin xyz="0 0 0.02"/><mass value="0.1"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial></link>
  <joint name="{name}_joint" type="prismatic"><parent link="hand"/><child link="{name}"/>
    <origin xyz="0 {y} 0.12"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/>{mimic}</joint>"#
            )
        };
        let text = ARM5DOF_URDF.replacen(
            "</robot>",
            &format!(
                "{}{}</robot>",
                finger("left", 0.01, ""),
                finger("right", -0.01, r#"<mimic joint="left_joint"/>"#)
            ),
            1,
        );
        let arm = parse(&text);
        assert_eq!((arm.dof(), arm.tip.as_str()), (5, "hand"));
        let hand = &arm.links[4];
        assert_eq!(
            hand.welded.iter().map(|w| w.0.as_str()).collect::<Vec<_>>(),
            ["left", "right"]
        );
        assert!(
            (hand.mass - 0.8).abs() < 1e-15,
            "0.6 + 2 x 0.1: {}",
            hand.mass
        );
        // Asked for, the chain runs on through the left finger: 6 joints.
        let long = ArmDescription::from_urdf_str(
            &text,
            &Chain {
                root: None,
                tip: Some("left".into()),
            },
        )
        .unwrap();
        assert_eq!(long.dof(), 6);
        assert_eq!(long.joints[5].kind, JointKind::Prismatic);
        // Through the mimic finger it is refused, by name.
        let err = ArmDescription::from_urdf_str(
            &text,
            &Chain {
                root: None,
                tip: Some("right".into()),
            },
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("joint 'right_joint' mimics 'left_joint'"),
            "{err}"
        );
        // A root in the middle: the links above it are not part of the arm.
        let upper = ArmDescription::from_urdf_str(
            &text,
            &Chain {
                root: Some("upper_arm".into()),
                tip: None,
            },
        )
        .unwrap();
        assert_eq!((upper.dof(), upper.base.as_str()), (3, "upper_arm"));
    }

    #[test]
    fn unsupported_constructs_are_refused_naming_the_joint() {
        assert!(
            broken(
                r#"<dynamics damping="0.05" friction="0"/>"#,
                r#"<dynamics damping="0.05" friction="-0.3"/>"#
            )
            .contains("joint 'base_yaw' has a negative or non-finite friction")
        );
        assert!(
            broken(
                r#"<joint name="elbow_pitch" type="revolute">"#,
                r#"<joint name="elbow_pitch" type="planar">"#
            )
            .contains("joint 'elbow_pitch' is Planar")
        );
        // A second parent for a link closes a loop.
        let looped = broken(
            "</robot>",
            r#"<joint name="loop" type="fixed"><parent link="hand"/><child link="turret"/></joint></robot>"#,
        );
        assert!(
            looped.contains("closed loops are not supported") && looped.contains("loop"),
            "{looped}"
        );
        let chain = |root: Option<&str>, tip: Option<&str>| {
            ArmDescription::from_urdf_str(
                ARM5DOF_URDF,
                &Chain {
                    root: root.map(Into::into),
                    tip: tip.map(Into::into),
                },
            )
            .unwrap_err()
            .to_string()
        };
        assert!(chain(Some("nowhere"), None).contains("root_link 'nowhere' is not a link"));
        assert!(
            chain(Some("forearm"), Some("turret"))
                .contains("tip_link 'turret' is not a link below 'forearm'")
        );
        assert!(
            chain(None, Some("base_link")).contains("no revolute, continuous or prismatic joint")
        );
    }

    #[test]
    fn the_shipped_robots_parse_as_published() {
        let robots = crate::plant::arm::robots::ROBOTS;
        let summary: Vec<(&str, usize, String, String)> = robots
            .iter()
            .map(|r| {
                let arm = ArmDescription::from_urdf_str(r.urdf, &Chain::default()).unwrap();
                (r.name, arm.dof(), arm.base, arm.tip)
            })
            .collect();
        let expected = [
            ("arm5dof", 5, "base_link", "hand"),
            ("ur5", 6, "world", "wrist_3_link"),
            ("panda", 7, "panda_link0", "panda_hand"),
        ];
        for ((name, dof, base, tip), want) in summary.iter().zip(expected) {
            assert_eq!((*name, *dof, base.as_str(), tip.as_str()), want);
        }
        // The Panda's hand carries its flange, fingers and TCP frame; its mass theirs too
        // (0.73 kg hand + 2 x 0.015 kg fingers as published).
        let panda = ArmDescription::from_urdf_str(robots[2].urdf, &Chain::default()).unwrap();
        let hand = panda.links.last().unwrap();
        assert_eq!(hand.name, "panda_link7");
        assert!(
            hand.welded.iter().any(|w| w.0 == "panda_leftfinger"),
            "{:?}",
            hand.welded
        );
    }
}
