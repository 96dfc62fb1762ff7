#include "editor_document.hpp"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <algorithm>
#include <cmath>

#include "editor_commands.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/hand_constraint_solver.hpp"
#include "signwright/kernel/json_reader.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace signwright::editor {

using nlohmann::ordered_json;

namespace {

// Times closer than this are the same keyframe time (the gesture's times are typed in
// milliseconds at most).
constexpr double kTimeTolerance = 0.0005;

// A stand-in gloss for a sign that has none yet: the sign document needs a non-empty gloss.
constexpr const char* kUntitledGloss = "UNTITLED";

Posture withComputedFields(Posture posture) {
  fillComputedFields(posture);
  return posture;
}

}  // namespace

Posture sampleNatural(const GestureTrack& track, double seconds) {
  Posture posture = sampleGesture(track, seconds);
  solvePosture(posture);
  fillComputedFields(posture);
  return posture;
}

SignDocument emptySign() {
  SignDocument sign;
  sign.language = "ase";
  return sign;
}

EditorDocument::EditorDocument(QObject* parent)
    : QObject(parent),
      posture_(withComputedFields(Posture::neutral())),
      gesture_(Gesture::makeDefault()),
      sign_(emptySign()) {
  rebuildTrack();
  connect(&undoStack_, &QUndoStack::cleanChanged, this, &EditorDocument::updateModified);
  connect(&undoStack_, &QUndoStack::indexChanged, this, [this] {
    touched();
    updateModified();
  });
}

EditorDocument::~EditorDocument() = default;

bool EditorDocument::modified() const {
  if (undoStack_.isClean()) return false;
  const int clean = undoStack_.cleanIndex();
  if (clean < 0) return true;  // the saved state is no longer on the stack
  // Edits of the Write panel's text (saved in a file of its own) leave the session as it was.
  const int from = std::min(clean, undoStack_.index());
  const int to = std::max(clean, undoStack_.index());
  for (int i = from; i < to; ++i) {
    if (undoStack_.command(i)->id() != kTextCommandId) return true;
  }
  return false;
}

void EditorDocument::updateModified() {
  const bool now = modified();
  if (now == lastModified_) return;
  lastModified_ = now;
  emit modifiedChanged(now);
}

void EditorDocument::touched() {
  ++revision_;
}

int EditorDocument::keyframeAtTime() const {
  for (std::size_t i = 0; i < gesture_.keyframes.size(); ++i) {
    if (std::abs(gesture_.keyframes[i].time - time_) <= kTimeTolerance) return static_cast<int>(i);
  }
  return -1;
}

bool EditorDocument::postureDiffersFromGesture() const {
  const int key = keyframeAtTime();
  const Posture shown = key >= 0 ? gesture_.keyframes[static_cast<std::size_t>(key)].posture
                                 : sampleNatural(*track_, time_);
  for (std::size_t i = 0; i < kDofCount; ++i) {
    if (std::abs(shown.dofs[i] - posture_.dofs[i]) > 1e-3f) return true;
  }
  return shown.fields != posture_.fields || shown.constraintsOff != posture_.constraintsOff;
}

void EditorDocument::setTime(double seconds) {
  if (!std::isfinite(seconds)) return;
  const double clamped = std::clamp(seconds, gesture_.startTime(), gesture_.endTime());
  time_ = clamped;
  const int key = keyframeAtTime();
  // On a keyframe the key itself (not a resampled copy) becomes current.
  setPostureDirect(key >= 0 ? gesture_.keyframes[static_cast<std::size_t>(key)].posture
                            : sampleNatural(*track_, time_));
  emit timeChanged(time_);
}

void EditorDocument::setCamera(ViewId view, const OrbitCamera& camera) {
  if (scene_.camera(view) == camera) return;
  scene_.camera(view) = camera;
  emit sceneChanged();
}

void EditorDocument::editPosture(const Posture& after, const QString& text, int mergeKey) {
  if (after.sameValues(posture_)) return;
  undoStack_.push(new PostureCommand(*this, posture_, after, text, mergeKey, interaction_));
}

