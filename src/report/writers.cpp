#include "pantosim/report/writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fmt/format.h>
#include <toml++/toml.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "line_samples.hpp"
#include "pantosim/report/data_files.hpp"
#include "pantosim/version.hpp"

namespace pantosim {

namespace {

using json = nlohmann::ordered_json;

// ---- text helpers ---------------------------------------------------------------------------

/// Shortest text that reads back to the same double.
std::string num(double v) { return fmt::format("{}", v); }

/// One CSV field, quoted when it must be (RFC 4180).
std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
  return out;
}

void append_row(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_field(fields[i]);
  }
  out += '\n';
}

/// Name of pantograph i for the outputs: its own name, or its case key when it has none.
std::string pantograph_label(const PantographHistory& h, std::size_t i) {
  return h.name.empty() ? fmt::format("pantographs[{}]", i) : h.name;
}

/// km/h for reports: the SI speed times 3.6, rounded to 12 significant digits so that a case
/// value such as 200 km/h prints as 200 and not as 200.00000000000003.
double speed_kmh(double speed_m_s) { return std::stod(fmt::format("{:.12g}", speed_m_s * 3.6)); }

// ---- JSON pieces ----------------------------------------------------------------------------

json diagnostics_json(const Diagnostics& diagnostics) {
  json out = json::array();
  for (const Diagnostic& d : diagnostics) {
    out.push_back({{"key", d.key},
                   {"value", d.value},
                   {"message", d.message},
                   {"file", d.file},
                   {"line", d.line},
                   {"text", d.text()}});
  }
  return out;
}

/// How M was chosen and how far from converged the kept frequencies are (NaN, inf: null).
json sine_terms_json(const ModalBasis& modes) {
  return {{"sine_terms", modes.sine_terms},
          {"chosen", modes.sine_terms_chosen},
          {"reference_sine_terms", modes.reference_sine_terms},
          {"estimated_error", modes.estimated_error},
          {"error_mode", modes.error_mode + 1},
          {"tolerance", modes.tolerance},
          {"converged", modes.converged()}};
}

json contact_json(const ContactStatistics& s) {
  json events = json::array();
  for (const LossOfContactEvent& e : s.loss_events) {
    events.push_back({{"start_time_s", e.start_time},
                      {"start_position_m", e.start_position},
                      {"duration_s", e.duration}});
  }
  return json{{"max_n", s.max},
              {"min_n", s.min},
              {"mean_n", s.mean},
              {"std_n", s.std},
              {"percent_variation", s.percent_variation},
              {"t_max_s", s.t_max},
              {"t_min_s", s.t_min},
              {"x_max_m", s.x_max},
              {"x_min_m", s.x_min},
              {"loss_of_contact", s.loss_of_contact},
              {"loss_fraction", s.loss_fraction},
              {"loss_events", std::move(events)},
              {"window_start_s", s.window_start_time},
              {"window_end_s", s.window_end_time},
              {"num_samples", s.num_samples},
              {"static_uplift_n", s.static_uplift}};
}

json extremum_json(const ForceExtremum& e) {
  return {{"value_n", e.value}, {"t_s", e.time}, {"x_m", e.position}};
}

json standard_statistics_json(const StandardStatistics& s) {
  json separations = json::array();
  for (const Separation& e : s.separations) {
    separations.push_back({{"start_time_s", e.start_time},
                           {"start_position_m", e.start_position},
                           {"duration_s", e.duration},
                           {"duration_in_window_s", e.duration_in_window},
                           {"arcing", e.arcing}});
  }
  // NaN (no support in the window) is written as null.
  return {{"window_start_s", s.window_start_time},
          {"window_end_s", s.window_end_time},
          {"window_start_m", s.window_start_position},
          {"window_end_m", s.window_end_position},
          {"window_duration_s", s.window_duration},
          {"num_samples", s.num_samples},
          {"sample_interval_s", s.sample_interval},
          {"cutoff_hz", s.cutoff},
          {"filter_order", s.filter_order},
          {"static_uplift_n", s.static_uplift},
          {"mean_n", s.mean},
          {"std_n", s.std},
          {"statistical_max_n", s.statistical_max},
          {"statistical_min_n", s.statistical_min},
          {"max_filtered", extremum_json(s.max_filtered)},
          {"min_filtered", extremum_json(s.min_filtered)},
          {"mean_raw_n", s.mean_raw},
          {"std_raw_n", s.std_raw},
          {"max_raw", extremum_json(s.max_raw)},
          {"min_raw", extremum_json(s.min_raw)},
          {"num_supports_in_window", s.num_supports_in_window},
          {"max_support_uplift_m", s.max_support_uplift},
          {"max_support_uplift_x_m", s.max_support_uplift_position},
          {"max_support_uplift_t_s", s.max_support_uplift_time},
          {"loss_of_contact_percent", s.loss_of_contact_percent},
          {"separations", separations},
          {"arc_threshold_s", s.arc_threshold},
          {"num_arcs", s.num_arcs},
          {"arcing_time_s", s.arcing_time},
          {"nq_percent", s.nq_percent}};
}

