#include "pantosim/catenary/catenary_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <random>
#include <set>

#include "pantosim/catenary/layout.hpp"
#include "pantosim/error.hpp"

namespace pantosim {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& valid) {
  throw InputError(key, value, valid);
}

void require_positive(const std::string& key, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    fail(key, format_value(value), "must be a finite number > 0");
}

void require_non_negative(const std::string& key, double value) {
  if (!(value >= 0.0) || !std::isfinite(value))
    fail(key, format_value(value), "must be a finite number >= 0");
}

std::vector<double> build_span_boundaries_impl(const SpanSpec& spans) {
  const bool by_count = spans.count != 0 || spans.length != 0.0;
  const bool by_list = !spans.lengths.empty();
  if (by_count == by_list) {
    fail("catenary.spans", "",
         "give either count and length_m, or lengths_m (exactly one of the two)");
  }
  std::vector<double> lengths;
  if (by_count) {
    if (spans.count < 1 || spans.count > kMaxSpans) {
      fail("catenary.spans.count", std::to_string(spans.count),
           fmt::format("must be an integer in 1..{}", kMaxSpans));
    }
    require_positive("catenary.spans.length_m", spans.length);
    lengths.assign(static_cast<size_t>(spans.count), spans.length);
  } else {
    if (spans.lengths.size() > static_cast<size_t>(kMaxSpans)) {
      fail("catenary.spans.lengths_m", fmt::format("[{} lengths]", spans.lengths.size()),
           fmt::format("must hold at most {} spans", kMaxSpans));
    }
    for (size_t i = 0; i < spans.lengths.size(); ++i) {
      require_positive(fmt::format("catenary.spans.lengths_m[{}]", i), spans.lengths[i]);
    }
    lengths = spans.lengths;
  }
  std::vector<double> boundaries{0.0};
  // Accumulate count x length as multiples so that boundaries are exact multiples of the span.
  for (size_t i = 0; i < lengths.size(); ++i) {
    boundaries.push_back(by_count ? spans.length * static_cast<double>(i + 1)
                                  : boundaries.back() + lengths[i]);
  }
  return boundaries;
}

int find_wire(const CatenaryModel& model, const std::string& key, const std::string& name) {
  const int index = model.wire_index(name);
  if (index < 0) {
    std::string names;
    for (const auto& w : model.wires) names += (names.empty() ? "" : ", ") + w.name;
    fail(key, '"' + name + '"', "must name one of the wires: " + names);
  }
  return index;
}

/// The message of a line feature the modal method cannot represent.
[[noreturn]] void modal_refuses(const std::string& key, const std::string& value,
                                std::string_view what) {
  fail(key, value,
       fmt::format("{} needs catenary.method = \"fe\": the modal method's wires are level, "
                   "pinned at x = 0 and L and uniform",
                   what));
}

void check_increasing(const std::vector<double>& x, const std::string& key) {
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      fail(fmt::format("{}[{}]", key, i), format_value(x[i]), "must be a finite number");
    if (i > 0 && !(x[i] > x[i - 1])) {
      fail(fmt::format("{}[{}]", key, i), format_value(x[i]), "positions must increase");
    }
  }
}

/// A profile given as positions and values of equal length (at least one point).
void check_profile(const std::vector<double>& x, const std::vector<double>& y,
                   const std::string& x_key, const std::string& y_key, bool required) {
  if (x.empty() && y.empty() && !required) return;
  if (x.empty()) fail(x_key, "[]", "give at least one position");
  if (x.size() != y.size()) {
    fail(y_key, fmt::format("{} values", y.size()),
         fmt::format("must have as many values as {} ({})", x_key, x.size()));
  }
  check_increasing(x, x_key);
  for (size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i]))
      fail(fmt::format("{}[{}]", y_key, i), format_value(y[i]), "must be a finite number");
  }
}

