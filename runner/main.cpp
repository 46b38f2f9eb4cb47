// The `dssi` command.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>

#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/yaml_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dssi: discrete element simulation of dynamic soil-structure interaction"};
  app.set_version_flag("--version", DSSI_VERSION);
  app.require_subcommand(1);

  std::string scene;
  dssi::runner::RunOptions opt;
  auto* run = app.add_subcommand("run", "run one scene file");
  run->add_option("scene", scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--out", opt.out, "output directory")->required();
  run->add_option("-t,--threads", opt.threads, "engine threads (default: OpenMP's)")->check(CLI::NonNegativeNumber);
  run->add_flag("--generic-kernel", opt.generic_kernel,
                "run the contact kernel with every slot compiled in (for benchmarks)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*run) {
      const auto spec = dssi::runner::load_scene_file(scene);
      const auto outcome = dssi::runner::run_scene(spec, opt);
      return outcome.ok ? 0 : 1;
    }
  } catch (const dssi::runner::InputError& e) {
    std::cerr << "dssi: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dssi: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
