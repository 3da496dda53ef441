// SPDX-License-Identifier: MIT
// JSON output of the applications: always through nlohmann-json (never pasted strings), with
// bytes that are not UTF-8 (a path may hold any) replaced by U+FFFD so that every reader can
// parse the document.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace strata::apps {

/// `value` as a JSON document: indented by 2 (or one line for indent < 0), newline-terminated.
template <class Json>
std::string json_document(const Json& value, int indent = 2) {
    return value.dump(indent, ' ', false, Json::error_handler_t::replace) + "\n";
}

/// At most about `keep` characters of `text` for an error message (cut at a UTF-8 boundary), so
/// that a hostile argument cannot turn a message into megabytes.
inline std::string clip_for_message(std::string_view text, size_t keep = 100) {
    if (text.size() <= keep) return std::string(text);
    size_t cut = keep;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        --cut;
    return std::string(text.substr(0, cut)) + "... (" + std::to_string(text.size()) +
           " characters)";
}

} // namespace strata::apps
