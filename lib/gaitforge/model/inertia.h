#pragma once
// Central inertia tensors of the thesis's building blocks (Table 4.1), in the shape's own
// principal frame. The thesis derives its models' inertias from these formulas rather than
// taking an engine's defaults; so do we.
#include <Simbody.h>

namespace gaitforge {

// Solid cuboid of mass m; width w along x, height h along y, depth d along z.
inline SimTK::Inertia cuboidInertia(double m, double w, double h, double d) {
  return SimTK::Inertia(m * (h * h + d * d) / 12.0, m * (w * w + d * d) / 12.0,
                        m * (w * w + h * h) / 12.0);
}

// Solid cylinder of mass m, radius r and height h, its axis along z.
inline SimTK::Inertia cylinderInertia(double m, double r, double h) {
  const double across = m * (3.0 * r * r + h * h) / 12.0;
  return SimTK::Inertia(across, across, m * r * r / 2.0);
}

// Solid sphere of mass m and radius r.
inline SimTK::Inertia sphereInertia(double m, double r) {
  return SimTK::Inertia(0.4 * m * r * r);
}

// Mass properties about a body's origin for a shape whose centre sits at `center` (body
// frame) and whose principal frame is rotated by `R_BS` from the body frame.
inline SimTK::MassProperties shapeMassProperties(double m, const SimTK::Vec3& center,
                                                 const SimTK::Rotation& R_BS,
                                                 const SimTK::Inertia& central_in_shape) {
  const SimTK::Inertia central_in_body = central_in_shape.reexpress(~R_BS);
  return SimTK::MassProperties(m, center, central_in_body.shiftFromMassCenter(-center, m));
}

}  // namespace gaitforge