json verdict_json(const Verdict& v) {
  json criteria = json::array();
  for (const Criterion& c : v.criteria) {
    criteria.push_back({{"id", c.id},
                        {"name", c.name},
                        {"rule", c.rule},
                        {"unit", c.unit},
                        {"value", c.value},
                        {"lower", c.lower},
                        {"upper", c.upper},
                        {"strict_lower", c.strict_lower},
                        {"grade", c.grade},
                        {"reconstruction", c.reconstruction()},
                        {"pass", c.pass}});
  }
  return {{"pass", v.pass},
          {"target_mean_force_n", v.target_mean_force},
          {"mean_force_deviation", v.mean_force_deviation},
          {"criteria", criteria}};
}

json toml_to_json(const toml::node& node) {
  if (const auto* v = node.as_integer()) return json(v->get());
  if (const auto* v = node.as_floating_point()) return json(v->get());
  if (const auto* v = node.as_boolean()) return json(v->get());
  if (const auto* v = node.as_string()) return json(v->get());
  if (const auto* a = node.as_array()) {
    json out = json::array();
    for (const toml::node& item : *a) out.push_back(toml_to_json(item));
    return out;
  }
  if (const auto* t = node.as_table()) {
    json out = json::object();
    for (const auto& [k, item] : *t) out[std::string(k.str())] = toml_to_json(item);
    return out;
  }
  // Dates and times: their TOML text.
  std::ostringstream text;
  node.visit([&text](const auto& n) { text << n; });
  return json(text.str());
}

/// A --set/--vary value as JSON: what its TOML text reads as; bare words are strings (as the
/// case reader takes them).
json value_json(const std::string& toml_value) {
  try {
    const toml::table t = toml::parse("v = " + toml_value);
    if (const toml::node* n = t.get("v")) return toml_to_json(*n);
  } catch (const toml::parse_error&) {
  }
  return json(toml_value);
}

/// The overrides as their "KEY=VALUE" texts, in order.
json overrides_json(const std::vector<Override>& overrides) {
  json out = json::array();
  for (const Override& o : overrides) out.push_back(o.key + "=" + o.value);
  return out;
}

/// What made a result, first in every JSON result: the case, its overrides, the version.
json provenance_json(const std::string& source, const std::vector<Override>& overrides) {
  return json{
      {"case", source}, {"overrides", overrides_json(overrides)}, {"pantosim_version", version()}};
}

/// m, offset of strip `s` of pantograph `p` from the head's centre, as the case gives it (0 for
/// the one strip of a pantograph without [[pantographs.strips]]).
double strip_offset(const Case& c, std::size_t p, std::size_t s) {
  if (p >= c.pantographs.size() || s >= c.pantographs[p].strips.size()) return 0.0;
  return c.pantographs[p].strips[s].offset;
}

/// Where the line's elements are: span boundaries, supports and droppers, one plain list per
/// element family (wires by name), for viewers and figures that mark them.
json layout_json(const CatenaryModel& model) {
  auto wire = [&model](int w) {
    return w >= 0 && w < model.num_wires() ? model.wires[static_cast<std::size_t>(w)].name
                                           : std::string();
  };
  json supports = json::array();
  for (const PointSpring& s : model.supports) {
    supports.push_back({{"wire", wire(s.wire_a)}, {"x_m", s.position}});
  }
  json droppers = json::array();
  for (const PointSpring& d : model.droppers) {
    droppers.push_back(
        {{"x_m", d.position}, {"upper_wire", wire(d.wire_a)}, {"lower_wire", wire(d.wire_b)}});
  }
  return {{"span_boundaries_m", model.span_boundaries},
          {"supports", std::move(supports)},
          {"droppers", std::move(droppers)}};
}

/// Statistics shown for a sweep point: those of the first pantograph.
const ContactStatistics* first_statistics(const SweepPoint& p) {
  return p.error.empty() && !p.statistics.empty() ? &p.statistics.front() : nullptr;
}

}  // namespace

// ---- sweep points ---------------------------------------------------------------------------

std::string case_fingerprint(std::string_view resolved_toml) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (const char ch : resolved_toml) {
    hash ^= static_cast<unsigned char>(ch);
    hash *= 1099511628211ull;
  }
  return fmt::format("{:016x}", hash);
}

std::string sweep_point_file_name(std::size_t index) { return fmt::format("{:04d}.json", index); }

std::string sweep_point_json(std::size_t index, std::string_view fingerprint,
                             const SweepPoint& point) {
  json overrides = overrides_json(point.overrides);
  json statistics = json::array();
  for (const ContactStatistics& s : point.statistics) statistics.push_back(contact_json(s));
  json out{{"index", index},
           {"fingerprint", std::string(fingerprint)},
           {"overrides", std::move(overrides)},
           {"error", point.error.empty() ? json(nullptr) : json(point.error)},
           {"statistics", std::move(statistics)}};
  return out.dump(2) + "\n";
}

