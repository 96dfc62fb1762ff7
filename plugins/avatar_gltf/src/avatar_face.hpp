#pragma once
// A file avatar's face: the canonical facial features (head.facialID with head.facialDegree,
// head.rEyeID, head.lEyeID, head.mouthID) shown through the file's VRM expressions (VRMC_vrm 1.0
// `expressions`, VRM 0.x `blendShapeMaster`), ARKit-named blend shapes or any morph targets, by the
// map in data/face_map.json; and the eyes' direction (head.gazeTurnA, head.gazeRaiseA) through the
// file's VRM lookAt (bone or expression type, with its range maps).

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::avatar {

// The features a posture asks of a face, in this order (face_map.json's channel names).
std::span<const std::string_view> faceChannelNames();
// Each channel's weight for the posture (expressions up to 1.2, the rest up to 1).
void faceChannelWeights(const Posture& posture, std::span<float> weights);

struct FaceMapAlternative {
  std::string source;
  std::string expression;                            // a VRM expression's name, or empty
  std::vector<std::pair<std::string, float>> names;  // else morph targets (or expressions)
};

struct FaceMap {
  std::vector<std::vector<FaceMapAlternative>> channels;         // faceChannelNames() order
  std::vector<std::pair<std::string, std::string>> vrm0Presets;  // 0.x preset -> 1.0 name
};

Result<FaceMap> parseFaceMap(std::string_view text);
const FaceMap& defaultFaceMap();  // data/face_map.json, read once

enum class LookAtKind { None, Bone, Expression };

// One VRM lookAt range map: an angle up to `inputMax` degrees maps linearly onto `outputScale`
// (degrees for bones, a weight for expressions), and stays there beyond.
struct RangeMap {
  float inputMax = 90.0f;
  float outputScale = 10.0f;
  float map(float degrees) const;
};

struct LookAt {
  LookAtKind kind = LookAtKind::None;
  RangeMap horizontalInner, horizontalOuter, verticalDown, verticalUp;
};

class AvatarFace {
 public:
  // Reads the document's VRM expressions and lookAt and resolves every channel of `map` against
  // them and the scene's morph target names (`morphNames`, the glTF targets' names as the scene
  // reader gave them). An error says what in the document is broken.
  static Result<AvatarFace> read(const nlohmann::json& document,
                                 std::span<const std::string> morphNames, const FaceMap& map);

  // The weight of each morph target (morphNames order) for the posture's facial fields and, with
  // an expression lookAt, its gaze.
  void morphWeights(const Posture& posture, std::span<float> weights) const;

  const LookAt& lookAt() const { return lookAt_; }
  // The eyes' turn (degrees about the head's up axis, + toward the signer's left) and raise
  // (+ up) for a bone lookAt: [0] right eye, [1] left eye.
  std::array<std::pair<float, float>, 2> eyeAngles(const Posture& posture) const;

  // The channels the file has no alternative for, and which alternative each other one uses.
  const std::vector<std::string>& lacking() const { return lacking_; }
  std::string channelSource(std::string_view channel) const;
  const std::vector<std::string>& expressionNames() const { return expressionNames_; }

 private:
  enum class Override { None, Block, Blend };
  struct Expression {
    std::string name;
    std::vector<std::pair<std::size_t, float>> binds;  // morph index, weight
    bool binary = false;
    Override blink = Override::None, lookAt = Override::None, mouth = Override::None;
  };
  struct Drive {
    bool expression = false;
    std::size_t index = 0;  // into expressions_ or the morph names
    float weight = 1.0f;
  };
  std::vector<Expression> expressions_;
  std::vector<std::string> expressionNames_;
  std::vector<std::vector<Drive>> channels_;
  std::vector<std::string> sources_;  // per channel, "" when lacking
  std::vector<std::string> lacking_;
  std::array<int, 4> look_{-1, -1, -1, -1};  // lookLeft, lookRight, lookUp, lookDown expressions
  LookAt lookAt_;
};

}  // namespace signwright::avatar
