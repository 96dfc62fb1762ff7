// The kernel's JSON reading toolkit: the paths and wording of every problem, typed members with
// their ranges and defaults, unknown keys, and the one DOF range check.
#include "signwright/kernel/json_reader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace signwright {
namespace {

using Json = nlohmann::ordered_json;

TEST(JsonReader, NamesWhatAValueIs) {
  EXPECT_EQ(jsonTypeName(Json::object()), "an object");
  EXPECT_EQ(jsonTypeName(Json::array()), "an array");
  EXPECT_EQ(jsonTypeName(Json("x")), "a string");
  EXPECT_EQ(jsonTypeName(Json(true)), "a boolean");
  EXPECT_EQ(jsonTypeName(Json(nullptr)), "null");
  EXPECT_EQ(jsonTypeName(Json(1)), "a number");
  EXPECT_EQ(jsonTypeName(Json(-1)), "a number");
  EXPECT_EQ(jsonTypeName(Json(1.5)), "a number");
  EXPECT_EQ(jsonTypeName(nlohmann::json::array()), "an array") << "the unordered kind too";
}

TEST(JsonReader, BuildsPaths) {
  EXPECT_EQ(jsonMemberPath("", "format"), "format");
  EXPECT_EQ(jsonMemberPath("rHand", "index"), "rHand.index");
  EXPECT_EQ(jsonItemPath("handConfigurations", 3), "handConfigurations[3]");
  EXPECT_EQ(jsonMemberPath(jsonItemPath("handConfigurations", 3), "hand"),
            "handConfigurations[3].hand");
}

TEST(JsonReader, CollectsOneProblemPerLine) {
  std::string sink = "earlier: problem";
  JsonProblems problems(sink, "keyframes[2].posture.");
  const std::size_t before = problems.count();
  problems.add("rHand.index.pipFE", "170 is outside [-12, 101]");
  problems.expected("head.nodA", "a number", Json(true));
  problems.addLines("a: one\nb: two");
  EXPECT_GT(problems.count(), before);
  EXPECT_EQ(sink,
            "earlier: problem\n"
            "keyframes[2].posture.rHand.index.pipFE: 170 is outside [-12, 101]\n"
            "keyframes[2].posture.head.nodA: expected a number, found a boolean\n"
            "a: one\nb: two")
      << "the prefix is for paths given to add, not for lines that carry their own";
  EXPECT_FALSE(problems.status().ok());
  EXPECT_EQ(problems.status().error().message, sink);

  JsonProblems own;
  EXPECT_TRUE(own.empty());
  EXPECT_TRUE(own.status().ok());

  std::string lines;
  appendProblems(lines, "signs[1].", "parts[0]: x\nparts[2]: y");
  EXPECT_EQ(lines, "signs[1].parts[0]: x\nsigns[1].parts[2]: y");
}

TEST(JsonReader, PrintsNumbersAsTheSchemaDoes) {
  EXPECT_EQ(outsideMessage(170.0, -12.0, 101.0), "170 is outside [-12, 101]");
  EXPECT_EQ(outsideMessage(4.36, -4.35, 4.35), "4.36 is outside [-4.35, 4.35]");
  EXPECT_EQ(outsideMessage(0.0, 0.0, 1.0, /*minOpen=*/true), "0 is outside (0, 1]");
  EXPECT_EQ(outsideMessage(std::int64_t{9}, 0, 6), "9 is outside [0, 6]");
}

TEST(JsonReader, ChecksADofAgainstItsSchemaLimits) {
  EXPECT_EQ(checkDofValue(Dof::rHand_index_pipFE, 170.0), "170 is outside [-12, 101]");
  EXPECT_EQ(checkDofValue(Dof::rHand_index_pipFE, 101.0), std::nullopt);
  EXPECT_EQ(checkDofValue(Dof::rHand_index_pipFE, -12.0), std::nullopt);
  // insideLimits compares as stored floats: the limit as printed is inside.
  const DofInfo& info = dofInfo(Dof::rHand_index_pipFE);
  EXPECT_EQ(checkDofValue(Dof::rHand_index_pipFE, std::stod(formatFloat(info.max))), std::nullopt);
  // Static limits off: an angle may leave its range but not a full turn; a length keeps its range.
  EXPECT_EQ(checkDofValue(Dof::rHand_index_pipFE, 170.0, /*staticLimitsOff=*/true), std::nullopt);
  EXPECT_EQ(checkDofValue(Dof::rHand_index_pipFE, 400.0, true), "400 is outside [-360, 360]");
  EXPECT_EQ(checkDofValue(Dof::center_y, 200.0, true), "200 is outside [-100, 100]");
  EXPECT_NE(checkDofValue(Dof::rHand_index_pipFE, std::nan("")), std::nullopt);

  JsonProblems problems;
  EXPECT_EQ(readDofValue(Json(45.5), Dof::rHand_index_pipFE, "pipFE", problems), 45.5f);
  EXPECT_EQ(readDofValue(Json("45"), Dof::rHand_index_pipFE, "pipFE", problems), std::nullopt);
  EXPECT_EQ(readDofValue(Json(170), Dof::rHand_index_pipFE, "pipFE", problems), std::nullopt);
  EXPECT_EQ(problems.text(),
            "pipFE: expected a number, found a string\npipFE: 170 is outside [-12, 101]");
}

TEST(JsonReader, ReadsNumbersAndIntegersInTheirRanges) {
  JsonProblems problems;
  EXPECT_EQ(readJsonNumber(Json(0.5), "w", problems, 0.0, 1.0, /*minOpen=*/true), 0.5);
  EXPECT_EQ(readJsonNumber(Json(0), "w", problems, 0.0, 1.0, true), std::nullopt);
  EXPECT_EQ(readJsonNumber(Json(0), "x", problems, 0.0, 1.0), 0.0) << "a closed limit is inside";
  EXPECT_EQ(readJsonInteger(Json(3), "id", problems, 0, 6), 3);
  EXPECT_EQ(readJsonInteger(Json(2.5), "id", problems, 0, 6), std::nullopt);
  EXPECT_EQ(readJsonInteger(Json("2"), "id", problems, 0, 6), std::nullopt);
  EXPECT_EQ(readJsonInteger(Json(-1), "id", problems, 0, 6), std::nullopt);
  EXPECT_EQ(problems.text(),
            "w: 0 is outside (0, 1]\n"
            "id: expected an integer, found a fraction\n"
            "id: expected an integer, found a string\n"
            "id: -1 is outside [0, 6]");
}

TEST(JsonReader, ReadsTypedMembersAndRefusesUnknownKeys) {
  const Json object = Json::parse(R"({"name": "B", "weight": 1.5, "count": 2, "flag": "yes",
                                      "list": {}, "empty": "", "typo": 1, "locations": {}})");
  JsonProblems problems;
  JsonObjectReader reader(object, "signs[0]", problems);
  EXPECT_EQ(reader.string("name", JsonObjectReader::Required), "B");
  EXPECT_EQ(reader.string("gloss", JsonObjectReader::Required), std::nullopt);
  EXPECT_EQ(reader.string("note", JsonObjectReader::Optional), std::nullopt)
      << "a missing optional member keeps the caller's default, silently";
  EXPECT_EQ(reader.string("empty", JsonObjectReader::Optional), std::nullopt);
  EXPECT_EQ(reader.string("empty", JsonObjectReader::Optional, /*nonEmpty=*/false), "");
  EXPECT_EQ(reader.number("weight", 0.0, 1.0), std::nullopt);
  EXPECT_EQ(reader.integer("count", 0, 5), 2);
  EXPECT_EQ(reader.boolean("flag"), std::nullopt);
  EXPECT_EQ(reader.array("list"), nullptr);
  EXPECT_EQ(reader.object("list") != nullptr, true);
  EXPECT_TRUE(reader.failed());
  reader.rejectUnknown({"locations"});
  EXPECT_EQ(problems.text(),
            "signs[0].gloss: missing\n"
            "signs[0].empty: must not be empty\n"
            "signs[0].weight: 1.5 is outside [0, 1]\n"
            "signs[0].flag: expected true or false, found a string\n"
            "signs[0].list: expected an array, found an object\n"
            "signs[0].typo: unknown field");

