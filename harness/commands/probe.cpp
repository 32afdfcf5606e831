#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/json_file.hpp"
#include "harness/commands.hpp"
#include "sim/physics_error.hpp"
#include "sim/probe.hpp"

namespace harness {
namespace {

Eigen::Vector2d parseOffset(const std::string& text) {
  std::istringstream in(text);
  double dx = 0, dy = 0;
  char comma = 0;
  if (!(in >> dx >> comma >> dy) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(dx) ||
      !std::isfinite(dy))
    throw common::InputError({"--offset", 0, 0, ""}, "expected 'dx,dy' in metres, found '" + text + "'");
  return {dx, dy};
}

struct Grid {
  double r_min_m = 0, r_max_m = 0;
  int count = 0;
};

Grid parseGrid(const std::string& text) {
  std::istringstream in(text);
  Grid g;
  char c1 = 0, c2 = 0;
  double count = 0;
  if (!(in >> g.r_min_m >> c1 >> g.r_max_m >> c2 >> count) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof() ||
      !std::isfinite(g.r_min_m) || !std::isfinite(g.r_max_m) || g.r_min_m < 0 || g.r_max_m < g.r_min_m ||
      count < 1 || count > 1e6 || count != std::floor(count))
    throw common::InputError({"--grid", 0, 0, ""}, "expected 'R_MIN,R_MAX,N' (metres, 0 <= R_MIN <= R_MAX, N a whole "
                                                   "number >= 1), found '" + text + "'");
  g.count = static_cast<int>(count);
  return g;
}

/// The peg must come down over the table: an offset of 1e300 m is a typo, not a probe. `reach` bounds the
/// offsets per axis (the offset itself, or R_MAX in both axes for a grid).
void checkOverTable(const sim::WorldSpec& spec, const Eigen::Vector2d& reach, const char* flag) {
  const Eigen::Vector2d room = 0.5 * spec.table.size_m.head<2>() - (spec.ring->position_m - spec.table.center_m).cwiseAbs();
  if ((reach.cwiseAbs().array() <= room.array()).all()) return;
  std::ostringstream msg;
  msg << "the peg would come down off the table: the table top reaches " << room.x() << " m in x and " << room.y()
      << " m in y from the ring axis";
  throw common::InputError({flag, 0, 0, ""}, msg.str());
}

/// A world that blows up under a plain descent was given values the solver cannot integrate: bad input,
/// reported on the world file.
[[noreturn]] void refuseUnstable(const std::string& world, const sim::PhysicsError& e) {
  throw common::InputError({world, 0, 0, ""}, std::string("the world is unstable under a probe: ") + e.what());
}

/// One CSV row per probe: offset, outcome, settled and peak wrench (sensor frame), contact time.
std::string gridCsv(const std::vector<Eigen::Vector2d>& offsets, const std::vector<sim::ProbeResult>& results) {
  std::string out = "probe,offset_x_m,offset_y_m,offset_m,inserted,insertion_depth_m,fx_n,fy_n,fz_n,tx_nm,ty_nm,tz_nm,"
                    "peak_fx_n,peak_fy_n,peak_fz_n,peak_tx_nm,peak_ty_nm,peak_tz_nm,contact_time_s,ring_shift_m\n";
  char buffer[64];
  auto add = [&](double v) {
    std::snprintf(buffer, sizeof buffer, ",%.17g", v);
    out += buffer;
  };
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const sim::ProbeResult& r = results[i];
    out += std::to_string(i);
    add(offsets[i].x());
    add(offsets[i].y());
    add(offsets[i].norm());
    out += r.inserted ? ",1" : ",0";
    add(r.insertion_depth_m);
    for (int k = 0; k < 6; ++k) add(r.wrench[k]);
    for (int k = 0; k < 6; ++k) add(r.peak_wrench[k]);
    add(r.contact_time_s);
    add(r.ring_shift_m);
    out += '\n';
  }
  return out;
}

common::Json wrenchJson(const sim::Wrench& w) {
  common::Json out = common::Json::array();
  for (int i = 0; i < 6; ++i) out.push_back(w[i]);
  return out;
}

}  // namespace

