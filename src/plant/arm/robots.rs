//! The robots shipped with the binary: published descriptions vendored under `urdf/` with their
//! licences (`urdf/README.md`), their URDF text compiled in so that the dynamics need no file,
//! their meshes read from the robots directory when contacts ask for them.

use std::path::PathBuf;

use crate::error::{Error, Result};
use crate::plant::arm::description::{ARM5DOF_URDF, ArmDescription, Chain};

/// A shipped robot.
#[derive(Debug)]
pub struct Robot {
    /// Its name in configs (`plant.robot`).
    pub name: &'static str,
    /// One line on it: maker, model, joints, where it was published.
    pub description: &'static str,
    /// The URDF, as published.
    pub urdf: &'static str,
    /// The URDF's path under the robots directory (its meshes are resolved from there).
    pub path: &'static str,
    /// The licence it was published under.
    pub licence: &'static str,
    /// Its published SRDF (MoveIt's semantic description): the link pairs never checked for
    /// contact.
    pub srdf: Option<&'static str>,
    /// A published home pose, one value per joint of its default chain: the reference's centre
    /// unless the config gives one (`None`: each joint's mid-range).
    pub home: Option<&'static [f64]>,
}

/// The shipped robots.
// The home poses are the published numbers (to 4-6 decimals), not approximations of pi's.
#[allow(clippy::approx_constant)]
pub const ROBOTS: &[Robot] = &[
    Robot {
        name: "arm5dof",
        description: "the paper's 5-DOF arm (primitive shapes), this project's",
        urdf: ARM5DOF_URDF,
        path: "arm5dof.urdf",
        licence: "MIT OR Apache-2.0",
        srdf: None,
        home: None,
    },
    Robot {
        name: "ur5",
        description: "Universal Robots UR5, 6 revolute joints (ROS-Industrial's ur_description, \
                      as example-robot-data 6.0.0 ships it)",
        urdf: include_str!(
            "../../../urdf/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
        ),
        path: "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf",
        licence: "BSD",
        srdf: Some(include_str!(
            "../../../urdf/example-robot-data/robots/ur_description/srdf/ur5.srdf"
        )),
        // MuJoCo Menagerie's UR5e keyframe `home` (its SRDF has no group state): upright, the
        // forearm level; the URDF's mid-range (all 0) lays the arm along the floor.
        home: Some(&[-1.5708, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]),
    },
    Robot {
        name: "panda",
        description: "Franka Emika Panda, 7 revolute joints, the hand and its two fingers welded \
                      (franka_description, as example-robot-data 6.0.0 ships it)",
        urdf: include_str!(
            "../../../urdf/example-robot-data/robots/panda_description/urdf/panda.urdf"
        ),
        path: "example-robot-data/robots/panda_description/urdf/panda.urdf",
        licence: "Apache-2.0",
        srdf: Some(include_str!(
            "../../../urdf/example-robot-data/robots/panda_description/srdf/panda.srdf"
        )),
        // Its SRDF's group state `default`.
        home: Some(&[0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]),
    },
];

/// The robots directory: `$MTLHRL_ROBOTS_DIR`, else this source tree's `urdf/`.
pub fn robots_dir() -> PathBuf {
    std::env::var_os("MTLHRL_ROBOTS_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/urdf")))
}

/// The shipped robot `name`; an unknown name is refused with the list.
pub fn find(name: &str) -> Result<&'static Robot> {
    ROBOTS.iter().find(|r| r.name == name).ok_or_else(|| {
        let names: Vec<&str> = ROBOTS.iter().map(|r| r.name).collect();
        Error::Config(format!(
            "robot: '{name}' is not a shipped robot (one of {names:?}; or give plant.urdf)"
        ))
    })
}

impl Robot {
    /// Every mesh its URDF names, as written and where it lies (under the robots directory),
    /// sorted by name: what the browser client draws it from.
    pub fn meshes(&self) -> Result<Vec<(String, PathBuf)>> {
        crate::plant::arm::description::mesh_files_of(self.urdf, &robots_dir().join(self.path))
    }

    /// Its description on `chain`, the meshes' file names resolved under the robots directory,
    /// its SRDF's pairs disabled.
    pub fn description(&self, chain: &Chain) -> Result<ArmDescription> {
        let mut arm =
            ArmDescription::from_urdf_text_at(self.urdf, &robots_dir().join(self.path), chain)?;
        if let Some(srdf) = self.srdf {
            arm.disable_collisions_from_srdf(srdf)?;
        }
        Ok(arm)
    }
}
