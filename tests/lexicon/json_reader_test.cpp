// The import's JSON reader against nlohmann's parser: the same texts accepted, the same events
// with the same strings and numbers (doubles bit for bit), on texts written to be hard and on
// many damaged copies of real documents. And the document text an import stores for a sign read
// from text: the entry's document without the lexicon's members and without white space.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "interchange_internal.hpp"
#include "json_reader.hpp"
#include "lexicon_test_support.hpp"

namespace signwright::lexicon::test {
namespace {

using Json = nlohmann::ordered_json;

// Every event as a line of text.
struct Recorder {
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  std::vector<std::string> events;
  bool add(std::string event) {
    events.push_back(std::move(event));
    return true;
  }
  bool null() { return add("null"); }
  bool boolean(bool b) { return add(b ? "true" : "false"); }
  bool number_integer(number_integer_t n) { return add("int " + std::to_string(n)); }
  bool number_unsigned(number_unsigned_t n) { return add("uint " + std::to_string(n)); }
  bool number_float(number_float_t n, const string_t&) {
    char text[64];
    std::snprintf(text, sizeof text, "float %a", n);
    return add(text);
  }
  bool string(string_t& s) { return add("string " + s); }
  bool binary(binary_t&) { return add("binary"); }
  bool start_object(std::size_t) { return add("{"); }
  bool key(string_t& k) { return add("key " + k); }
  bool end_object() { return add("}"); }
  bool start_array(std::size_t) { return add("["); }
  bool end_array() { return add("]"); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) {
    return false;
  }
};

struct Outcome {
  bool ok = false;
  std::vector<std::string> events;
};

Outcome byNlohmann(const std::string& text) {
  Recorder recorder;
  Outcome outcome;
  try {
    outcome.ok = Json::sax_parse(text.begin(), text.end(), &recorder);
  } catch (const Json::exception&) {
    outcome.ok = false;
  }
  outcome.events = std::move(recorder.events);
  return outcome;
}

Outcome byReader(const std::string& text) {
  Recorder recorder;
  json::Reader<Recorder> reader(text, recorder);
  Outcome outcome;
  outcome.ok = reader.document();
  outcome.events = std::move(recorder.events);
  return outcome;
}

// The reader accepts exactly what nlohmann accepts, telling the same.
void expectSame(const std::string& text) {
  const Outcome expected = byNlohmann(text);
  const Outcome read = byReader(text);
  ASSERT_EQ(read.ok, expected.ok) << "[" << text << "]";
  if (expected.ok) {
    ASSERT_EQ(read.events, expected.events) << "[" << text << "]";
  }
}

TEST(LexiconJsonReader, ReadsWhatNlohmannReads) {
  const std::vector<std::string> texts = {
      "",
      " ",
      "{}",
      "[]",
      " { } ",
      "[[]]",
      "[{}]",
      "{\"a\":{}}",
      "null",
      "true",
      "false",
      "nul",
      "truth",
      "tru",
      "fals",
      "nulll",
      "0",
      "-0",
      "1",
      "-1",
      "01",
      "-01",
      "1.",
      "1.5",
      ".5",
      "-.5",
      "1e5",
      "1E+5",
      "1e-5",
      "1e",
      "1e+",
      "-",
      "+1",
      "0x10",
      "1.5e3",
      "0.000001",
      "18446744073709551615",
      "18446744073709551616",
      "-9223372036854775808",
      "-9223372036854775809",
      "123456789012345678901234567890",
      "1e308",
      "1e309",
      "-1e309",
      "4.9406564584124654e-324",
      "2.2250738585072014e-308",
      "0.1",
      "0.30000000000000004",
      "3.141592653589793238462643383279",
      "\"\"",
      "\"abc\"",
      "\"a\\\"b\"",
      "\"\\\\\"",
      "\"\\/\"",
      "\"\\b\\f\\n\\r\\t\"",
      "\"\\u0041\"",
      "\"\\u00e9\"",
      "\"\\u20AC\"",
      "\"\\ud834\\udd1e\"",
      "\"\\ud834\"",
      "\"\\udd1e\"",
      "\"\\ud834\\u0041\"",
      "\"\\ud834x\"",
      "\"\\u12\"",
      "\"\\u12g4\"",
      "\"\\x\"",
      "\"\\u0000\"",
      "\"a\tb\"",
      "\"a\nb\"",
      "\"a\x01\"",
      "\"\x7f\"",
      "\"caf\xc3\xa9\"",
      "\"\xe2\x82\xac\"",
      "\"\xf0\x9d\x84\x9e\"",
      "\"\xc3\"",
      "\"\xc0\xaf\"",
      "\"\xc1\xbf\"",
      "\"\xe0\x80\xaf\"",
      "\"\xed\xa0\x80\"",
      "\"\xed\x9f\xbf\"",
      "\"\xf4\x8f\xbf\xbf\"",
      "\"\xf4\x90\x80\x80\"",
      "\"\xf5\x80\x80\x80\"",
      "\"\xff\"",
      "\"\x80\"",
      "\"unterminated",
      "\"\\",
      "{\"a\":1,}",
      "[1,]",
      "[,1]",
      "[1 2]",
      "{\"a\" 1}",
      "{\"a\":}",
      "{a:1}",
      "{\"a\":1 \"b\":2}",
      "{\"a\":1,\"a\":2}",
      "{1:2}",
      "[1]]",
      "[[1]",
      "{}}",
      "{} {}",
      "[] x",
      "1 2",
      "\xef\xbb\xbf{}",
      "\xef\xbb{}",
      "\xef{}",
      " \xef\xbb\xbf{}",
      "\t\r\n [ 1 , \"x\" , { \"k\" : [ true , false , null ] } ] \n",
      "[1,\n2,\r3,\t4]",
      "{\"\":\"\"}",
      "[\"a\\u0000b\"]",
      std::string("[\"a\0b\"]", 7),
      std::string("[1]\0", 4),
      std::string("[1] \0x", 6),
      std::string("\0", 1),
      std::string("[\0]", 3),
      "[1e400]",
      "[-1e400]",
  };
  for (const std::string& text : texts) expectSame(text);
  // A number too small for a double: nlohmann takes it as 0, this reader refuses it, and the
  // document is then read by nlohmann's parser (see readLexiconText).
  for (const std::string text : {"[1e-400]", "[-1.0e-400]"}) {
    EXPECT_TRUE(byNlohmann(text).ok) << text;
    EXPECT_FALSE(byReader(text).ok) << text;
    std::string problems;
    const auto read =
        readLexiconText(R"({"format": "signwright.lexicon/1", "x": )" + text + "}", problems);
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_NE(problems.find("x: unknown field"), std::string::npos) << problems;
  }
}

// Damaged copies of real documents: bytes changed, dropped, doubled; texts cut short.
TEST(LexiconJsonReader, ReadsDamagedDocumentsAsNlohmannDoes) {
  LexiconContent content;
  content.signs = {sampleSign("EASY"), sampleSign("WE")};
  content.signs[0].words.push_back({"simple", WordRelation::Keyword, 0.5});
  content.signs[1].notations.push_back({"signwriting", "M518x529S14c20481x471"});
  const std::vector<std::string> seeds = {
      writeLexiconDocument(content).dump(),
      writeLexiconDocument(content).dump(2),
      R"({"a": [1, -2, 3.5e-3, "x\u00e9\"y", true, false, null, {"b": {"c": []}}]})",
  };
  const std::string alphabet = "{}[]:,\"\\ 0123456789-+.eEtrufalsn\xc3\xa9\xed\xa0\x80u";
  std::mt19937 random(20261220);
  int accepted = 0;
  for (int round = 0; round < 30000; ++round) {
    std::string text = seeds[random() % seeds.size()];
    const int edits = 1 + static_cast<int>(random() % 3);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = random() % text.size();
      switch (random() % 4) {
        case 0:
          text[at] = alphabet[random() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1);
          break;
        case 2:
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
          break;
        default:
          text.resize(at);
          break;
      }
    }
    const Outcome expected = byNlohmann(text);
    const Outcome read = byReader(text);
    if (expected.ok && !read.ok) {  // only a number too small for a double (see above)
      ASSERT_NE(text.find("e-"), std::string::npos) << "[" << text << "]";
      continue;
    }
    ASSERT_EQ(read.ok, expected.ok) << "[" << text << "]";
    if (expected.ok) {
      ++accepted;
      ASSERT_EQ(read.events, expected.events) << "[" << text << "]";
    }
  }
  EXPECT_GT(accepted, 1000) << "the damage left enough documents whole to compare their events";
}