std::optional<SweepPoint> read_sweep_point_json(std::string_view text, std::size_t index,
                                                std::string_view fingerprint,
                                                const std::vector<Override>& overrides) {
  // A double as written by contact_json: a number, or null for a non-finite value.
  auto number = [](const json& j) {
    return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
  };
  try {
    const json j = json::parse(text);
    if (j.at("index").get<std::size_t>() != index ||
        j.at("fingerprint").get<std::string>() != fingerprint) {
      return std::nullopt;
    }
    const json& written = j.at("overrides");
    if (written.size() != overrides.size()) return std::nullopt;
    for (std::size_t k = 0; k < overrides.size(); ++k) {
      if (written[k].get<std::string>() != overrides[k].key + "=" + overrides[k].value) {
        return std::nullopt;
      }
    }
    SweepPoint point;
    point.overrides = overrides;
    if (!j.at("error").is_null()) point.error = j["error"].get<std::string>();
    for (const json& c : j.at("statistics")) {
      ContactStatistics s;
      s.max = number(c.at("max_n"));
      s.min = number(c.at("min_n"));
      s.mean = number(c.at("mean_n"));
      s.std = number(c.at("std_n"));
      s.percent_variation = number(c.at("percent_variation"));
      s.t_max = number(c.at("t_max_s"));
      s.t_min = number(c.at("t_min_s"));
      s.x_max = number(c.at("x_max_m"));
      s.x_min = number(c.at("x_min_m"));
      s.loss_of_contact = c.at("loss_of_contact").get<bool>();
      s.loss_fraction = number(c.at("loss_fraction"));
      for (const json& e : c.at("loss_events")) {
        s.loss_events.push_back({number(e.at("start_time_s")), number(e.at("start_position_m")),
                                 number(e.at("duration_s"))});
      }
      s.window_start_time = number(c.at("window_start_s"));
      s.window_end_time = number(c.at("window_end_s"));
      s.num_samples = c.at("num_samples").get<int>();
      s.static_uplift = number(c.at("static_uplift_n"));
      point.statistics.push_back(std::move(s));
    }
    return point;
  } catch (const json::exception&) {
    return std::nullopt;  // not a whole point file: run the point again
  }
}

// ---- CSV ------------------------------------------------------------------------------------

std::string history_csv(const SimulationResult& result) {
  // The union of body names, first seen first, so that one header serves every pantograph.
  std::vector<std::string> bodies;
  for (const PantographHistory& h : result.pantographs) {
    for (const std::string& b : h.body_names) {
      if (std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
    }
  }
  std::vector<std::string> header = {"pantograph", "t_s", "x_m", "contact_force_n",
                                     "wire_height_m"};
  for (const std::string& b : bodies) header.push_back(b + "_m");
  header.push_back("in_contact");
  // Then the strips' forces (union of names) and the actuator force, where a pantograph has them.
  std::vector<std::string> strips;
  bool any_actuator = false;
  for (const PantographHistory& h : result.pantographs) {
    for (const std::string& s : h.strip_names) {
      if (std::find(strips.begin(), strips.end(), s) == strips.end()) strips.push_back(s);
    }
    any_actuator = any_actuator || !h.actuator_force.empty();
  }
  for (const std::string& s : strips) header.push_back("strip_" + s + "_force_n");
  if (any_actuator) header.push_back("actuator_force_n");
  // Several contact wires: the force each carries; a staggered line: the lateral contact
  // position of each strip ("lateral_m" for a pantograph with one strip).
  std::vector<std::string> contact_wires;
  std::vector<std::string> laterals;
  for (const PantographHistory& h : result.pantographs) {
    for (const std::string& w : h.wire_names) {
      if (std::find(contact_wires.begin(), contact_wires.end(), w) == contact_wires.end())
        contact_wires.push_back(w);
    }
    for (std::size_t k = 0; k < h.lateral_position.size(); ++k) {
      const std::string column =
          k < h.strip_names.size() ? "strip_" + h.strip_names[k] + "_lateral_m" : "lateral_m";
      if (std::find(laterals.begin(), laterals.end(), column) == laterals.end())
        laterals.push_back(column);
    }
  }
  for (const std::string& w : contact_wires) header.push_back("wire_" + w + "_force_n");
  for (const std::string& l : laterals) header.push_back(l);

  std::string out;
  append_row(out, header);
  for (std::size_t p = 0; p < result.pantographs.size(); ++p) {
    const PantographHistory& h = result.pantographs[p];
    const std::string label = csv_field(pantograph_label(h, p));
    // Column of each body of this pantograph in `bodies`.
    std::vector<int> body_row(bodies.size(), -1);
    for (std::size_t b = 0; b < h.body_names.size() && b < h.body_displacement.size(); ++b) {
      const auto it = std::find(bodies.begin(), bodies.end(), h.body_names[b]);
      body_row[static_cast<std::size_t>(it - bodies.begin())] = static_cast<int>(b);
    }
    std::vector<int> strip_row(strips.size(), -1);
    for (std::size_t s = 0; s < h.strip_names.size() && s < h.strip_force.size(); ++s) {
      const auto it = std::find(strips.begin(), strips.end(), h.strip_names[s]);
      strip_row[static_cast<std::size_t>(it - strips.begin())] = static_cast<int>(s);
    }
    std::vector<int> wire_row(contact_wires.size(), -1);
    for (std::size_t w = 0; w < h.wire_names.size() && w < h.wire_force.size(); ++w) {
      const auto it = std::find(contact_wires.begin(), contact_wires.end(), h.wire_names[w]);
      wire_row[static_cast<std::size_t>(it - contact_wires.begin())] = static_cast<int>(w);
    }
    std::vector<int> lateral_row(laterals.size(), -1);
    for (std::size_t k = 0; k < h.lateral_position.size(); ++k) {
      const std::string column =
          k < h.strip_names.size() ? "strip_" + h.strip_names[k] + "_lateral_m" : "lateral_m";
      const auto it = std::find(laterals.begin(), laterals.end(), column);
      lateral_row[static_cast<std::size_t>(it - laterals.begin())] = static_cast<int>(k);
    }
    for (int i = 0; i < h.num_samples(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{}", label, h.time[k], h.position[k],
                     h.contact_force[k], h.wire_height[k]);
      for (int row : body_row) {
        out += ',';
        if (row >= 0) out += num(h.body_displacement[static_cast<std::size_t>(row)][k]);
      }
      fmt::format_to(std::back_inserter(out), ",{}", h.in_contact[k] ? 1 : 0);
      for (int row : strip_row) {
        out += ',';
        if (row >= 0) out += num(h.strip_force[static_cast<std::size_t>(row)][k]);
      }
      if (any_actuator) {
        out += ',';
        if (!h.actuator_force.empty()) out += num(h.actuator_force[k]);
      }
      for (int row : wire_row) {
        out += ',';
        if (row >= 0) out += num(h.wire_force[static_cast<std::size_t>(row)][k]);
      }
      for (int row : lateral_row) {
        out += ',';
        if (row >= 0) out += num(h.lateral_position[static_cast<std::size_t>(row)][k]);
      }
      out += '\n';
    }
  }
  return out;
}

std::string snapshots_csv(const SimulationResult& result) {
  const std::size_t num_pantographs = result.pantographs.size();
  std::vector<std::string> header = {"t_s", "wire", "x_m", "displacement_m"};
  for (std::size_t p = 0; p < num_pantographs; ++p) {
    header.push_back(fmt::format("pantograph_{}_x_m", p));
  }
  std::string out;
  append_row(out, header);
  for (const WireSnapshot& s : result.snapshots) {
    // The pantograph columns are the same on every row of a snapshot.
    std::string tail;
    for (std::size_t p = 0; p < num_pantographs; ++p) {
      tail += ',';
      if (p < s.pantograph_positions.size()) tail += num(s.pantograph_positions[p]);
    }
    for (std::size_t w = 0; w < s.wire_displacement.size(); ++w) {
      const std::string wire =
          csv_field(w < result.wire_names.size() ? result.wire_names[w] : fmt::format("{}", w));
      const std::vector<double>& y = s.wire_displacement[w];
      for (std::size_t k = 0; k < y.size() && k < result.snapshot_positions.size(); ++k) {
        fmt::format_to(std::back_inserter(out), "{},{},{},{}{}\n", s.time, wire,
                       result.snapshot_positions[k], y[k], tail);
      }
    }
  }
  return out;
}

std::string modes_csv(const ModalBasis& modes) {
  std::string out = "mode,frequency_hz,modal_mass_kg,damping_ratio\n";
  for (int i = 0; i < modes.num_modes(); ++i) {
    fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", i + 1, modes.frequency_hz(i),
                   modes.modal_mass(i), modes.damping_ratio(i));
  }
  return out;
}

