// Problem definition: the reader of [axial] and the instant the scene starts at (reader.hpp).
#include "problem_definition/reader.hpp"
#include "problem_definition/scene_resolve.hpp"

#include "kinematic_parameters/kinematic_parameters.hpp"

namespace flexb::scene::detail {

void read_axial(TableReader& r, const toml::table& t) {
  Axial ax;
  ax.profile = r.required_choice(t, "axial", "profile", kProfiles);
  ax.cause = r.choice(t, "axial", "cause", kCauses).value_or(Cause::root_force);
  ax.quasi_static = r.flag(t, "axial", "quasi_static").value_or(false);
  const std::string why = "for profile = \"" + std::string(kProfiles.name(ax.profile)) + "\"";
  const Range length = kLengthRange;
  const Range speed = symmetric(kMaxSpeed, "m/s");
  switch (ax.profile) {
    case Profile::polynomial:
      r.only(t, "axial", {"profile", "cause", "L0", "v", "a", "quasi_static"}, why);
      ax.L0 = r.number_in(t, "axial", "L0", length, std::nullopt);
      ax.v = r.number_in(t, "axial", "v", speed, 0.0);
      ax.a = r.number_in(t, "axial", "a", symmetric(kMaxAccel, "m/s^2"), 0.0);
      break;
    case Profile::smooth_ramp:
      r.only(t, "axial", {"profile", "cause", "L0", "c", "tau", "hold", "quasi_static"}, why);
      ax.L0 = r.number_in(t, "axial", "L0", length, std::nullopt);
      ax.c = r.number_in(t, "axial", "c", symmetric(kMaxLength, "m"), std::nullopt);
      ax.tau = r.number_in(t, "axial", "tau", positive(kMaxTime, "s"), std::nullopt);
      ax.hold = r.flag(t, "axial", "hold").value_or(false);
      break;
    case Profile::parabolic:
      r.only(t, "axial", {"profile", "cause", "eta", "quasi_static"}, why);
      ax.eta = r.number_in(t, "axial", "eta", positive(kMaxSpeed, "m/s^0.5"), std::nullopt);
      break;
    case Profile::perturbed:
      r.only(t, "axial", {"profile", "cause", "L0", "v", "epsilon", "omega", "quasi_static"}, why);
      ax.L0 = r.number_in(t, "axial", "L0", length, std::nullopt);
      ax.v = r.number_in(t, "axial", "v", speed, 0.0);
      ax.epsilon = r.number_in(t, "axial", "epsilon", {-1.0, 1.0, true, true, ""}, std::nullopt);
      ax.omega = r.number_in(t, "axial", "omega", {0.0, kMaxOmega, false, false, "rad/s"},
                             std::nullopt);
      break;
  }
  r.scene().axial = ax;
}

void resolve_start(TableReader& r) {
  Scene& scene = r.scene();
  Derived& d = scene.derived;
  const Axial& ax = *scene.axial;
  if (scene.time) {
    d.t_start = scene.time->start;
  } else if (ax.profile == Profile::parabolic) {
    // Without [time], the instant of the parabolic profile is where L = frozen_L (1 m by
    // default): L = eta sqrt(t) gives t = (L/eta)^2.
    const double L = scene.stability ? scene.stability->frozen_L : 1.0;
    d.t_start = (L / ax.eta) * (L / ax.eta);
  }
  const kin::AxialProfile profile = make_profile(ax);
  if (scene.time) {
    const std::optional<double> t0 =
        kin::first_nonpositive_length(profile, scene.time->start, scene.time->end);
    if (t0) {
      r.fail_key("axial.profile", quote_value(kProfiles.name(ax.profile)),
                 "L(t) > 0 on [time.start, time.end] = [" + shortest(scene.time->start) + ", " +
                     shortest(scene.time->end) + "] s; axial.profile gives L(t) = 0 at t = " +
                     digits4(*t0) + " s, before time.end = " + shortest(scene.time->end));
    }
  }
  const kin::AxialState s = profile.at(d.t_start);
  if (!(s.L >= kMinLength)) {
    // The parabolic profile's L(t_start) = eta sqrt(time.start): its start is the key to change.
    const bool parabolic = ax.profile == Profile::parabolic;
    r.fail_key(parabolic && scene.time ? "time.start" : "axial.L0",
               parabolic && scene.time ? shortest(scene.time->start) : shortest(s.L),
               "L(t_start) >= " + shortest(kMinLength) + " m (axial.profile gives L(t_start) = " +
                   shortest(s.L) + " m)");
  }
  d.L = s.L;
  d.L_dot = ax.quasi_static ? 0.0 : s.L_dot;  // the equations' L̇, L̈ (Sec. 6.7.2)
  d.L_ddot = ax.quasi_static ? 0.0 : s.L_ddot;
  const Beam& b = *scene.beam;
  d.U = s.L * d.L_dot * std::sqrt(b.rho_A / b.EI);
  d.element_length = s.L / b.elements;
}

}  // namespace flexb::scene::detail
