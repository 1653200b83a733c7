// The flexb command: `flexb stability --richardson` (R-STAB-21): the study of a scene swept on
// 2n and 4n elements besides its own n, the critical values extrapolated (order 2 for a beam,
// 4 for a pipe: R-STAB-15, docs/stability.md) and written. Defined in stability_richardson.cpp.
#pragma once

#include "output/output.hpp"
#include "problem_definition/scene.hpp"
#include "stability_analysis/richardson.hpp"
#include "stability_analysis/stability_analysis.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace flexb::cli {

/// The extrapolation of --richardson: the element counts, the order used and the values.
struct Extrapolation {
  std::array<int, 3> elements{};
  double order = stab::kBeamOrder;
  std::vector<stab::ExtrapolatedValue> values;
};

/// Sweeps the scene with every element count doubled and quadrupled (the study of
/// `flexb stability` with modes, step; study_of) and matches the three results with r, the
/// sweep of the scene's own mesh. A finer sweep that stops leaves its message in failed (the
/// command then exits 1; values empty). Throws InvalidArgument when 4n exceeds
/// scene::kMaxElements.
[[nodiscard]] Extrapolation extrapolate(const scene::Scene& s, int modes, double step,
                                        const stab::StabilityResult& r, std::string& failed);

/// The JSON object "richardson" (docs/outputs.md).
[[nodiscard]] out::Json extrapolation_json(const Extrapolation& x);

/// The text table's section "Richardson extrapolation over n, 2n, 4n elements".
void print_extrapolation(const Extrapolation& x);

/// The CSV of --richardson-csv.
void write_extrapolation(const Extrapolation& x, const std::filesystem::path& path);

}  // namespace flexb::cli
