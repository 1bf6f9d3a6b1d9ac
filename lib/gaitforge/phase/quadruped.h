#pragma once
// The quadruped's phases (thesis sections 6.2-6.3), one class because they share the model and
// the trot starts where standing ended:
// - Stand (6.2.1-6.2.2): smooth speed pulses on the three pitch joints; the forelimbs run the
//   forelimb standing solution (settings.front_pulses), the hind limbs the 9 genes, left and
//   right alike; roll and yaw held still (see below). Fitness after the duration: the mean of
//   five terms, the four of section 3.3 over the four limbs (cost/standing.h) and front and
//   hind at the same height (1 at zero difference, 0 at kLevelHeightScale).
// - Trot (6.2.3): 0.8 Hz speeds on all 20 joints, diagonal pairs together: front right and
//   hind left run the functions from phase 0, front left and hind right half a period later.
//   The directions of Table 6.1 fix each joint's sign (the "support" half of the cycle comes
//   first): scapula pitch back, elbow pitch back in front and forward behind (the fast-return
//   function), roll with the foot inward, yaw back. Only the shoulder's direction is "not
//   determined": its gene is signed. 10 genes, front and hind amplitudes; left and right
//   share them, mirrored by the joint frames. Fitness: mean of standing height (each of the
//   four scapula-body joints scored against 0.24 m, the scores averaged) and forward speed of
//   the torso against 0.15 m/s.
//   Options beyond the thesis (doc/models.md says why): each angle may start mid-swing
//   (mid_range_start), the elbows may lead (elbow_phase_deg), and the fitness may add the
//   diagonal pairs' contact pattern (pattern_weight) and the backward replay's speed
//   (backward_weight).
//   Backward (section 6.3): the same genes with the joints' motion reversed, in three
//   readings (QuadrupedPhaseSettings::Motion), each replayed and reported.
//
// Roll and yaw "act as passive joints" while standing (6.2.1). A Simbody Motion drives all
// mobilities of its mobilizer, and the scapula-body joint is one Gimbal; leaving two of its
// three free would take three pins and two massless bodies per limb, 1.7 times the cost per
// realization (engine-notes), in every phase. Here they are held at their rest angle.
//
// A body other than a foot touching the ground is a fall, scored as on the cart: halved and
// scaled by how long the run lasted; so is a torso pitched or rolled beyond max_tilt_deg
// (the trot's study sets 20 degrees: the GA's best trot without it rolled 29 degrees and
// turned 65 degrees in 2 s, doc/results.md). A recorded trot run (the best one, for best.json) also
// simulates, from the same start, the validation replay (validation_duration, 6 s) and the
// backward replay, and reports their speeds and the 6 s run's gait (report/gait_metrics.h).
#include <array>
#include <string>
#include <vector>

#include "gaitforge/model/quadruped.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"

namespace gaitforge {

enum class QuadrupedTask { Stand, Trot };

constexpr double kLevelHeightScale = 0.05;  // m, front minus hind height scoring 0 (~10 deg)

struct QuadrupedPhaseSettings {
  QuadrupedTask task = QuadrupedTask::Stand;
  double duration = 2.0;                 // s
  IntegratorSettings integrator;
  // The forelimbs' standing pulses (a, t1, t2 for scapula, shoulder, elbow), section 6.2.1.
  // The default holds them still; a study states the forelimb study's solution.
  std::array<double, 9> front_pulses{0, 0.5, 1.5, 0, 0.5, 1.5, 0, 0.5, 1.5};
  double standing_height = 0.24;         // m
  double frequency_hz = 0.8;
  double reference_speed = 0.15;         // m/s
  double validation_duration = 6.0;      // s, the trot's validation replay
  // Torso pitch or roll beyond this is a fall, scored as a touch (0 = no limit).
  double max_tilt_deg = 0.0;
  // The elbow's speed function runs this far ahead of its limb's other joints (0 = the
  // thesis's 0 / 180 degree sequences; doc/models.md explains why a trot needs about 90).
  double elbow_phase_deg = 0.0;
  // false (the thesis): each speed starts its cycle at phase 0, so every angle swings to one
  // side of the standing posture and back; true: each starts a quarter cycle later, in the
  // middle of its swing, so the angles oscillate about the standing posture.
  bool mid_range_start = false;
  // Weight of the trot's contact-pattern term (report/gait_metrics.h trotPatternScore, over
  // the run's last whole period) beside height and speed, each of weight 1; 0 = the thesis's
  // two terms only.
  double pattern_weight = 0.0;
  // Weight of a backward term: the speed of the backward replay in backward_reading (below)
  // scored against -reference_speed as the forward speed is, a fall scaled as a fall; 0 = not
  // scored (each evaluation then simulates once, not twice).
  double backward_weight = 0.0;
  // > 0: the backward term is a requirement instead (cost/walking.h requiredSpeedScore): 1 once
  // the replay goes backward this fast (m/s), so beyond it the search weighs only the forward
  // trot; 0 = scored against -reference_speed.
  double backward_required_speed = 0.0;
  // How the joints move (section 6.3's "reversing the direction of the joint motion", read
  // three ways; doc/models.md):
  // - TimeReversed: every joint's motion played in reverse time, u_b(t) = -u(-t), so each
  //   joint retraces its path the other way;
  // - Negated: every speed's sign flipped, u_b(t) = -u(t);
  // - Mirrored: each joint moves as its front-back mirror image would: the pitch joints
  //   (scapula pitch, shoulder, elbow) and yaw reversed, roll kept (a reflection through the
  //   transverse plane reverses rotations about the lateral and vertical axes, not about
  //   the fore-aft one).
  enum class Motion { Forward, TimeReversed, Negated, Mirrored };
  Motion motion = Motion::Forward;
  Motion backward_reading = Motion::TimeReversed;  // the backward term's replay
};

struct QuadrupedPrelude {
  QuadrupedPhaseSettings settings;
  std::vector<double> genes;             // canonical order
};

class QuadrupedPhase : public Phase {
 public:
  static const std::vector<std::string>& geneNames(QuadrupedTask task);
  // Names of the front_pulses options, in their order: front_scapula_a, ...
  static const std::vector<std::string>& frontPulseNames();

  QuadrupedPhase(const QuadrupedSpec& spec, QuadrupedPhaseSettings settings,
                 const std::vector<std::string>& gene_order,
                 const std::vector<QuadrupedPrelude>& prelude);

  PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) override;
  double failureFitness() const override { return 0.0; }
  const Mechanism& mechanism() const override { return *model_.mechanism; }
  const Quadruped& model() const { return model_; }
  const SimTK::State& startState() const { return start_; }

 private:
  void setJointFunctions(const QuadrupedPhaseSettings& settings, const std::vector<double>& p);
  // Simulates from start_ for `duration` with the functions set; fills `end`.
  SimulationStatus simulateFromStart(double duration, const IntegratorSettings& integrator,
                                     const std::vector<SimulationObserver*>& observers,
                                     SimTK::State* end);
  // The backward term of the trot's fitness (QuadrupedPhaseSettings::backward_weight).
  double backwardTerm(const std::vector<double>& p);
  // The torso's mean forward speed from the start state to `s` (realized here to Position).
  double speedFromStart(const SimTK::State& s) const;
  // The trot's replays, for a recorded run: validation speed and gait, backward speed.
  void addReplayMetrics(const std::vector<double>& p, PhaseOutcome& outcome);

  QuadrupedSpec spec_;
  QuadrupedPhaseSettings settings_;
  Quadruped model_;
  GeneSlots slots_;
  SimTK::State start_;
};

}  // namespace gaitforge