std::string mode_shapes_csv(const CatenaryModel& model, const ModalBasis& modes) {
  std::string out = "mode,wire,x_m,displacement\n";
  const report_detail::ModeShapeSamples shapes = report_detail::sample_mode_shapes(modes);
  if (shapes.x.size() == 0) return out;  // e.g. the FE method
  for (int i = 0; i < modes.num_modes(); ++i) {
    for (int w = 0; w < modes.num_wires; ++w) {
      const std::string wire =
          csv_field(w < model.num_wires() ? model.wires[static_cast<std::size_t>(w)].name
                                          : fmt::format("{}", w));
      const Eigen::MatrixXd& y = shapes.wires[static_cast<std::size_t>(w)];
      for (Eigen::Index k = 0; k < shapes.x.size(); ++k) {
        fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", i + 1, wire, shapes.x(k), y(k, i));
      }
    }
  }
  return out;
}

std::string fe_mode_shapes_csv(const FeModel& model, const FeModes& modes) {
  std::string out;
  append_row(out, {"mode", "wire", "x_m", "displacement"});
  for (int i = 0; i < modes.num_modes(); ++i) {
    for (int w = 0; w < model.catenary.num_wires(); ++w) {
      const FeWireMesh& m = model.wires[static_cast<std::size_t>(w)];
      const std::string wire = csv_field(model.catenary.wires[static_cast<std::size_t>(w)].name);
      for (std::size_t k = 0; k < m.x.size(); ++k) {
        const int dof = m.w_dof[k];
        fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", i + 1, wire, m.x[k],
                       dof < 0 ? 0.0 : modes.shapes(dof, i));
      }
    }
  }
  return out;
}

std::string sweep_csv(const std::vector<Vary>& vary, const std::vector<SweepPoint>& points) {
  std::vector<std::string> header;
  for (const Vary& v : vary) header.push_back(v.key);
  for (const char* h : {"max_n", "min_n", "mean_n", "std_n", "percent_variation", "loss_of_contact",
                        "loss_fraction", "error"}) {
    header.emplace_back(h);
  }
  std::string out;
  append_row(out, header);
  for (const SweepPoint& p : points) {
    std::vector<std::string> fields;
    for (const Override& o : p.overrides) fields.push_back(o.value);
    if (const ContactStatistics* s = first_statistics(p)) {
      for (double v : {s->max, s->min, s->mean, s->std, s->percent_variation}) {
        fields.push_back(num(v));
      }
      fields.emplace_back(s->loss_of_contact ? "1" : "0");
      fields.push_back(num(s->loss_fraction));
    } else {
      fields.insert(fields.end(), 7, std::string());
    }
    fields.push_back(p.error);
    append_row(out, fields);
  }
  return out;
}

