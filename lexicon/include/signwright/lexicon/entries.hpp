#pragma once
// What a lexicon holds: hand configurations, body postures, facial signals, gestures, signs and
// the sign languages the signs belong to. These are plain values; the Lexicon stores them.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/posture.hpp"
#include "signwright/lexicon/location_classes.hpp"

namespace signwright::lexicon {

enum class EntryKind : std::uint8_t {
  HandConfiguration = 1,
  Posture = 2,
  FacialSignal = 3,
  Gesture = 4,
  Sign = 5,
};
std::string_view entryKindName(EntryKind kind);  // "handConfiguration", "posture", ...
std::optional<EntryKind> parseEntryKind(std::string_view name);

// Whether a signer has checked an entry. Everything in the default lexicon is an approximation
// written from dictionaries and notation tables, to be reviewed by signers.
enum class Review : std::uint8_t { Approximation = 1, Reviewed = 2 };
std::string_view reviewName(Review review);  // "approximation", "reviewed"
std::optional<Review> parseReview(std::string_view name);

// Metadata every entry carries.
struct EntryInfo {
  std::string description;
  Review review = Review::Approximation;
  std::string source;  // where the entry comes from: a dictionary, a notation table, a person
  bool operator==(const EntryInfo&) const = default;
};

// A written form of an entry in one notation system. System ids are lower-case words:
// "stokoe", "hamnosys" (HamNoSys 4 symbols as their Unicode private-use code points, U+E000..),
// "signwriting" (ISWA 2010 symbol keys such as S14c20, or Formal SignWriting for whole signs).
struct Notation {
  std::string system;
  std::string code;
  bool operator==(const Notation&) const = default;
};

struct HandConfigurationEntry {
  std::int64_t id = 0;         // 0 until stored
  std::string name;            // unique among hand configurations ("B", "claw-5")
  HandConfiguration angles{};  // a right hand, degrees (kernel order: thumb, index .. pinky)
  // The finger tips the thumb tip touches in this shape ("contacts" in the interchange format);
  // postures built from the shape carry them and the kernel's solver keeps them.
  ThumbContacts contacts = 0;
  std::vector<Notation> notations;
  std::vector<std::uint8_t> icon;  // a PNG image, or empty
  EntryInfo info;
};

struct PostureEntry {
  std::int64_t id = 0;
  std::string name;                      // unique among postures
  Posture posture = Posture::neutral();  // computed fields are filled when stored and read
  LocationClasses locations;             // filled from the computed centres when stored and read
  EntryInfo info;
};

// The six basic expressions (head.facialID 1..6).
enum class FacialExpression : std::uint8_t {
  Anger = 1,
  Disgust = 2,
  Fear = 3,
  Happiness = 4,
  Sadness = 5,
  Surprise = 6,
};
std::string_view expressionName(FacialExpression expression);  // "anger", ...
std::optional<FacialExpression> parseExpression(std::string_view name);

// A non-manual signal: an expression with its degree plus head, eye and mouth features by id.
struct FacialSignalEntry {
  std::int64_t id = 0;
  std::string name;
  std::optional<FacialExpression> expression;  // none: features only
  float degree = 1.0f;                         // head.facialDegree, [0, 1.2]
  std::int64_t rEyeId = 0;                     // head.rEyeID feature id (0: neutral)
  std::int64_t lEyeId = 0;                     // head.lEyeID
  std::int64_t mouthId = 0;                    // head.mouthID
  // Head movement that belongs to the signal (head.nodA, head.tiltA, head.turnA, gaze), degrees.
  std::vector<std::pair<Dof, float>> head;
  EntryInfo info;

  // Sets the signal's expression, degree, features and head DOFs on a posture.
  void applyTo(Posture& posture) const;
};

// A gesture document (signwright.gesture/1, docs/formats.md) kept as JSON.
struct GestureEntry {
  std::int64_t id = 0;
  std::string name;  // the document's "name"
  nlohmann::ordered_json document;
  EntryInfo info;
};

enum class WordRelation : std::uint8_t {
  Keyword = 1,  // a word to find the sign by (a translation)
  Synonym = 2,
  Antonym = 3,
  Compound = 4,  // a compound the sign takes part in, or one of its parts
  Related = 5,
};
std::string_view wordRelationName(WordRelation relation);
std::optional<WordRelation> parseWordRelation(std::string_view name);

// A keyword or related word with its weight in (0, 1]: how strongly it points at the sign.
struct SignWord {
  std::string word;
  WordRelation relation = WordRelation::Keyword;
  double weight = 1.0;
  bool operator==(const SignWord&) const = default;
};

enum class LinkRelation : std::uint8_t {
  Synonym = 1,
  Antonym = 2,
  Compound = 3,
  Variant = 4,
  Related = 5,
};
std::string_view linkRelationName(LinkRelation relation);
std::optional<LinkRelation> parseLinkRelation(std::string_view name);

// A link to another sign of the lexicon, by gloss and sign language.
struct SignLink {
  std::string gloss;
  std::string language;  // ISO 639-3
  LinkRelation relation = LinkRelation::Related;
  bool operator==(const SignLink&) const = default;
};

// A sign (word item): a signwright.sign/1 document plus what the lexicon indexes about it.
struct SignEntry {
  std::int64_t id = 0;
  std::string gloss;     // the document's "gloss"; unique within its sign language
  std::string language;  // the document's "language", an ISO 639-3 code ("ase")
  nlohmann::ordered_json document;
  std::vector<Notation> notations;
  std::vector<SignWord> words;  // keywords and related words, in the order written
  std::vector<SignLink> links;
  EntryInfo info;
  std::int64_t uses = 0;  // how often it was chosen in autocomplete (read only)
};

struct SignLanguage {
  std::string code;  // ISO 639-3: three lower-case letters ("ase", "bfi", "gsg")
  std::string name;  // "American Sign Language"
  bool operator==(const SignLanguage&) const = default;
};

// True for three lower-case ASCII letters.
bool isLanguageCode(std::string_view code);

}  // namespace signwright::lexicon
