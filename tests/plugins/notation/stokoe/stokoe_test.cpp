// ASCII-Stokoe: the examples Mandel gives for his notation (GOOD, DEAF, FEEL), syllables,
// compounds, double dez and diacritics, and errors with positions.
#include <gtest/gtest.h>

#include <string>

#include "signwright/notation/stokoe/stokoe.hpp"

namespace st = signwright::stokoe;

namespace {
st::Text parsed(std::string_view text) {
  st::Text out;
  const auto error = st::parse(text, out);
  EXPECT_FALSE(error) << text << ": " << (error ? error->reason : "");
  return out;
}
}  // namespace

TEST(MandelExample, Good) {
  const st::Text text = parsed("l/Bt/x|Ba-/Ba/x");
  ASSERT_EQ(text.signs.size(), 1u);
  ASSERT_EQ(text.signs[0].syllables.size(), 2u);
  const st::Syllable& first = text.signs[0].syllables[0];
  EXPECT_EQ(first.tab.symbol, 'l');
  EXPECT_EQ(st::findSymbol("tab", 'l')->location, "chin");
  ASSERT_EQ(first.dez.size(), 1u);
  EXPECT_EQ(first.dez[0].shape, 'B');
  EXPECT_EQ(first.dez[0].orientation, "t");
  EXPECT_EQ(first.sig.at(0).at(0).symbol, 'x');
  const st::Syllable& second = text.signs[0].syllables[1];
  ASSERT_TRUE(second.tab.hand);
  EXPECT_EQ(second.tab.hand->shape, 'B');
  EXPECT_EQ(second.tab.hand->orientation, "a");
  EXPECT_EQ(second.tab.relation, '-');
  EXPECT_EQ(second.tab.offset, 7u);
  EXPECT_EQ(st::format(text), "l/Bt/x|Ba-/Ba/x");
}

TEST(MandelExample, DeafHasThreeMovementsInTurn) {
  const st::Text text = parsed("c/O</x,t,x");
  const st::Syllable& s = text.signs[0].syllables[0];
  EXPECT_EQ(s.tab.symbol, 'c');
  EXPECT_EQ(s.dez[0].orientation, "<");
  ASSERT_EQ(s.sig.size(), 3u);
  EXPECT_EQ(s.sig[1][0].symbol, 't');
  EXPECT_EQ(st::findSymbol("sig", 't')->movement, "toward");
  EXPECT_EQ(st::format(text), "c/O</x,t,x");
}

TEST(MandelExample, FeelHasTwoMovementsAtOnce) {
  const st::Text text = parsed("[/8t/^x");
  const st::Syllable& s = text.signs[0].syllables[0];
  EXPECT_EQ(s.tab.symbol, '[');
  EXPECT_EQ(s.dez[0].shape, '8');
  ASSERT_EQ(s.sig.size(), 1u);
  ASSERT_EQ(s.sig[0].size(), 2u);
  EXPECT_EQ(s.sig[0][0].symbol, '^');
  EXPECT_EQ(s.sig[0][1].symbol, 'x');
  EXPECT_EQ(st::toJson(text)["signs"][0]["syllables"][0]["tab"]["location"], "chest");
}

TEST(Grammar, ReadsZeroTabDoubleDezDiacriticsAndCompounds) {
  const st::Text text = parsed("/B'aB\"b/z.!,x||Q/5/@");
  ASSERT_EQ(text.signs.size(), 2u);
  const st::Syllable& s = text.signs[0].syllables[0];
  EXPECT_EQ(s.tab.symbol, 0);
  ASSERT_EQ(s.dez.size(), 2u);
  EXPECT_EQ(s.dez[0].diacritics, "'");
  EXPECT_EQ(s.dez[1].diacritics, "\"");
  EXPECT_EQ(s.sig[0][0].diacritics, ".!");
  EXPECT_EQ(text.signs[1].syllables[0].tab.symbol, 'Q');
  EXPECT_EQ(st::format(text), "/B'aB\"b/z.!,x||Q/5/@");
}

TEST(SyntaxErrors, NameThePositionAndTheReason) {
  struct Case {
    std::string text;
    std::size_t offset;
    std::string reason;
  };
  const Case cases[] = {
      {"", 0, "the text is empty: a sign is TAB/DEZ/SIG"},
      {"l", 1, "expected '/' between the tab and the dez"},
      {"Z/B/x", 0, "'Z' is not a tab (location): Q h u m l c k [ \\ j a b or a base hand"},
      {"l/Z/x", 2, "'Z' is not a hand shape (A B 5 C E F G H I K L O R V W X Y 3 8)"},
      {"l//x", 2, "expected a dez (a hand shape: A B 5 C E F G H I K L O R V W X Y 3 8)"},
      {"l/BBB/x", 4, "a sign has at most two dez"},
      {"l/Btaf/x", 5, "a dez takes at most two orientation marks"},
      {"l/B", 3, "expected '/' between the dez and the sig"},
      {"l/B/", 4, "expected a sig (movement) after the second '/'"},
      {"l/B/x,", 6, "',' (then) needs a sig after it"},
      {"l/B/,x", 4, "',' (then) needs a sig before it"},
      {"l/B/.x", 4, "'.' marks a sig: write it right after one"},
      {"l/B/xQ", 5, "'Q' is not a sig (movement) symbol"},
      {"l/B/x|", 6, "expected a syllable after the '|'"},
      {"l/B?/x", 3, "'?' is not a diacritic or orientation of the dez, nor the '/' before the sig"},
  };
  for (const Case& c : cases) {
    st::Text out;
    const auto error = st::parse(c.text, out);
    ASSERT_TRUE(error) << c.text;
    EXPECT_EQ(error->offset, c.offset) << c.text;
    EXPECT_EQ(error->reason, c.reason) << c.text;
  }
}

TEST(Inventory, SaysWhereEverySymbolComesFrom) {
  ASSERT_FALSE(st::allSymbols().empty());
  for (const st::SymbolInfo& info : st::allSymbols()) {
    EXPECT_FALSE(info.meaning.empty()) << info.text;
    EXPECT_TRUE(info.source == "stokoe1960" || info.source == "mandel1993" ||
                info.source == "signwright")
        << info.text << " " << info.source;
    if (info.category == "tab") {
      EXPECT_FALSE(info.location.empty()) << info.text;
    }
    if (info.category == "sig") {
      EXPECT_FALSE(info.movement.empty()) << info.text;
    }
  }
}
