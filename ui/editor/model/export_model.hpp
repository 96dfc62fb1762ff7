#pragma once
// What File > Export... works with, without widgets: what can be exported from which panel (the
// current posture, the gesture, the sign being composed, the Write panel's text), the controls a
// kind's options are shown with, the destination's name following the format, and the export run
// off the UI thread. The export itself is the application layer's flow (app/export.hpp): this
// only gathers what it needs and reports what it did.

#include <QObject>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/app/export.hpp"
#include "signwright/app/session.hpp"
#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::editor {

class EditorDocument;
class SignModel;
class WriteModel;

// What an export is made from.
enum class ExportSubject : std::uint8_t { Posture = 1, Gesture, Sign, Text };
inline constexpr ExportSubject kExportSubjects[] = {ExportSubject::Posture, ExportSubject::Gesture,
                                                    ExportSubject::Sign, ExportSubject::Text};

// What a panel (by its --panel name: "hand", "gesture", ...) holds: the posture panels (hand,
// body, face, location) the current posture, the gesture and scene panels the gesture, the sign
// panel the sign, the Write panel its text.
ExportSubject exportSubjectForPanel(std::string_view panel);

// One subject taken from the editor: a posture held still, or a timeline.
struct ExportSource {
  ExportSubject subject = ExportSubject::Posture;
  std::string title;                  // for the file's metadata: the gloss, the text's title, ...
  std::optional<Posture> posture;     // Posture
  std::optional<GestureTrack> track;  // Gesture, Sign, Text
  // Seconds of motion: the timeline's length, a second for a posture (app::stillFrames).
  double duration() const;
  // The frames at `fps` (app::clipFrames or app::stillFrames): sampled through the hand
  // constraints, so this may take a while for a long text; any thread.
  std::vector<Posture> frames(double fps) const;
};

// The subject as the editor holds it now, or why it cannot be exported ("The sign has no parts
// yet."). `write` may be null (no Write panel): then there is no text.
Result<ExportSource> exportSource(ExportSubject subject, const EditorDocument& document,
                                  const SignModel& sign, WriteModel* write);

// The frames a timeline of `duration` seconds has at `fps` (app::frameTimes; one second for a
// posture).
std::size_t exportFrameCount(const ExportSource& source, double fps);

// ---- Options --------------------------------------------------------------------------------
// The control an option is shown with.
enum class OptionControl : std::uint8_t {
  Choice = 1,  // a string with its values listed: a combo box
  Text,        // any string: a line edit
  Integer,     // a spin box
  Number,      // a spin box with decimals
  Switch,      // a boolean: a check box
  Json,        // an array, an object or any value: its JSON text in a line edit
};

struct OptionField {
  std::string name;     // the option's key ("boneNames")
  QString label;        // for people, from the name: "Bone names"
  QString description;  // the kind's description of it
  OptionControl control = OptionControl::Text;
  std::vector<std::string> choices;     // Choice: the values
  double minimum = 0.0, maximum = 0.0;  // Integer and Number: the rule's range, else wide
  int decimals = 0;                     // Number: the decimals shown
  nlohmann::ordered_json value;         // the default
};

// One field per option of the kind, in the kind's order.
std::vector<OptionField> optionFields(const plugin::ExportKind& kind);
// "boneNames" -> "Bone names", "fps" -> "Fps".
QString optionLabel(std::string_view name);

// ---- Destinations ---------------------------------------------------------------------------
// `path` renamed for `kind`: its extension (any extension one of `kinds` writes) replaced by the
// kind's first, unless it already ends with one of the kind's; for a Folder kind the name without
// such an extension, ending in '/' (the folder the frames go into). An empty path stays empty.
std::string destinationForKind(std::string_view path, const plugin::ExportKind& kind,
                               std::span<const app::AvailableExportKind> kinds);
// A file name from a title ("LEARN" -> "learn", "Hello, world" -> "hello-world"); "export" when
// nothing is left.
std::string exportFileStem(std::string_view title);
// The file dialog's filter for a File kind: "MP4 video (*.mp4)".
QString exportFileFilter(const plugin::ExportKind& kind);
// "MP4 video (.mp4)", "PNG sequence (a folder)".
QString exportKindLabel(const plugin::ExportKind& kind);

// The plan of an export of `chosen` to `destination` with `options` (app::planExport, which
// reads the kind from the name; destinationForKind names it so), and whether the destination can
// be written (app::exportDestinationProblem): everything said before any work starts. When
// another exporter claims the same extension the plan is made for the chosen one.
Result<app::ExportPlan> planChosenExport(plugin::PluginRegistry& registry,
                                         const app::AvailableExportKind& chosen,
                                         const std::string& destination,
                                         const nlohmann::ordered_json& options);

// ---- The run --------------------------------------------------------------------------------
// One export on a thread of its own: the session's plugins loaded again for it (runExport keeps
// its registry), the frames sampled, then app::runExport. Signals arrive on the thread the run
// lives on (the UI thread). Destroying a run cancels it and waits for its thread.
class ExportRun : public QObject {
  Q_OBJECT

 public:
  ExportRun(app::SessionOptions session, app::ExportPlan plan, app::ExportSettings settings,
            ExportSource source, QObject* parent = nullptr);
  ~ExportRun() override;

  void start();
  void cancel();
  bool running() const { return running_; }
  bool cancelled() const { return progress_.cancelled(); }
  const app::ExportPlan& plan() const { return plan_; }
  // Once finished.
  const std::optional<Result<app::ExportResult>>& result() const { return result_; }

 signals:
  // Steps done of all (frames, usually) and the seconds left (negative: not known yet).
  void progressed(std::size_t done, std::size_t total, double secondsLeft);
  // The export ended: result() says what it wrote, or why not ("cancelled" when it was).
  void finished();

 private:
  void work();

  app::SessionOptions session_;
  app::ExportPlan plan_;
  app::ExportSettings settings_;
  ExportSource source_;
  app::ExportProgress progress_;
  std::thread thread_;
  bool running_ = false;
  std::optional<Result<app::ExportResult>> result_;
};

// What an ended export says: "Wrote 46 frames (1.50 s) to wave.mp4." and the files, or the error.
QString exportOutcome(const Result<app::ExportResult>& result);

}  // namespace signwright::editor
