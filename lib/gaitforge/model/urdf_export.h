#pragma once
// A built model (sim/mechanism.h) written as URDF (issue 41: `gaitforge export-urdf`), so that
// a body of this program opens in any URDF viewer or simulator. The tree is read from Simbody,
// not from a body file, so any model the program builds from pins, gimbals and sliders exports
// the same way:
// - each mobilized body is a link, named by its shape, foot or spring (the body file's names:
//   torso, front_left_humerus, front_left_foot, ...), its frame its mobilizer's outboard frame,
//   so that at q = 0 the link frame is the joint frame as URDF defines it;
// - a pin is a continuous joint about z, a slider a prismatic joint along x with the limits
//   of its bump stops, and a gimbal (the roll-pitch-yaw scapula) three revolute joints about
//   x, y and z with two light links between them (kLightLinkMass);
// - the root (the torso, free) is the URDF root; its link frame is turned so that URDF's z is
//   the program's up (model/urdf_body.h has the conversion);
// - feet are collision spheres, every other shape a collision and visual box.
// What URDF cannot say is written as XML comments: a suspension's spring (stiffness, rest
// length, damping). Throws gaitforge::Error for a mobilizer type
// it cannot write.
#include <string>

#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

// The mass of each light link between a gimbal's three joints, kg, and its inertia, kg m^2:
// small against the scapula's 0.25 kg, and what a round trip adds to the body.
constexpr double kLightLinkMass = 1e-6;
constexpr double kLightLinkInertia = 1e-10;

std::string urdfOf(const Mechanism& mechanism, const std::string& robot_name);

}  // namespace gaitforge
