#include "gaitforge/phase/standing_pulses.h"

#include "gaitforge/core/error.h"
#include "gaitforge/functions/smooth_pulse.h"
#include "gaitforge/sim/prescribed_speed.h"

namespace gaitforge {

const std::vector<std::string>& standingPulseGeneNames() {
  static const std::vector<std::string> names = {
      "scapula_a", "scapula_t1", "scapula_t2", "shoulder_a", "shoulder_t1",
      "shoulder_t2", "elbow_a", "elbow_t1", "elbow_t2"};
  return names;
}

double& pulseGene(LimbPulses& pulses, std::size_t i) {
  GF_CHECK(i < 9, "a limb has nine standing pulse genes, asked for number " << i);
  PulseGenes* joint[3] = {&pulses.scapula, &pulses.shoulder, &pulses.elbow};
  double PulseGenes::*part[3] = {&PulseGenes::a, &PulseGenes::t1, &PulseGenes::t2};
  return joint[i / 3]->*part[i % 3];
}

LimbPulses limbPulses(const double* nine) {
  LimbPulses pulses;
  for (std::size_t i = 0; i < 9; ++i) pulseGene(pulses, i) = nine[i];
  return pulses;
}

void setLimbPulses(Mechanism& m, const Forelimb& limb, const LimbPulses& pulses) {
  auto pulse = [](const PulseGenes& g) { return std::make_unique<SmoothPulse>(g.a, g.t1, g.t2); };
  limb.scapula_pitch.setFunction(m, pulse(pulses.scapula));
  limb.shoulder.setFunction(m, pulse(pulses.shoulder));
  limb.elbow.setFunction(m, pulse(pulses.elbow));
}

}  // namespace gaitforge
