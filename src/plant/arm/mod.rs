//! `arm5dof`: the paper's 5-DOF manipulator (§"5-DOF Robot Manipulator") from `urdf/arm5dof.urdf`.

pub mod description;
pub mod rigid_body;
pub mod sim;
