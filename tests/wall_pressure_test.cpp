// Wall pressures of dam breaks read by the probes (`probes:`, libisph/include/isph/io/probes.hpp):
// the 3D dam break of Lobovsky et al. (2014), J. Fluids Struct. 48:407-434, H = 300 mm, sensors 1,
// 3 and 4 on the downstream wall (tests/reference/dambreak3d_lobovsky_2014_H300_p*.csv, as
// digitised by the PySPH developers; their headers name the source). Impact peaks of dam breaks
// scatter strongly between repeated experiments; the plateau after the impact (4 <= t* <= 5.5)
// and the impact's arrival much less: those are asserted, the peaks reported. The curves go to
// validation-results/ for the report.
#include "scene.hpp"
#include "scene_support.hpp"
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

constexpr double g = 9.81, rho = 1000.0;

/// t* and p* of each probe column of a run of `scene` with its probes read every probe interval.
struct Curves {
  std::vector<std::string> names;
  std::vector<double> t;              ///< t sqrt(g / H)
  std::vector<std::vector<double>> p; ///< per column, p / (rho g H)
};

template <int D>
Curves run_probes(const std::string& scene_file, const std::vector<std::string>& sets, double H) {
  const auto r = testing_support::record_probes<D>(scene_file, sets);
  Curves c;
  c.names = r.names;
  for (const double t : r.t)
    c.t.push_back(t * std::sqrt(g / H));
  for (const auto& column : r.values) {
    c.p.emplace_back();
    for (const double p : column)
      c.p.back().push_back(p / (rho * g * H));
  }
  return c;
}

/// The mean of each window of `width` samples centred on a sample (the ends over what exists).
std::vector<double> running_mean(const std::vector<double>& y, int width) {
  std::vector<double> out(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    const std::size_t a = i >= std::size_t(width / 2) ? i - width / 2 : 0;
    const std::size_t b = std::min(y.size(), i + width / 2 + 1);
    double s = 0.0;
    for (std::size_t k = a; k < b; ++k)
      s += y[k];
    out[i] = s / static_cast<double>(b - a);
  }
  return out;
}

/// What a pressure curve shows: the impact's arrival (p* first above 0.1), the first peak
/// within 1 of it in t*, and the mean over the plateau 4 <= t* <= 5.5.
struct Reading {
  double arrival = NAN, peak = NAN, peak_time = NAN, plateau = NAN;
};

Reading read_curve(const std::vector<double>& t, const std::vector<double>& p) {
  Reading r;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isnan(r.arrival) && p[i] > 0.1) r.arrival = t[i];
    if (!std::isnan(r.arrival) && t[i] <= r.arrival + 1.0 && !(p[i] <= r.peak))
      r.peak = p[i], r.peak_time = t[i];
    if (t[i] >= 4.0 && t[i] <= 5.5) sum += p[i], ++n;
  }
  r.plateau = n > 0 ? sum / n : NAN;
  return r;
}

TEST(WallPressureValidation, LobovskyDamBreak3D) {
  const double H = 0.3;
  const Curves c = run_probes<3>("dam_break_lobovsky_3d.yaml", {"dx=0.015"}, H);
  std::vector<testing_support::Check> checks;
  for (const char* sensor : {"p1", "p3", "p4"}) {
    const auto at = std::find(c.names.begin(), c.names.end(), sensor);
    ASSERT_NE(at, c.names.end());
    const std::vector<double>& raw = c.p[at - c.names.begin()];
    // Five samples of the probe interval (0.5 ms): 2.5 ms, of the order of a transducer's
    // response, against single steps' spikes.
    const std::vector<double> smooth = running_mean(raw, 5);
    std::vector<double> te, pe;
    for (const auto& row : testing_support::read_reference(
             fmt::format("dambreak3d_lobovsky_2014_H300_{}_pysph.csv", sensor))) {
      te.push_back(row[0]);
      pe.push_back(row[1]);
    }
    const Reading sim = read_curve(c.t, smooth), exp = read_curve(te, pe);
    fmt::print("Lobovsky {}: arrival t* {:.3f} (experiment {:.3f}); first peak {:.2f} at t* "
               "{:.3f} (experiment {:.2f} at {:.3f}; raw maximum {:.1f}); plateau {:.3f} "
               "(experiment {:.3f}, {:+.1f} %)\n",
               sensor, sim.arrival, exp.arrival, sim.peak, sim.peak_time, exp.peak, exp.peak_time,
               *std::max_element(raw.begin(), raw.end()), sim.plateau, exp.plateau,
               100 * (sim.plateau / exp.plateau - 1));
    auto csv = testing_support::result_csv(
        fmt::format("lobovsky_{}.csv", sensor),
        fmt::format("Lobovsky et al. 2014 H = 300 mm, sensor {}, 3D ISPH at dx = H/20", sensor));
    csv << "t_star,p_star,p_star_smoothed\n";
    for (std::size_t i = 0; i < c.t.size(); ++i)
      csv << c.t[i] << "," << raw[i] << "," << smooth[i] << "\n";
    auto ref = testing_support::result_csv(
        fmt::format("lobovsky_{}_experiment.csv", sensor),
        fmt::format("Lobovsky et al. 2014, J. Fluids Struct. 48:407-434, sensor {} (digitised by "
                    "the PySPH developers)",
                    sensor));
    ref << "t_star,p_star\n";
    for (std::size_t i = 0; i < te.size(); ++i)
      ref << te[i] << "," << pe[i] << "\n";
    checks.push_back({fmt::format("{} plateau p/(rho g H)", sensor), exp.plateau, sim.plateau});
    checks.push_back({fmt::format("{} arrival t sqrt(g/H)", sensor), exp.arrival, sim.arrival});
    EXPECT_NEAR(sim.plateau, exp.plateau, 0.10 * exp.plateau) << sensor;
    EXPECT_NEAR(sim.arrival, exp.arrival, 0.10) << sensor;
  }
  testing_support::write_checks(
      "lobovsky_3d", "3D dam break, Lobovsky et al. 2014 (H = 300 mm), dx = H/20", checks);
}

} // namespace