// ---- JSON -----------------------------------------------------------------------------------

// The FE moving window a run used (docs/fe-model.md, "Moving window"), or null.
json moving_window_json(const CaseResult& result) {
  const FeLine* fe = result.line.fe();
  if (fe == nullptr || !fe->model.fe.uses_moving_window()) return json(nullptr);
  return json{{"ahead_m", fe->model.fe.moving_window_ahead},
              {"behind_m", fe->model.fe.moving_window_behind},
              {"absorbing_m", fe->model.fe.moving_window_absorbing},
              {"moves", result.run_statistics.window_moves}};
}

std::string summary_json(const Case& c, const CaseResult& result) {
  const CatenaryModel& model = result.model();
  const ModalBasis* modes = result.modes();
  json wires = json::array();
  for (const WireSpec& w : model.wires) wires.push_back(w.name);
  json pantographs = json::array();
  const SimulationResult& sim = result.simulation;
  for (std::size_t i = 0; i < sim.pantographs.size(); ++i) {
    const PantographHistory& h = sim.pantographs[i];
    json p{{"name", pantograph_label(h, i)},
           {"offset_m", i < c.pantographs.size() ? c.pantographs[i].offset : 0.0},
           {"uplift",
            {{"static_n", h.uplift.static_force},
             {"aerodynamic_n", h.uplift.aerodynamic_force},
             {"total_n", h.static_uplift},
             {"law", h.uplift.law},
             {"direction", h.uplift.direction}}}};
    if (i < result.statistics.size()) p["contact"] = contact_json(result.statistics[i]);
    if (!h.strip_names.empty()) {
      json strips = json::array();
      for (std::size_t s = 0; s < h.strip_names.size(); ++s) {
        json strip{{"name", h.strip_names[s]},
                   {"offset_m", strip_offset(c, i, s)},
                   {"static_force_n", h.strip_static_force[s]}};
        if (i < result.strip_statistics.size() && s < result.strip_statistics[i].size()) {
          strip["contact"] = contact_json(result.strip_statistics[i][s]);
        }
        strips.push_back(std::move(strip));
      }
      p["strips"] = std::move(strips);
    }
    if (!h.wire_names.empty()) {
      // Several contact wires: the share each took over the run (N s, the force's integral).
      json wires_json = json::array();
      for (std::size_t w = 0; w < h.wire_names.size(); ++w) {
        double impulse = 0.0;
        double peak = 0.0;
        for (std::size_t k = 0; k < h.wire_force[w].size(); ++k) {
          impulse += h.wire_force[w][k];
          peak = std::max(peak, h.wire_force[w][k]);
        }
        const double dt = h.time.size() > 1 ? h.time[1] - h.time[0] : 0.0;
        wires_json.push_back(
            {{"wire", h.wire_names[w]}, {"impulse_n_s", impulse * dt}, {"max_n", peak}});
      }
      p["contact_wires"] = std::move(wires_json);
    }
    if (i < result.lateral.size() && !result.lateral[i].empty()) {
      json lateral = json::array();
      for (const StripLateral& l : result.lateral[i]) {
        lateral.push_back({{"strip", l.name},
                           {"min_m", l.min},
                           {"max_m", l.max},
                           {"range_m", l.range()},
                           {"working_width_m", l.working_width},
                           {"within_working_width", l.within_width},
                           {"outside_s", l.outside_time},
                           {"bin_edges_m", l.edges},
                           {"wear_work_n_m", l.work},
                           {"contact_time_s", l.contact_time}});
      }
      p["lateral"] = std::move(lateral);
    }
    pantographs.push_back(std::move(p));
  }
  json out = provenance_json(c.source, c.overrides);
  out.update(
      json{{"catenary",
            {{"name", model.name},
             {"length_m", model.length},
             {"num_spans", model.num_spans()},
             {"wires", std::move(wires)},
             {"contact_wire", model.wires.empty()
                                  ? std::string()
                                  : model.wires[static_cast<std::size_t>(model.contact_wire)].name},
             {"wave_speed_m_s", model.contact_wave_speed()},
             {"sine_terms", modes != nullptr ? modes->sine_terms : 0},
             {"num_modes", modes != nullptr ? modes->num_modes() : 0},
             {"modal", modes != nullptr ? sine_terms_json(*modes) : json(nullptr)},
             {"fe_damping",
              result.line.fe() != nullptr
                  ? json{{"rayleigh_alpha_1_s", result.line.fe()->model.fe.rayleigh_mass},
                         {"rayleigh_beta_s", result.line.fe()->model.fe.rayleigh_stiffness}}
                  : json(nullptr)}}},
           {"run",
            {{"speed_kmh", speed_kmh(c.run.speed)},
             {"speed_m_s", c.run.speed},
             {"time_step_s", sim.time_step},
             {"duration_s", sim.duration},
             {"num_steps", sim.num_steps},
             {"fe_moving_window", moving_window_json(result)}}},
           {"pantographs", std::move(pantographs)},
           {"contact",
            result.statistics.empty() ? json(nullptr) : contact_json(result.statistics.front())},
           {"diagnostics", diagnostics_json(result.diagnostics)}});
  out["layout"] = layout_json(model);
  return out.dump(2) + "\n";
}

