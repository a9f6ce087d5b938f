#pragma once
/// \file The gain ranges the lab report draws the scheme-1 loci over (and its exported script
/// recomputes their special points over).

namespace ardrone::height {

constexpr double kScheme1LocusMaxKp = 16.0;       ///< k_p in 0..16 (m/s)/m
constexpr double kScheme1LocusMaxKdFactor = 12.0; ///< k_d in 0..12 m [N s/m]

} // namespace ardrone::height
