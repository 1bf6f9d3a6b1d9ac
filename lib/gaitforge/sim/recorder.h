#pragma once
// Records a simulation's channels at the output rate, for the runs that are exported (the
// optimizer's evaluations do not record). Channels, with units in their names:
//   per joint mobility: <joint>_<axis>_angle_rad, _speed_rad_s, _torque_Nm, _power_W
//                       (the gait's joints, then the other drives: a cart's wheels)
//   per suspension:     <spring>_length_m
//   per foot:           <foot>_height_m (lowest point above ground), <foot>_contact (0/1)
//   for stick figures:  <shape>_from/_to_{x,y,z}_m, <foot>_{x,y,z}_m (centre),
//                       <spring>_top/_bottom_{x,y,z}_m
//   per attitude body:  <body>_yaw_rad, _pitch_rad, _roll_rad (sim/mechanism.h AttitudeBody)
//   com_x_m, com_y_m, com_z_m
//   kinetic_J, gravity_J, spring_J (springs and bump stops), contact_elastic_J,
//   dissipated_J (contact, friction, suspension dampers and bump stops), work_J (all driven joints and
//   drives); both 0 at the first sample, wherever the state came from (a hand-over's
//   dissipation stays in the hand-over)
// Work and damper dissipation are integrated with the trapezoid rule over every internal
// integrator step; contact dissipation is Simbody's own integral of the dissipated power.
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/sim/simulation.h"

namespace gaitforge {

class Recorder : public SimulationObserver {
 public:
  explicit Recorder(const Mechanism& mechanism);

  void onStep(const SimTK::State& s) override;
  void onSample(const SimTK::State& s) override;
  bool wantsSamples() const override { return true; }

  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  // Index of a channel by name; throws gaitforge::Error if there is none.
  std::size_t column(const std::string& name) const;
  std::vector<double> channel(const std::string& name) const;
  // <foot>_contact of the mechanism's foot number `foot` (Mechanism::feet).
  std::vector<double> footContact(std::size_t foot) const;
  std::string toCsv() const;

  double work() const { return work_; }
  // Per driven mobility, "<joint>_<axis>": what its motor did over the run. Positive work is
  // the integral of max(P, 0), negative of min(P, 0) (<= 0); their difference is the energy
  // the motor handled, the integral of |P| (positive and negative work both cost a real
  // motor). Peaks are the largest magnitudes at any step or sample.
  struct MobilityEnergy {
    std::string name;
    double positive_work_J = 0.0, negative_work_J = 0.0;
    double peak_torque_Nm = 0.0, peak_power_W = 0.0;
    double energy() const { return positive_work_J - negative_work_J; }
  };
  const std::vector<MobilityEnergy>& mobilityEnergies() const { return energies_; }
  double damperDissipation() const { return damper_dissipated_; }
  // The model's mass (kg) and gravity (m/s^2), read at the first state.
  double mass() const { return mass_; }
  double gravity() const { return gravity_; }

 private:
  // What the suspension dampers and the bump stops' dissipation take out, W.
  double damperPower(const SimTK::State& s) const;
  // Work and energy integrals (trapezoid rule) up to the state `s`.
  void accumulate(const SimTK::State& s);

  const Mechanism& mechanism_;
  std::vector<std::string> header_;
  std::vector<std::vector<double>> rows_;
  double work_ = 0.0;
  double damper_dissipated_ = 0.0;
  double last_time_ = 0.0;
  double last_power_ = 0.0;
  double last_damper_power_ = 0.0;
  std::vector<const DrivenJoint*> driven_;  // the joints, then the drives
  std::vector<MobilityEnergy> energies_;
  std::vector<double> last_power_of_;      // per mobility, W
  std::vector<double> mobility_power_;     // this step's, per mobility, W (no allocation per step)
  double contact_dissipated_at_start_ = 0.0;
  double mass_ = 0.0, gravity_ = 0.0;
  bool started_ = false;
};

}  // namespace gaitforge
