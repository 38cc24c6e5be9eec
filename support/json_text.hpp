// The JSON documents the library writes (results.json, sweep.json,
// fuzz_report.json, summary.json) are built as nlohmann-json values and
// printed here, all alike: two-space indentation, keys in the order the
// writer inserts them (ordered_json: the order scripts and readers have
// always seen), NaN and the infinities as null (JSON has neither), bytes that
// are not UTF-8 replaced by U+FFFD so that the file is always valid JSON,
// and a final newline.
//
// Header-only over <nlohmann/json.hpp>: include it only from a layer that
// links nlohmann_json::nlohmann_json (fuzz, reports).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace fc {

using Json = nlohmann::ordered_json;

inline std::string json_text(const Json& document) {
  return document.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace fc
