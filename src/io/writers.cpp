#include "pantosim/io/writers.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <Eigen/Core>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace pantosim {

namespace {

using json = nlohmann::ordered_json;

// ---- atomic files ---------------------------------------------------------------------------

[[noreturn]] void throw_write_error(const std::filesystem::path& path, const char* what, int err) {
  throw std::runtime_error(
      fmt::format("cannot write {}: {}: {}", path.string(), what, std::strerror(err)));
}

/// Closes a file descriptor and removes the temporary file unless released.
struct TempFile {
  std::filesystem::path path;
  int fd = -1;
  bool keep = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!keep && !path.empty()) ::unlink(path.c_str());
  }
};

/// fsync a directory so that a rename in it survives a crash (best effort: some file systems
/// refuse to open directories for reading, which does not make the rename less atomic).
void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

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

/// Statistics shown for a sweep point: those of the first pantograph.
const ContactStatistics* first_statistics(const SweepPoint& p) {
  return p.error.empty() && !p.statistics.empty() ? &p.statistics.front() : nullptr;
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.parent_path();
  // A unique name in the same directory (rename is atomic only within one file system).
  static std::atomic<unsigned long> counter{0};
  TempFile tmp;
  for (int attempt = 0; tmp.fd < 0; ++attempt) {
    tmp.path = dir / fmt::format(".{}.{}.{}.tmp", path.filename().string(), ::getpid(),
                                 counter.fetch_add(1));
    // 0666 and the process umask: the same permissions as an ordinary new file.
    tmp.fd = ::open(tmp.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (tmp.fd < 0 && (errno != EEXIST || attempt > 100)) {
      const int err = errno;
      tmp.path.clear();  // nothing to remove
      throw_write_error(path, "cannot create a temporary file", err);
    }
  }
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(tmp.fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_write_error(path, "write failed", errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(tmp.fd) != 0) throw_write_error(path, "fsync failed", errno);
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) throw_write_error(path, "close failed", errno);
  if (::rename(tmp.path.c_str(), path.c_str()) != 0) throw_write_error(path, "rename failed", errno);
  tmp.keep = true;
  sync_directory(dir);
}

void write_output_files(const std::filesystem::path& dir, const std::vector<OutputFile>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error(fmt::format("cannot create the output directory {}: {}", dir.string(),
                                         ec ? ec.message() : "not a directory"));
  }
  if (files.empty()) return;
  // The marker goes first, so that a kill part-way never leaves an old marker beside new files.
  const std::filesystem::path marker = dir / files.back().name;
  if (::unlink(marker.c_str()) != 0 && errno != ENOENT) {
    throw_write_error(marker, "cannot remove the old completion marker", errno);
  }
  sync_directory(dir);
  for (const OutputFile& f : files) write_file_atomic(dir / f.name, f.content);
}

void remove_temporary_files(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 5 && name.front() == '.' && name.ends_with(".tmp")) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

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
  json overrides = json::array();
  for (const Override& o : point.overrides) overrides.push_back(o.key + "=" + o.value);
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
    for (int i = 0; i < h.num_samples(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{}", label, h.time[k], h.position[k],
                     h.contact_force[k], h.wire_height[k]);
      for (int row : body_row) {
        out += ',';
        if (row >= 0) out += num(h.body_displacement[static_cast<std::size_t>(row)][k]);
      }
      fmt::format_to(std::back_inserter(out), ",{}\n", h.in_contact[k] ? 1 : 0);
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
  if (modes.num_modes() == 0 || modes.sine_terms <= 0) return out;  // e.g. the FE method
  const int num_terms = modes.sine_terms;
  const int num_intervals = 16 * num_terms;
  const int num_points = num_intervals + 1;
  // Sine terms at every sample point once; each wire's shapes are then one product.
  Eigen::MatrixXd sines(num_points, num_terms);
  std::vector<double> row(static_cast<std::size_t>(num_terms));
  Eigen::VectorXd x(num_points);
  for (int k = 0; k < num_points; ++k) {
    x(k) = modes.length * k / num_intervals;
    sine_terms_at(x(k), modes.length, num_terms, row.data());
    for (int m = 0; m < num_terms; ++m) sines(k, m) = row[static_cast<std::size_t>(m)];
  }
  std::vector<Eigen::MatrixXd> shapes;  // [wire] num_points x num_modes
  for (int w = 0; w < modes.num_wires; ++w) shapes.push_back(sines * modes.wire_coefficients(w));
  for (int i = 0; i < modes.num_modes(); ++i) {
    for (int w = 0; w < modes.num_wires; ++w) {
      const std::string wire = csv_field(w < model.num_wires() ? model.wires[static_cast<std::size_t>(w)].name
                                                               : fmt::format("{}", w));
      for (int k = 0; k < num_points; ++k) {
        fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", i + 1, wire, x(k),
                       shapes[static_cast<std::size_t>(w)](k, i));
      }
    }
  }
  return out;
}