void check_wire_shape(const WireSpec& w, const std::string& key, bool fe) {
  if (!fe) {
    if (!w.profile_positions.empty() || !w.profile_heights.empty()) {
      modal_refuses(key + ".profile_positions_m",
                    fmt::format("{} points", w.profile_positions.size()),
                    "a design-height profile");
    }
    for (const auto& [k, v] : {std::pair{".start_condition", &w.start_condition},
                               std::pair{".end_condition", &w.end_condition}}) {
      if (!v->empty() && *v != "anchored")
        modal_refuses(key + k, '"' + *v + '"', "an end that is not anchored");
    }
    if (!w.start_attached_to.empty())
      modal_refuses(key + ".start_attached_to", '"' + w.start_attached_to + '"', "an attached end");
    if (!w.end_attached_to.empty())
      modal_refuses(key + ".end_attached_to", '"' + w.end_attached_to + '"', "an attached end");
    return;
  }
  check_profile(w.profile_positions, w.profile_heights, key + ".profile_positions_m",
                key + ".profile_heights_m", false);
  for (const auto& [k, v] : {std::pair{".start_condition", &w.start_condition},
                             std::pair{".end_condition", &w.end_condition}}) {
    if (!v->empty() && *v != "anchored" && *v != "free" && *v != "absorbing") {
      fail(key + k, '"' + *v + '"',
           "must be \"anchored\" (pinned), \"free\", \"absorbing\" or \"\" (the default)");
    }
    if (*v == "absorbing" && !(w.tension > 0.0)) {
      fail(key + k, "\"absorbing\"",
           "an absorbing end matches the impedance sqrt(T rho) of a tensioned wire; this wire "
           "has no tension");
    }
  }
}

}  // namespace

double PiecewiseLinear::operator()(double at) const {
  if (x.empty()) return 0.0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const size_t k = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

double PiecewiseLinear::slope_left(double at) const {
  if (x.size() < 2 || at <= x.front() || at > x.back()) return 0.0;
  const size_t k = static_cast<size_t>(std::lower_bound(x.begin(), x.end(), at) - x.begin());
  return (y[k] - y[k - 1]) / (x[k] - x[k - 1]);
}

double PiecewiseLinear::slope_right(double at) const {
  if (x.size() < 2 || at < x.front() || at >= x.back()) return 0.0;
  const size_t k = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  return (y[k] - y[k - 1]) / (x[k] - x[k - 1]);
}

double RandomProfile::operator()(double x) const {
  double dz = 0.0;
  const double k0 = 2.0 * std::numbers::pi / length;
  for (size_t i = 0; i < harmonics.size(); ++i) dz += std::sin(k0 * harmonics[i] * x + phases[i]);
  return amplitude * dz;
}

RandomProfile random_profile(const IrregularitySpec& spec, double length, const std::string& key) {
  if (!(spec.min_wavelength > 0.0 && std::isfinite(spec.min_wavelength))) {
    fail(key + ".min_wavelength_m", format_value(spec.min_wavelength),
         "must be a finite number > 0");
  }
  if (!(spec.max_wavelength > spec.min_wavelength && std::isfinite(spec.max_wavelength))) {
    fail(key + ".max_wavelength_m", format_value(spec.max_wavelength),
         fmt::format("must be a finite number > min_wavelength_m ({} m)",
                     format_value(spec.min_wavelength)));
  }
  // The harmonics j = L / wavelength in the band; counted in double first (a tiny wavelength
  // on a long line gives more than an int holds).
  const double last_j = std::floor(length / spec.min_wavelength + 1e-9);
  if (last_j > static_cast<double>(kMaxProfileHarmonics)) {
    fail(key + ".min_wavelength_m", format_value(spec.min_wavelength),
         fmt::format("too short for this {} m line: it gives harmonics up to L / {} = {}, at most "
                     "{}",
                     format_value(length), format_value(spec.min_wavelength), format_value(last_j),
                     kMaxProfileHarmonics));
  }
  RandomProfile p;
  p.length = length;
  const int first = static_cast<int>(std::ceil(length / spec.max_wavelength - 1e-9));
  const int last = static_cast<int>(last_j);
  std::mt19937_64 rng(static_cast<std::uint64_t>(static_cast<std::int64_t>(spec.seed)));
  for (int j = std::max(first, 1); j <= last; ++j) {
    p.harmonics.push_back(j);
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), platform-free
    p.phases.push_back(2.0 * std::numbers::pi * u);
  }
  if (p.harmonics.empty()) {
    fail(key + ".max_wavelength_m", format_value(spec.max_wavelength),
         fmt::format("the band {}..{} m holds no wavelength L / j of the {} m line",
                     format_value(spec.min_wavelength), format_value(spec.max_wavelength),
                     format_value(length)));
  }
  p.amplitude = spec.rms * std::sqrt(2.0 / static_cast<double>(p.harmonics.size()));
  return p;
}

bool CatenaryModel::has_surface_offsets() const {
  return std::any_of(geometry.begin(), geometry.end(),
                     [](const WireGeometry& g) { return !g.surface.empty(); });
}

bool CatenaryModel::has_stagger() const {
  return std::any_of(geometry.begin(), geometry.end(),
                     [](const WireGeometry& g) { return !g.lateral.empty(); });
}

