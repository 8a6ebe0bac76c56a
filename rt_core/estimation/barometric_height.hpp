// Height from static pressure: the international standard atmosphere's
// troposphere, h = T0/L (1 - (p/p_ref)^(R L / (g M))), relative to the
// pressure p_ref at a datum (the take-off point). 1 mbar is about 8.3 m near
// sea level. The inverse gives the pressure a simulated sensor reads.
#pragma once

#include <cmath>

namespace navbox::estimation {

inline constexpr double kIsaScaleHeight_m = 44330.8;  ///< T0 / L
inline constexpr double kIsaExponent = 0.190263;     ///< R L / (g M)

/// Height above the datum where the pressure is p_ref_mbar.
inline double barometric_height_m(double p_mbar, double p_ref_mbar) {
  return kIsaScaleHeight_m * (1.0 - std::pow(p_mbar / p_ref_mbar, kIsaExponent));
}

/// Pressure h_m above a datum of pressure p_ref_mbar (inverse of the above).
inline double barometric_pressure_mbar(double h_m, double p_ref_mbar) {
  return p_ref_mbar * std::pow(1.0 - h_m / kIsaScaleHeight_m, 1.0 / kIsaExponent);
}

}  // namespace navbox::estimation
