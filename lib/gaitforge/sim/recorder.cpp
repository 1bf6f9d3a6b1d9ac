#include "gaitforge/sim/recorder.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "gaitforge/core/error.h"

namespace gaitforge {

Recorder::Recorder(const Mechanism& mechanism) : mechanism_(mechanism) {
  header_.push_back("time_s");
  for (const auto& joint : mechanism.joints) {
    for (const auto& axis : joint.axes) {
      const std::string base = joint.name + "_" + axis;
      mobility_names_.push_back(base);
      for (const char* suffix : {"_angle_rad", "_speed_rad_s", "_torque_Nm", "_power_W"})
        header_.push_back(base + suffix);
    }
  }
  for (const auto& spring : mechanism.springs) header_.push_back(spring.name + "_length_m");
  for (const auto& foot : mechanism.feet) {
    header_.push_back(foot.name + "_height_m");
    header_.push_back(foot.name + "_contact");
  }
  // Where the model is, for stick figures: each shape's long axis (its two end points) and each
  // foot's centre, in ground (x forward, y up).
  for (const auto& shape : mechanism.shapes)
    for (const char* end : {"_from", "_to"})
      for (const char* axis : {"_x_m", "_y_m", "_z_m"}) header_.push_back(shape.name + end + axis);
  for (const auto& foot : mechanism.feet)
    for (const char* axis : {"_x_m", "_y_m", "_z_m"}) header_.push_back(foot.name + axis);
  // Each suspension from its top (where its link ends) to the foot it carries.
  for (const auto& spring : mechanism.springs)
    for (const char* end : {"_top", "_bottom"})
      for (const char* axis : {"_x_m", "_y_m", "_z_m"}) header_.push_back(spring.name + end + axis);
  for (const auto& body : mechanism.attitudes)
    for (const char* angle : {"_yaw_rad", "_pitch_rad", "_roll_rad"})
      header_.push_back(body.name + angle);
  for (const char* name : {"com_x_m", "com_y_m", "com_z_m", "kinetic_J", "gravity_J", "spring_J",
                           "contact_elastic_J", "dissipated_J", "work_J"})
    header_.push_back(name);
  joint_energy_.assign(mobility_names_.size(), 0.0);
  last_abs_power_.assign(mobility_names_.size(), 0.0);
  mobility_power_.assign(mobility_names_.size(), 0.0);
}

std::vector<std::pair<std::string, double>> Recorder::jointEnergies() const {
  std::vector<std::pair<std::string, double>> energies;
  for (std::size_t i = 0; i < mobility_names_.size(); ++i)
    energies.emplace_back(mobility_names_[i], joint_energy_[i]);
  return energies;
}

double Recorder::damperPower(const SimTK::State& s) const {
  double power = 0.0;
  for (const auto& spring : mechanism_.springs) {
    const double v = spring.slider.getOneU(s, SimTK::MobilizerUIndex(0));
    power += spring.damping * v * v;
  }
  return power;
}

void Recorder::onStep(const SimTK::State& s) { accumulate(s); }

void Recorder::accumulate(const SimTK::State& s) {
  const double t = s.getTime();
  // Steps and samples arrive in time order; the state at t = 0 and at the end comes as both.
  if (started_ && t <= last_time_) return;
  mechanism_.system.realize(s, SimTK::Stage::Acceleration);
  // Each motor's power once: summed for the work, its magnitude for the joint's energy.
  double power = 0.0;
  std::size_t k = 0;
  for (const auto& joint : mechanism_.joints) {
    for (int i = 0; i < static_cast<int>(joint.axes.size()); ++i, ++k) {
      mobility_power_[k] = appliedJointTorque(s, joint.mobod, i) *
                           joint.mobod.getOneU(s, SimTK::MobilizerUIndex(i));
      power += mobility_power_[k];
    }
  }
  const double damper = damperPower(s);
  const double dt = started_ ? t - last_time_ : 0.0;
  if (started_) {
    work_ += 0.5 * (power + last_power_) * dt;
    damper_dissipated_ += 0.5 * (damper + last_damper_power_) * dt;
  }
  for (std::size_t m = 0; m < mobility_power_.size(); ++m) {
    const double p = std::abs(mobility_power_[m]);
    if (started_) joint_energy_[m] += 0.5 * (p + last_abs_power_[m]) * dt;
    last_abs_power_[m] = p;
  }
  started_ = true;
  last_time_ = t;
  last_power_ = power;
  last_damper_power_ = damper;
}

void Recorder::onSample(const SimTK::State& s) {
  // The samples between steps also enter the work integrals: the trapezoid rule over steps
  // alone is too coarse where the integrator takes long steps.
  accumulate(s);
  const Mechanism& m = mechanism_;
  m.system.realize(s, SimTK::Stage::Acceleration);
  std::vector<double> row;
  row.reserve(header_.size());
  row.push_back(s.getTime());
  for (const auto& joint : m.joints) {
    for (int i = 0; i < static_cast<int>(joint.axes.size()); ++i) {
      const double u = joint.mobod.getOneU(s, SimTK::MobilizerUIndex(i));
      const double tau = appliedJointTorque(s, joint.mobod, i);
      row.push_back(joint.mobod.getOneQ(s, SimTK::MobilizerQIndex(i)));
      row.push_back(u);
      row.push_back(tau);
      row.push_back(tau * u);
    }
  }
  double spring_energy = 0.0;
  for (const auto& spring : m.springs) {
    row.push_back(m.springLength(s, spring));
    spring_energy += spring.spring.calcPotentialEnergyContribution(s) +
                     spring.stop.calcPotentialEnergyContribution(s);
  }
  for (const auto& foot : m.feet) {
    row.push_back(foot.heightAboveGround(s));
    row.push_back(foot.touchesGround(s) ? 1.0 : 0.0);
  }
  for (const auto& shape : m.shapes) {
    int axis = 0;  // the box's longest half extent
    for (int k = 1; k < 3; ++k)
      if (shape.half_extents[k] > shape.half_extents[axis]) axis = k;
    SimTK::Vec3 half(0);
    half[axis] = shape.half_extents[axis];
    for (double sign : {-1.0, 1.0}) {
      const SimTK::Vec3 p = shape.body.findStationLocationInGround(s, shape.X_BS * (sign * half));
      row.insert(row.end(), {p[0], p[1], p[2]});
    }
  }
  for (const auto& foot : m.feet) {
    const SimTK::Vec3 p = foot.body.findStationLocationInGround(s, foot.p_BC);
    row.insert(row.end(), {p[0], p[1], p[2]});
  }
  for (const auto& spring : m.springs) {
    // The slider's inboard frame sits at the rest length along its X axis from the top.
    const SimTK::Transform& X_PF = spring.slider.getInboardFrame(s);
    const SimTK::Vec3 top = spring.slider.getParentMobilizedBody().findStationLocationInGround(
        s, X_PF.p() - spring.rest_length * SimTK::Vec3(X_PF.R().x()));
    const SimTK::Vec3 bottom = spring.slider.getBodyOriginLocation(s);
    row.insert(row.end(), {top[0], top[1], top[2], bottom[0], bottom[1], bottom[2]});
  }
  for (const auto& body : m.attitudes) {
    const SimTK::Vec3 angles = body.body.getBodyRotation(s).convertThreeAxesRotationToThreeAngles(
        SimTK::BodyRotationSequence, SimTK::YAxis, SimTK::ZAxis, SimTK::XAxis);
    row.insert(row.end(), {angles[0], angles[1], angles[2]});
  }
  const SimTK::Vec3 com = m.matter.calcSystemMassCenterLocationInGround(s);
  const double gravity = m.gravity.calcPotentialEnergyContribution(s);
  const double potential = m.system.calcPotentialEnergy(s);
  row.push_back(com[0]);
  row.push_back(com[1]);
  row.push_back(com[2]);
  row.push_back(m.system.calcKineticEnergy(s));
  row.push_back(gravity);
  row.push_back(spring_energy);
  row.push_back(potential - gravity - spring_energy);
  row.push_back(m.contactDissipatedEnergy(s) + damper_dissipated_);
  row.push_back(work_);
  rows_.push_back(std::move(row));
}

std::size_t Recorder::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw Error("no channel named '" + name + "'");
}

std::vector<double> Recorder::channel(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> values;
  values.reserve(rows_.size());
  for (const auto& row : rows_) values.push_back(row[c]);
  return values;
}

std::vector<double> Recorder::footContact(std::size_t foot) const {
  GF_CHECK(foot < mechanism_.feet.size(), "the model has no foot number " << foot);
  return channel(mechanism_.feet[foot].name + "_contact");
}

std::string Recorder::toCsv() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < header_.size(); ++i) out << (i ? "," : "") << header_[i];
  out << '\n' << std::setprecision(10);
  for (const auto& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
    out << '\n';
  }
  return out.str();
}

}  // namespace gaitforge
