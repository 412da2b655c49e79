// The spin frame S of a mission forecast (docs/forecast.md, "The spin frame"): body-fixed axes
// whose z_S is the target's spin axis, so the response model measures the view's elevation over
// x_S-y_S and its roll about the line of sight against z_S. A flat spin about z_S then holds
// both still, whichever body axis the target spins about (DMSP spins about z_B, the Zenit stage
// and the 3U CubeSat about y_B: measured in B, their view elevation sweeps ±90° every
// revolution).
//
// Chosen once per scenario from the inertia tensor and the initial body rates: z_S is the
// principal axis nearest the initial angular momentum L_B = I ω_B (a torque-free body cones
// about L with its principal axis, so the sweep is centred on the cell z_S along L), signed
// along L. Eigenvalues within 1e-9 of the largest are one eigenspace (an axisymmetric body), and
// z_S is then L's direction within it. x_S is the body axis most nearly across z_S (the first of
// x_B, y_B, z_B on a tie) made orthogonal to z_S, y_S = z_S × x_S (a proper rotation). An axis
// within 1e-9 rad of a body axis is that body axis exactly, so a spin about z_B gives S = B
// exactly and the model's numbers are bit-identical to measuring in B.
#pragma once

#include <string>

#include "physics/units.hpp"

namespace despin::forecast {

struct SpinFrame {
  Quat q_BS = Quat::Identity();  // v_B = q_BS · v_S
  bool identity = true;          // S = B exactly (every conversion below is then a copy)

  Mat3 axes_B() const;                      // columns x_S, y_S, z_S in B
  Quat attitude_SN(const Quat& q_BN) const;  // q_SN = q_BN · q_BS
  Quat attitude_BN(const Quat& q_SN) const;  // q_BN = q_SN · q_BS⁻¹
  // For a cache key: "" for S = B (keys of models measured in B stay as they were), else q_BS
  // to 17 digits.
  std::string key_text() const;
};

// Throws std::invalid_argument for a non-finite or non-positive-definite inertia or non-finite
// rates. Zero rates (no L): S = B.
SpinFrame spin_frame_for(const Mat3& inertia_B_kgm2, const Vec3& omega_BN_B_rad_s);

}  // namespace despin::forecast
