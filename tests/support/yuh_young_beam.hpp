// Test support: the [beam] table of Yuh & Young's test beam as scene text, for the tests that
// write a small scene of their own (the rest of the scene, [axial] and after, is each test's).
// No gtest here: the MPI driver of tests/parameter_sweep (not a gtest program) uses it too.
#pragma once

namespace flexb::testing {

/// Yuh & Young's aluminium strip, ρA = 0.018389 kg/m and EI = 0.098288 N·m² (inferred in SRS
/// Sec. 5.3.1 from Tables 6.4 and 5.2: src/verification_catalogue/beam_data.hpp, the values of
/// the shipped scenes), on 4 elements: a [beam] table ending in a newline.
/// The same beam's ρA (kg/m) and EI (N·m²) as numbers, for the tests that build a model in code.
inline constexpr double kYuhYoungRhoA = 0.018389;
inline constexpr double kYuhYoungEI = 0.098288;

inline constexpr const char* kYuhYoungBeamToml = R"([beam]
rho_A = 0.018389
EI = 0.098288
elements = 4
)";

}  // namespace flexb::testing
