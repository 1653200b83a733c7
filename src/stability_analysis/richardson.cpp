// Module: stability analysis — Richardson extrapolation over three meshes (richardson.hpp).
#include "stability_analysis/richardson.hpp"

#include "contracts/contracts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace flexb::stab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One Richardson step from the coarser value a to the finer b (mesh ratio 2, order p).
double extrapolate(const double a, const double b, const double order) {
  return b + (b - a) / (std::exp2(order) - 1.0);
}

/// log2 of (U_n − U_2n)/(U_2n − U_4n); NaN when a difference is zero or they differ in sign.
double observed(const std::array<double, 3>& U) {
  const double d1 = U[0] - U[1];
  const double d2 = U[1] - U[2];
  if (!(d1 * d2 > 0.0)) {
    return kNaN;
  }
  return std::log2(d1 / d2);
}

/// The U of the finest mesh that found the value (the sort key).
double finest(const ExtrapolatedValue& v) {
  for (std::size_t k = v.U.size(); k > 0; --k) {
    if (!std::isnan(v.U[k - 1])) {
      return v.U[k - 1];
    }
  }
  return kNaN;  // not reached: every entry was found on at least one mesh
}

void complete(ExtrapolatedValue& v, const double order) {
  const std::array<bool, 3> on{!std::isnan(v.U[0]), !std::isnan(v.U[1]), !std::isnan(v.U[2])};
  v.observed_order = kNaN;
  v.extrapolated = kNaN;
  v.error = kNaN;
  if (on[1] && on[2]) {
    v.extrapolated = extrapolate(v.U[1], v.U[2], order);
    v.match = MeshMatch::finer_two;
    if (on[0]) {
      v.match = MeshMatch::all;
      v.error = std::abs(v.extrapolated - extrapolate(v.U[0], v.U[1], order));
      v.observed_order = observed(v.U);
    }
  } else {
    v.match = MeshMatch::partial;
  }
}

}  // namespace

const char* to_string(const MeshMatch match) {
  switch (match) {
    case MeshMatch::all: return "all";
    case MeshMatch::finer_two: return "finer_two";
    case MeshMatch::partial: return "partial";
  }
  return "partial";
}

std::vector<ExtrapolatedValue> richardson(const std::array<std::vector<CriticalValue>, 3>& meshes,
                                          const double order) {
  require(std::isfinite(order) && order >= 1.0 && order <= 8.0, "richardson", "order", order,
          "a convergence order in [1, 8]");
  std::vector<ExtrapolatedValue> out;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    for (const CriticalValue& e : meshes[m]) {
      auto it = std::find_if(out.begin(), out.end(), [&e](const ExtrapolatedValue& v) {
        return v.type == e.type && v.name == e.name;
      });
      if (it == out.end()) {
        ExtrapolatedValue v;
        v.name = e.name;
        v.label = e.label;
        v.type = e.type;
        v.U = {kNaN, kNaN, kNaN};
        out.push_back(v);
        it = out.end() - 1;
      }
      it->U[m] = e.U;
    }
  }
  for (ExtrapolatedValue& v : out) {
    complete(v, order);
  }
  std::stable_sort(out.begin(), out.end(), [](const ExtrapolatedValue& a,
                                              const ExtrapolatedValue& b) {
    return finest(a) < finest(b);
  });
  return out;
}

}  // namespace flexb::stab
