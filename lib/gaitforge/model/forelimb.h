#pragma once
// The thesis's limb (sections 3.2-3.2.1, 4.1, Table 3.1), built once and used by every model
// that has limbs: a scapula link from the scapula-body joint A to the shoulder B, offset
// laterally by d so that A and B are not in one sagittal plane; a shoulder-elbow link (B to the
// elbow C); an elbow-foot link from C; a passive prismatic suspension with a spring along the
// elbow-foot link; a sphere foot with compliant contact.
//
// Frames: X forward, Y up, Z to the right. Every link's body frame has its origin at the
// link's inboard joint and, at the rest posture (all joint angles 0), the orientation of the
// body the limb hangs from; joint angles are measured from the rest posture. Axis signs (the
// thesis's own are unknown; with the rest posture below these give its standing gene ranges
// the motion that stands the limb up, doc/models.md):
//   pitch + = nose up (a hanging link's end swings forward), about the lateral axis;
//   roll  + = the foot swings inward (towards the body's midline), about the forward axis;
//   yaw   + = the toe turns inward, about the vertical axis;
// roll and yaw are mirrored between left and right, so mirrored limbs take equal angles.
// A roll-pitch-yaw scapula-body joint is one Gimbal (body-fixed roll, yaw, pitch), cheaper than
// three pins with massless bodies between them.
//
// Every dimension the thesis leaves open is a field of ForelimbSpec, with its reason in
// doc/models.md; the defaults here are the one place the values live.
#include <memory>
#include <string>

#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

enum class ScapulaJoint { Pitch, RollPitchYaw };

// A limb's rest posture in its sagittal plane: each link's direction at joint angles 0. The
// scapula (its sagittal projection, A -> B) by its slant below the horizontal, pointing
// forward (above 90 degrees it points back); the other two by their angle from the downward
// vertical, + forward (the link's end ahead of its start). The suspension runs along the
// elbow-foot link. Forelimbs take theirs from ForelimbSpec (slant_deg, humerus_rest_deg,
// forearm_rest_deg); hind limbs from model/hind_rest_posture.h.
struct LimbRestPosture {
  double scapula_slant_deg = 0.0;  // A -> B below the horizontal, forward
  double humerus_deg = 0.0;        // B -> C from the downward vertical
  double forearm_deg = 0.0;        // C -> the forearm's end from the downward vertical
};

// The limbs' feet on the ground (doc/models.md, "Feet and contact"): a hard rubber pad on the
// friction spring of sim/ground_contact.h. E = 1e7 Pa sinks a foot about 0.3 mm under a
// quarter of the quadruped's weight; dissipation 2 s/m (restitution about 0.4 at 0.5 m/s);
// the friction spring, about as stiff tangentially as the pad is normally, damped near
// critically on the foot, holds a standing foot without creep.
inline ContactSpec defaultFootContact() {
  ContactSpec c;
  c.model = ContactModel::FrictionSpring;
  c.material.stiffness = 1e7;               // Pa
  c.material.dissipation = 2.0;             // s/m
  c.material.friction_static = 0.8;
  c.material.friction_dynamic = 0.6;
  c.material.slip_speed = 0.01;             // m/s
  c.material.tangential_stiffness = 2e4;    // N/m
  c.material.tangential_damping = 60.0;     // N s/m
  return c;
}

struct ForelimbSpec {
  double scapula_length = 0.115;   // m, l: A to B in 3-D (the thesis's optimized value)
  double slant_deg = 54.7;         // theta: A->B below the horizontal in the sagittal plane
  double lateral_offset = 0.06;    // m, d: B outboard of A (Table 3.1)
  double humerus_length = 0.1;     // m, L2 (shoulder-elbow)
  double forearm_length = 0.1;     // m, L3 (elbow to the suspension's top)
  double link_width = 0.01;        // m, L4: link cross-section (Table 3.1)
  double link_depth = 0.01;        // m, L5
  double scapula_mass = 0.25;      // kg, m1
  double humerus_mass = 0.25;      // kg, m2
  double forearm_mass = 0.25;      // kg, m3
  double foot_mass = 0.2;          // kg, paw and lower limb (doc/models.md: a lighter foot is
                                   // the model's fastest mode)
  double foot_radius = 0.015;      // m
  double spring_rest_length = 0.02;   // m, suspension from the forearm's end to the foot centre
  double spring_stiffness = 5000.0;   // N/m
  double spring_damping = 40.0;       // N·s/m
  double spring_min_fraction = 0.1;   // bump stop at 10 % of rest length
  double spring_max_fraction = 1.5;   // and at 150 %
  // Rest posture (folded): the shoulder-elbow link points down and forward, the elbow-foot
  // link down and back, each this far from the vertical (doc/models.md compares this with the
  // dog-like fold, elbow behind the shoulder, on the chapter 3-4 studies).
  double humerus_rest_deg = 70.0;
  double forearm_rest_deg = 70.0;
  ScapulaJoint scapula_joint = ScapulaJoint::Pitch;
  // Foot-ground contact (doc/models.md gives each value its reason).
  ContactSpec contact = defaultFootContact();

