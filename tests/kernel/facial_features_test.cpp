// The feature codes of head.rEyeID, head.lEyeID and head.mouthID, component by component.
#include <gtest/gtest.h>

#include "signwright/kernel/facial_features.hpp"

namespace signwright {
namespace {

TEST(FacialFeatures, EyeCodesAreTenTimesTheBrowPlusTheLid) {
  EXPECT_EQ(decodeEyeFeature(0), (EyeFeature{Brow::Neutral, Lid::Open}));
  EXPECT_EQ(decodeEyeFeature(10), (EyeFeature{Brow::Raised, Lid::Open}));      // yes/no question
  EXPECT_EQ(decodeEyeFeature(22), (EyeFeature{Brow::Furrowed, Lid::Squint}));  // wh-question
  EXPECT_EQ(decodeEyeFeature(3), (EyeFeature{Brow::Neutral, Lid::Closed}));
  for (int brow = 0; brow < 3; ++brow) {
    for (int lid = 0; lid < 4; ++lid) {
      const EyeFeature feature{static_cast<Brow>(brow), static_cast<Lid>(lid)};
      EXPECT_EQ(decodeEyeFeature(encodeEyeFeature(feature)), feature) << brow << lid;
    }
  }
}

TEST(FacialFeatures, MouthCodesAreCheeksOpeningAndLips) {
  EXPECT_EQ(decodeMouthFeature(1), (MouthFeature{Lips::Rounded, MouthOpening::Closed}));  // "oo"
  EXPECT_EQ(decodeMouthFeature(20), (MouthFeature{Lips::Neutral, MouthOpening::Wide}));   // "cha"
  EXPECT_EQ(decodeMouthFeature(11), (MouthFeature{Lips::Rounded, MouthOpening::Half}));   // "o"
  EXPECT_EQ(decodeMouthFeature(100),
            (MouthFeature{Lips::Neutral, MouthOpening::Closed, Cheeks::Puffed}));
  for (int cheeks = 0; cheeks < 2; ++cheeks) {
    for (int opening = 0; opening < 3; ++opening) {
      for (int lips = 0; lips < 4; ++lips) {
        const MouthFeature feature{static_cast<Lips>(lips), static_cast<MouthOpening>(opening),
                                   static_cast<Cheeks>(cheeks)};
        EXPECT_EQ(decodeMouthFeature(encodeMouthFeature(feature)), feature);
      }
    }
  }
}

TEST(FacialFeatures, CodesOutsideTheTablesAreABodyModelsOwn) {
  for (std::int64_t code : {4, 30, 35, 100, -1}) {
    EXPECT_FALSE(decodeEyeFeature(code).has_value()) << code;
  }
  for (std::int64_t code : {4, 30, 200, 1000, -10}) {
    EXPECT_FALSE(decodeMouthFeature(code).has_value()) << code;
  }
}

}  // namespace
}  // namespace signwright
