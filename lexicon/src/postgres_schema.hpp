#pragma once
// The shared lexicon's schema on PostgreSQL, as numbered migrations (internal to the lexicon).
// Version N is what migrations 1..N build; lexicon.schema_version lists those applied.

#include <string_view>
#include <vector>

namespace signwright::lexicon::pg {

struct Migration {
  int version;
  std::string_view what;  // for messages
  std::string_view sql;
};

const std::vector<Migration>& sharedMigrations();

}  // namespace signwright::lexicon::pg
