#pragma once
// A sign text as JSON and back: the "items" of the plugin's documents
// (signwright.notation.signwriting/1, docs/notation.md). A sign is {"kind": "sign", "prefix" (the
// sort prefix's keys, S00000 for a null key, or null), "box", "max": [x, y], "symbols": [{"key",
// "category", "x", "y"}], "style" (a style string or null)}; punctuation is {"kind":
// "punctuation", "key", "x", "y", "style"}.

#include <nlohmann/json.hpp>

#include "signwright/kernel/result.hpp"
#include "signwright/notation/signwriting/formal_signwriting.hpp"

namespace signwright::signwriting {

nlohmann::ordered_json toJson(const SignText& text);
// The text of items toJson could have made; the error names the path of what is wrong
// ("items[2].key: ..."). A value of the wrong JSON type throws nlohmann::json's exception.
Result<SignText> fromJson(const nlohmann::ordered_json& items);

}  // namespace signwright::signwriting
