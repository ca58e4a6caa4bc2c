#pragma once
// The beam model's parameters as a small JSON file: what
// `classmate learn-beam-model --write` writes and `--beam-model` reads.

#include <nlohmann/json.hpp>
#include <string>

#include "engine/localization/beam_model.h"

namespace classmate::cli {

nlohmann::json BeamModelJson(const localization::SeedBeamParams& p);
/// Atomically.
void WriteBeamModelFile(const std::string& path, const localization::SeedBeamParams& p);
/// The file's q1..q4, delta and lambda over `base`; @throws std::runtime_error
/// (naming the file) for a file that cannot be read, is not JSON, lacks a
/// field or holds one out of bounds.
localization::SeedBeamParams ReadBeamModelFile(const std::string& path,
                                               localization::SeedBeamParams base = {});

}  // namespace classmate::cli