void EditorDocument::beginInteraction() {
  if (interaction_ == 0) interaction_ = nextInteraction_++;
}

void EditorDocument::endInteraction() {
  interaction_ = 0;
}

Status EditorDocument::editGesture(const GestureEdit& edit, const QString& text) {
  auto inverse = applyEdit(gesture_, edit);
  if (!inverse.ok()) return inverse.error();
  gestureEdited();
  undoStack_.push(new GestureEditCommand(*this, std::move(inverse).value(), text));
  return {};
}

Status EditorDocument::promoteCurrentPosture() {
  auto inverse = promoteInBetween(gesture_, time_, posture_);
  if (!inverse.ok()) return inverse.error();
  gestureEdited();
  undoStack_.push(
      new GestureEditCommand(*this, std::move(inverse).value(),
                             tr("Promote the in-between at %1 s").arg(time_, 0, 'f', 2)));
  return {};
}

void EditorDocument::replaceGesture(const Gesture& after, const QString& text) {
  undoStack_.push(new GestureReplaceCommand(*this, gesture_, after, text));
}

void EditorDocument::editSign(const SignDocument& after, const QString& text) {
  undoStack_.push(new SignCommand(*this, sign_, after, text));
}

void EditorDocument::editScene(const SceneSettings& after, const QString& text) {
  if (after == scene_) return;
  undoStack_.push(new SceneCommand(*this, scene_, after, text));
}

void EditorDocument::pushCommand(QUndoCommand* command) {
  undoStack_.push(command);
}

void EditorDocument::setPostureDirect(const Posture& posture) {
  posture_ = posture;
  fillComputedFields(posture_);
  emit postureChanged();
}

void EditorDocument::gestureEdited() {
  rebuildTrack();
  time_ = std::clamp(time_, gesture_.startTime(), gesture_.endTime());
  emit gestureChanged();
}

void EditorDocument::setGestureDirect(const Gesture& gesture) {
  gesture_ = gesture;
  gestureEdited();
}

void EditorDocument::setSignDirect(const SignDocument& sign) {
  sign_ = sign;
  emit signChanged();
}

void EditorDocument::setSceneDirect(const SceneSettings& scene) {
  scene_ = scene;
  emit sceneChanged();
}

void EditorDocument::rebuildTrack() {
  auto track = GestureTrack::build(gesture_);
  if (track.ok()) {
    track_ = std::move(track).value();
  } else {
    // Every edit keeps the gesture valid; an invalid one can only come from a broken session
    // file, which load() refuses. Fall back to the default gesture rather than sample garbage.
    gesture_ = Gesture::makeDefault();
    track_ = GestureTrack::build(gesture_).value();
  }
}

ordered_json EditorDocument::toJson() const {
  PostureWriteOptions postureOptions;
  postureOptions.includeFormat = false;
  postureOptions.includeComputed = false;
  postureOptions.onlyNonDefault = true;
  SignDocument sign = sign_;
  const bool untitled = sign.gloss.empty();
  if (untitled) sign.gloss = kUntitledGloss;
  ordered_json document = {{"format", kSessionFormat},
                           {"posture", postureToJson(posture_, postureOptions)},
                           {"gesture", gestureToJson(gesture_, false)},
                           {"time", time_},
                           {"sign", signToJson(sign)},
                           {"signUntitled", untitled},
                           {"scene", sceneToJson(scene_)}};
  return document;
}