std::string modes_json(const Case& c, const ModalBasis& modes,
                       const std::vector<ModalBasis>& refinements, const Diagnostics& diagnostics) {
  json list = json::array();
  for (int i = 0; i < modes.num_modes(); ++i) {
    list.push_back({{"index", i + 1},
                    {"frequency_hz", modes.frequency_hz(i)},
                    {"modal_mass_kg", modes.modal_mass(i)},
                    {"damping_ratio", modes.damping_ratio(i)}});
  }
  json out = provenance_json(c.source, c.overrides);
  out.update(json{{"modes", std::move(list)},
                  {"sine_terms", modes.sine_terms},
                  {"num_candidates", modes.num_candidates},
                  {"num_physical", modes.num_physical},
                  {"spurious_threshold_hz", modes.spurious_threshold},
                  {"convergence_estimate", sine_terms_json(modes)},
                  {"diagnostics", diagnostics_json(diagnostics)}});
  if (!refinements.empty()) {
    json levels = json::array();
    auto add_level = [&levels](const ModalBasis& b) {
      json f = json::array();
      for (int i = 0; i < b.num_modes(); ++i) f.push_back(b.frequency_hz(i));
      levels.push_back({{"sine_terms", b.sine_terms}, {"frequency_hz", std::move(f)}});
    };
    add_level(modes);
    for (const ModalBasis& b : refinements) add_level(b);
    out["convergence"] = std::move(levels);
  }
  return out.dump(2) + "\n";
}

std::string spread_csv(const std::vector<Vary>& vary, const std::string& key,
                       const std::vector<SweepSpread>& spreads) {
  std::vector<std::string> header;
  for (const Vary& v : vary) {
    if (v.key != key) header.push_back(v.key);
  }
  for (const char* h : {"pantograph", "statistic", "n", "failed", "mean", "std", "min", "p05",
                        "median", "p95", "max"})
    header.emplace_back(h);
  std::string out;
  append_row(out, header);
  for (const SweepSpread& g : spreads) {
    for (const SpreadStatistic& st : g.statistics) {
      std::vector<std::string> fields;
      for (const Override& o : g.group) fields.push_back(csv_field(o.value));
      fields.push_back(std::to_string(g.pantograph));
      fields.push_back(st.name);
      fields.push_back(std::to_string(g.num_points));
      fields.push_back(std::to_string(g.num_failed));
      for (double v : {st.mean, st.std, st.min, st.p05, st.median, st.p95, st.max})
        fields.push_back(num(v));
      append_row(out, fields);
    }
  }
  return out;
}

std::string fe_modes_json(const FeModes& modes) {
  json list = json::array();
  for (int i = 0; i < modes.num_modes(); ++i)
    list.push_back({{"index", i + 1}, {"frequency_hz", modes.frequency_hz(i)}});
  json out{{"method", "fe"}};
  if (std::isfinite(modes.max_hz)) {
    // Every mode up to max_hz, counted; "modes" lists the lowest of them (all unless capped).
    out["max_hz"] = modes.max_hz;
    out["modes_below_max_hz"] = modes.modes_below;
  }
  out["modes"] = std::move(list);
  return out.dump(2) + "\n";
}

std::string sweep_json(const CaseSource& source, const std::vector<Vary>& vary,
                       const std::vector<SweepPoint>& points) {
  json vary_json = json::array();
  for (const Vary& v : vary) {
    json values = json::array();
    for (const std::string& text : v.values) values.push_back(value_json(text));
    json entry{{"key", v.key}, {"values", std::move(values)}};
    if (v.zip) entry["zip"] = true;  // stepped together with the other zipped keys
    vary_json.push_back(std::move(entry));
  }
  json rows = json::array();
  for (const SweepPoint& p : points) {
    json row = json::object();
    for (const Override& o : p.overrides) row[o.key] = value_json(o.value);
    const ContactStatistics* s = first_statistics(p);
    auto stat = [s](double ContactStatistics::*field) {
      return s != nullptr ? json(s->*field) : json(nullptr);
    };
    row["max_n"] = stat(&ContactStatistics::max);
    row["min_n"] = stat(&ContactStatistics::min);
    row["mean_n"] = stat(&ContactStatistics::mean);
    row["std_n"] = stat(&ContactStatistics::std);
    row["percent_variation"] = stat(&ContactStatistics::percent_variation);
    row["loss_of_contact"] = s != nullptr ? json(s->loss_of_contact) : json(nullptr);
    row["loss_fraction"] = stat(&ContactStatistics::loss_fraction);
    row["error"] = p.error.empty() ? json(nullptr) : json(p.error);
    rows.push_back(std::move(row));
  }
  json out = provenance_json(
      source.file.empty() ? std::string("<built-in default>") : source.file.string(),
      source.overrides);
  out["vary"] = std::move(vary_json);
  out["points"] = std::move(rows);
  return out.dump(2) + "\n";
}

