#include "cli/config_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>

namespace classmate::cli {
namespace {

int LineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

// The value of one field, read as the field's type. Bounds are the field's
// own check (ConfigField::Set).
double ReadValue(const YAML::Node& node, slam::FieldType type, std::string* problem) {
  const bool is_bool = type == slam::FieldType::kBool;
  const std::string expected = is_bool ? "expected true or false" : "expected a number";
  if (!node.IsScalar()) {
    *problem = expected;
    return 0.0;
  }
  try {
    return is_bool ? (node.as<bool>() ? 1.0 : 0.0) : node.as<double>();
  } catch (const YAML::Exception&) {
    *problem = expected + ", got '" + node.Scalar() + "'";
    return 0.0;
  }
}

// Shortest text that reads back as the same double, with a decimal point so
// that a reader sees the field takes fractions.
std::string FormatDouble(double v) {
  char buffer[32];
  std::string s(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

ConfigFileError::ConfigFileError(std::string file, int line, std::string key,
                                 const std::string& problem)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string() : key + ": ") + problem),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

void LoadSlamConfig(const std::string& path, slam::SlamConfig* config) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigFileError(path, 0, "", "cannot open the configuration file");
  } catch (const YAML::ParserException& e) {
    throw ConfigFileError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) return;  // an empty file changes nothing
  if (!root.IsMap()) {
    throw ConfigFileError(path, LineOf(root), "", "expected a mapping of SLAM parameters");
  }

  slam::SlamConfig c = *config;  // *config changes only when all is well
  std::map<std::string, int> line_of;
  for (const auto& kv : root) {
    const int line = LineOf(kv.first);
    if (!kv.first.IsScalar()) throw ConfigFileError(path, line, "", "expected a parameter name");
    const std::string key = kv.first.Scalar();
    if (!line_of.emplace(key, line).second) {
      throw ConfigFileError(path, line, key,
                            "given twice (first on line " + std::to_string(line_of[key]) + ")");
    }
    try {
      const slam::ConfigField& field = slam::FieldNamed(key);
      std::string problem;
      const double value = ReadValue(kv.second, field.type(), &problem);
      if (!problem.empty()) throw ConfigFileError(path, LineOf(kv.second), key, problem);
      field.Set(&c, value);
    } catch (const slam::ConfigError& e) {
      throw ConfigFileError(path, line, key, e.problem());
    }
  }
  try {
    c.Validate();
  } catch (const slam::ConfigError& e) {
    // A rule between fields: point at the named field's line when the file has it.
    const auto it = line_of.find(e.field());
    throw ConfigFileError(path, it == line_of.end() ? 0 : it->second, e.field(), e.problem());
  }
  *config = c;
}

std::string SlamConfigYaml(const slam::SlamConfig& config) {
  std::ostringstream out;
  out << "# SLAM parameters for `classmate slam --config FILE.yaml` (docs/slam.md).\n"
         "# Each line: a field, its value, then [allowed range] and what it does.\n"
         "# Fields left out keep their defaults.\n";
  for (const slam::ConfigField& f : slam::SlamConfigFields()) {
    const auto text = [&f](double v) -> std::string {
      switch (f.type()) {
        case slam::FieldType::kBool:
          return v != 0.0 ? "true" : "false";
        case slam::FieldType::kInt:
          return std::to_string(static_cast<long long>(v));
        case slam::FieldType::kDouble:
          break;
      }
      return FormatDouble(v);
    };
    std::string line = std::string(f.name) + ": " + text(f.Get(config));
    line.resize(std::max<std::size_t>(line.size() + 2, 44), ' ');  // comments in a column
    out << line << "# [" << text(f.min) << ", " << text(f.max) << "] " << f.doc << "\n";
  }
  return out.str();
}

}  // namespace classmate::cli