void addProbeCommand(CLI::App& app) {
  struct Options {
    std::string world, offset, grid, out;
    std::vector<std::string> sets;
    std::uint64_t seed = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("probe", "Peg descents at offsets from the ring axis: one (--offset, a JSON line) or a "
                                          "random annulus grid (--grid, a CSV file)");
  cmd->add_option("WORLD", opt->world, "World file (JSON)")->required();
  auto* offset = cmd->add_option("--offset", opt->offset, "Offset dx,dy from the ring axis in metres");
  auto* grid = cmd->add_option("--grid", opt->grid,
                               "R_MIN,R_MAX,N: N offsets uniform in area over that annulus (metres), random "
                               "directions from --seed; needs --out");
  offset->excludes(grid);
  cmd->add_option("--out", opt->out, "CSV file of the --grid probes (one row per probe)")->needs(grid);
  cmd->add_option("--set", opt->sets, "Override key.path=value (repeatable)");
  cmd->add_option("--seed", opt->seed, "Seed of the world's randomness (ring jitter, sensor noise) and of the grid");
  cmd->callback([opt] {
    if (opt->offset.empty() && opt->grid.empty())
      throw common::InputError({"--offset", 0, 0, ""}, "give --offset dx,dy or --grid R_MIN,R_MAX,N");
    if (!opt->grid.empty() && opt->out.empty())
      throw common::InputError({"--out", 0, 0, ""}, "--grid needs --out FILE.csv");
    const Eigen::Vector2d single = opt->offset.empty() ? Eigen::Vector2d::Zero() : parseOffset(opt->offset);
    const Grid g = opt->grid.empty() ? Grid{} : parseGrid(opt->grid);
    const sim::WorldSpec spec = sim::loadWorldSpec(opt->world, opt->sets);
    if (!spec.ring || spec.tool.type != sim::ToolShape::cylinder)
      throw common::InputError({opt->world, 0, 0, "ring"}, "probe needs a world with a ring and a peg tool");
    checkOverTable(spec, opt->grid.empty() ? single : Eigen::Vector2d::Constant(g.r_max_m),
                   opt->grid.empty() ? "--offset" : "--grid");
    if (!opt->grid.empty()) {
      const auto start = std::chrono::steady_clock::now();
      const std::vector<Eigen::Vector2d> offsets = sim::probeGrid(g.r_min_m, g.r_max_m, g.count, opt->seed);
      std::vector<sim::ProbeResult> results;
      long long steps = 0, inserted = 0;
      for (const Eigen::Vector2d& o : offsets) {
        try {
          results.push_back(sim::runProbe(spec, opt->seed, o));
        } catch (const sim::PhysicsError& e) {
          refuseUnstable(opt->world, e);  // nothing written
        }
        steps += results.back().steps;
        inserted += results.back().inserted ? 1 : 0;
      }
      common::writeFileAtomic(opt->out, gridCsv(offsets, results));
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << common::Json{{"probes", g.count},
                                {"inserted", inserted},
                                {"out", opt->out},
                                {"steps", steps},
                                {"wall_s", wall},
                                {"steps_per_second", wall > 0 ? static_cast<double>(steps) / wall : 0.0},
                                {"contact_model", sim::toString(spec.contact.model)}}
                       .dump()
                << std::endl;
      return;
    }
    common::Json out;
    try {
      const sim::ProbeResult r = sim::runProbe(spec, opt->seed, single);
      out = {{"inserted", r.inserted},
             {"insertion_depth_m", r.insertion_depth_m},
             {"wrench", wrenchJson(r.wrench)},
             {"peak_wrench", wrenchJson(r.peak_wrench)},
             {"contact_time_s", r.contact_time_s},
             {"ring_shift_m", r.ring_shift_m},
             {"steps", r.steps},
             {"wall_s", r.wall_s},
             {"steps_per_second", r.steps_per_second}};
    } catch (const sim::PhysicsError& e) {
      refuseUnstable(opt->world, e);
    }
    out["offset_m"] = {single.x(), single.y()};
    out["contact_model"] = sim::toString(spec.contact.model);
    std::cout << out.dump() << std::endl;
  });
}

}  // namespace harness