  // Throws gaitforge::Error naming the first invalid field.
  void validate() const;
  // Length of the scapula's projection on the sagittal plane: sqrt(l^2 - d^2).
  double scapulaSagittal() const;
  double limbMass() const;
  // The forelimb's rest posture: scapula forward at the slant, shoulder-elbow link forward by
  // humerus_rest_deg, elbow-foot link back by forearm_rest_deg.
  LimbRestPosture forelimbRestPosture() const;
  // Height of A above the ground at a rest posture (the forelimb's by default) with the foot
  // just touching the ground and the spring at its rest length.
  double restHeight() const;
  double restHeight(const LimbRestPosture& posture) const;
};

// A driven mobility: its joint (an index into Mechanism::joints, -1 = none) and which of that
// joint's mobilities it is.
struct LimbAxis {
  int joint = -1;
  int mobility = 0;
  bool exists() const { return joint >= 0; }
  PrescribedSpeed& motion(Mechanism& m) const { return *m.joints.at(joint).motion; }
  void setFunction(Mechanism& m, std::unique_ptr<JointFunction> function) const {
    motion(m).setFunction(mobility, std::move(function));
  }
};

// The bodies and the points the costs need, each in its body's frame.
struct Forelimb {
  std::string name;                 // "left", "right" or "limb"
  int side = 1;                     // +1 right (+Z), -1 left
  SimTK::MobilizedBody scapula, humerus, forearm, foot;
  SimTK::Vec3 p_scapula_B;          // shoulder B on the scapula
  SimTK::Vec3 p_humerus_C;          // elbow C on the humerus
  SimTK::Vec3 p_forearm_E;          // forearm's end (suspension top) on the forearm
  // Each driven mobility of the limb: the scapula-body joint's roll, yaw and pitch (joint -1
  // for roll and yaw on a pitch-only scapula), the shoulder and the elbow. One Gimbal carries
  // all three of the scapula's (mobilities 0, 1, 2); a body built from a URDF, three pins.
  LimbAxis scapula_roll, scapula_yaw, scapula_pitch, shoulder, elbow;
  int foot_index = -1;              // into Mechanism::feet

  SimTK::Vec3 jointA(const SimTK::State& s) const;   // Ground positions, Stage::Position
  SimTK::Vec3 jointB(const SimTK::State& s) const;
  SimTK::Vec3 jointC(const SimTK::State& s) const;
  SimTK::Vec3 forearmEnd(const SimTK::State& s) const;
  SimTK::Vec3 footCentre(const SimTK::State& s) const;
};

// Adds a limb hanging from `parent` with A at `p_PA` (parent frame), its joints named
// "<name>_scapula", "<name>_shoulder", "<name>_elbow", its spring "<name>_spring", its foot
// "<name>_foot"; link boxes and the foot go into the mechanism's shapes. The limb rests in
// `posture` (addForelimb: the spec's forelimb posture).
Forelimb addLimb(Mechanism& m, SimTK::MobilizedBody& parent, const SimTK::Vec3& p_PA, int side,
                 const std::string& name, const ForelimbSpec& spec,
                 const LimbRestPosture& posture);
Forelimb addForelimb(Mechanism& m, SimTK::MobilizedBody& parent, const SimTK::Vec3& p_PA,
                     int side, const std::string& name, const ForelimbSpec& spec);


}  // namespace gaitforge
