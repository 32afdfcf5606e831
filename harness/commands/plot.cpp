#include <iostream>
#include <memory>

#include "../src/plots.hpp"
#include "harness/commands.hpp"

namespace harness {

void addPlotCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("plot", "Render PNG plots under RESULT_DIR/plots (gnuplot)");
  cmd->add_option("RESULT_DIR", *dir, "Result directory")->required();
  cmd->callback([dir] {
    for (const auto& png : plotResultDir(*dir)) std::cout << png << '\n';
  });
}

}  // namespace harness