std::string sweep_csv(const std::vector<Vary>& vary, const std::vector<SweepPoint>& points) {
  std::vector<std::string> header;
  for (const Vary& v : vary) header.push_back(v.key);
  for (const char* h :
       {"max_n", "min_n", "mean_n", "std_n", "percent_variation", "loss_of_contact", "error"}) {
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
    } else {
      fields.insert(fields.end(), 6, std::string());
    }
    fields.push_back(p.error);
    append_row(out, fields);
  }
  return out;
}

// ---- JSON -----------------------------------------------------------------------------------

std::string summary_json(const Case& c, const CaseResult& result) {
  const CatenaryModel& model = result.model;
  json wires = json::array();
  for (const WireSpec& w : model.wires) wires.push_back(w.name);
  json pantographs = json::array();
  const SimulationResult& sim = result.simulation;
  for (std::size_t i = 0; i < sim.pantographs.size(); ++i) {
    json p{{"name", pantograph_label(sim.pantographs[i], i)},
           {"offset_m", i < c.pantographs.size() ? c.pantographs[i].offset : 0.0}};
    if (i < result.statistics.size()) p["contact"] = contact_json(result.statistics[i]);
    pantographs.push_back(std::move(p));
  }
  json out{
      {"case", c.source},
      {"catenary",
       {{"name", model.name},
        {"length_m", model.length},
        {"num_spans", model.num_spans()},
        {"wires", std::move(wires)},
        {"contact_wire", model.wires.empty()
                             ? std::string()
                             : model.wires[static_cast<std::size_t>(model.contact_wire)].name},
        {"wave_speed_m_s", model.contact_wave_speed()},
        {"sine_terms", result.modes.sine_terms},
        {"num_modes", result.modes.num_modes()}}},
      {"run",
       {{"speed_kmh", speed_kmh(c.run.speed)},
        {"speed_m_s", c.run.speed},
        {"time_step_s", sim.time_step},
        {"duration_s", sim.duration},
        {"num_steps", sim.num_steps}}},
      {"pantographs", std::move(pantographs)},
      {"contact", result.statistics.empty() ? json(nullptr)
                                            : contact_json(result.statistics.front())}};
  return out.dump(2) + "\n";
}

std::string modes_json(const ModalBasis& modes, const std::vector<ModalBasis>& refinements) {
  json list = json::array();
  for (int i = 0; i < modes.num_modes(); ++i) {
    list.push_back({{"index", i + 1},
                    {"frequency_hz", modes.frequency_hz(i)},
                    {"modal_mass_kg", modes.modal_mass(i)},
                    {"damping_ratio", modes.damping_ratio(i)}});
  }
  json out{{"modes", std::move(list)},
           {"sine_terms", modes.sine_terms},
           {"num_candidates", modes.num_candidates},
           {"num_physical", modes.num_physical},
           {"spurious_threshold_hz", modes.spurious_threshold}};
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

std::string sweep_json(const CaseSource& source, const std::vector<Vary>& vary,
                       const std::vector<SweepPoint>& points) {
  json overrides = json::array();
  for (const Override& o : source.overrides) overrides.push_back(o.key + "=" + o.value);
  json vary_json = json::array();
  for (const Vary& v : vary) {
    json values = json::array();
    for (const std::string& text : v.values) values.push_back(value_json(text));
    vary_json.push_back({{"key", v.key}, {"values", std::move(values)}});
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
    row["error"] = p.error.empty() ? json(nullptr) : json(p.error);
    rows.push_back(std::move(row));
  }
  json out{{"case", source.file.empty() ? std::string("<built-in default>") : source.file.string()},
           {"overrides", std::move(overrides)},
           {"vary", std::move(vary_json)},
           {"points", std::move(rows)}};
  return out.dump(2) + "\n";
}

std::vector<OutputFile> run_output_files(const Case& c, const CaseResult& result) {
  std::vector<OutputFile> files;
  files.push_back({"history.csv", history_csv(result.simulation)});
  files.push_back({"snapshots.csv", snapshots_csv(result.simulation)});
  files.push_back({"modes.csv", modes_csv(result.modes)});
  files.push_back({"modes-shapes.csv", mode_shapes_csv(result.model, result.modes)});
  files.push_back({"case.toml", c.resolved_toml});
  files.push_back({"summary.json", summary_json(c, result)});  // last: marks a complete result
  return files;
}

std::vector<OutputFile> sweep_output_files(const CaseSource& source, const std::vector<Vary>& vary,
                                           const std::vector<SweepPoint>& points) {
  return {{"sweep.csv", sweep_csv(vary, points)}, {"sweep.json", sweep_json(source, vary, points)}};
}

}  // namespace pantosim
