// The link tree of a URDF: joints connect links by name; this resolves the names to indices and
// checks that the result is one tree (urdf_reader's last step).
#pragma once

#include "robot/urdf_model.h"

namespace wiresim {

// Fills UrdfJoint::parent_link/child_link, UrdfLink::parent_joint/child_joints,
// UrdfModel::root_link and UrdfMimic::joint_index. Throws UrdfError (file model.file, at the
// joint's <parent>/<child>/<mimic> or the link) for a reference to a link or joint the model
// lacks, a joint from a link to itself, a link with two parent joints, a loop of joints, more
// than one root link, and a mimic that refers to itself, to a fixed joint, or loops.
// Requires at least one link.
void connect_urdf_tree(UrdfModel& model);

}  // namespace wiresim
