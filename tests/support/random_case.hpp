#pragma once
// Random valid-looking case files for the end-to-end model fuzzer (tests/cli/test_model_fuzz.cpp)
// and its energy check (tests/property/test_model_energy.cpp): a catenary of 1-3 wires over
// 1-4 spans with supports, droppers and point masses, run by either method, one or two lumped
// pantographs and a speed below the contact wire's wave speed, written as case-file text
// (docs/case-files.md) so that the whole reader, builders, checks and run are exercised.
// Every number comes from the std::mt19937 passed in (docs/robustness.md).

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace pantosim::test {

/// What the generator may produce.
struct RandomCaseOptions {
  bool damping = true;  ///< false: no modal, Rayleigh, stage or one-way damping
  bool stops = true;    ///< false: no mechanical stops on the stages
  int max_pantographs = 2;
  std::string method;  ///< "modal", "fe" or empty (either, at random)
};

/// A generated case: its text and what the checks need to know about it.
struct RandomCase {
  std::string text;           ///< the case file
  std::string method;         ///< "modal" or "fe"
  double contact_wave_speed;  ///< m/s, sqrt(T / rho) of the contact wire
  int num_pantographs;
};

namespace random_case_detail {

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int integer(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
/// Log-uniform in [lo, hi]: stiffnesses span decades.
inline double log_uniform(std::mt19937& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}
/// Shortest text that reads back to the same double (TOML needs a '.' or an exponent).
inline std::string num(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos) {
    s += ".0";
  }
  return s;
}

}  // namespace random_case_detail

/// One random case from `rng` (the same seed gives the same text).
inline RandomCase random_case(std::mt19937& rng, const RandomCaseOptions& options = {}) {
  using namespace random_case_detail;
  RandomCase out;
  out.method =
      !options.method.empty() ? options.method : (integer(rng, 0, 1) == 0 ? "modal" : "fe");
  const bool fe = out.method == "fe";
  std::string t;
  t += fmt::format("description = \"random {} case\"\n\n[catenary]\nname = \"random\"\n",
                   out.method);
  t += fmt::format("method = \"{}\"\n", out.method);

  const int num_spans = integer(rng, 1, 4);
  const double span = uniform(rng, 30.0, 65.0);
  const double length = num_spans * span;
  t += fmt::format("\n[catenary.spans]\ncount = {}\nlength_m = {}\n", num_spans, num(span));

  // Wires from the top down; the last one is the contact wire.
  const int num_wires = integer(rng, 1, 3);
  std::vector<std::string> names;
  double height = 0.0;
  std::vector<double> heights(static_cast<std::size_t>(num_wires));
  for (int w = num_wires - 1; w >= 0; --w) {
    heights[static_cast<std::size_t>(w)] = height;
    height += uniform(rng, 0.3, 1.6);
  }
  double contact_tension = 0.0, contact_density = 0.0;
  for (int w = 0; w < num_wires; ++w) {
    const std::string name = w + 1 == num_wires ? "contact" : fmt::format("wire{}", w);
    names.push_back(name);
    const double tension = uniform(rng, 8.0e3, 3.0e4);
    const double density = uniform(rng, 0.5, 2.5);
    const double ei = (!fe && integer(rng, 0, 3) == 0) ? 0.0 : uniform(rng, 10.0, 3000.0);
    t += fmt::format(
        "\n[[catenary.wires]]\nname = \"{}\"\ntension_n = {}\nlinear_density_kg_m = {}\n"
        "bending_stiffness_n_m2 = {}\n",
        name, num(tension), num(density), num(ei));
    if (fe) t += fmt::format("height_m = {}\n", num(heights[static_cast<std::size_t>(w)]));
    if (w + 1 == num_wires) {
      contact_tension = tension;
      contact_density = density;
    }
  }
  out.contact_wave_speed = std::sqrt(contact_tension / contact_density);

  // Supports at the interior span boundaries on the top wire (the ends are pinned anyway).
  if (num_spans > 1) {
    t += fmt::format(
        "\n[[catenary.supports]]\nwire = \"{}\"\nstiffness_n_m = {}\nat_span_boundaries = true\n",
        names.front(), num(log_uniform(rng, 1.0e5, 2.0e7)));
  }
  // Droppers between neighbouring wires.
  for (int w = 0; w + 1 < num_wires; ++w) {
    t += fmt::format("\n[[catenary.droppers]]\nupper_wire = \"{}\"\nlower_wire = \"{}\"\n",
                     names[static_cast<std::size_t>(w)], names[static_cast<std::size_t>(w + 1)]);
    t += fmt::format("per_span = {}\n", integer(rng, 2, 8));
    if (fe && integer(rng, 0, 1) == 0) {
      t += fmt::format("axial_stiffness_n = {}\n", num(uniform(rng, 1.0e5, 3.0e5)));
    } else {
      t += fmt::format("stiffness_n_m = {}\n", num(log_uniform(rng, 1.0e4, 5.0e7)));
    }
    if (fe && integer(rng, 0, 1) == 0) t += "slack = true\n";
    if (fe && integer(rng, 0, 2) == 0) {
      t += fmt::format("linear_density_kg_m = {}\n", num(uniform(rng, 0.05, 0.2)));
    }
  }
  // Clamps.
  for (int w = 0; w < num_wires; ++w) {
    if (integer(rng, 0, 2) != 0) continue;
    t += fmt::format("\n[[catenary.point_masses]]\nwire = \"{}\"\nmass_kg = {}\nper_span = {}\n",
                     names[static_cast<std::size_t>(w)], num(uniform(rng, 0.1, 3.0)),
                     integer(rng, 1, 4));
  }

  if (fe) {
    t += fmt::format("\n[catenary.fe]\nelement_length_m = {}\n", num(uniform(rng, 0.25, 1.0)));
    if (num_wires > 1 && integer(rng, 0, 1) == 0) {
      t += fmt::format("presag_m = {}\n", num(uniform(rng, 0.0, 0.08)));
    }
    if (options.damping) {
      switch (integer(rng, 0, 2)) {
        case 0:
          t += fmt::format("rayleigh_alpha_1_s = {}\nrayleigh_beta_s = {}\n",
                           num(uniform(rng, 0.0, 0.05)), num(uniform(rng, 0.0, 2.0e-4)));
          break;
        case 1: {
          const double f1 = uniform(rng, 0.5, 3.0);
          t += fmt::format("damping_ratio = {}\ndamping_frequencies_hz = [{}, {}]\n",
                           num(uniform(rng, 0.005, 0.05)), num(f1), num(f1 + uniform(rng, 5, 30)));
          break;
        }
        default:
          break;  // undamped
      }
      // A moving window on a third of the damped lines (its layers dissipate: not with the
      // energy check), short enough to cut and move on these lines.
      if (integer(rng, 0, 2) == 0) {
        const double layer = uniform(rng, 5.0, 20.0);
        t += fmt::format(
            "moving_window_absorbing_m = {}\nmoving_window_ahead_m = {}\n"
            "moving_window_behind_m = {}\n",
            num(layer), num(layer * uniform(rng, 1.05, 3.0)), num(layer * uniform(rng, 1.05, 3.0)));
      }
    } else {
      t += "gravity_m_s2 = 0.0\n";  // the energy check has no gravity potential
    }
  } else {
    // M chosen from the line only on short lines: the doubling's eigenproblems grow fast.
    const bool chosen = num_spans == 1 && num_wires == 1 && integer(rng, 0, 1) == 0;
    t += fmt::format("\n[catenary.modal]\nsine_terms = {}\n", chosen ? 0 : integer(rng, 8, 40));
    if (!chosen) t += "unconverged_on_purpose = true\n";
    t += fmt::format("damping_ratio = {}\n", num(options.damping ? uniform(rng, 0.0, 0.05) : 0.0));
  }

  // Pantographs, base to head.
  // A second pantograph only where the line is long enough for both to run on it.
  out.num_pantographs = length > 100.0 ? integer(rng, 1, std::max(1, options.max_pantographs)) : 1;
  double largest_offset = 0.0;
  for (int p = 0; p < out.num_pantographs; ++p) {
    t += fmt::format(
        "\n[[pantographs]]\nname = \"pantograph {}\"\nstatic_uplift_n = {}\n"
        "contact_stiffness_n_m = {}\n",
        p, num(uniform(rng, 40.0, 150.0)), num(log_uniform(rng, 5.0e3, 1.0e5)));
    if (p > 0) {
      const double offset = uniform(rng, 5.0, 20.0);
      largest_offset = std::max(largest_offset, offset);
      t += fmt::format("offset_m = {}\n", num(offset));
    }
    const int num_stages = integer(rng, 1, 3);
    for (int s = 0; s < num_stages; ++s) {
      t += fmt::format(
          "[[pantographs.stages]]\nname = \"stage {}\"\nmass_kg = {}\nstiffness_n_m = {}\n", s,
          num(uniform(rng, 3.0, 25.0)),
          num(integer(rng, 0, 2) == 0 ? 0.0 : log_uniform(rng, 50.0, 2.0e4)));
      if (options.damping) {
        t += fmt::format("damping_n_s_m = {}\n", num(uniform(rng, 0.0, 100.0)));
        if (integer(rng, 0, 1) == 0) {
          t += fmt::format("one_way_damping_n_s_m = {}\n", num(uniform(rng, 0.0, 100.0)));
        }
      }
      if (options.stops && integer(rng, 0, 2) == 0) {
        t += fmt::format("stop_min_m = {}\nstop_max_m = {}\n", num(-uniform(rng, 0.02, 0.3)),
                         num(uniform(rng, 0.02, 0.3)));
      }
    }
  }

  // The run: below the wave speed, from a quarter of the line (the trailing pantograph on it)
  // over at most half of it and at most about a second (bounded work per case).
  const double speed = uniform(rng, 0.2, 0.8) * out.contact_wave_speed;
  const double start = 0.25 * length + largest_offset;
  const double end = std::min(start + std::min(0.5 * length, speed * 1.0), 0.95 * length);
  const double step = log_uniform(rng, 2.0e-4, 1.0e-3);
  t += fmt::format(
      "\n[run]\nspeed_kmh = {}\nstart_m = {}\nend_m = {}\ntime_step_s = {}\n"
      "output_interval_s = {}\n",
      num(3.6 * speed), num(start), num(std::max(end, start + 1.0)), num(step),
      num(std::ceil(5.0e-3 / step) * step));  // a whole multiple of the step, about 5 ms
  out.text = std::move(t);
  return out;
}

}  // namespace pantosim::test