std::vector<double> span_boundaries_of(const SpanSpec& spans) {
  return build_span_boundaries_impl(spans);
}

int CatenaryModel::wire_index(const std::string& name) const {
  for (int i = 0; i < num_wires(); ++i) {
    if (wires[static_cast<size_t>(i)].name == name) return i;
  }
  return -1;
}

double CatenaryModel::contact_wave_speed() const {
  const WireSpec& w = wires[static_cast<size_t>(contact_wire)];
  return std::sqrt(w.tension / w.linear_density);
}

std::vector<double> place_points(const Placement& placement,
                                 const std::vector<double>& span_boundaries,
                                 const std::string& key) {
  const int ways = int{placement.span_boundaries} + int{placement.per_span != 0} +
                   int{!placement.span_offsets.empty()} + int{!placement.positions.empty()};
  if (ways != 1) {
    fail(key, "",
         fmt::format("gives {} placements; give exactly one of at_span_boundaries = true, "
                     "per_span, span_offsets_m or positions_m",
                     ways));
  }
  const double length = span_boundaries.back();
  const size_t spans = span_boundaries.size() - 1;
  const size_t count = placement.span_boundaries ? spans - 1
                       : placement.per_span > 0
                           ? static_cast<size_t>(placement.per_span) * spans
                           : placement.span_offsets.size() * spans + placement.positions.size();
  if (count > static_cast<size_t>(kMaxPointElements)) {
    fail(key, "",
         fmt::format("places {} points; at most {} point elements fit on a line", count,
                     kMaxPointElements));
  }
  std::vector<double> points;
  if (placement.span_boundaries) {
    // Interior boundaries only: the ends are pinned already.
    points.assign(span_boundaries.begin() + 1, span_boundaries.end() - 1);
    if (points.empty())
      fail(key + ".at_span_boundaries", "true", "needs at least two spans (one interior boundary)");
  } else if (placement.per_span != 0) {
    if (placement.per_span < 0 || placement.per_span > 1000) {
      fail(key + ".per_span", std::to_string(placement.per_span), "must be an integer in 1..1000");
    }
    for (size_t s = 0; s + 1 < span_boundaries.size(); ++s) {
      const double span = span_boundaries[s + 1] - span_boundaries[s];
      for (int i = 0; i < placement.per_span; ++i) {
        points.push_back(span_boundaries[s] + (i + 0.5) * span / placement.per_span);
      }
    }
  } else if (!placement.span_offsets.empty()) {
    for (size_t s = 0; s + 1 < span_boundaries.size(); ++s) {
      const double span = span_boundaries[s + 1] - span_boundaries[s];
      for (size_t i = 0; i < placement.span_offsets.size(); ++i) {
        const double offset = placement.span_offsets[i];
        if (!(offset >= 0.0 && offset <= span)) {
          fail(fmt::format("{}.span_offsets_m[{}]", key, i), format_value(offset),
               fmt::format("must lie within the span, 0..{} m", format_value(span)));
        }
        if (i > 0 && !(offset > placement.span_offsets[i - 1])) {
          fail(fmt::format("{}.span_offsets_m[{}]", key, i), format_value(offset),
               "offsets must be in increasing order");
        }
        points.push_back(span_boundaries[s] + offset);
      }
    }
  } else {
    for (size_t i = 0; i < placement.positions.size(); ++i) {
      const double x = placement.positions[i];
      if (!(x >= 0.0 && x <= length)) {
        fail(fmt::format("{}.positions_m[{}]", key, i), format_value(x),
             fmt::format("must lie on the line, 0..{} m", format_value(length)));
      }
      if (i > 0 && !(x > placement.positions[i - 1])) {
        fail(fmt::format("{}.positions_m[{}]", key, i), format_value(x),
             "positions must be in increasing order");
      }
      points.push_back(x);
    }
  }
  return points;
}

