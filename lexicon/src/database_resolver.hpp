#pragma once
// Answers the names in gesture and sign documents from the database, optionally looking first at
// content that is about to be imported (so that a document can use entries defined beside it).

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>

#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/posture_reference.hpp"
#include "signwright/kernel/sign_document.hpp"
#include "signwright/lexicon/interchange.hpp"
#include "sqlite.hpp"

namespace signwright::lexicon {

// Reads entries by name from a database (SQLite or PostgreSQL) for OverlayResolver.
class EntryReader {
 public:
  virtual ~EntryReader() = default;
  virtual std::optional<PostureEntry> postureNamed(std::string_view name) = 0;
  virtual std::optional<HandConfigurationEntry> handConfigurationNamed(std::string_view name) = 0;
  virtual std::optional<FacialSignalEntry> facialSignalNamed(std::string_view name) = 0;
  virtual std::optional<GestureEntry> gestureNamed(std::string_view name) = 0;
  virtual std::optional<SignEntry> signNamed(std::string_view gloss, std::string_view language) = 0;
};

// Answers names from content about to be imported first, then from the reader's database.
class OverlayResolver : public LexiconResolver {
 public:
  // `reader` and `overlay` (may be null) must outlive the resolver. With `cache`, each name is
  // read once: right for one import or one flattening, wrong across changes.
  OverlayResolver(EntryReader& reader, const LexiconContent* overlay, bool cache);

  std::optional<Posture> posture(std::string_view name) const override;
  std::optional<HandConfiguration> handConfiguration(std::string_view name) const override;
  ThumbContacts handContacts(std::string_view name) const override;
  std::optional<PostureOverrides> facialSignal(std::string_view name) const override;
  std::optional<Gesture> gesture(std::string_view name) const override;
  std::optional<SignDocument> sign(std::string_view gloss,
                                   std::string_view language) const override;

 private:
  template <typename T>
  using Cache = std::unordered_map<std::string, std::optional<T>>;
  struct HandShape {
    HandConfiguration angles{};
    ThumbContacts contacts = 0;
  };
  std::optional<HandShape> hand(std::string_view name) const;

  EntryReader& reader_;
  const LexiconContent* overlay_;
  bool cache_;
  std::unordered_map<std::string, std::size_t> overlayPostures_, overlayHands_, overlayFacial_,
      overlayGestures_, overlaySigns_;
  mutable Cache<Posture> postures_;
  mutable Cache<HandShape> hands_;
  mutable Cache<PostureOverrides> facial_;
  mutable Cache<Gesture> gestures_;
  mutable Cache<SignDocument> signs_;
};

// The SQLite lexicon's entries by name.
class SqliteEntryReader final : public EntryReader {
 public:
  explicit SqliteEntryReader(sql::Database& db) : db_(db) {}
  std::optional<PostureEntry> postureNamed(std::string_view name) override;
  std::optional<HandConfigurationEntry> handConfigurationNamed(std::string_view name) override;
  std::optional<FacialSignalEntry> facialSignalNamed(std::string_view name) override;
  std::optional<GestureEntry> gestureNamed(std::string_view name) override;
  std::optional<SignEntry> signNamed(std::string_view gloss, std::string_view language) override;

 private:
  sql::Database& db_;
};

// The reader a DatabaseResolver owns, made before the OverlayResolver that uses it (bases are
// made in the order they are listed).
struct SqliteReaderHolder {
  explicit SqliteReaderHolder(sql::Database& db) : sqliteReader(db) {}
  SqliteEntryReader sqliteReader;
};

// Names from the SQLite database, optionally looking first at content about to be imported.
class DatabaseResolver final : private SqliteReaderHolder, public OverlayResolver {
 public:
  DatabaseResolver(sql::Database& db, const LexiconContent* overlay, bool cache)
      : SqliteReaderHolder(db), OverlayResolver(sqliteReader, overlay, cache) {}
};

// The overrides a facial signal applies to a posture (head.facialID, facialDegree, feature ids,
// head angles).
PostureOverrides facialOverrides(const FacialSignalEntry& entry);

// Reads a stored or imported gesture document with names resolved; `prefix` starts every
// message ("gestures[2]." or "gesture \"wave\": ").
Result<Gesture> readGestureDocument(const nlohmann::ordered_json& document,
                                    const LexiconResolver& resolver, const std::string& prefix);
// Reads a sign document and flattens it, which checks every name and Movement-Hold rule.
Status checkSignDocument(const nlohmann::ordered_json& document, const LexiconResolver& resolver,
                         const std::string& prefix);

// An entry's own checks before add() or update() writes it: the gesture's name is its document's
// and every name it uses resolves; the sign's gloss and language are its document's, it
// flattens, its lists are sound and its language is known.
Status checkGestureEntry(const GestureEntry& entry, const LexiconResolver& resolver);
Status checkSignEntry(const SignEntry& entry, const LexiconResolver& resolver,
                      const std::function<bool(const std::string&)>& languageExists);

}  // namespace signwright::lexicon
