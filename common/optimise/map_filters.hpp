// Jitter-aware map filters (paper §4.2 and §5.3): an erosion that keeps the aim a safety
// distance away from restricted surfaces and edges, and a low-pass of the merit that
// averages it over the spot the jitter spreads the pulse over.
#pragma once

#include <cstdint>
#include <vector>

namespace despin::optimise {

// Erodes an n×n 0/1 mask with an elliptical (disc) kernel of radius `radius_px` pixels
// (cv::getStructuringElement(MORPH_ELLIPSE, 2r+1) ⊇ every integer offset with |offset| ≤ r).
// Outside the image counts as invalid, so the aim also keeps its distance from the border.
// radius_px = 0 returns the mask unchanged.
std::vector<uint8_t> erode_mask(const std::vector<uint8_t>& mask, int n, int radius_px);

// Normalised convolution: G_σ * (m·valid) / G_σ * valid, evaluated where valid, NaN elsewhere,
// so invalid pixels (whatever they hold, NaN included) do not bleed in. Gaussian kernel of
// standard deviation sigma_px, truncated at 4σ; sigma_px ≤ 0 returns the valid merit.
std::vector<float> lowpass_merit(const std::vector<float>& merit,
                                 const std::vector<uint8_t>& valid, int n, double sigma_px);

// Erosion radius in pixels for a physical radius: ceil(radius_rad / pitch) with a 1e-6 px
// allowance for round-off, so 5 px computed as 4.9999999 stays 5.
int radius_in_pixels(double radius_rad, double pixel_pitch_rad);

// The `count` lowest-merit pixels of `mask` (ties: lower index first) with a Chebyshev
// separation ≥ min_separation_px between any two; indices v·n + u, best first.
std::vector<int> select_candidates(const std::vector<float>& merit,
                                   const std::vector<uint8_t>& mask, int n, int count,
                                   int min_separation_px);

}  // namespace despin::optimise
