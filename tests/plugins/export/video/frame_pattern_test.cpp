// The PNG sequence's file name patterns.
#include "signwright/export_video/frame_pattern.hpp"

#include <gtest/gtest.h>

namespace signwright::export_video {
namespace {

TEST(FramePattern, NumbersAreWrittenWithTheConversionsWidth) {
  EXPECT_EQ(frameFileName("frame_%05d.png", 0), "frame_00000.png");
  EXPECT_EQ(frameFileName("frame_%05d.png", 123), "frame_00123.png");
  EXPECT_EQ(frameFileName("f%d.png", 7), "f7.png");
  EXPECT_EQ(frameFileName("f%3i.png", 7), "f  7.png");
  EXPECT_EQ(frameFileName("100%%-%04u.png", 42), "100%-0042.png");
  EXPECT_EQ(frameFileName("%02d", 1234), "1234");
}

TEST(FramePattern, GoodPatternsPass) {
  for (const char* pattern : {"frame_%05d.png", "%d.png", "a%%b%9d.png", "x-%0d"}) {
    EXPECT_TRUE(checkFramePattern(pattern).ok()) << pattern;
  }
}

TEST(FramePattern, BadPatternsAreRefusedSayingWhy) {
  auto why = [](const char* pattern) {
    Status checked = checkFramePattern(pattern);
    EXPECT_FALSE(checked.ok()) << pattern;
    return checked.ok() ? std::string() : checked.error().message;
  };
  EXPECT_NE(why("frame.png").find("no frame number conversion"), std::string::npos);
  EXPECT_NE(why("%d_%d.png").find("more than one"), std::string::npos);
  EXPECT_NE(why("frame_%s.png").find("not an integer conversion"), std::string::npos);
  EXPECT_NE(why("frame_%5.png").find("not an integer conversion"), std::string::npos);
  EXPECT_NE(why("frame_%-5d.png").find("not an integer conversion"), std::string::npos);
  EXPECT_NE(why("frame_%10d.png").find("more than 9"), std::string::npos);
  EXPECT_NE(why("sub/frame_%d.png").find("a path"), std::string::npos);
  EXPECT_NE(why("50%").find("not an integer conversion"), std::string::npos);
  EXPECT_EQ(why(""), "option pattern: empty");
  EXPECT_EQ(why("frame.png").rfind("option pattern: ", 0), 0u);
}

}  // namespace
}  // namespace signwright::export_video
