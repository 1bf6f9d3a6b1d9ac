#include "gaitforge/sim/recorder.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "gaitforge/core/error.h"

namespace gaitforge {

Recorder::Recorder(const Mechanism& mechanism) : mechanism_(mechanism) {
  header_.push_back("time_s");
  for (const auto* list : {&mechanism.joints, &mechanism.drives})
    for (const auto& joint : *list) driven_.push_back(&joint);
  for (const DrivenJoint* joint : driven_) {
    for (const auto& axis : joint->axes) {
      // A one-axis joint may leave its axis unnamed (a URDF joint: "knee_angle_rad").
      const std::string base = axis.empty() ? joint->name : joint->name + "_" + axis;
      energies_.push_back({base});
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
  last_power_of_.assign(energies_.size(), 0.0);
  mobility_power_.assign(energies_.size(), 0.0);
}

double Recorder::damperPower(const SimTK::State& s) const {
  double power = 0.0;
  for (const auto& spring : mechanism_.springs) {
    const double v = spring.slider.getOneU(s, SimTK::MobilizerUIndex(0));
    power += spring.damping * v * v;
  }
  // A stop's force f (Simbody: min(0, -k x (1 + d qdot)) past the upper bound, x = q - bound,
  // the mirror below the lower) less its elastic part -k x, whose energy is potential:
  // dissipated power -qdot (f + k x).
  for (const BumpStop& b : mechanism_.stops) {
    const double q = b.mobod.getOneQ(s, b.q), qdot = b.mobod.getOneQDot(s, b.q);
    const double k = b.stop.getStiffness(s), d = b.stop.getDissipation(s);
    double x = 0.0, f = 0.0;
    if (q > b.stop.getUpperBound(s)) {
      x = q - b.stop.getUpperBound(s);
      f = std::min(0.0, -k * x * (1 + d * qdot));
    } else if (q < b.stop.getLowerBound(s)) {
      x = q - b.stop.getLowerBound(s);
      f = std::max(0.0, -k * x * (1 - d * qdot));
    }
    power += -qdot * (f + k * x);
  }
  return power;
}

void Recorder::onStep(const SimTK::State& s) { accumulate(s); }

void Recorder::accumulate(const SimTK::State& s) {
  const double t = s.getTime();
  // Steps and samples arrive in time order; the state at t = 0 and at the end comes as both.
  if (started_ && t <= last_time_) return;
  mechanism_.system.realize(s, SimTK::Stage::Acceleration);
  if (!started_) {
    contact_dissipated_at_start_ = mechanism_.contactDissipatedEnergy(s);
    mass_ = mechanism_.matter.calcSystemMass(s);
    gravity_ = mechanism_.gravity.getMagnitude(s);
  }
  // Each motor's power once: summed for the work, split by sign for the mobility's work.
  double power = 0.0;
  std::size_t k = 0;
  for (const DrivenJoint* joint : driven_) {
    for (int i = 0; i < static_cast<int>(joint->axes.size()); ++i, ++k) {
      const double torque = appliedJointTorque(s, joint->mobod, i);
      mobility_power_[k] = torque * joint->mobod.getOneU(s, SimTK::MobilizerUIndex(i));
      power += mobility_power_[k];
      MobilityEnergy& e = energies_[k];
      e.peak_torque_Nm = std::max(e.peak_torque_Nm, std::abs(torque));
      e.peak_power_W = std::max(e.peak_power_W, std::abs(mobility_power_[k]));
    }
  }
  const double damper = damperPower(s);
  const double dt = started_ ? t - last_time_ : 0.0;
  if (started_) {
    work_ += 0.5 * (power + last_power_) * dt;
    damper_dissipated_ += 0.5 * (damper + last_damper_power_) * dt;
  }
  for (std::size_t m = 0; m < mobility_power_.size(); ++m) {
    // The trapezoid rule on each sign's part: their sum is the trapezoid rule on |P|.
    const double p = mobility_power_[m], last = last_power_of_[m];
    if (started_) {
      energies_[m].positive_work_J += 0.5 * (std::max(p, 0.0) + std::max(last, 0.0)) * dt;
      energies_[m].negative_work_J += 0.5 * (std::min(p, 0.0) + std::min(last, 0.0)) * dt;
    }
    last_power_of_[m] = p;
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
  for (const DrivenJoint* joint : driven_) {
    for (int i = 0; i < static_cast<int>(joint->axes.size()); ++i) {
      const double u = joint->mobod.getOneU(s, SimTK::MobilizerUIndex(i));
      const double tau = appliedJointTorque(s, joint->mobod, i);
      row.push_back(joint->mobod.getOneQ(s, SimTK::MobilizerQIndex(i)));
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
  row.push_back(m.contactDissipatedEnergy(s) - contact_dissipated_at_start_ +
                damper_dissipated_);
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
