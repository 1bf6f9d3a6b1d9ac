#pragma once
// A built Simbody model and the handles the simulation, recorder and costs need: its driven
// joints, its suspension springs and its feet. Model builders (model/) make one; each worker
// thread owns its own, and nothing in it changes during a simulation except through the State.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "gaitforge/sim/contact_spec.h"
#include "gaitforge/sim/ground_contact.h"
#include "gaitforge/sim/prescribed_speed.h"

namespace gaitforge {

// A speed-controlled joint: every mobility of `mobod` follows a function of time.
struct DrivenJoint {
  std::string name;                      // e.g. "top"; channel names derive from it
  SimTK::MobilizedBody mobod;
  PrescribedSpeed* motion = nullptr;     // owned by the System
  // One name per mobility, e.g. {"pitch"}; a one-mobility joint may give {""} (no axis name).
  std::vector<std::string> axes;
};

// A passive prismatic suspension: spring length = rest_length + q of `slider`.
struct Suspension {
  std::string name;
  SimTK::MobilizedBody slider;
  double rest_length = 0.0;              // m
  double damping = 0.0;                  // N·s/m of the linear damper in parallel
  SimTK::Force::MobilityLinearSpring spring;
  SimTK::Force::MobilityLinearStop stop; // bump stops at the compressed / extended limits
};

// A bump stop on one coordinate (Simbody's Hunt-Crossley-like stop: a joint limit, a
// suspension's end), kept so that the Recorder can count what its dissipation takes out.
struct BumpStop {
  SimTK::MobilizedBody mobod;
  SimTK::MobilizerQIndex q;
  SimTK::Force::MobilityLinearStop stop;
};

// A box drawn for the model and checked for ground clearance: links, cart body, wheels. Feet
// and wheels may touch the ground; anything else touching it is reported (a fall).
struct Shape {
  std::string name;
  SimTK::MobilizedBody body;
  SimTK::Transform X_BS;                 // box centre and axes in the body frame
  SimTK::Vec3 half_extents;              // m
  bool may_touch_ground = false;
};

// A body whose attitude the Recorder writes (a quadruped's torso): <name>_yaw_rad,
// _pitch_rad, _roll_rad, the body-fixed Y-Z-X angles of R_GB = Ry(yaw) Rz(pitch) Rx(roll) with
// ground x forward, y up. Yaw is the heading of the body's x axis (positive turning from x
// towards -z, as the quadruped's heading_deg), pitch its x axis above the horizontal, roll about
// that axis. Yaw is wrapped to (-pi, pi]: unwrap it before taking differences.
struct AttitudeBody {
  std::string name;
  SimTK::MobilizedBody body;
};

struct Foot {
  std::string name;
  SimTK::MobilizedBody body;
  SimTK::Vec3 p_BC;                      // sphere centre in the body frame
  double radius = 0.0;

  // The sphere's lowest point above the ground plane y = 0 (negative while it presses in).
  double heightAboveGround(const SimTK::State& s) const {
    return body.findStationLocationInGround(s, p_BC)[1] - radius;
  }
  // In contact: the sphere reaches into the ground (the Recorder's <foot>_contact).
  bool touchesGround(const SimTK::State& s) const { return heightAboveGround(s) < 0.0; }
};

class Mechanism {
 public:
  // `contact` chooses how the spheres added by addGroundSphere meet the ground.
  explicit Mechanism(const ContactSpec& contact = {});
  Mechanism(const Mechanism&) = delete;
  Mechanism& operator=(const Mechanism&) = delete;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::Gravity gravity;
  GroundContact ground;  // ContactModel::FrictionSpring
  // ContactModel::SimbodyCompliant only (null otherwise).
  std::unique_ptr<SimTK::ContactTrackerSubsystem> tracker;
  std::unique_ptr<SimTK::CompliantContactSubsystem> compliant;

  std::vector<DrivenJoint> joints;
  // Driven mobilities that are not the gait's joints (the cart's wheels): the Recorder writes
  // and integrates them like joints, so the energy ledger holds their work, but a phase's
  // joint functions never drive them.
  std::vector<DrivenJoint> drives;
  std::vector<Suspension> springs;
  std::vector<BumpStop> stops;  // every bump stop, the suspensions' among them
  std::vector<Foot> feet;
  std::vector<Shape> shapes;
  std::vector<AttitudeBody> attitudes;
  // Times no integrator step may cross, where a force switches on or off (a push's start and
  // end, sim/body_pushes.h): while the motion is smooth an error-controlled step could pass
  // over a short pulse without once sampling it. Sorted; simulate() lands a step on each.
  std::vector<double> step_breaks;

  // A sphere of `radius` centred at `p_BC` on `body` that touches the ground (a foot, a
  // wheel), with the contact model chosen at construction.
  void addGroundSphere(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BC, double radius,
                       const GroundContactMaterial& material);
  // What every ground contact has dissipated since the model was built, J. Stage::Velocity.
  double contactDissipatedEnergy(const SimTK::State& s) const;

  // Call once after the builder added everything: realizes the topology and stores the
  // model's initial posture (set by the builder through `setInitialPosture`).
  void finalize(const std::function<void(SimTK::State&)>& setInitialPosture);
  // The state every simulation starts from (time 0, posture set, realized to Position).
  const SimTK::State& initialState() const { return initial_state_; }

  // Replaces the initial state (for a phase that starts where another ended); its time is
  // reset to 0 so that joint functions start from their beginning.
  void setInitialState(const SimTK::State& s);

  double springLength(const SimTK::State& s, const Suspension& spring) const;
  // Height above the ground (y = 0) of the lowest corner of a shape. Stage::Position.
  double lowestCorner(const SimTK::State& s, const Shape& shape) const;

 private:
  ContactSpec contact_;
  bool floor_added_ = false;

 private:
  SimTK::State initial_state_;
};

}  // namespace gaitforge
