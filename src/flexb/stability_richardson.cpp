// The flexb command: `flexb stability --richardson` (R-STAB-21, docs/stability.md) — the study
// swept again on 2n and 4n elements, its critical values matched and extrapolated by the
// stability module (stability_analysis/richardson.hpp), and written as a text table, JSON and
// CSV (docs/outputs.md). Declared in stability_richardson.hpp.
#include "flexb/stability_richardson.hpp"

#include "contracts/contracts.hpp"
#include "dynamic_equations/system.hpp"
#include "flexb/analyses.hpp"
#include "flexb/command.hpp"
#include "linear_algebra/linear_algebra.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>

namespace flexb::cli {

namespace {

/// The scene with every element count multiplied by factor (the ratios of the parts kept).
scene::Scene refined_scene(scene::Scene s, const int factor) {
  const auto scale = [factor](int& n) {
    if (n * factor > scene::kMaxElements) {
      throw InvalidArgument("flexb stability --richardson",
                            "the elements times " + std::to_string(factor),
                            std::to_string(n * factor),
                            "at most " + std::to_string(scene::kMaxElements) +
                                " (a scene of at most " +
                                std::to_string(scene::kMaxElements / 4) + " elements)");
    }
    n *= factor;
  };
  if (s.pipe) {
    scale(s.pipe->elements);
  }
  if (s.beam) {
    scale(s.beam->elements);
    scale(s.beam->left_elements);
  }
  if (s.envelope) {
    scale(s.envelope->elements);
  }
  return s;
}

std::string error_bar_text(const Extrapolation& x) {
  return "|R(" + std::to_string(x.elements[1]) + "," + std::to_string(x.elements[2]) +
         ") - R(" + std::to_string(x.elements[0]) + "," + std::to_string(x.elements[1]) + ")|";
}

/// A number of the text table, or "-" for NaN (not found, not formed).
std::string table_cell(const double x, const char* format) {
  std::array<char, 32> b{'-'};
  if (!std::isnan(x)) {
    (void)std::snprintf(b.data(), b.size(), format, x);
  }
  return b.data();
}

/// name left-aligned in 10 columns (a prime ′ is three bytes of UTF-8, one column).
std::string name_column(const std::string& name) {
  std::size_t width = 0;
  for (const char c : name) {
    width += (static_cast<unsigned char>(c) & 0xC0U) != 0x80U ? 1 : 0;  // UTF-8 lead bytes
  }
  return name + std::string(width < 10 ? 10 - width : 0, ' ');
}

}  // namespace

Extrapolation extrapolate(const scene::Scene& s, const int modes, const double step,
                          const stab::StabilityResult& r, std::string& failed) {
  Extrapolation x;
  x.order = s.is_pipe() ? stab::kPipeOrder : stab::kBeamOrder;
  std::array<std::vector<stab::CriticalValue>, 3> meshes{r.critical, {}, {}};
  for (std::size_t k = 0; k < 3; ++k) {
    const int factor = 1 << k;
    const Study st = study_of(refined_scene(s, factor), modes, step);
    x.elements[k] = st.elements;
    if (k == 0) {
      continue;
    }
    const stab::FrozenFamily family = [&st](const double U, dyn::SystemMatrices& m) {
      throw_if_stopped("stability");
      st.family(U, m);
    };
    const stab::StabilityResult fine = stab::analyse(family, st.sweep);
    if (fine.status != la::Status::success) {
      failed = "on " + std::to_string(st.elements) + " elements (--richardson): " + fine.message;
      return x;
    }
    meshes[k] = fine.critical;
  }
  x.values = stab::richardson(meshes, x.order);
  return x;
}

out::Json extrapolation_json(const Extrapolation& x) {
  out::Json j;
  j.set("elements", out::Json::numbers(std::array<double, 3>{
                        static_cast<double>(x.elements[0]), static_cast<double>(x.elements[1]),
                        static_cast<double>(x.elements[2])}));
  j.set("order", x.order).set("error_bar", error_bar_text(x));
  out::Json values{out::Json::Array{}};
  for (const stab::ExtrapolatedValue& v : x.values) {
    out::Json e;
    e.set("label", v.name).set("label_base", v.label).set("type", stab::to_string(v.type));
    e.set("found_on", stab::to_string(v.match)).set("U", out::Json::numbers(v.U));
    e.set("observed_order", v.observed_order).set("extrapolated", v.extrapolated);
    e.set("error", v.error);
    values.push(std::move(e));
  }
  j.set("values", std::move(values));
  return j;
}

void print_extrapolation(const Extrapolation& x) {
  std::cout << "Richardson extrapolation over " << x.elements[0] << ", " << x.elements[1]
            << ", " << x.elements[2] << " elements (order " << out::format_double(x.order)
            << ", the verified order of the "
            << (x.order == stab::kPipeOrder ? "pipe" : "beam families") << "; error bar " << error_bar_text(x) << "):\n"
            << "label     type          U(n)           U(2n)          U(4n)          observed"
               "  extrapolated   error bar\n";
  for (const stab::ExtrapolatedValue& v : x.values) {
    std::array<char, 192> line{};
    (void)std::snprintf(
        line.data(), line.size(), "%-12s  %-13s  %-13s  %-13s  %-8s  %-13s  %s\n",
        stab::to_string(v.type), table_cell(v.U[0], "%.10g").c_str(),
        table_cell(v.U[1], "%.10g").c_str(), table_cell(v.U[2], "%.10g").c_str(),
        table_cell(v.observed_order, "%.2f").c_str(), table_cell(v.extrapolated, "%.10g").c_str(),
        table_cell(v.error, "%.2e").c_str());
    std::cout << name_column(v.name) << line.data();
  }
}

void write_extrapolation(const Extrapolation& x, const std::filesystem::path& path) {
  out::AtomicFile file(path);
  out::CsvWriter csv(file.stream(), {"label", "label_base", "type", "found_on", "U_n", "U_2n",
                                     "U_4n", "observed_order", "extrapolated", "error"});
  for (const stab::ExtrapolatedValue& v : x.values) {
    csv.row({v.name, v.label, stab::to_string(v.type), stab::to_string(v.match), v.U[0], v.U[1],
             v.U[2], v.observed_order, v.extrapolated, v.error});
  }
  file.commit();
}

}  // namespace flexb::cli
