#pragma once
// The genes that stand a limb up (thesis sections 3.3, 4.2, 6.2.1): one smooth speed pulse
// (a, t1, t2; Fig. 3.6, functions/smooth_pulse.h) on each of its three pitch joints. Shared by
// the single forelimb, the cart's standing phase and the quadruped's.
#include <cstddef>
#include <string>
#include <vector>

#include "gaitforge/model/forelimb.h"

namespace gaitforge {

struct PulseGenes {
  double a = 0.0;   // rad/s, the pulse's peak speed (0 holds the joint)
  double t1 = 0.5;  // s, start
  double t2 = 1.5;  // s, end
};

struct LimbPulses {
  PulseGenes scapula, shoulder, elbow;
};

// scapula_a, scapula_t1, scapula_t2, shoulder_a, ..., elbow_t2: LimbPulses in order.
const std::vector<std::string>& standingPulseGeneNames();

// The i-th of the nine, in standingPulseGeneNames() order.
double& pulseGene(LimbPulses& pulses, std::size_t i);
// Nine values in standingPulseGeneNames() order.
LimbPulses limbPulses(const double* nine);

// Gives the limb's scapula, shoulder and elbow pitch joints their pulses.
void setLimbPulses(Mechanism& mechanism, const Forelimb& limb, const LimbPulses& pulses);

}  // namespace gaitforge
