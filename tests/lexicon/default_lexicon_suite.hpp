#pragma once
// A test suite over the default lexicon the build compiles from lexicon/data: the file opened
// read only (its integrity checked) and its content exported, once per suite.
#include <gtest/gtest.h>

#include "signwright/lexicon/lexicon.hpp"

namespace signwright::lexicon::test {

class DefaultLexiconSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    OpenOptions options;
    options.readOnly = true;
    options.verifyIntegrity = true;
    auto opened = Lexicon::open(SIGNWRIGHT_DEFAULT_LEXICON_FILE, options);
    ASSERT_TRUE(opened) << opened.error().message;
    lexicon_ = new Lexicon(std::move(opened).value());
    auto exported = lexicon_->exportContent();
    ASSERT_TRUE(exported) << exported.error().message;
    content_ = new LexiconContent(std::move(exported).value());
  }
  static void TearDownTestSuite() {
    delete content_;
    delete lexicon_;
    content_ = nullptr;
    lexicon_ = nullptr;
  }
  static inline Lexicon* lexicon_ = nullptr;
  static inline LexiconContent* content_ = nullptr;
};

}  // namespace signwright::lexicon::test
