#pragma once
// The hind limbs' rest posture (thesis section 6.2, eq. 6.1-6.3 and the formulas after them):
// a dog's hind leg at rest. The hind limb is the forelimb's design; only its rest posture
// differs:
// - the scapula link (hip to "shoulder", a dog's femur) starts as the forelimb's, C1 its
//   centre, and is turned by theta_a (20 degrees) towards the vertical about the lateral axis
//   through the scapula-body joint O, keeping its distance a = |C1| in the sagittal plane
//   (eq. 6.1: theta_2 = theta_1 - theta_a; the rotation is a cone in 3-D because the link is
//   offset laterally by d, Fig. 6.2);
// - the elbow-foot link (a dog's metatarsus) stands theta_b (10 degrees) from the vertical,
//   its foot ahead of the elbow, the foot on the ground: eq. 6.2 gives the elbow's height;
// - the shoulder-elbow link (a dog's tibia) closes the chain from the shoulder back to the
//   elbow: eq. 6.3 gives its angle theta_shoulder from the horizontal and the elbow's x.
//
// Coordinates: the limb's sagittal plane, x forward, y up, the ground at y = 0 and O at
// (0, hip_height). The thesis's compliance h_c is our suspension plus foot: the foot centre
// lies spring_rest_length beyond the forearm's end along the link, and the foot's lowest point
// a radius below it. The thesis fixes O's height by a formula that does not close with its
// own dimensions (h = y_c1 + 0.1 m + h_c / 2); we put O at the forelimbs' rest height, so the
// torso rests level with all four feet down (doc/models.md).
#include "gaitforge/model/forelimb.h"

namespace gaitforge {

struct HindRestPostureSpec {
  double theta_a_deg = 20.0;   // scapula link turned towards the vertical (eq. 6.1)
  double theta_b_deg = 10.0;   // elbow-foot link from the vertical, foot forward (eq. 6.2)
};

struct Point2 {
  double x = 0.0, y = 0.0;
};

struct HindRestPosture {
  double a = 0.0;                 // m, |C1| = |C2|: half the scapula's sagittal length
  double theta_1_deg = 0.0;       // C1 from the downward vertical, forward
  double theta_2_deg = 0.0;       // C2 from the downward vertical, forward
  double theta_shoulder_deg = 0.0;  // shoulder-elbow link from the horizontal, + elbow above
  Point2 c1, c2;                  // scapula link centre before and after the turn
  Point2 shoulder, elbow;         // joints B and C
  Point2 c3, c4;                  // centres of the shoulder-elbow and elbow-foot links
  Point2 compliance;              // the foot's centre (the suspension at rest length)
  LimbRestPosture posture;        // the same as link directions, for addLimb
};

// Throws gaitforge::Error when the chain cannot close: the elbow's height differs from the
// shoulder's by more than the shoulder-elbow link's length.
HindRestPosture hindRestPosture(const ForelimbSpec& limb, double hip_height,
                                const HindRestPostureSpec& spec = {});

}  // namespace gaitforge