// A part of a text read in place: the entries of an array up to its closing bracket, and a text
// with a stretch left out.
TEST(LexiconJsonReader, ReadsPartsOfATextInPlace) {
  const std::string text = R"({"signs": [{"a": 1}, {"b": [2]}, "c"], "x": 3})";
  const std::size_t comma = text.find(", {\"b\"");
  const std::size_t close = text.find("], \"x\"");
  {
    Recorder recorder;
    json::Reader<Recorder> reader(text, recorder);
    ASSERT_TRUE(reader.elements(comma + 1, close));
    EXPECT_EQ(recorder.events,
              (std::vector<std::string>{"{", "key b", "[", "uint 2", "]", "}", "string c", "]"}));
    EXPECT_FALSE(json::Reader<Recorder>(text, recorder).elements(comma + 1, close - 1))
        << "the array must close where it was said to";
  }
  {
    Recorder recorder;
    json::Reader<Recorder> reader(text, recorder);
    reader.skip(comma, close);
    ASSERT_TRUE(reader.document());
    EXPECT_EQ(byNlohmann(R"({"signs": [{"a": 1}], "x": 3})").events, recorder.events);
  }
}

TEST(LexiconJsonReader, TheStoredDocumentOfASignIsItsTextWithoutTheLexiconsMembers) {
  const std::string entry = R"( {
      "keywords": [{"word": "easy", "weight": 0.50}],
      "format": "signwright.sign/1", "gloss": "EASY \"x\"", "language": "ase",
      "notations": {"stokoe": "B  5"},
      "parts": [ { "kind" : "hold", "duration" : 0.20, "scale": 1E2, "big": 18446744073709551616,
                   "use": {"posture": "caf\u00e9 \\ au lait", "posture": "later"} } ],
      "id": 7, "note": "n", "source": "s", "approximation": true, "related": [],
      "relatedSigns": [] } )";
  const auto stored = signDocumentText(entry);
  ASSERT_TRUE(stored);
  EXPECT_EQ(*stored,
            R"({"format":"signwright.sign/1","gloss":"EASY \"x\"","language":"ase",)"
            R"("parts":[{"kind":"hold","duration":0.20,"scale":1E2,"big":18446744073709551616,)"
            R"("use":{"posture":"caf\u00e9 \\ au lait","posture":"later"}}]})");
  // What the document reader makes of the same entry dumps to text that reads back the same.
  std::string problems;
  const auto read = readLexiconText(R"({"signs": [)" + entry + "]}", problems);
  ASSERT_TRUE(read);
  ASSERT_EQ(read->signs.size(), 1u);
  EXPECT_EQ(Json::parse(*stored), Json::parse(read->signs[0].document.dump()));

  EXPECT_EQ(signDocumentText(R"({"gloss": "A", "gloss": "B"})"), std::nullopt)
      << "a member given twice is left to the document reader";
  EXPECT_EQ(signDocumentText(R"({"glos\u0073": "A"})"), std::nullopt) << "an escaped key";
  EXPECT_EQ(signDocumentText("[1]"), std::nullopt);
  EXPECT_EQ(signDocumentText(" {} "), std::optional<std::string>("{}"));
}

}  // namespace
}  // namespace signwright::lexicon::test
