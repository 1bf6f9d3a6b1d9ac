#pragma once
// Records a simulation's channels at the output rate, for the runs that are exported (the
// optimizer's evaluations do not record). Channels, with units in their names:
//   per joint mobility: <joint>_<axis>_angle_rad, _speed_rad_s, _torque_Nm, _power_W
//   per suspension:     <spring>_length_m
//   per foot:           <foot>_height_m (lowest point above ground), <foot>_contact (0/1)
//   for stick figures:  <shape>_from/_to_{x,y,z}_m, <foot>_{x,y,z}_m (centre),
//                       <spring>_top/_bottom_{x,y,z}_m
//   per attitude body:  <body>_yaw_rad, _pitch_rad, _roll_rad (sim/mechanism.h AttitudeBody)
//   com_x_m, com_y_m, com_z_m
//   kinetic_J, gravity_J, spring_J (springs and bump stops), contact_elastic_J,
//   dissipated_J (contact, friction and suspension dampers), work_J (all driven joints)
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
  // Per joint mobility, "<joint>_<axis>": the energy its motor handled, integral of |power| dt
  // (positive and negative work both cost a real motor), in J.
  std::vector<std::pair<std::string, double>> jointEnergies() const;
  double damperDissipation() const { return damper_dissipated_; }

 private:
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
  std::vector<std::string> mobility_names_;
  std::vector<double> joint_energy_;       // per mobility, J
  std::vector<double> last_abs_power_;     // per mobility, W
  std::vector<double> mobility_power_;     // this step's, per mobility, W (no allocation per step)
  bool started_ = false;
};

}  // namespace gaitforge
