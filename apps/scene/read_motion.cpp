#include "reader.hpp"
#include <charconv>
#include <fstream>
#include <sstream>

namespace scene {

namespace {

/// The fields of a line of a table file: comma-separated when it has a comma, else
/// whitespace-separated; a trailing carriage return dropped.
std::vector<std::string> fields(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> out;
  if (line.find(',') != std::string::npos) {
    std::stringstream in(line);
    std::string f;
    while (std::getline(in, f, ',')) {
      const auto b = f.find_first_not_of(" \t"), e = f.find_last_not_of(" \t");
      out.push_back(b == std::string::npos ? "" : f.substr(b, e - b + 1));
    }
  } else {
    std::stringstream in(line);
    std::string f;
    while (in >> f)
      out.push_back(f);
  }
  return out;
}

bool number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  return ec == std::errc() && p == end && std::isfinite(v);
}

/// A column of a table file: a 1-based number, or a name of the header (the last line before
/// the first row of numbers).
std::size_t column(const Reader& r, const YAML::Node& n, const std::string& key,
                   const std::vector<std::string>& header, const std::string& file) {
  if (n.IsScalar() && n.Scalar().find_first_not_of("0123456789") == std::string::npos) {
    const int c = r.integer(n, key);
    if (c < 1) r.fail(n, key, "columns count from 1");
    return static_cast<std::size_t>(c - 1);
  }
  if (!n.IsScalar()) r.fail(n, key, "expected a column's number (from 1) or its name");
  const auto it = std::find(header.begin(), header.end(), n.Scalar());
  if (it == header.end()) {
    std::string names;
    for (const auto& h : header)
      names += fmt::format("{}'{}'", names.empty() ? "" : ", ", h);
    r.fail(n, key,
           fmt::format("{} has no column '{}' (its header: {}); give the name as it is there "
                       "or the column's number",
                       file, n.Scalar(), names.empty() ? "none" : names));
  }
  return static_cast<std::size_t>(it - header.begin());
}

/// One signal: exactly one of `sine: {amplitude, period, phase, ramp}`, `table: [[t, s], ...]`
/// or `file: {...}` (read_file).
isph::MotionSignal read_signal(const Reader& r, const YAML::Node& n, const std::string& key,
                               const std::filesystem::path& base) {
  r.keys(n, key, {"sine", "table", "file"});
  if (n.size() != 1) r.fail(n, key, "give one of 'sine', 'table' or 'file'");
  try {
    if (const auto s = n["sine"]) {
      const auto k = key + ".sine";
      r.keys(s, k, {"amplitude", "period", "phase", "ramp"});
      if (!s["amplitude"] || !s["period"]) r.fail(s, k, "a sine needs 'amplitude' and 'period'");
      double phase = 0.0, ramp = 0.0;
      r.number(s, k, "phase", phase);
      r.number(s, k, "ramp", ramp);
      if (ramp < 0) r.fail(s["ramp"], k + ".ramp", "must be >= 0 (s; 0: no ramp)");
      const double period = r.number(s["period"], k + ".period");
      if (!(period > 0)) r.fail(s["period"], k + ".period", "must be > 0 (s)");
      return isph::MotionSignal::sine(r.number(s["amplitude"], k + ".amplitude"), period, phase,
                                      ramp);
    }
    if (const auto t = n["table"]) {
      const auto k = key + ".table";
      if (!t.IsSequence()) r.fail(t, k, "expected a list of [time, value] rows");
      std::vector<double> times, values;
      for (std::size_t i = 0; i < t.size(); ++i) {
        const auto row = r.vec(t[i], fmt::format("{}.{}", k, i), 2);
        times.push_back(row[0]), values.push_back(row[1]);
      }
      try {
        return isph::MotionSignal::table(times, values);
      } catch (const std::invalid_argument& e) {
        r.fail(t, k, e.what());
      }
    }
  } catch (const std::invalid_argument& e) {
    r.fail(n, key, e.what());
  }
  return read_motion_file(r, n["file"], key + ".file", base);
}

} // namespace

