#include <iostream>
#include <memory>

#include "../src/result_dir.hpp"
#include "harness/commands.hpp"

namespace harness {

void addPlotCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("plot", "Render PNG plots under RESULT_DIR/plots (gnuplot)");
  cmd->add_option("RESULT_DIR", *dir, "Result directory")->required();
  cmd->callback([dir] {
    const ResultSummary r = readResult(*dir);
    const auto pngs = renderingSummary(*dir + "/summary.json", [&] { return r.task->plot(*dir, r.summary); });
    for (const auto& png : pngs) std::cout << png << '\n';
  });
}

}  // namespace harness
