// Module: stability analysis — Richardson extrapolation of the critical values of one study
// computed on three meshes of n, 2n and 4n elements.
//
// A critical value U(h) of the frozen beam families converges as U(h) = U* + C h^p + o(h^p)
// with p = 2 in the element length h (the slope coordinates θ = ∂y/∂X of the element scale
// with its length l(t), so the frozen operator is consistent only to O(h²); docs/stability.md),
// and the pipe's (fixed elements) with p = 4. With U_1, U_2, U_4 on n, 2n, 4n elements:
//   R(a, b)  = U_b + (U_b − U_a)/(2^p − 1)          (Richardson, one step)
//   value    = R(2n, 4n)
//   error    = |R(2n, 4n) − R(n, 2n)|               (the difference of two extrapolations)
//   observed = log2((U_1 − U_2)/(U_2 − U_4))        (reported; not used)
// The error bar estimates the error of the coarser extrapolation R(n, 2n); the finer one's
// error is smaller by the factor 2^q of the next term (q > p) once the meshes are asymptotic,
// so the bar is conservative there, and it grows where the three meshes are not asymptotic
// (where R(n, 2n) and R(2n, 4n) disagree), which |value − U_4| would not show.
// Critical values are matched between the meshes by their type and their name (the label
// with the primes of a repeated event, R-STAB-3, R-STAB-19); a value found on some meshes
// only is returned with the meshes it was found on, never dropped.
#pragma once

#include "stability_analysis/stability_analysis.hpp"

#include <array>
#include <string>
#include <vector>

namespace flexb::stab {

/// The verified orders p (docs/stability.md): the beam families (constant velocity, the
/// similarity solution: U1 of Table 5.1 and U_i → (2i − 1)π converge at h²) and the pipe
/// (fixed elements: U_i → iπ at h⁴).
inline constexpr double kBeamOrder = 2.0;
inline constexpr double kPipeOrder = 4.0;

/// On which of the three meshes a critical value was found, and what is made of it.
enum class MeshMatch {
  all,        ///< n, 2n and 4n: extrapolated, with an error bar
  finer_two,  ///< 2n and 4n only: extrapolated, no error bar (error NaN)
  partial,    ///< not on both finer meshes: not extrapolated (value and error NaN)
};

[[nodiscard]] const char* to_string(MeshMatch match);

/// One critical value over the three meshes. NaN marks what a mesh did not find or what could
/// not be formed.
struct ExtrapolatedValue {
  std::string name;   ///< the unique name (U1,2′) shared by the matched values
  std::string label;  ///< the label without primes (U1,2)
  EventType type = EventType::divergence;
  std::array<double, 3> U{};  ///< on n, 2n, 4n elements
  MeshMatch match = MeshMatch::partial;
  double observed_order = 0.0;  ///< log2 of the ratio of successive differences (NaN when a
                                ///< difference is zero or the two differ in sign)
  double extrapolated = 0.0;    ///< R(2n, 4n)
  double error = 0.0;           ///< |R(2n, 4n) − R(n, 2n)|
};

/// The critical values of meshes[0..2] (n, 2n, 4n elements) matched by type and name, ascending
/// in the U of the finest mesh that found them, each extrapolated with the given order p
/// (R = U_b + (U_b − U_a)/(2^p − 1)). Pre: order finite in [1, 8] (InvalidArgument).
[[nodiscard]] std::vector<ExtrapolatedValue> richardson(
    const std::array<std::vector<CriticalValue>, 3>& meshes, double order);

}  // namespace flexb::stab
