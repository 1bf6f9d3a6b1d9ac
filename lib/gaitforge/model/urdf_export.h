#pragma once
// A built model (sim/mechanism.h) written as URDF (issue 41: `gaitforge export-urdf`), so that
// a body of this program opens in any URDF viewer or simulator. The tree is read from Simbody,
// not from a body file, so any model the program builds from pins, gimbals and sliders exports
// the same way:
// - each mobilized body is a link, named by its shape, foot or spring (the body file's names:
//   torso, front_left_humerus, front_left_foot, ...), its frame its mobilizer's outboard frame,
//   so that at q = 0 the link frame is the joint frame as URDF defines it;
// - a pin is a continuous joint about z, a slider a prismatic joint along x with the limits
//   of its bump stops, and a gimbal (the roll-pitch-yaw scapula) three continuous joints about
//   x, y and z, named by the driven joint's axes (front_left_scapula_roll, _yaw, _pitch), with
//   two light links between them (kLightLinkMass);
// - the root (the torso, free) is the URDF root; its link frame is turned so that URDF's z is
//   the program's up (model/urdf_body.h has the conversion);
// - feet are collision spheres, every other shape a collision and visual box.
// What URDF cannot say, a suspension's spring and bump stops, is this program's
// <gaitforge_spring> element in the joint (model/urdf_robot.h reads it back; other readers
// ignore it), its damper URDF's <dynamics damping>. Throws gaitforge::Error for a mobilizer
// type it cannot write.
#include <string>

#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

// The mass of each light link between a gimbal's three joints, kg, and its inertia, kg m^2
// (a 1 cm radius of gyration): what a round trip adds to the body. Measured on the stored
// trot at a fixed step (tests/run/urdf_round_trip_test.cpp, doc/urdf.md): links of 1e-6 kg
// move its fitness by 7e-5, of 1e-9 kg by 3e-8; all three joints of a limb are driven, so
// Simbody never divides by these masses.
constexpr double kLightLinkMass = 1e-9;
constexpr double kLightLinkInertia = 1e-13;

std::string urdfOf(const Mechanism& mechanism, const std::string& robot_name);

}  // namespace gaitforge
