#pragma once
// The quadruped's genes by name and as named groups (thesis sections 6.2.1, 6.2.3):
// - Stand: the hind limbs' standing pulses, hind_scapula_a ... hind_elbow_t2 (LimbPulses; the
//   forelimbs' come from the settings, the forelimb study's solution);
// - Trot: one amplitude per joint kind, front and hind, left and right sharing theirs.
// - TrotClosedLoop: the trot's amplitudes, then the limb clocks' gains (control/trot_cpg.h):
//   contact_gain, contact_phase, coupling_gain, heading_gain, roll_gain.
// - Either trot, on a body with a "middle" group (doc/bodies.md): the middle legs' own five
//   amplitudes, middle_scapula_amplitude ... middle_yaw_amplitude, after the task's genes, when
//   the study names them; without them the middle legs run their posture's (front or hind).
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/phase/standing_pulses.h"

namespace gaitforge {

enum class QuadrupedTask { Stand, Trot, TrotClosedLoop };
// Trot and TrotClosedLoop: the same cost, joint families of their own.
inline bool isTrot(QuadrupedTask task) { return task != QuadrupedTask::Stand; }

// A limb's trot amplitudes (rad/s): magnitudes, except the shoulder's, whose direction Table 6.1
// leaves "not determined".
struct TrotLimbGenes {
  double scapula = 0.0, shoulder = 0.0, elbow = 0.0, roll = 0.0, yaw = 0.0;
};
// The closed-loop trot's gains (their units: control/trot_cpg.h TrotCpgGains).
struct CpgGeneGains {
  double contact = 0.0, contact_phase = 0.0, coupling = 0.0, heading = 0.0, roll = 0.0;
};
struct TrotGenes {
  TrotLimbGenes front, hind;
  std::optional<TrotLimbGenes> middle;  // the middle legs' own, when the study names them
  CpgGeneGains gains;                   // zero for the open-loop trot
};

// The canonical gene names of a task, in the order of the groups above, with the middle legs'
// own amplitudes last when `middle`.
std::vector<std::string> quadrupedGeneNames(QuadrupedTask task, bool middle = false);
// middle_scapula_amplitude ... middle_yaw_amplitude.
const std::vector<std::string>& middleGeneNames();
// front_scapula_a ... front_elbow_t2: the settings' front pulses, named as options.
const std::vector<std::string>& frontPulseNames();

// From canonical genes (throws Error for a vector of another length).
LimbPulses hindPulses(const std::vector<double>& stand_genes);
// Either trot's genes (10 open loop, 15 closed loop; 5 more with `middle`).
TrotGenes trotGenes(const std::vector<double>& trot_genes, bool middle = false);

}  // namespace gaitforge