CatenaryModel build_catenary(const CatenarySpec& spec) {
  CatenaryModel model;
  model.name = spec.name;
  if (spec.method != "modal" && spec.method != "fe") {
    fail("catenary.method", '"' + spec.method + '"',
         "must be \"modal\" (the Fourier-Lagrange model) or \"fe\" (finite elements)");
  }
  for (size_t i = 0; i < spec.shared_methods.size(); ++i) {
    const std::string& m = spec.shared_methods[i];
    if (m != "modal" && m != "fe") {
      fail(fmt::format("catenary.shared_methods[{}]", i), '"' + m + '"',
           "must be \"modal\" or \"fe\"");
    }
  }
  if (!spec.shared_methods.empty() &&
      std::find(spec.shared_methods.begin(), spec.shared_methods.end(), spec.method) ==
          spec.shared_methods.end()) {
    fail("catenary.shared_methods", "", "must list catenary.method too, e.g. [\"modal\", \"fe\"]");
  }
  const bool fe = spec.method == "fe";
  model.span_boundaries = build_span_boundaries_impl(spec.spans);
  model.length = model.span_boundaries.back();

  if (spec.wires.empty())
    fail("catenary.wires", "[]", "give at least one wire ([[catenary.wires]])");
  std::set<std::string> names;
  for (size_t i = 0; i < spec.wires.size(); ++i) {
    const WireSpec& w = spec.wires[i];
    const std::string key = fmt::format("catenary.wires[{}]", i);
    if (w.name.empty()) fail(key + ".name", "\"\"", "every wire needs a non-empty name");
    if (!names.insert(w.name).second)
      fail(key + ".name", '"' + w.name + '"', "wire names must be unique");
    if (fe && w.tension == 0.0 && w.bending_stiffness > 0.0) {
      // FE: a rigid conductor rail carries its weight by bending alone.
    } else if (!(w.tension > 0.0) || !std::isfinite(w.tension)) {
      fail(key + ".tension_n", format_value(w.tension),
           fe ? "must be a finite number > 0 (or 0 for a beam with bending_stiffness_n_m2 > 0, "
                "a conductor rail)"
              : "must be a finite number > 0");
    }
    require_positive(key + ".linear_density_kg_m", w.linear_density);
    require_non_negative(key + ".bending_stiffness_n_m2", w.bending_stiffness);
    if (!std::isfinite(w.height))
      fail(key + ".height_m", format_value(w.height), "must be a finite number");
    const bool partial = !std::isnan(w.start) || !std::isnan(w.end);
    if (!fe && partial) {
      fail(key + (std::isnan(w.start) ? ".end_m" : ".start_m"),
           format_value(std::isnan(w.start) ? w.end : w.start),
           "the modal method needs every wire over the whole line; leave start_m and end_m unset "
           "or use method = \"fe\"");
    }
    if (!fe && w.contact) {
      fail(key + ".contact", "true",
           "the modal method has one contact wire (catenary.contact_wire); use method = \"fe\"");
    }
    check_wire_shape(w, key, fe);
  }
  model.wires = spec.wires;
  // FE: each wire's own extent [start, end] within the line (unset = the line's end).
  std::vector<std::pair<double, double>> extent;
  for (size_t i = 0; i < spec.wires.size(); ++i) {
    const WireSpec& w = spec.wires[i];
    const std::string key = fmt::format("catenary.wires[{}]", i);
    const double a = std::isnan(w.start) ? 0.0 : w.start;
    const double b = std::isnan(w.end) ? model.length : w.end;
    if (!(a >= 0.0 && a < model.length)) {
      fail(key + ".start_m", format_value(a),
           fmt::format("must lie on the line, 0 <= start_m < {} m", format_value(model.length)));
    }
    if (!(b > a && b <= model.length)) {
      fail(key + ".end_m", format_value(b),
           fmt::format("must lie after start_m ({} m) and on the line (<= {} m)", format_value(a),
                       format_value(model.length)));
    }
    extent.emplace_back(a, b);
  }
  // A point off its wire: an error when its position was written out, skipped when a
  // placement rule (span boundaries, per span, span offsets) generated it for a wire that
  // spans only part of the line.
  const auto on_wire = [&](int wire, double x, const std::string& key, const Placement& placed) {
    const auto [a, b] = extent[static_cast<size_t>(wire)];
    if (x >= a - 1e-9 && x <= b + 1e-9) return true;
    if (placed.positions.empty()) return false;
    fail(
        key, format_value(x),
        fmt::format("lies off wire \"{}\", which spans {}..{} m",
                    model.wires[static_cast<size_t>(wire)].name, format_value(a), format_value(b)));
  };
  model.contact_wire = spec.contact_wire.empty()
                           ? model.num_wires() - 1
                           : find_wire(model, "catenary.contact_wire", spec.contact_wire);

  for (size_t i = 0; i < spec.supports.size(); ++i) {
    const SupportSpec& s = spec.supports[i];
    const std::string key = fmt::format("catenary.supports[{}]", i);
    const int wire = find_wire(model, key + ".wire", s.wire);
    require_positive(key + ".stiffness_n_m", s.stiffness);
    for (double x : place_points(s.placement, model.span_boundaries, key)) {
      if (on_wire(wire, x, key, s.placement))
        model.supports.push_back({wire, -1, x, s.stiffness, static_cast<int>(i)});
    }
  }
  for (size_t i = 0; i < spec.droppers.size(); ++i) {
    const DropperSpec& d = spec.droppers[i];
    const std::string key = fmt::format("catenary.droppers[{}]", i);
    const int upper = find_wire(model, key + ".upper_wire", d.upper_wire);
    const int lower = find_wire(model, key + ".lower_wire", d.lower_wire);
    if (upper == lower)
      fail(key + ".lower_wire", '"' + d.lower_wire + '"', "must differ from upper_wire");
    if (fe && d.axial_stiffness != 0.0) {
      // FE: the stiffness follows from EA and the length form-finding gives; not both.
      require_positive(key + ".axial_stiffness_n", d.axial_stiffness);
      if (d.stiffness != 0.0) {
        fail(key + ".stiffness_n_m", format_value(d.stiffness),
             "give stiffness_n_m or axial_stiffness_n, not both");
      }
    } else {
      require_positive(key + ".stiffness_n_m", d.stiffness);
    }
    require_non_negative(key + ".compression_stiffness_n_m", d.compression_stiffness);
    require_non_negative(key + ".linear_density_kg_m", d.linear_density);
    if (d.stiffness > 0.0 && d.compression_stiffness > d.stiffness) {
      fail(key + ".compression_stiffness_n_m", format_value(d.compression_stiffness),
           fmt::format("must not exceed stiffness_n_m ({} N/m)", format_value(d.stiffness)));
    }
    if (!fe) {
      if (d.slack)
        fail(key + ".slack", "true",
             "the modal method is linear: slack droppers need method = \"fe\"");
      if (d.axial_stiffness != 0.0) {
        fail(key + ".axial_stiffness_n", format_value(d.axial_stiffness),
             "the modal method knows no dropper lengths: give stiffness_n_m, or use method = "
             "\"fe\"");
      }
      if (d.linear_density != 0.0) {
        fail(key + ".linear_density_kg_m", format_value(d.linear_density),
             "the modal method smears dropper mass into the wires: leave it 0, or use method = "
             "\"fe\"");
      }
    }
    for (double x : place_points(d.placement, model.span_boundaries, key)) {
      if (on_wire(upper, x, key, d.placement) && on_wire(lower, x, key, d.placement))
        model.droppers.push_back({upper, lower, x, d.stiffness, static_cast<int>(i)});
    }
  }
  for (size_t i = 0; i < spec.point_masses.size(); ++i) {
    const PointMassSpec& m = spec.point_masses[i];
    const std::string key = fmt::format("catenary.point_masses[{}]", i);
    const int wire = find_wire(model, key + ".wire", m.wire);
    require_positive(key + ".mass_kg", m.mass);
    for (double x : place_points(m.placement, model.span_boundaries, key)) {
      if (on_wire(wire, x, key, m.placement)) model.point_masses.push_back({wire, x, m.mass});
    }
  }
  const size_t num_points =
      model.supports.size() + model.droppers.size() + model.point_masses.size();
  if (num_points > static_cast<size_t>(kMaxPointElements)) {
    fail("catenary", "",
         fmt::format("places {} supports, droppers and point masses; at most {} point elements "
                     "fit on a line",
                     num_points, kMaxPointElements));
  }

  // Ends tied to other wires (stitch wires): FE only (refused above for the modal method).
  for (size_t i = 0; i < spec.wires.size(); ++i) {
    const WireSpec& w = spec.wires[i];
    const std::string key = fmt::format("catenary.wires[{}]", i);
    for (int end = 0; end < 2; ++end) {
      const std::string& to = end == 0 ? w.start_attached_to : w.end_attached_to;
      const std::string& condition = end == 0 ? w.start_condition : w.end_condition;
      const std::string k = key + (end == 0 ? ".start_attached_to" : ".end_attached_to");
      if (to.empty()) continue;
      const int other = find_wire(model, k, to);
      if (other == static_cast<int>(i)) fail(k, '"' + to + '"', "a wire cannot be tied to itself");
      if (!condition.empty() && condition != "anchored") {
        fail(key + (end == 0 ? ".start_condition" : ".end_condition"), '"' + condition + '"',
             "an end tied to another wire takes that wire's motion; leave the condition unset");
      }
      const double x = end == 0 ? extent[i].first : extent[i].second;
      const auto [a, b] = extent[static_cast<size_t>(other)];
      if (!(x > a + 1e-9 && x < b - 1e-9)) {
        fail(k, '"' + to + '"',
             fmt::format("the end at x = {} m must lie strictly inside wire \"{}\" ({}..{} m)",
                         format_value(x), to, format_value(a), format_value(b)));
      }
      if (!spec.wires[static_cast<size_t>(other)].start_attached_to.empty() ||
          !spec.wires[static_cast<size_t>(other)].end_attached_to.empty()) {
        fail(k, '"' + to + '"', "the wire it is tied to is itself tied to another: one level only");
      }
    }
  }

  // Steady arms (FE).
  for (size_t i = 0; i < spec.steady_arms.size(); ++i) {
    const SteadyArmSpec& a = spec.steady_arms[i];
    const std::string key = fmt::format("catenary.steady_arms[{}]", i);
    if (!fe) {
      modal_refuses(key, "",
                    "a steady arm (use [[catenary.supports]] and [[catenary.point_masses]] "
                    "on the contact wire for the modal method)");
    }
    const int wire = a.wire.empty() ? model.contact_wire : find_wire(model, key + ".wire", a.wire);
    if (a.model != "arm" && a.model != "spring") {
      fail(key + ".model", '"' + a.model + '"',
           "must be \"arm\" (a hinged arm: stiffness from its geometry and pull-off force) or "
           "\"spring\" (a vertical spring)");
    }
    if (a.registration != "held" && a.registration != "free") {
      fail(key + ".registration", '"' + a.registration + '"',
           "must be \"held\" (the wire is at its design height at the arm) or \"free\" (the "
           "arm gives way under the wire's weight)");
    }
    require_non_negative(key + ".mass_kg", a.mass);
    if (a.model == "arm") {
      require_positive(key + ".length_m", a.length);
      require_non_negative(key + ".inertia_kg_m2", a.inertia);
      require_non_negative(key + ".pull_off_n", a.pull_off);
      if (a.stiffness != 0.0) {
        fail(key + ".stiffness_n_m", format_value(a.stiffness),
             "an arm's stiffness follows from its geometry and pull-off force; give "
             "stiffness_n_m only with model = \"spring\"");
      }
    } else {
      require_positive(key + ".stiffness_n_m", a.stiffness);
    }
    for (double x : place_points(a.placement, model.span_boundaries, key)) {
      on_wire(wire, x, key, a.placement);
    }
  }

  // Stagger: one entry per wire.
  model.geometry.assign(spec.wires.size(), WireGeometry{});
  for (size_t i = 0; i < spec.stagger.size(); ++i) {
    const StaggerSpec& st = spec.stagger[i];
    const std::string key = fmt::format("catenary.stagger[{}]", i);
    const int wire =
        st.wire.empty() ? model.contact_wire : find_wire(model, key + ".wire", st.wire);
    WireGeometry& g = model.geometry[static_cast<size_t>(wire)];
    if (!g.lateral.empty()) {
      fail(key + ".wire", '"' + model.wires[static_cast<size_t>(wire)].name + '"',
           "has a stagger already: give one [[catenary.stagger]] per wire");
    }
    if (st.offsets.empty()) fail(key + ".offsets_m", "[]", "give at least one lateral offset");
    for (size_t k = 0; k < st.offsets.size(); ++k) {
      if (!std::isfinite(st.offsets[k]))
        fail(fmt::format("{}.offsets_m[{}]", key, k), format_value(st.offsets[k]),
             "must be a finite number");
    }
    check_increasing(st.positions, key + ".positions_m");
    g.lateral.x = st.positions.empty() ? model.span_boundaries : st.positions;
    for (size_t k = 0; k < g.lateral.x.size(); ++k)
      g.lateral.y.push_back(st.offsets[k % st.offsets.size()]);
  }

  // Irregularities: measured and random parts, both methods (they shift the surface the
  // pantograph meets).
  for (size_t i = 0; i < spec.irregularities.size(); ++i) {
    const IrregularitySpec& r = spec.irregularities[i];
    const std::string key = fmt::format("catenary.irregularities[{}]", i);
    const int wire = r.wire.empty() ? model.contact_wire : find_wire(model, key + ".wire", r.wire);
    WireGeometry& g = model.geometry[static_cast<size_t>(wire)];
    check_profile(r.positions, r.offsets, key + ".positions_m", key + ".offsets_m", false);
    if (!r.positions.empty()) g.surface.push_back({r.positions, r.offsets});
    require_non_negative(key + ".rms_m", r.rms);
    if (r.rms > 0.0) {
      const RandomProfile p = random_profile(r, model.length, key);
      // Tabulated at 1/64 of the shortest wavelength (linear interpolation: 0.1 % of the
      // amplitude at most).
      const double h = std::min(r.min_wavelength / 64.0, 0.05);
      const long n = static_cast<long>(std::ceil(model.length / h)) + 1;
      const double terms = static_cast<double>(n) * static_cast<double>(p.harmonics.size());
      if (n > kMaxProfileSamples || terms > kMaxProfileTerms) {
        fail(
            key + ".min_wavelength_m", format_value(r.min_wavelength),
            fmt::format("too short for this line: the profile would need {} samples of {} "
                        "harmonics (at most {} samples and {} terms); raise it, or give a "
                        "measured profile",
                        n, p.harmonics.size(), kMaxProfileSamples, format_value(kMaxProfileTerms)));
      }
      PiecewiseLinear table;
      table.x.resize(static_cast<size_t>(n));
      table.y.resize(static_cast<size_t>(n));
      for (long k = 0; k < n; ++k) {
        const double x = std::min(
            model.length, static_cast<double>(k) * model.length / static_cast<double>(n - 1));
        table.x[static_cast<size_t>(k)] = x;
        table.y[static_cast<size_t>(k)] = p(x);
      }
      g.surface.push_back(std::move(table));
    } else if (r.positions.empty()) {
      fail(key, "", "gives no profile: give positions_m and offsets_m, or rms_m > 0");
    }
  }

  // Wear (FE).
  for (size_t i = 0; i < spec.wear.size(); ++i) {
    const WearSpec& w = spec.wear[i];
    const std::string key = fmt::format("catenary.wear[{}]", i);
    if (!fe) modal_refuses(key, "", "a worn wire (its mass and stiffness change along it)");
    if (!w.wire.empty()) find_wire(model, key + ".wire", w.wire);
    check_profile(w.positions, w.remaining, key + ".positions_m", key + ".remaining", true);
    for (size_t k = 0; k < w.remaining.size(); ++k) {
      if (!(w.remaining[k] > 0.0 && w.remaining[k] <= 1.0)) {
        fail(fmt::format("{}.remaining[{}]", key, k), format_value(w.remaining[k]),
             "must be in (0, 1]: the fraction of the new cross-section that is left");
      }
    }
  }

  // Layout helpers and line ends: FE only (the FE builder expands the helpers first).
  if (!fe) {
    if (!spec.stitch_wires.empty()) modal_refuses("catenary.stitch_wires", "", "a stitch wire");
    if (!spec.overlaps.empty()) modal_refuses("catenary.overlaps", "", "an overlap");
    if (spec.fe.line_ends != "anchored")
      modal_refuses("catenary.fe.line_ends", '"' + spec.fe.line_ends + '"', "an absorbing end");
  } else {
    if (!spec.stitch_wires.empty() || !spec.overlaps.empty()) {
      fail(!spec.overlaps.empty() ? "catenary.overlaps" : "catenary.stitch_wires", "",
           "internal: layout helpers must be expanded before the line is built");
    }
    if (spec.fe.line_ends != "anchored" && spec.fe.line_ends != "absorbing") {
      fail("catenary.fe.line_ends", '"' + spec.fe.line_ends + '"',
           "must be \"anchored\" (pinned) or \"absorbing\" (quiet ends)");
    }
  }
  const auto by_position = [](const auto& a, const auto& b) { return a.position < b.position; };
  std::stable_sort(model.supports.begin(), model.supports.end(), by_position);
  std::stable_sort(model.droppers.begin(), model.droppers.end(), by_position);
  std::stable_sort(model.point_masses.begin(), model.point_masses.end(), by_position);

  const ModalSpec& modal = spec.modal;
  const int max_terms = kMaxModalUnknowns / model.num_wires();
  if (modal.sine_terms < 0 || modal.sine_terms > max_terms) {
    fail("catenary.modal.sine_terms", std::to_string(modal.sine_terms),
         fmt::format("must be an integer in 0..{} (0 = chosen from the line; at most {} "
                     "sine-term unknowns over the {} wire{})",
                     max_terms, kMaxModalUnknowns, model.num_wires(),
                     model.num_wires() == 1 ? "" : "s"));
  }
  const int max_modes = (modal.sine_terms > 0 ? modal.sine_terms : max_terms) * model.num_wires();
  if (modal.num_modes < 0 || modal.num_modes > max_modes) {
    fail("catenary.modal.num_modes", std::to_string(modal.num_modes),
         fmt::format("must be in 0..{} (sine terms x wires; 0 = every physical mode)", max_modes));
  }
  if (!(modal.tolerance > 0.0 && modal.tolerance < 1.0)) {
    fail("catenary.modal.tolerance", format_value(modal.tolerance),
         "must be a relative error in (0, 1), e.g. 0.005 for 0.5 %");
  }
  require_non_negative("catenary.modal.cutoff_hz", modal.cutoff_frequency);
  if (!(modal.damping_ratio >= 0.0 && modal.damping_ratio < 1.0)) {
    fail("catenary.modal.damping_ratio", format_value(modal.damping_ratio), "must be in [0, 1)");
  }
  model.modal = modal;

  const FeSpec& f = spec.fe;
  if (!(std::isfinite(f.element_length) && f.element_length >= 1e-3 && f.element_length <= 100.0)) {
    fail("catenary.fe.element_length_m", format_value(f.element_length), "must be in 0.001..100 m");
  }
  if (f.mass_matrix != "lumped" && f.mass_matrix != "consistent") {
    fail("catenary.fe.mass_matrix", '"' + f.mass_matrix + '"',
         "must be \"lumped\" or \"consistent\"");
  }
  require_non_negative("catenary.fe.rayleigh_alpha_1_s", f.rayleigh_mass);
  require_non_negative("catenary.fe.rayleigh_beta_s", f.rayleigh_stiffness);
  const bool by_ratio = !std::isnan(f.damping_ratio);
  if (by_ratio) {
    if (!(f.damping_ratio >= 0.0 && f.damping_ratio < 1.0)) {
      fail("catenary.fe.damping_ratio", format_value(f.damping_ratio), "must be in [0, 1)");
    }
    if (f.rayleigh_mass != 0.0 || f.rayleigh_stiffness != 0.0) {
      fail("catenary.fe.damping_ratio", format_value(f.damping_ratio),
           "give the damping as damping_ratio with damping_frequencies_hz, or as "
           "rayleigh_alpha_1_s and rayleigh_beta_s, not both");
    }
    const std::vector<double>& band = f.damping_frequencies;
    if (band.size() != 2 || !(band[0] > 0.0 && band[1] > band[0] && std::isfinite(band[1]))) {
      std::string written = "[";
      for (size_t i = 0; i < band.size(); ++i)
        written += (i > 0 ? ", " : "") + format_value(band[i]);
      fail("catenary.fe.damping_frequencies_hz", written + "]",
           "must be two frequencies 0 < f1 < f2 in Hz, e.g. [1.0, 20.0]");
    }
  } else if (!f.damping_frequencies.empty()) {
    fail("catenary.fe.damping_frequencies_hz", "",
         "needs catenary.fe.damping_ratio (the ratio at these frequencies)");
  }
  require_non_negative("catenary.fe.gravity_m_s2", f.gravity);
  if (!std::isfinite(f.presag))
    fail("catenary.fe.presag_m", format_value(f.presag), "must be a finite number");
  require_non_negative("catenary.fe.moving_window_ahead_m", f.moving_window_ahead);
  require_non_negative("catenary.fe.moving_window_behind_m", f.moving_window_behind);
  if (!(std::isfinite(f.moving_window_absorbing) && f.moving_window_absorbing >= 1.0)) {
    fail("catenary.fe.moving_window_absorbing_m", format_value(f.moving_window_absorbing),
         "must be a length of at least 1 m (e.g. 100; a layer must be longer than the waves it "
         "absorbs, and the window moves on by half of it)");
  }
  if (f.uses_moving_window()) {
    for (const WireSpec& w : spec.wires) {
      if (w.tension > 0.0) continue;
      fail(f.moving_window_ahead > 0.0 ? "catenary.fe.moving_window_ahead_m"
                                       : "catenary.fe.moving_window_behind_m",
           format_value(f.moving_window_ahead > 0.0 ? f.moving_window_ahead
                                                    : f.moving_window_behind),
           fmt::format("a moving window needs every wire under tension (its absorbing layers "
                       "are matched to sqrt(T rho)); wire \"{}\" has none (a conductor rail: "
                       "integrate the whole line)",
                       w.name));
    }
    for (const auto& [key, margin] :
         {std::pair{"catenary.fe.moving_window_ahead_m", f.moving_window_ahead},
          std::pair{"catenary.fe.moving_window_behind_m", f.moving_window_behind}}) {
      if (!(std::isfinite(margin) && margin >= f.moving_window_absorbing)) {
        fail(key, format_value(margin),
             fmt::format(
                 "a moving window needs both margins at least as long as its "
                 "absorbing layer, catenary.fe.moving_window_absorbing_m = {} m (they include "
                 "it)",
                 format_value(f.moving_window_absorbing)));
      }
    }
  }
  return model;
}

}  // namespace pantosim