isph::MotionSignal read_motion_file(const Reader& r, const YAML::Node& n, const std::string& key,
                                    const std::filesystem::path& base) {
  r.keys(n, key, {"path", "time", "value", "start", "scale"});
  if (!n["path"] || !n["value"])
    r.fail(n, key, "a file signal needs 'path' and 'value' (its column)");
  const std::filesystem::path path = base / n["path"].as<std::string>();
  std::ifstream in(path);
  if (!in) r.fail(n["path"], key + ".path", fmt::format("cannot read {}", path.string()));
  double start = 0.0, scale = 1.0;
  r.number(n, key, "start", start);
  r.number(n, key, "scale", scale);
  std::vector<std::string> header, row;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
  std::string line;
  for (int k = 1; std::getline(in, line); ++k) {
    row = fields(line);
    if (row.empty()) continue;
    double v;
    const bool numbers =
        std::all_of(row.begin(), row.end(), [&](const std::string& f) { return number(f, v); });
    if (!numbers && rows.empty()) {
      header = row;
      continue;
    }
    if (!numbers)
      r.fail(n["path"], key + ".path",
             fmt::format("{}:{}: not a row of numbers after the first one", path.string(), k));
    rows.push_back(row), lines.push_back(k);
  }
  const std::size_t tc = n["time"] ? column(r, n["time"], key + ".time", header, path.string()) : 0;
  const std::size_t vc = column(r, n["value"], key + ".value", header, path.string());
  std::vector<double> times, values;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (std::max(tc, vc) >= rows[k].size())
      r.fail(n["path"], key + ".path",
             fmt::format("{}:{}: {} columns, column {} asked for", path.string(), lines[k],
                         rows[k].size(), std::max(tc, vc) + 1));
    double t, v;
    number(rows[k][tc], t), number(rows[k][vc], v);
    times.push_back(t - start), values.push_back(scale * v);
  }
  try {
    return isph::MotionSignal::table(times, values);
  } catch (const std::invalid_argument& e) {
    r.fail(n["path"], key + ".path", fmt::format("{}: {}", path.string(), e.what()));
  }
}

isph::PrescribedMotion read_prescribed(const Reader& r, const YAML::Node& n,
                                       const std::string& path, int body,
                                       const std::filesystem::path& base,
                                       const isph::SimulationConfig& c,
                                       std::vector<std::string>& warnings) {
  const std::vector<std::string> axes =
      c.dim == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
  std::vector<std::string> allowed = axes;
  for (const char* k : {"angle", "about"})
    allowed.push_back(k);
  if (c.dim == 3) allowed.push_back("axis");
  r.keys(n, path, allowed);
  isph::PrescribedMotion m;
  m.body = body;
  bool any = false;
  double ends = std::numeric_limits<double>::infinity();
  const auto signal = [&](const std::string& k, isph::MotionSignal& out) {
    if (!n[k]) return;
    out = read_signal(r, n[k], path + "." + k, base);
    any = true;
    ends = std::min(ends, out.end());
  };
  for (int a = 0; a < c.dim; ++a)
    signal(axes[a], m.position[a]);
  signal("angle", m.angle);
  if (!any)
    r.fail(n, path, fmt::format("no motion given: give one of {}", fmt::join(allowed, ", ")));
  if (n["axis"]) {
    m.axis = r.vec(n["axis"], path + ".axis", 3);
    if (std::hypot(m.axis[0], m.axis[1], m.axis[2]) == 0.0)
      r.fail(n["axis"], path + ".axis", "the rotation's axis must not be zero");
  }
  if (n["about"]) m.pivot = r.vec(n["about"], path + ".about", c.dim);
  if (m.angle.moves() && !n["about"])
    r.fail(n, path + ".about", "a rotation needs 'about', the point it turns about at t = 0");
  if (ends < c.time.end)
    warnings.push_back(fmt::format("{}: a table ends at t = {:g} s, before time.end = {:g} s; the "
                                   "body stops there",
                                   path, ends, c.time.end));
  return m;
}

} // namespace scene
