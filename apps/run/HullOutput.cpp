#include "apps/run/HullOutput.hpp"

#include <filesystem>
#include <utility>

#include "apps/case/BodyGeometry.hpp"
#include "apps/io/CsvWriter.hpp"

namespace slamsph::app {

HullOutput::HullOutput(const CaseConfig& cfg, std::string out_dir)
    : cfg_(cfg), out_dir_(std::move(out_dir)) {}

void HullOutput::start(RunContext&) {
  CsvWriter csv((std::filesystem::path(out_dir_) / "hull.csv").string(),
                {"body", "point", "x_m", "y_m"});
  for (std::size_t k = 0; k < cfg_.bodies.size(); ++k) {
    const BodyConfig& b = cfg_.bodies[k];
    const bodies::HullPolygon shape = hullInShapeFrame(b);
    const auto& v = shape.vertices();
    for (std::size_t i = 0; i < v.size(); ++i)
      csv.row({static_cast<double>(k), static_cast<double>(i), v[i].x, v[i].y});
    const bodies::Vec2 g = centreOfGravity(b, shape);
    csv.row({static_cast<double>(k), -1.0, g.x, g.y});
  }
}

}  // namespace slamsph::app