  // An item of a list makes its path only for a problem.
  const Json word = Json::parse(R"({"word": 1})");
  JsonObjectReader item(word, reader, "keywords", 4, problems);
  EXPECT_EQ(item.path(), "signs[0].keywords[4]");
  EXPECT_EQ(item.string("word", JsonObjectReader::Required), std::nullopt);
  EXPECT_NE(problems.text().find("signs[0].keywords[4].word: expected a string, found a number"),
            std::string::npos);

  JsonProblems more;
  rejectUnknownKeys(Json::parse(R"({"a": 1, "b": 2})"), "x", {"a"}, more);
  EXPECT_EQ(more.text(), "x.b: unknown field");
}

TEST(JsonReader, ReadsADocumentAndTheHeaderOfADataFile) {
  JsonProblems problems;
  EXPECT_EQ(parseJsonDocument("{", problems), std::nullopt);
  EXPECT_EQ(problems.text().rfind("(document): not valid JSON: ", 0), 0u) << problems.text();

  JsonProblems none;
  const auto document = parseJsonDocument(R"({"format": "x/2", "sources": {"a": "A", "b": ""},
      "group": {"source": "c", "value": 1}})",
                                          none);
  ASSERT_TRUE(document);
  JsonProblems found;
  JsonObjectReader reader(*document, "", found);
  const auto sources = readDataFileHeader(reader, "x/1");
  EXPECT_EQ(sources, std::vector<std::string>{"a"});
  JsonObjectReader group((*document)["group"], "group", found);
  EXPECT_EQ(readDataSource(group, sources), std::nullopt);
  EXPECT_EQ(found.text(),
            "format: expected \"x/1\"\n"
            "sources.b: expected the source's description\n"
            "group.source: \"c\" is not in \"sources\"");
}

