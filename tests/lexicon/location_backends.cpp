// Location queries with counts on both backends: every posture of a random set found by exactly
// the queries its classes match, counted, and paged in location order.
#include <random>
#include <set>

#include "backend_fixture.hpp"
#include "signwright/kernel/forward_kinematics.hpp"

namespace signwright::lexicon::test {
namespace {

class LocationQueries : public BackendTest {};

std::vector<PostureEntry> randomPostures(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> swing(-20, 120), raise(-20, 100), rotate(-60, 60),
      bend(0, 140);
  std::vector<PostureEntry> postures;
  for (std::size_t i = 0; i < count; ++i) {
    PostureEntry entry;
    entry.name = "p" + std::to_string(i);
    for (Side side : {Side::Right, Side::Left}) {
      const bool right = side == Side::Right;
      entry.posture[right ? Dof::rShoulder_swingA : Dof::lShoulder_swingA] = swing(rng);
      entry.posture[right ? Dof::rShoulder_raiseA : Dof::lShoulder_raiseA] = raise(rng);
      entry.posture[right ? Dof::rShoulder_rotateA : Dof::lShoulder_rotateA] = rotate(rng);
      entry.posture[right ? Dof::rForearm_bendA : Dof::lForearm_bendA] = bend(rng);
    }
    postures.push_back(std::move(entry));
  }
  return postures;
}

TEST_P(LocationQueries, CountAndListExactlyTheMatchingPostures) {
  LexiconStore& lexicon = *lexicon_;
  LexiconContent content;
  content.postures = randomPostures(600, 7);
  ASSERT_TRUE(lexicon.importContent(content));

  std::vector<LocationClasses> classes;
  for (PostureEntry& entry : content.postures) {
    fillComputedFields(entry.posture);
    classes.push_back(classifyLocations(entry.posture.computed));
  }
  std::vector<LocationQuery> queries(4);
  // The dissertation's example (figure 6.3b): right hand [All, Far, Low], right elbow Mid, left
  // hand [All, Mid, Mid], left elbow All.
  queries[1].side(Side::Right).depth = DepthClass::Far;
  queries[1].side(Side::Right).height = HeightClass::Low;
  queries[1].side(Side::Right).elbowHeight = HeightClass::Mid;
  queries[1].side(Side::Left).depth = DepthClass::Mid;
  queries[1].side(Side::Left).height = HeightClass::Mid;
  queries[2].side(Side::Right).height = HeightClass::High;
  queries[3].side(Side::Left).across = AcrossClass::Far;
  queries[3].side(Side::Right).elbowHeight = HeightClass::Low;
  for (const LocationQuery& query : queries) {
    std::set<std::string> expected;
    for (std::size_t i = 0; i < classes.size(); ++i) {
      if (query.matches(classes[i])) expected.insert(content.postures[i].name);
    }
    auto result = lexicon.findPostures(query, 1000);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->count, static_cast<std::int64_t>(expected.size()));
    std::set<std::string> listed;
    for (const PostureMatch& match : result->postures) {
      listed.insert(match.name);
      EXPECT_TRUE(query.matches(match.locations)) << match.name;
    }
    EXPECT_EQ(listed, expected);
  }
  EXPECT_EQ(lexicon.findPostures(queries[0], 10)->count, 600);
  // Pages: limit and offset walk the same order.
  auto first = *lexicon.findPostures(queries[0], 5, 0);
  auto second = *lexicon.findPostures(queries[0], 5, 5);
  ASSERT_EQ(first.postures.size(), 5u);
  ASSERT_EQ(second.postures.size(), 5u);
  EXPECT_NE(first.postures[4].name, second.postures[0].name);
  EXPECT_LE(locationKey(first.postures[4].locations), locationKey(second.postures[0].locations));
}

SIGNWRIGHT_BOTH_BACKENDS(LocationQueries);

}  // namespace
}  // namespace signwright::lexicon::test
