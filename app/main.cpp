// graindrag: command line. Each subcommand parses its arguments here and hands over to its module.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "app/exit_codes.hpp"
#include "app/fit_command.hpp"
#include "app/lammps_command.hpp"
#include "app/plot_command.hpp"
#include "app/presets_command.hpp"
#include "app/replica_commands.hpp"
#include "app/sweep_commands.hpp"
#include "app/threads_check.hpp"
#include "config/schema_doc.hpp"
#include "io/provenance.hpp"
#include "replica/schema.hpp"

int main(int argc, char** argv) {
  using namespace gd::app;
  CLI::App app{"graindrag: drag and lift on an intruder moving through a settled granular bed (2D DEM)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(gd::io::project_version()));

  ReplicaArgs ra;
  auto add_config = [&](CLI::App* sub) {
    sub->add_option("config", ra.config, "replica config (TOML)")->required()->check(CLI::ExistingFile);
    sub->add_option("--set", ra.sets, "override a key: --set drag.speed=2.06 (repeatable)");
  };

  CLI::App* settle = app.add_subcommand("settle", "generate and settle a bed, write it for later runs");
  add_config(settle);
  settle->add_option("--out", ra.out, "settled bed (HDF5)")->required();
  settle->add_option("--bed", ra.bed, "settle these grains (a LAMMPS data file, or a bed) instead of a random gas");
  const CLI::Validator threads = gd::app::threads_check();
  settle->add_option("--threads", ra.threads, "threads for this replica")->check(threads);

  CLI::App* run = app.add_subcommand("run", "one replica: settle (or reuse a bed), drag, measure");
  add_config(run);
  run->add_option("--out", ra.out, "result (HDF5; snapshots add .xdmf files beside it)")->required();
  run->add_option("--bed", ra.bed, "start from this settled bed (HDF5, or a LAMMPS data file) instead of settling");
  run->add_option("--checkpoint", ra.checkpoint, "write checkpoints here; resume from it if it exists");
  run->add_option("--threads", ra.threads, "threads for this replica")->check(threads);

  CLI::App* show = app.add_subcommand("config", "print the resolved config (every key) as TOML");
  add_config(show);

  CLI::App* keys = app.add_subcommand("keys", "print every config key: type, default, units, allowed values");
  bool keys_json = false;
  keys->add_flag("--json", keys_json, "as JSON (for editors) instead of a Markdown table");

  const gd::app::SweepCommands sweeps(app);  // sweep, status, aggregate

  CLI::App* presets = app.add_subcommand("presets", "list the shipped configs (config/*.toml): replica or sweep, and what");

  FitArgs fa;
  CLI::App* fit = app.add_subcommand("fit", "weighted polynomial fit of a results table's column against another");
  fit->add_option("table", fa.table, "a results table (CSV)")->required()->check(CLI::ExistingFile);
  fit->add_option("--x", fa.x, "column of the abscissa, e.g. speed")->required();
  fit->add_option("--y", fa.y, "column fitted, e.g. drag_mean")->required();
  fit->add_option("--sigma", fa.sigma, "column of y's standard errors (weights 1/sigma^2), e.g. drag_sem");
  fit->add_option("--degree", fa.degree, "degree of the polynomial")->check(CLI::Range(0, 6));
  fit->add_option("--where", fa.where, "only rows with column=value (repeatable), e.g. shape=circle");

  PlotArgs pa;
  CLI::App* plot = app.add_subcommand("plot", "pictures of a replica result or of a sweep's results table (PNG, SVG, PDF)");
  plot->add_option("path", pa.path, "a result file (graindrag run --out) or a sweep directory")->required()
      ->check(CLI::ExistingPath);
  plot->add_option("--out", pa.out, "directory for the pictures")->required();
  plot->add_option("--format", pa.format, "png, svg or pdf")->check(CLI::IsMember({"png", "svg", "pdf"}));
  plot->add_option("--color-by", pa.color_by, "snapshots: species or speed")->check(CLI::IsMember({"species", "speed"}));

  ExportLammpsArgs la;
  CLI::App* lammps = app.add_subcommand("export-lammps", "a bed, or a result's snapshot frame, as a LAMMPS data file and input deck");
  lammps->add_option("file", la.file, "a bed (graindrag settle) or a result with snapshots (graindrag run)")->required()
      ->check(CLI::ExistingFile);
  lammps->add_option("--out", la.out, "directory for NAME.data and NAME.in (made if missing)")->required();
  lammps->add_option("--frame", la.frame, "a result: the snapshot frame to export (0-based)");

  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->get_name() == argv[1];
    }
    if (!found) {
      std::fprintf(stderr, "graindrag: unknown subcommand '%s'; the subcommands are %s (see graindrag --help)\n",
                   argv[1], known.c_str());
      return kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    std::printf("graindrag %s\n", std::string(gd::io::project_version()).c_str());
    return kOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "graindrag: %s (see graindrag --help)\n", e.what());
    return kBadInput;
  }

  if (settle->parsed()) return settle_command(ra);
  if (run->parsed()) return run_command(ra);
  if (show->parsed()) return print_config_command(ra);
  if (const auto status = sweeps.run()) return *status;
  if (plot->parsed()) return plot_command(pa);
  if (presets->parsed()) return presets_command();
  if (fit->parsed()) return fit_command(fa);
  if (lammps->parsed()) return export_lammps_command(la);
  if (keys->parsed()) {
    const auto& schema = gd::replica::replica_schema();
    std::fputs((keys_json ? gd::cfg::schema_json(schema) : gd::cfg::schema_markdown(schema)).c_str(), stdout);
    return kOk;
  }
  return kBadInput;
}