std::string assessment_json(const Case& c, const Assessment& a) {
  json pantographs = json::array();
  for (const PantographAssessment& p : a.pantographs) {
    pantographs.push_back({{"name", p.name},
                           {"statistics", standard_statistics_json(p.statistics)},
                           {"verdict", verdict_json(p.verdict)}});
  }
  const StatisticsWindow& w = a.window;
  json doc = provenance_json(c.source, c.overrides);
  doc.update(json{{"speed_kmh", 3.6 * a.speed},
                  {"speed_m_s", a.speed},
                  {"window",
                   {{"source", a.window_from_case ? "case" : "central_spans"},
                    {"num_edge_spans", a.window_from_case ? json(nullptr) : json(a.num_edge_spans)},
                    {"x_min_m", w.x_min},
                    {"x_max_m", w.x_max},
                    {"t_min_s", w.t_min},
                    {"t_max_s", w.t_max}}},
                  {"filter",
                   {{"type", "butterworth"},
                    {"order", a.filter.order},
                    {"cutoff_hz", a.filter.cutoff_hz},
                    {"zero_phase", true}}},
                  {"pantographs", pantographs},
                  {"pass", a.pass},
                  {"diagnostics", diagnostics_json(a.diagnostics)}});
  return doc.dump(2) + "\n";
}

std::string statics_csv(const CaseResult& result) {
  const FeLine* fe = result.line.fe();
  if (fe == nullptr) return {};
  const CatenaryModel& model = result.model();
  std::string out = "wire,x_m,height_m\n";
  const std::vector<double> x = report_detail::static_sample_positions(model.length);
  for (std::size_t w = 0; w < model.wires.size(); ++w) {
    const std::string wire = csv_field(model.wires[w].name);
    for (const double xk : x) {
      const double y = report_detail::static_wire_height(*fe, static_cast<int>(w), xk);
      if (!std::isnan(y)) fmt::format_to(std::back_inserter(out), "{},{},{}\n", wire, xk, y);
    }
  }
  return out;
}

OutputFormats parse_output_formats(std::string_view text) {
  OutputFormats f{false, false, false};
  bool any = false;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string_view name = text.substr(begin, end - begin);
    if (name == "csv") {
      f.csv = true;
    } else if (name == "mat") {
      f.mat = true;
    } else if (name == "hdf5") {
      f.hdf5 = true;
    } else {
      throw InputError("--format", std::string(text),
                       "a comma-separated list of csv, mat, hdf5 (e.g. csv,mat)");
    }
    any = true;
    begin = end + 1;
  }
  if (!any) throw InputError("--format", std::string(text), "at least one of csv, mat, hdf5");
  return f;
}

namespace {

/// The run's files up to, not including, summary.json; `assessment` may be null.
std::vector<OutputFile> run_files(const Case& c, const CaseResult& result,
                                  const Assessment* assessment, const OutputFormats& formats) {
  std::vector<OutputFile> files;
  if (formats.csv) {
    files.push_back({"history.csv", history_csv(result.simulation)});
    files.push_back({"snapshots.csv", snapshots_csv(result.simulation)});
    if (const ModalBasis* modes = result.modes()) {
      files.push_back({"modes.csv", modes_csv(*modes)});
      files.push_back({"modes-shapes.csv", mode_shapes_csv(result.model(), *modes)});
    }
    if (result.line.is_fe()) files.push_back({"statics.csv", statics_csv(result)});
  }
  for (const auto& [wanted, format] :
       {std::pair{formats.mat, DataFormat::mat}, std::pair{formats.hdf5, DataFormat::hdf5}}) {
    if (!wanted) continue;
    files.push_back({run_data_file_name(format), assessment != nullptr
                                                     ? run_data_file(c, result, *assessment, format)
                                                     : run_data_file(c, result, format)});
  }
  files.push_back({"case.toml", c.resolved_toml});
  return files;
}

}  // namespace

std::vector<OutputFile> run_output_files(const Case& c, const CaseResult& result,
                                         const OutputFormats& formats) {
  std::vector<OutputFile> files = run_files(c, result, nullptr, formats);
  files.push_back({"summary.json", summary_json(c, result)});  // last: marks a complete result
  return files;
}

std::vector<OutputFile> assess_output_files(const Case& c, const CaseResult& result,
                                            const Assessment& assessment,
                                            const OutputFormats& formats) {
  std::vector<OutputFile> files = run_files(c, result, &assessment, formats);
  files.push_back({"assessment.json", assessment_json(c, assessment)});
  files.push_back({"summary.json", summary_json(c, result)});  // last: marks a complete result
  return files;
}

// ---- statics -------------------------------------------------------------------------------

