#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addPlotCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("plot", "Render PNG plots under RESULT_DIR/plots (gnuplot)");
  cmd->add_option("RESULT_DIR", *dir, "Result directory")->required();
  cmd->callback([] { throw NotImplemented("plot"); });
}

}  // namespace harness
