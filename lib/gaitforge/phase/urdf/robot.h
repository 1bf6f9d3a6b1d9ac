#pragma once
// A study's URDF robot built for its phases (doc/urdf.md): the body (model/urdf_body.h) from
// [phase.robot], each driven joint's foot, and each foot's place in the gait's cycle.
//
// A joint belongs to the foot below it: the one foot whose chain to the root passes through
// it. A joint above several feet (a spine) or none (a tail) belongs to none and runs at
// offset 0.
//
// The offsets: with [phase.robot] groups, group k of G starts its support half at k / G of the
// cycle. Without, the gait pattern's (control/gait_pattern.h) over the feet's rows and sides
// where they stand at the start: the feet sorted front to back (program x) taken two by two,
// each pair one left (z < 0) and one right; feet that are not such pairs need groups.
//
// Mirrored genes (the option symmetry = "mirrored"): each right foot's driven joints, from the
// root down, run the genes of its left partner's (same row), as the thesis quadruped's left
// and right share their amplitudes. The sign makes the motion the mirror image: +1 where the
// left joint's axis mirrored across the body's middle plane points along the right one's
// (a pitch axis), -1 where against it (a roll axis both sides give as +x).
//
// The closed loop (cost closed_loop_gait; control/trot_cpg.h): one limb clock per foot, its
// offset the foot's place in the cycle, each joint of a foot's chain run on that foot's clock.
// A pin whose axis lies within 30 degrees of the root's forward axis at the start is a roll
// joint and takes the roll correction, one within 30 degrees of the vertical a yaw joint and
// takes the heading correction, each turning the same way about the root's axis on every leg
// (the sign of its axis along it); a robot without either takes that correction nowhere.
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/control/trot_cpg.h"
#include "gaitforge/model/urdf_body.h"
#include "gaitforge/model/urdf_robot.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

struct UrdfRobotModel {
  UrdfRobot robot;
  UrdfBody body;
  // Per driven joint (mechanism joints' order), the index of its foot, or -1.
  std::vector<int> joint_foot;
  // Per foot (the study's order), its offset in [0, 1) of the cycle.
  std::vector<double> foot_offsets;
  // Per driven joint: the driven joint whose genes it runs (itself, or its left mirror
  // partner) and the sign it runs them with.
  std::vector<int> gene_joint;
  std::vector<double> gene_sign;
  // Per driven joint, the correction it takes in the closed loop and its sign (see the top).
  std::vector<CpgFeedback> feedback;
  std::vector<double> feedback_side;
  std::optional<LimbClocks> clocks;  // with `clocks` (the closed loop): one per foot

  // Whether any driven joint takes `kind` of correction.
  bool takes(CpgFeedback kind) const;

  // The driven joints that own genes, in order: their names name the genes.
  std::vector<std::string> geneJointNames() const;
  // Per driven joint, the place of its genes' owner among geneJointNames().
  std::vector<int> geneSlots() const;
};

// Builds `use`'s robot; `pattern` gives the offsets without groups ("" = no gait, every
// offset 0); `mirrored`, the right legs on the left's genes; `clocks`, the limb clocks of the
// closed loop (on the friction-spring contact, whose loads they read). Throws InputError
// naming the URDF file and the element, or `use`'s missing names and feet that need groups.
UrdfRobotModel buildUrdfRobotModel(const study::RobotUse& use, const std::string& pattern,
                                   bool mirrored = false, bool clocks = false);

// The joints `use` drives: its list, or every moving joint in the file's order.
std::vector<std::string> drivenJointNames(const UrdfRobot& robot, const study::RobotUse& use);

}  // namespace gaitforge
