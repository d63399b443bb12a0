#pragma once
/// \file dotted_key.h
/// TOML dotted keys ("controller.V", "plant.kc0_N_per_m") as the overrides of `--set` and the
/// keys of a sweep name them: split into their parts, and a value set at such a key of a table,
/// creating the tables on the way — typed values, never text to parse again.

#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

namespace vsclab::loader {

/// The parts of `key` split at its dots, blanks around each part dropped (as in TOML); empty
/// if a part is empty.
std::vector<std::string> dotted_key_parts(std::string_view key);

/// Sets `value` at the key `parts` of `t`, creating the tables on the way. False (and `t`
/// unchanged at that key) if the key is already set, or a part on the way is not a table.
bool insert_at(toml::table& t, const std::vector<std::string>& parts, const toml::node& value);

}  // namespace vsclab::loader
