#include "beam_cases.hpp"

#include <utility>

namespace flexb::vtest {

dyn::BeamSystem make_beam(const Beam& b) {
  db::ModelSpec spec = db::protruding_beam_spec(b.n, kRhoA, kEI);
  spec.tip_mass = b.tip_mass_ratio * kRhoA * 1.0;
  if (b.xi1 > 0.0 || b.xi2 > 0.0) {
    spec.damping = db::DampingSpec{db::DampingKind::constant_ratios, b.xi1, b.xi2};
  }
  spec.effects = db::implied_effects(spec);
  return dyn::BeamSystem(db::Model(std::move(spec)));
}

stab::FrozenFamily constant_velocity(const Beam& b, const stab::Direction d) {
  return stab::fixed_length_family(make_beam(b), 1.0, d, 0.0, kRhoA, kEI);
}

stab::StabilityResult sweep(const stab::FrozenFamily& f, const double U_begin, const double U_end,
                            const int modes) {
  stab::SweepOptions o;
  o.U_begin = U_begin;
  o.U_end = U_end;
  o.step = 0.25;
  o.modes = modes;
  return stab::analyse(f, o);
}

std::vector<stab::CriticalValue> of_type(const stab::StabilityResult& r,
                                         const stab::EventType type) {
  std::vector<stab::CriticalValue> out;
  for (const stab::CriticalValue& e : r.critical) {
    if (e.type == type) {
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace flexb::vtest