// ---- Limits of a document (jsonLimitProblem) --------------------------------------------------

TEST(JsonLimits, DeepNestingIsRefusedAtTheBracketThatGoesTooDeep) {
  EXPECT_EQ(jsonLimitProblem(std::string(64, '[') + std::string(64, ']')), std::nullopt);
  EXPECT_EQ(jsonLimitProblem(std::string(200000, '[')),
            "(document): arrays and objects nested deeper than 64 at offset 64");
  std::string objects;
  for (int i = 0; i < 100; ++i) objects += "{\"a\": ";
  EXPECT_EQ(
      jsonLimitProblem(objects),
      "(document): arrays and objects nested deeper than 64 at offset " + std::to_string(64 * 6));
  EXPECT_EQ(jsonLimitProblem("[[[[", {.maxBytes = 0, .maxDepth = 3}),
            "(document): arrays and objects nested deeper than 3 at offset 3");
  // Brackets inside strings do not count; a byte order mark is passed over.
  EXPECT_EQ(jsonLimitProblem("\xEF\xBB\xBF[\"" + std::string(100, '[') + "\"]"), std::nullopt);
  EXPECT_NE(jsonLimitProblem("\xEF\xBB\xBF" + std::string(100, '[')), std::nullopt);
  // ... and comments, for the readers that allow them.
  EXPECT_NE(jsonLimitProblem("// [\n/* { */" + std::string(100, '[')), std::nullopt);
}

TEST(JsonLimits, ADocumentLargerThanTheLimitIsRefusedBeforeItIsRead) {
  EXPECT_EQ(jsonLimitProblem(std::string(3u << 20, ' '), {.maxBytes = 2u << 20}),
            "(document): 3145728 bytes, more than the 2 MiB a document may have");
  EXPECT_EQ(jsonLimitProblem(std::string(3u << 20, ' '), {.maxBytes = 0}), std::nullopt);
}

