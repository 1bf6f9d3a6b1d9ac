#pragma once
// The two-link spring case study (thesis section 2.4.3, Figs. 2.7-2.8): a support fixed above
// the ground holds a chain of two speed-driven pitch links; a passive prismatic suspension
// with a spring runs along the lower link to a sphere foot that touches the ground. Every
// dimension the thesis leaves open is a field of TwoLinkSpec, with its reason in
// doc/models.md; defaults() is the one place the values live.
#include <memory>

#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

// The two-link's foot on the ground (doc/models.md): a rubber pad on the friction spring of
// sim/ground_contact.h; 3e6 Pa sinks it about 0.4 mm under the 3.5 N the spring carries at
// 70 % compression.
inline ContactSpec defaultTwoLinkContact() {
  ContactSpec c;
  c.model = ContactModel::FrictionSpring;
  c.material.stiffness = 3e6;             // Pa
  c.material.dissipation = 1.0;           // s/m
  c.material.friction_static = 0.8;
  c.material.friction_dynamic = 0.6;
  c.material.slip_speed = 0.01;           // m/s
  c.material.tangential_stiffness = 2e4;  // N/m
  c.material.tangential_damping = 20.0;   // N s/m
  return c;
}

struct TwoLinkSpec {
  double upper_length = 0.1;        // m, support pin to knee pin
  double lower_length = 0.1;        // m, knee pin to the suspension's top
  double link_mass = 0.1;           // kg, each link
  double link_width = 0.01;         // m, square cross-section of each link
  double spring_rest_length = 0.05; // m, the thesis's "unity" length
  double spring_stiffness = 100.0;  // N/m
  double spring_damping = 0.5;      // N·s/m
  double spring_min_fraction = 0.1; // bump stop when compressed to 10 % of rest length
  double foot_mass = 0.05;          // kg (a lighter foot is the fastest mode)
  double foot_radius = 0.01;        // m
  double upper_angle_deg = 40.0;    // initial pitch of the upper link from hanging straight down
  double knee_angle_deg = -80.0;    // initial pitch of the lower link relative to the upper
  // Ground contact: a rubber-like foot (doc/models.md).
  ContactSpec contact = defaultTwoLinkContact();

  // Throws gaitforge::Error naming the first invalid field.
  void validate() const;
  // Height of the support pin above the ground: the foot touches the ground at the initial
  // posture with the spring at its rest length.
  double supportHeight() const;
};

// Builds the model: joints "top" (support) and "bottom" (knee), suspension "spring", foot
// "foot". The initial posture is TwoLinkSpec's angles with both joints at rest.
std::unique_ptr<Mechanism> buildTwoLink(const TwoLinkSpec& spec);

}  // namespace gaitforge
