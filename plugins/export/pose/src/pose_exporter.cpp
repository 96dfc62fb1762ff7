// The exporter: a clip's postures as a pose-format file of MediaPipe Holistic's landmarks.
#include <algorithm>

#include <glm/geometric.hpp>

#include "signwright/export/export_common.hpp"
#include "signwright/export_pose/pose_export.hpp"

namespace signwright::exporting::pose {
namespace {

constexpr std::size_t kDims = 3;  // X, Y, Z (C is the confidence)

// Component offsets in a frame's points.
constexpr std::size_t kPoseAt = 0;
constexpr std::size_t kFaceAt = kPoseAt + kPosePoints;
constexpr std::size_t kLeftAt = kFaceAt + kFacePoints;
constexpr std::size_t kRightAt = kLeftAt + kHandPoints;
constexpr std::size_t kWorldAt = kRightAt + kHandPoints;
static_assert(kWorldAt + kPosePoints == kHolisticPoints);

// One frame's values: image components in pixels with MediaPipe's relative depth, the world
// component in metres on the camera's axes from the hips' centre.
class FrameWriter {
 public:
  FrameWriter(std::span<float> data, std::span<float> confidence, const ImageProjection& camera,
              float width)
      : data_(data), confidence_(confidence), camera_(camera), width_(width) {}

  // Points [at, at + points.size()) in pixels. Z is MediaPipe's relative depth, as pose-format
  // files keep it: the depth relative to `reference` in the scale of x normalised by the image
  // width (pixels per metre at the reference's depth, or at the point's own when the reference is
  // behind the camera, divided by the width). A point behind the camera, or not placed, has
  // confidence 0 and position 0.
  void image(std::size_t at, std::span<const glm::vec3> points, glm::vec3 reference,
             std::span<const bool> placed = {}) {
    const float referenceDepth = camera_.depth(reference);
    const bool referenceVisible = camera_.visible(reference);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!(placed.empty() || placed[i]) || !camera_.visible(points[i])) continue;  // zero already
      const float depth = camera_.depth(points[i]);
      const float zScale =
          camera_.pixelsPerMetre(referenceVisible ? referenceDepth : depth) / width_;
      const glm::vec2 p = camera_.pixel(points[i]);
      float* out = &data_[(at + i) * kDims];
      out[0] = p.x;
      out[1] = p.y;
      out[2] = (depth - referenceDepth) * zScale;
      confidence_[at + i] = 1.0f;
    }
  }

  void world(std::size_t at, std::span<const glm::vec3> points, glm::vec3 origin,
             std::span<const bool> placed) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!placed[i]) continue;
      const glm::vec3 d = points[i] - origin;
      float* out = &data_[(at + i) * kDims];
      out[0] = glm::dot(d, camera_.right());
      out[1] = glm::dot(d, camera_.down());
      out[2] = glm::dot(d, camera_.forward());
      confidence_[at + i] = 1.0f;
    }
  }

 private:
  std::span<float> data_, confidence_;
  const ImageProjection& camera_;
  float width_;
};

glm::vec3 centroid(std::span<const glm::vec3> points) {
  glm::vec3 sum(0.0f);
  for (const glm::vec3& p : points) sum += p;
  return sum / static_cast<float>(std::max<std::size_t>(points.size(), 1));
}

class PoseExporter final : public plugin::Exporter {
 private:
  std::vector<plugin::ExportKind> doKinds() const noexcept override {
    plugin::ExportKind kind;
    kind.file = {.id = "pose",
                 .name = "pose-format (MediaPipe Holistic landmarks)",
                 .extensions = {".pose"},
                 .mediaType = "application/octet-stream",
                 .documentFormats = {"signwright.posture/1", "signwright.gesture/1",
                                     "signwright.sign/1", "signwright.text/1"}};
    kind.input = plugin::ExportInput::Motion;
    kind.destination = plugin::ExportDestination::File;
    return {kind};
  }

  Status doWriteMotion(const plugin::ExportClip& clip, const plugin::ExportKind&,
                       const std::filesystem::path& path,
                       plugin::ExportMonitor& monitor) noexcept override {
    return plugin::guarded("pose export", [&]() -> Status {
      auto landmarker = HolisticLandmarker::of(*clip.bodyModel);
      if (!landmarker.ok()) return landmarker.error();
      const std::size_t frames = clip.postures.size();
      std::vector<float> data(frames * kHolisticPoints * kDims, 0.0f);
      std::vector<float> confidence(frames * kHolisticPoints, 0.0f);
      HolisticFrame frame;
      for (std::size_t f = 0; f < frames; ++f) {
        if (monitor.cancelled()) return Error{"cancelled"};
        if (Status placed = landmarker->place(clip.postures[f], frame); !placed.ok()) return placed;
        const ImageProjection camera(clip.cameras[f], clip.width, clip.height);
        FrameWriter out(
            std::span<float>(data).subspan(f * kHolisticPoints * kDims, kHolisticPoints * kDims),
            std::span<float>(confidence).subspan(f * kHolisticPoints, kHolisticPoints), camera,
            static_cast<float>(clip.width));
        out.image(kPoseAt, frame.pose, frame.hipsCentre, frame.posePlaced);
        if (!frame.face.empty()) out.image(kFaceAt, frame.face, centroid(frame.face));
        out.image(kLeftAt, frame.leftHand, frame.leftHand[0]);
        out.image(kRightAt, frame.rightHand, frame.rightHand[0]);
        out.world(kWorldAt, frame.pose, frame.hipsCentre, frame.posePlaced);
        monitor.progress(f + 1, frames);
      }
      PoseHeader header;
      header.width = static_cast<std::uint16_t>(clip.width);
      header.height = static_cast<std::uint16_t>(clip.height);
      header.depth = 0;
      header.components = holisticComponents();
      return writeWholeFile(path,
                            encodePoseFile(header, static_cast<float>(clip.fps),
                                           static_cast<std::uint32_t>(frames), data, confidence));
    });
  }
};

}  // namespace

std::unique_ptr<plugin::Exporter> makePoseExporter() {
  return std::make_unique<PoseExporter>();
}

}  // namespace signwright::exporting::pose
