// Problem definition: the readers of [stability] and [pipe] (reader.hpp).
#include "problem_definition/reader.hpp"

namespace flexb::scene::detail {

void read_stability(TableReader& r, const toml::table& t) {
  Scene& scene = r.scene();
  Stability st;
  st.U_max = r.number_in(t, "stability", "U_max", positive(kMaxU, ""), std::nullopt);
  if (scene.is_pipe()) {
    r.only(t, "stability", {"U_max"}, "in a pipe scene");
    scene.stability = st;
    return;
  }
  const Axial& ax = *scene.axial;
  const double sign = ax.profile == Profile::smooth_ramp ? ax.c
                      : ax.profile == Profile::parabolic ? 1.0
                                                         : ax.v;
  st.direction = r.choice(t, "stability", "direction", kDirections)
                     .value_or(sign < 0.0 ? Direction::retraction : Direction::extrusion);
  const double default_L = ax.profile == Profile::parabolic ? 1.0 : ax.L0;
  st.frozen_L = r.number_in(t, "stability", "frozen_L", kLengthRange, default_L);
  scene.stability = st;
}

void read_pipe(TableReader& r, const toml::table& t) {
  Pipe p;
  p.supports = r.required_choice(t, "pipe", "supports", kPipeSupports);
  // The pipe family of the stability analysis is defined for 0 < β < 1 (Sec. 5.6): the reader
  // refuses what it would refuse, so scene-check and flexb stability agree.
  p.beta = r.number_in(t, "pipe", "beta", {0.0, 1.0, true, true, "(beta = M/(M+m))"},
                       std::nullopt);
  p.elements = r.count(t, "pipe", "elements");
  r.scene().pipe = p;
}

}  // namespace flexb::scene::detail
