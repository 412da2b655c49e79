// The pulse response model of a mission forecast (docs/forecast.md): what the aim
// optimiser's chosen pulse does, tabulated over the direction the laser is seen from in the
// body frame B. Built from the real optimiser and tracer (response_builder.hpp); a long run
// then looks a pulse up instead of rendering a map and tracing candidates.
//
// Grid: view direction v_B = unit vector from the target's centre of mass to the laser, in B,
// v_B = (cos el cos az, cos el sin az, sin el). Azimuth nodes az_i = 2π i / n_az (periodic),
// elevation nodes evenly over [el_min, el_max] (inclusive; one node = that elevation only).
// Lookup: bilinear in (az, el), periodic in az, clamped at the elevation band's edges. A held
// pulse is a zero response with fired = 0, so an interpolated `fired` is the fraction of
// neighbouring nodes that fire.
#pragma once

#include <vector>

#include "physics/units.hpp"

namespace despin::forecast {

struct PulseResponse {
  Vec3 delta_L_B_kgm2_s = Vec3::Zero();
  Vec3 delta_p_B_Ns = Vec3::Zero();
  double energy_on_target_J = 0.0;
  double energy_restricted_J = 0.0;
  double fired = 0.0;  // 1 fired, 0 held; in [0, 1] when interpolated
};

// (1 − f)·a + f·b, every field: the linear interpolation the grids and roll slices use.
PulseResponse blend(const PulseResponse& a, const PulseResponse& b, double f);

struct ResponseGridSpec {
  int azimuth_nodes = 360;        // [4, 100 000]
  int elevation_nodes = 1;        // [1, 100 000]
  double elevation_min_rad = 0.0;  // [−π/2, π/2], ≤ elevation_max_rad
  double elevation_max_rad = 0.0;
};

// Throws std::invalid_argument naming the field, its value and the allowed range.
void validate(const ResponseGridSpec& spec);

class ResponseGrid {
 public:
  explicit ResponseGrid(ResponseGridSpec spec);  // all nodes zero (held)
  const ResponseGridSpec& spec() const { return spec_; }
  size_t size() const { return nodes_.size(); }
  // Node (i_az, i_el): its view direction and its stored response.
  Vec3 view_B(int i_az, int i_el) const;
  PulseResponse& node(int i_az, int i_el);
  const PulseResponse& node(int i_az, int i_el) const;
  // Interpolated response for any unit view direction in B.
  PulseResponse at(const Vec3& view_B) const;

 private:
  double elevation(int i_el) const;
  ResponseGridSpec spec_;
  std::vector<PulseResponse> nodes_;  // index i_el · n_az + i_az
};

}  // namespace despin::forecast
