#pragma once
// What differs between two scenes: both YAML texts flattened to dotted keys
// ("phenomena.0.activation_energy") with their values, compared key by key. A restart
// refuses a scene that differs from its checkpoint's, naming these keys.
#include <string>
#include <vector>

namespace solvo::app {

/// Dotted keys whose values differ, or that only one of the scenes has, in key order.
/// Keys in `ignored` (exact dotted keys) are left out.
std::vector<std::string> differing_keys(const std::string& yaml_a, const std::string& yaml_b,
                                        const std::vector<std::string>& ignored = {});

}  // namespace solvo::app
