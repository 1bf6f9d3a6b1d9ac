#pragma once
// A legged body (model/legged_body.h) whose mechanism comes from a URDF instead of from its
// values: the file export-urdf writes from the body (model/urdf_export.h), or one edited from
// it. The legs are found by the names export-urdf gives them, for a leg `L`:
//   links  L_scapula, L_humerus, L_forearm, L_foot (the foot's sphere collision its foot);
//   joints L_scapula (a pitch-only scapula) or L_scapula_roll, L_scapula_yaw, L_scapula_pitch
//          (the roll-pitch-yaw one, three pins), L_shoulder, L_elbow, and L_spring (prismatic,
//          with its <gaitforge_spring>: the suspension);
// the URDF's root link is the torso. Every joint without a spring is driven. Each leg's points
// (the shoulder B, the elbow C, the forearm's end) are where the URDF puts the joints; the
// torso starts where the body's values rest it (torsoRest), every joint at 0.
//
// Throws InputError naming the URDF file, the link or joint and its line for a file that is
// not a robot, or lacks a link or joint a leg needs.
#include "gaitforge/model/legged_body.h"

namespace gaitforge {

LeggedBody buildLeggedBodyFromUrdf(const LeggedBodySpec& spec,
                                   const BeforeFinalize& before_finalize = {});

}  // namespace gaitforge