TEST(JsonLimits, NumbersBeyondADoubleDuplicateKeysAndNulsAreRefusedWithTheirPath) {
  EXPECT_EQ(jsonLimitProblem(R"({"rForearm": {"bendA": 1e999}})"),
            "rForearm.bendA: the number 1e999 is too large");
  EXPECT_EQ(jsonLimitProblem(R"({"keyframes": [{"time": 0}, {"time": -1E+999}]})"),
            "keyframes[1].time: the number -1E+999 is too large");
  const std::string digits(1000000, '7');
  const auto many = jsonLimitProblem("[" + digits + "]");
  ASSERT_TRUE(many);
  EXPECT_EQ(many->rfind("[0]: the number 7777", 0), 0u) << *many;
  EXPECT_LT(many->size(), 120u) << "the number is quoted shortened";
  EXPECT_EQ(jsonLimitProblem("[1e-999, 0.5, -0, 18446744073709551616]"), std::nullopt)
      << "what a double holds (or rounds to 0) is a number";
  EXPECT_EQ(jsonLimitProblem(R"({"gloss": "A", "parts": [], "gloss": "B"})"),
            "gloss: the key appears twice in its object");
  EXPECT_EQ(jsonLimitProblem(R"({"a": {"x": 1, "\u0078": 2}})"),
            "a.x: the key appears twice in its object")
      << "keys compare as the text they stand for";
  std::string wide = "{";
  for (int i = 0; i < 100; ++i) wide += "\"k" + std::to_string(i) + "\": 0, ";
  EXPECT_EQ(jsonLimitProblem(wide + "\"k7\": 1}"), "k7: the key appears twice in its object");
  EXPECT_EQ(jsonLimitProblem(R"([{"a": 1}, {"a": 2}])"), std::nullopt) << "other objects";
  // Escaped keys at every level of a deep document, compared after the levels below were read
  // (found by fuzz_sign: the decoded keys once moved with the levels' records).
  std::string nested;
  for (int i = 0; i < 60; ++i) nested += "{\"\\u00" + std::to_string(41 + i % 9) + "x\": ";
  nested += "0";
  for (int i = 59; i >= 0; --i) nested += ", \"" + std::string(1, char('A' + i % 9)) + "x\": 1}";
  const auto twice = jsonLimitProblem(nested);
  ASSERT_TRUE(twice);
  EXPECT_EQ(twice->rfind("Ax.Bx.Cx.", 0), 0u) << *twice;
  EXPECT_NE(twice->find("Fx: the key appears twice in its object"), std::string::npos) << *twice;
  EXPECT_EQ(jsonLimitProblem(R"({"signs": [{"gloss": "HO\u0000USE"}]})"),
            "signs[0].gloss: holds \\u0000, which no text may");
  EXPECT_EQ(jsonLimitProblem(R"({"a\u0000": 1})"),
            "a\\u0000: the key holds \\u0000, which no text may");
}

TEST(JsonLimits, ParseJsonDocumentChecksThemAndCapsWhatItQuotes) {
  JsonProblems problems;
  EXPECT_FALSE(parseJsonDocument(std::string(100000, '['), problems));
  EXPECT_EQ(problems.text(), "(document): arrays and objects nested deeper than 64 at offset 64");
  // An invalid string of a megabyte is quoted by its first bytes only.
  JsonProblems invalid;
  EXPECT_FALSE(parseJsonDocument("[\"" + std::string(1 << 20, 'x') + "\n\"]", invalid));
  EXPECT_LT(invalid.text().size(), 600u) << invalid.text().substr(0, 600);
  EXPECT_NE(invalid.text().find("more bytes)"), std::string::npos) << invalid.text();
  EXPECT_EQ(capQuoted("short"), "short");
  EXPECT_EQ(capQuoted(std::string(10, 'a'), 4), "aaaa... (6 more bytes)");
  EXPECT_EQ(capQuoted("\xC3\xA9\xC3\xA9", 3), "\xC3\xA9... (2 more bytes)") << "at a character";
}

}  // namespace
}  // namespace signwright
