#include "pipeline/io/joint_limits_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <vector>

#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// The entry of joint `name`: the exact key, else the one key ending in "_" + name.
YAML::Node EntryOf(const std::string& path, const YAML::Node& limits, const std::string& name) {
  if (limits[name]) return limits[name];
  std::vector<std::string> matches;
  for (const auto& item : limits) {
    const std::string key = item.first.as<std::string>();
    if (EndsWith(key, "_" + name)) matches.push_back(key);
  }
  if (matches.size() != 1) {
    throw ConfigError(path + ": " + (matches.empty() ? "no entry for joint '" + name + "'"
                                                     : "two entries for joint '" + name + "': " + matches[0] + ", " +
                                                           matches[1]) +
                      " in joint_limits");
  }
  return limits[matches[0]];
}

// The number at `key` if the joint's `flag` is true; none where the flag is false or missing.
std::optional<double> Limit(const std::string& path, const std::string& joint, const YAML::Node& entry,
                            const char* flag, const char* key) {
  if (!entry[flag] || !entry[flag].as<bool>()) return std::nullopt;
  const double v = entry[key] ? entry[key].as<double>() : NAN;
  if (!(v > 0) || !std::isfinite(v))
    throw ConfigError(path + ": joint '" + joint + "': " + flag + " is true but " + key + " is not a number > 0");
  return v;
}

}  // namespace

JointLimitsYaml ReadJointLimitsYaml(const std::string& path, const std::string& text,
                                    const std::array<std::string, 6>& joint_names) {
  JointLimitsYaml out;
  try {
    const YAML::Node root = YAML::Load(text);
    const YAML::Node limits = root.IsMap() ? root["joint_limits"] : YAML::Node();
    if (!limits || !limits.IsMap()) throw ConfigError(path + ": no joint_limits map (a MoveIt joint_limits.yaml)");
    for (int j = 0; j < 6; ++j) {
      const YAML::Node entry = EntryOf(path, limits, joint_names[j]);
      const std::optional<double> accel =
          Limit(path, joint_names[j], entry, "has_acceleration_limits", "max_acceleration");
      if (!accel) {
        throw ConfigError(path + ": joint '" + joint_names[j] +
                          "' has no acceleration limit (has_acceleration_limits is false or missing)");
      }
      out.max_accel_rad_s2[j] = *accel;
      out.max_speed_rad_s[j] = Limit(path, joint_names[j], entry, "has_velocity_limits", "max_velocity");
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not a joint_limits YAML file: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  return out;
}

}  // namespace surfcap