namespace {

std::string droppers_csv(const LineStatics& s) {
  std::string out;
  append_row(out, {"x_m", "upper_wire", "lower_wire", "length_m", "unstretched_length_m", "force_n",
                   "stiffness_n_m", "mass_kg", "taut"});
  for (const StaticsDropper& d : s.droppers) {
    append_row(out, {num(d.position), csv_field(d.upper_wire), csv_field(d.lower_wire),
                     num(d.length), num(d.unstretched_length), num(d.force), num(d.stiffness),
                     num(d.mass), d.taut ? "1" : "0"});
  }
  return out;
}

std::string registrations_csv(const LineStatics& s) {
  std::string out;
  append_row(out, {"x_m", "wire", "model", "held", "reaction_n", "angle_deg", "pull_off_n",
                   "stiffness_n_m", "mass_kg", "height_m"});
  for (const StaticsRegistration& r : s.registrations) {
    append_row(out, {num(r.position), csv_field(r.wire), r.model, r.held ? "1" : "0",
                     num(r.reaction), num(r.angle * 180.0 / 3.14159265358979323846),
                     num(r.pull_off), num(r.stiffness), num(r.mass), num(r.height)});
  }
  return out;
}

std::string supports_csv(const LineStatics& s) {
  std::string out;
  append_row(out, {"x_m", "wire", "stiffness_n_m", "reaction_n"});
  for (const StaticsSupport& p : s.supports) {
    append_row(out, {num(p.position), csv_field(p.wire), num(p.stiffness), num(p.reaction)});
  }
  return out;
}

std::string sag_csv(const LineStatics& s) {
  std::string out;
  append_row(out, {"wire", "span", "sag_m", "cable_sag_m", "ratio", "load_n_m"});
  for (const StaticsSag& g : s.sags) {
    append_row(out, {csv_field(g.wire), std::to_string(g.span), num(g.sag), num(g.cable_sag),
                     num(g.sag / g.cable_sag), num(g.load)});
  }
  return out;
}

std::string heights_csv(const LineStatics& s) {
  std::string out;
  append_row(out, {"wire", "x_m", "design_height_m", "static_height_m"});
  for (size_t k = 0; k < s.node_x.size(); ++k) {
    fmt::format_to(std::back_inserter(out), "{},{},{},{}\n",
                   csv_field(s.wires[static_cast<size_t>(s.node_wire[k])]), s.node_x[k],
                   s.node_design[k], s.node_static[k]);
  }
  return out;
}

}  // namespace

std::string statics_json(const LineStatics& s) {
  json droppers = json::array();
  for (const StaticsDropper& d : s.droppers) {
    droppers.push_back({{"x_m", d.position},
                        {"upper_wire", d.upper_wire},
                        {"lower_wire", d.lower_wire},
                        {"length_m", d.length},
                        {"unstretched_length_m", d.unstretched_length},
                        {"force_n", d.force},
                        {"stiffness_n_m", d.stiffness},
                        {"mass_kg", d.mass},
                        {"taut", d.taut}});
  }
  json registrations = json::array();
  for (const StaticsRegistration& r : s.registrations) {
    registrations.push_back({{"x_m", r.position},
                             {"wire", r.wire},
                             {"model", r.model},
                             {"held", r.held},
                             {"reaction_n", r.reaction},
                             {"angle_deg", r.angle * 180.0 / 3.14159265358979323846},
                             {"pull_off_n", r.pull_off},
                             {"stiffness_n_m", r.stiffness},
                             {"mass_kg", r.mass},
                             {"height_m", r.height}});
  }
  json supports = json::array();
  for (const StaticsSupport& p : s.supports) {
    supports.push_back({{"x_m", p.position},
                        {"wire", p.wire},
                        {"stiffness_n_m", p.stiffness},
                        {"reaction_n", p.reaction}});
  }
  json sags = json::array();
  for (const StaticsSag& g : s.sags) {
    sags.push_back({{"wire", g.wire},
                    {"span", g.span},
                    {"sag_m", g.sag},
                    {"cable_sag_m", g.cable_sag},
                    {"ratio", g.sag / g.cable_sag},
                    {"load_n_m", g.load}});
  }
  json out{{"case", s.source},
           {"catenary", s.catenary},
           {"wires", s.wires},
           {"contact_wires", s.contact_wires},
           {"profile_error_m", s.profile_error},
           {"num_slack", s.num_slack},
           {"iterations", s.iterations},
           {"droppers", std::move(droppers)},
           {"registrations", std::move(registrations)},
           {"supports", std::move(supports)},
           {"sag", std::move(sags)}};
  return out.dump(2) + "\n";
}

std::vector<OutputFile> statics_output_files(const LineStatics& s) {
  std::vector<OutputFile> files;
  files.push_back({"droppers.csv", droppers_csv(s)});
  if (!s.registrations.empty()) files.push_back({"registrations.csv", registrations_csv(s)});
  files.push_back({"supports.csv", supports_csv(s)});
  files.push_back({"sag.csv", sag_csv(s)});
  files.push_back({"heights.csv", heights_csv(s)});
  files.push_back({"statics.json", statics_json(s)});  // last: marks a complete result
  return files;
}

std::vector<OutputFile> sweep_output_files(const CaseSource& source, const std::vector<Vary>& vary,
                                           const std::vector<SweepPoint>& points,
                                           const OutputFormats& formats) {
  std::vector<OutputFile> files;
  if (formats.csv) files.push_back({"sweep.csv", sweep_csv(vary, points)});
  for (const auto& [wanted, format] :
       {std::pair{formats.mat, DataFormat::mat}, std::pair{formats.hdf5, DataFormat::hdf5}}) {
    if (wanted) {
      files.push_back(
          {sweep_data_file_name(format), sweep_data_file(source, vary, points, format)});
    }
  }
  files.push_back({"sweep.json", sweep_json(source, vary, points)});
  return files;
}

}  // namespace pantosim
