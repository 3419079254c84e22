/// \file main.cpp
/// The `isph` command line: verbs wired to the libraries.
#include "compare.hpp"
#include "isph/version.hpp"
#include "keys.hpp"
#include "mesh_check_cmd.hpp"
#include "number_checks.hpp"
#include "over_ranks.hpp"
#include "render_run.hpp"
#include "report.hpp"
#include "run.hpp"
#include "seed.hpp"
#include <CLI/CLI.hpp>
#include <fmt/format.h>

int main(int argc, char** argv) {
  CLI::App cli{"isph: incompressible SPH for water-soil-structure interaction"};
  cli.set_version_flag("--version", fmt::format("isph {} ({})", isph::version(), isph::revision()));
  cli.require_subcommand(1);

  app::RunOptions run;
  auto* r = cli.add_subcommand(
      "run", "Run a scene and write particles.h5, particles.xmf, diagnostics.csv");
  auto* scene_opt =
      r->add_option("scene", run.scene, "Scene file (YAML)")->check(CLI::ExistingFile);
  auto* out_opt = r->add_option("--out", run.out, "Output directory (default runs/<scene name>)");
  r->add_option("--restart", run.restart,
                "Continue the run in this directory from its checkpoint.isph (bit for bit on one "
                "rank, on any --threads; over MPI ranks on any rank count, partitioned anew); "
                "--end-time takes a finished run further")
      ->check(CLI::ExistingDirectory)
      ->excludes(scene_opt)
      ->excludes(out_opt);
  r->callback([&] {
    if (run.scene.empty() && run.restart.empty())
      throw CLI::RequiredError("a scene file (or --restart DIR)");
  });
  r->add_option("--end-time", run.end_time, "Simulated end time [s], overrides time.end")
      ->check(app::number_above_zero("s"));
  r->add_option("--set", run.overrides, "Override a scene value: key.path=value (repeatable)");
  r->add_option("--threads", run.threads, "OpenMP threads (default: all cores)")
      ->check(app::whole_number_at_least(1));
  r->add_flag("--quiet", run.quiet, "No progress output");
  int run_ranks = 1;
  r->add_option("--ranks", run_ranks,
                "Run over this many MPI ranks, started with mpiexec, one thread each (the fast "
                "path on a multi-core machine: docs/performance.md; the scene must run on several "
                "ranks, docs/parallel.md)")
      ->check(app::whole_number_at_least(1))
      ->excludes("--threads");

  app::SeedOptions sd;
  auto* s = cli.add_subcommand(
      "seed", "Seed a scene's particles without running: frame 0 (particles.h5/.xmf), summary.txt");
  s->add_option("scene", sd.scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  s->add_option("--out", sd.out, "Output directory (default runs/<scene name>)");
  s->add_option("--set", sd.overrides, "Override a scene value: key.path=value (repeatable)");

  app::KeysOptions ko;
  auto* k = cli.add_subcommand(
      "keys", "Every scalar scene key: default, unit, values allowed, what it is (with a scene: "
              "its values too)");
  k->add_option("scene", ko.scene, "Scene file (YAML)")->check(CLI::ExistingFile);
  k->add_option("--set", ko.overrides, "Override a scene value: key.path=value (repeatable)");
  k->add_flag("--markdown", ko.markdown, "As the README's Markdown table");

  std::vector<std::filesystem::path> mesh_files;
  auto* m = cli.add_subcommand("mesh", "Mesh tools");
  m->require_subcommand(1);
  auto* mc = m->add_subcommand(
      "check", "Report on mesh files (STL, OBJ, PLY); exit 0 clean, 4 repairable, 2 faulty");
  mc->add_option("files", mesh_files, "Mesh files")->required();

  render::RenderOptions ren;
  bool profiles_on = false, profiles_off = false;
  auto* v = cli.add_subcommand(
      "render", "Render the frames of a run directory to PNG (and MP4); several: a montage");
  v->add_option("run_dirs", ren.run_dirs, "Run directories (hold particles.h5)")->required();
  v->add_option("--out", ren.out,
                "Image directory (default renders/<run directory name>, renders/montage)");
  v->add_option("--color", ren.color, "phase | velocity | pressure | concentration | stress")
      ->capture_default_str();
  v->add_option("--frames", ren.frames, "Frames A:B:STEP (B inclusive; default all)");
  v->add_option("--size", ren.size, "Image size WxH")->capture_default_str();
  v->add_option("--camera", ren.camera,
                "Region lo_x,lo_y:hi_x,hi_y (3D: with z), or 3D azimuth,elevation[,zoom] [deg]");
  v->add_flag("--movie", ren.movie, "Also make movie.mp4 with ffmpeg");
  bool walls_on = false, walls_off = false;
  v->add_flag("--walls", walls_on, "Draw the wall particles (default in 2D)");
  v->add_flag("--no-walls", walls_off, "Hide them (default in 3D, where they hide the flow)");
  v->add_flag("--spheres", ren.spheres,
              "3D: draw the water and the soil as spheres, not as their surfaces");
  v->add_flag("--profiles", profiles_on, "Draw the free surface and bed lines (2D)");
  v->add_flag("--no-profiles", profiles_off,
              "Do not draw them (default: drawn when the run wrote profiles/)");

  comparison::CompareOptions cmp;
  auto* c = cli.add_subcommand(
      "compare", "Compare designs: run scenes (or read finished runs) and tabulate, plot and "
                 "render their metrics (scour behind the structure, its motion, loads)");
  c->add_option("inputs", cmp.inputs, "Scene files (YAML) or finished run directories")->required();
  c->add_option("--out", cmp.out, "Output directory")->capture_default_str();
  c->add_option("--dx", cmp.dx,
                "Resolution to run the scenes at [m] (repeatable: two give the resolution "
                "check; default each scene's dx)")
      ->check(app::number_above_zero("m"));
  c->add_option("--end-time", cmp.end_time, "Simulated end time [s], overrides time.end")
      ->check(app::number_above_zero("s"));
  c->add_option("--threads", cmp.threads, "OpenMP threads (default: all cores)")
      ->check(app::whole_number_at_least(1));

  report::ReportOptions rep;
  auto* rp = cli.add_subcommand(
      "report", "Write the validation report (validation.md and plots) from the tests' CSVs");
  rp->add_option("results", rep.results,
                 "Directory of the validation CSVs "
                 "(build/tests/validation-results)")
      ->required();
  rp->add_option("--out", rep.out, "Output directory (default docs)")->capture_default_str();

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : app::InputError;
  }
  if (*r && run_ranks > 1 && !launch::under_mpiexec())
    return launch::exec_over_ranks(run_ranks, launch::arguments_without_ranks(argc, argv));
  if (*r) return app::run(run);
  if (*s) return app::seed(sd);
  if (*k) return app::keys(ko);
  if (*mc) return app::mesh_check(mesh_files);
  if (*v) {
    if (profiles_on || profiles_off) ren.profiles = profiles_on ? 1 : 0;
    if (walls_on || walls_off) ren.walls = walls_on ? 1 : 0;
    return render::render_run(ren);
  }
  if (*c) return comparison::compare_designs(cmp);
  if (*rp) return report::validation_report(rep);
  return app::InputError;
}
