#pragma once
// Settling and rise times of a sampled step response, from its start value y0 to its final
// value yf (the last sample), with the crossing times interpolated linearly between samples:
// - settle: the time after which |y - yf| stays within `band` times |yf - y0| (2 %);
// - rise: the first time y has gone `rise_fraction` of the way from y0 to yf (98 %, counted
//   from the start, t[0]).
#include <optional>
#include <span>

namespace rig::sim {

inline constexpr double settle_band_2pc = 0.02;    //!< the settling band, of the travel
inline constexpr double rise_fraction_98pc = 0.98; //!< the rise level, of the travel

struct StepResponse {
  double y0 = 0, yf = 0;
  double settle_time_s = 0;             //!< from t[0]; 0 when it never leaves the band
  std::optional<double> rise_time_s;    //!< from t[0]; none if it never gets that far
  double overshoot = 0;                 //!< the largest excursion past yf, as a fraction of |yf - y0|
};

//! The metrics of samples (t[i], y[i]); needs at least two samples, t increasing and yf != y0.
StepResponse step_response(std::span<const double> t, std::span<const double> y, double band = settle_band_2pc,
                           double rise_fraction = rise_fraction_98pc);

} // namespace rig::sim
