#include "cli/beam_model_file.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/io/trajectory_io.h"

namespace classmate::cli {

nlohmann::json BeamModelJson(const localization::SeedBeamParams& p) {
  return {{"q1", p.q1}, {"q2", p.q2},       {"q3", p.q3},
          {"q4", p.q4}, {"delta", p.delta}, {"lambda", p.lambda}};
}

void WriteBeamModelFile(const std::string& path, const localization::SeedBeamParams& p) {
  io::WriteFileAtomically(path, BeamModelJson(p).dump(2) + "\n");
}

localization::SeedBeamParams ReadBeamModelFile(const std::string& path,
                                               localization::SeedBeamParams base) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw std::runtime_error(path + ": not a beam model file (JSON object)");
  auto field = [&](const char* name, double lo, double hi) {
    if (!j.contains(name) || !j[name].is_number())
      throw std::runtime_error(path + ": no number \"" + name + "\"");
    const double v = j[name].get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw std::runtime_error(path + ": \"" + name + "\" = " + std::to_string(v) +
                               " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                               "]");
    }
    return v;
  };
  base.q1 = field("q1", 0.0, 1.0);
  base.q2 = field("q2", 0.0, 1.0);
  base.q3 = field("q3", 0.0, 1.0);
  base.q4 = field("q4", 0.0, 1.0);
  const double sum = base.q1 + base.q2 + base.q3 + base.q4;
  if (std::abs(sum - 1.0) > 1e-3)
    throw std::runtime_error(path + ": q1..q4 sum to " + std::to_string(sum) + ", not 1");
  base.delta = field("delta", 1e-4, 10.0);
  base.lambda = field("lambda", 1e-4, 1000.0);
  // Optional: how far from z* U1 still counts (SeedBeamParams::u1_cutoff; 0: every ray in full).
  if (j.contains("u1_cutoff")) base.u1_cutoff = field("u1_cutoff", 0.0, 100.0);
  return base;
}

}  // namespace classmate::cli
