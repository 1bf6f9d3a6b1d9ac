#pragma once
// The phases of two forelimbs on the support cart (thesis sections 4.2-5.6), one class for the
// three tasks because they share the model and hand their final state on to each other:
// - Stand (4.2): smooth speed pulses on the three pitch joints, left and right alike (9 genes,
//   standingPulseGeneNames()); fitness: the standing terms of cost/standing.h.
// - Step (4.3): sine speeds on the three pitch joints, left = +amplitude, right = -amplitude
//   (3 genes); fitness: the mean of standing height and lifted foot (cost/walking.h).
// - Walk (5.2-5.6): sine speeds on the scapula and shoulder pitch, the fast-return function on
//   the elbow, the right limb half a period behind the left (for the sines that is right =
//   -amplitude) (3 genes); with a roll-pitch-yaw scapula also sine speeds on each limb's roll
//   and yaw with their own amplitudes (4 more genes); fitness: the mean of standing height and
//   forward speed (cost/walking.h).
// The periodic functions start at phase zero at the phase's own t = 0.
//
// A body other than a foot or wheel reaching the ground is a fall: the run is scored at that
// instant, halved and scaled by how long it lasted (so it ranks below runs that did not fall,
// and later falls above earlier ones); while optimizing the simulation stops there.
//
// A phase may start from where earlier phases ended (its prelude): they are re-simulated once,
// when the phase is built, on this phase's own model, and every evaluation starts from the
// state they end in (time reset to 0).
#include <string>
#include <vector>

#include "gaitforge/model/forelimb_cart.h"
#include "gaitforge/phase/descriptor.h"
#include "gaitforge/phase/gait_targets.h"
#include "gaitforge/phase/gene_slots.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

enum class CartTask { Stand, Step, Walk };

struct CartPhaseSettings {
  CartTask task = CartTask::Stand;
  double duration = 2.0;                 // s
  IntegratorSettings integrator;
  ForelimbCartSpec model;                // its limb's scapula joint is the model name's
  bool wheels_driven = false;
  double wheel_speed = 3.5;              // rad/s when driven (section 5.4)
  double standing_height = 0.24;         // m, target of the height terms (section 5.2)
  double frequency_hz = 0.8;             // periodic functions (sections 4.3, 5.2)
  double reference_speed = 0.15;         // m/s (section 5.2)
};

// [phase.options] of the cart models.
inline const SettingsTable<CartPhaseSettings>& cartSettingsTable() {
  using S = CartPhaseSettings;
  static const SettingsTable<S> table = [] {
    SettingsTable<S> t("forelimb_cart");
    t.choice("wheels", &S::wheels_driven, {{"passive", false}, {"driven", true}},
             "the cart's wheels roll freely or are driven at wheel_speed")
        .number("wheel_speed", &S::wheel_speed, SettingRange::closed(-20, 20), "rad/s",
                "of driven wheels, + forward (section 5.4: 3.5)");
    addGaitTargetRows(t, &S::standing_height, &S::frequency_hz, &S::reference_speed);
    return t;
  }();
  return table;
}

using CartPrelude = PreludeStep<CartPhaseSettings>;

class ForelimbCartPhase : public Phase {
 public:
  // The canonical genes of a task on a model with the given scapula joint.
  static const std::vector<std::string>& geneNames(CartTask task, ScapulaJoint scapula);

  // Throws gaitforge::Error if a prelude step fails to simulate.
  ForelimbCartPhase(CartPhaseSettings settings, const std::vector<std::string>& gene_order,
                    const std::vector<CartPrelude>& prelude);

  PhaseOutcome run(const std::vector<double>& genes, Recorder* recorder) override;
  double failureFitness() const override { return 0.0; }
  const Mechanism& mechanism() const override { return *model_.mechanism; }

  // The state every evaluation starts from (after the prelude, time 0).
  const SimTK::State& startState() const { return start_; }

 private:
  // Gives the joints the functions of `task` for `genes` (canonical order).
  void setJointFunctions(CartTask task, const std::vector<double>& genes);
  SimTK::State prepareStart(const CartPhaseSettings& settings) const;
  SimTK::Vec3 frontMassCenter(const SimTK::State& s) const;

  CartPhaseSettings settings_;
  ForelimbCart model_;
  GeneSlots slots_;
  SimTK::State start_;
};

// Models "forelimb_cart" (pitch-only scapula) and "forelimb_cart_rpy" (roll-pitch-yaw), each
// with costs stand_up, step and walk, and options from cartSettingsTable().
std::vector<PhaseDescriptor> forelimbCartDescriptors();

}  // namespace gaitforge