Status EditorDocument::loadJson(const ordered_json& document) {
  if (!document.is_object()) return Error{"(document): expected a session object"};
  const auto format = document.find("format");
  if (format == document.end() || !format->is_string() ||
      format->get<std::string>() != kSessionFormat) {
    return Error{"format: expected \"" + std::string(kSessionFormat) + "\""};
  }
  std::string problems;
  Posture posture = Posture::neutral();
  if (const auto found = document.find("posture"); found != document.end()) {
    PostureJsonOptions options;
    options.requireFormat = false;
    options.pathPrefix = "posture.";
    auto parsed = postureFromJson(*found, options);
    if (parsed.ok())
      posture = parsed.value();
    else
      appendProblem(problems, parsed.error().message);
  }
  Gesture gesture = Gesture::makeDefault();
  if (const auto found = document.find("gesture"); found != document.end()) {
    GestureJsonOptions options;
    options.requireFormat = false;
    options.pathPrefix = "gesture.";
    auto parsed = gestureFromJson(*found, options);
    if (parsed.ok())
      gesture = parsed.value();
    else
      appendProblem(problems, parsed.error().message);
  }
  SignDocument sign = emptySign();
  if (const auto found = document.find("sign"); found != document.end()) {
    SignJsonOptions options;
    options.requireFormat = false;
    options.pathPrefix = "sign.";
    auto parsed = signFromJson(*found, options);
    if (parsed.ok()) {
      sign = parsed.value();
      const auto untitled = document.find("signUntitled");
      if (untitled != document.end() && untitled->is_boolean() && untitled->get<bool>()) {
        sign.gloss.clear();
      }
    } else {
      appendProblem(problems, parsed.error().message);
    }
  }
  SceneSettings scene;
  if (const auto found = document.find("scene"); found != document.end()) {
    auto parsed = sceneFromJson(*found);
    if (parsed.ok())
      scene = parsed.value();
    else
      appendProblem(problems, parsed.error().message);
  }
  double time = 0.0;
  if (const auto found = document.find("time"); found != document.end()) {
    if (!found->is_number() || !std::isfinite(found->get<double>()))
      appendProblem(problems, "time: expected a number of seconds");
    else
      time = found->get<double>();
  }
  if (!problems.empty()) return Error{problems};

  undoStack_.clear();
  gesture_ = std::move(gesture);
  rebuildTrack();
  sign_ = std::move(sign);
  scene_ = scene;
  time_ = std::clamp(time, gesture_.startTime(), gesture_.endTime());
  setPostureDirect(posture);
  emit gestureChanged();
  emit timeChanged(time_);
  emit signChanged();
  emit sceneChanged();
  touched();
  return {};
}

Status EditorDocument::save(const QString& path) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    return Error{path.toStdString() + ": " + file.errorString().toStdString()};
  }
  const std::string text = toJson().dump(2) + "\n";
  file.write(text.data(), static_cast<qint64>(text.size()));
  if (!file.commit()) return Error{path.toStdString() + ": " + file.errorString().toStdString()};
  filePath_ = path;
  undoStack_.setClean();
  emit fileChanged();
  return {};
}

Status EditorDocument::load(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{path.toStdString() + ": " + file.errorString().toStdString()};
  }
  const QByteArray bytes = file.readAll();
  if (auto problem = jsonLimitProblem(std::string_view(bytes.constData(), bytes.size())))
    return Error{path.toStdString() + ": " + *problem};
  const ordered_json document =
      ordered_json::parse(bytes.constData(), bytes.constData() + bytes.size(), nullptr,
                          /*allow_exceptions=*/false);
  if (document.is_discarded()) return Error{path.toStdString() + ": not a JSON document"};
  if (Status loaded = loadJson(document); !loaded) {
    return Error{path.toStdString() + ": " + loaded.error().message};
  }
  filePath_ = path;
  undoStack_.setClean();
  emit fileChanged();
  return {};
}

void EditorDocument::clear() {
  undoStack_.clear();
  gesture_ = Gesture::makeDefault();
  rebuildTrack();
  sign_ = emptySign();
  scene_ = SceneSettings{};
  time_ = 0.0;
  filePath_.clear();
  setPostureDirect(Posture::neutral());
  emit gestureChanged();
  emit timeChanged(time_);
  emit signChanged();
  emit sceneChanged();
  emit fileChanged();
  touched();
}

}  // namespace signwright::editor
