#include "export_model.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMetaObject>
#include <QStringList>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <utility>

#include "editor_document.hpp"
#include "sign_model.hpp"
#include "signwright/app/render_session.hpp"
#include "signwright/kernel/forward_kinematics.hpp"
#include "write_model.hpp"

namespace signwright::editor {

namespace {

bool endsWithNoCase(std::string_view text, std::string_view end) {
  if (end.size() > text.size()) return false;
  return std::equal(end.begin(), end.end(), text.end() - static_cast<std::ptrdiff_t>(end.size()),
                    [](char a, char b) {
                      return std::tolower(static_cast<unsigned char>(a)) ==
                             std::tolower(static_cast<unsigned char>(b));
                    });
}

Result<GestureTrack> trackOf(const Gesture& gesture) {
  return GestureTrack::build(gesture);
}

}  // namespace

ExportSubject exportSubjectForPanel(std::string_view panel) {
  if (panel == "gesture" || panel == "scene") return ExportSubject::Gesture;
  if (panel == "sign") return ExportSubject::Sign;
  if (panel == "write") return ExportSubject::Text;
  return ExportSubject::Posture;
}

double ExportSource::duration() const {
  if (track) return track->endTime() - track->startTime();
  return 1.0;
}

std::vector<Posture> ExportSource::frames(double fps) const {
  if (track) return app::clipFrames(*track, fps);
  if (posture) return app::stillFrames(*posture, fps);
  return {};
}

std::size_t exportFrameCount(const ExportSource& source, double fps) {
  if (!(fps > 0.0)) return 0;
  if (source.track)
    return app::frameTimes(source.track->startTime(), source.track->endTime(), fps).size();
  if (source.posture) return app::stillFrames(*source.posture, fps).size();
  return 0;
}

Result<ExportSource> exportSource(ExportSubject subject, const EditorDocument& document,
                                  const SignModel& sign, WriteModel* write) {
  ExportSource source;
  source.subject = subject;
  switch (subject) {
    case ExportSubject::Posture: {
      source.title = QCoreApplication::translate("ExportModel", "posture").toStdString();
      Posture posture = document.posture();
      fillComputedFields(posture);
      source.posture = std::move(posture);
      return source;
    }
    case ExportSubject::Gesture:
      source.title = QCoreApplication::translate("ExportModel", "gesture").toStdString();
      source.track = document.track();
      return source;
    case ExportSubject::Sign: {
      const auto& timeline = sign.timeline();
      if (!timeline.ok()) return timeline.error();
      if (timeline.value().keys.empty())
        return Error{
            QCoreApplication::translate("ExportModel", "The sign has no parts yet.").toStdString()};
      auto track = trackOf(timeline.value().toGesture());
      if (!track.ok()) return track.error();
      source.title = sign.sign().gloss.empty()
                         ? QCoreApplication::translate("ExportModel", "sign").toStdString()
                         : sign.sign().gloss;
      source.track = std::move(track).value();
      return source;
    }
    case ExportSubject::Text: {
      if (write == nullptr)
        return Error{QCoreApplication::translate("ExportModel", "There is no text to export.")
                         .toStdString()};
      app::TextRange whole;
      whole.scope = app::TextRange::Scope::Whole;
      const auto& composed = write->composed(whole);
      if (!composed.ok()) return composed.error();
      if (composed.value().timeline.keys.empty()) {
        return Error{
            QCoreApplication::translate(
                "ExportModel", "The text is empty: write something in the Write panel first.")
                .toStdString()};
      }
      auto track = trackOf(composed.value().timeline.toGesture());
      if (!track.ok()) return track.error();
      source.title = write->text().title;
      if (source.title.empty() && !write->filePath().isEmpty())
        source.title = QFileInfo(write->filePath()).completeBaseName().toStdString();
      if (source.title.empty())
        source.title = QCoreApplication::translate("ExportModel", "text").toStdString();
      source.track = std::move(track).value();
      return source;
    }
  }
  return Error{"unknown export subject"};
}

// ---- Options ----------------------------------------------------------------------------------

QString optionLabel(std::string_view name) {
  QString label;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool upper = std::isupper(static_cast<unsigned char>(c)) != 0;
    if (i == 0) {
      label += QChar::fromLatin1(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    } else if (upper) {
      // "boneNames" -> "Bone names"; a run of capitals ("useGLTF") stays one word.
      const bool previousUpper = std::isupper(static_cast<unsigned char>(name[i - 1])) != 0;
      const bool nextLower =
          i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1])) != 0;
      if (!previousUpper || nextLower) label += QLatin1Char(' ');
      label +=
          nextLower
              ? QChar::fromLatin1(static_cast<char>(std::tolower(static_cast<unsigned char>(c))))
              : QChar::fromLatin1(c);
    } else if (c == '_' || c == '-') {
      label += QLatin1Char(' ');
    } else {
      label += QChar::fromLatin1(c);
    }
  }
  return label;
}

std::vector<OptionField> optionFields(const plugin::ExportKind& kind) {
  std::vector<OptionField> fields;
  for (const plugin::ExportOption& option : kind.options) {
    OptionField field;
    field.name = option.name;
    field.label = optionLabel(option.name);
    field.description = QString::fromStdString(option.description);
    field.value = option.value;
    plugin::SettingType type = option.rule.type;
    if (type == plugin::SettingType::Any) {
      // Without a declared type the default's JSON type says what the option takes.
      if (option.value.is_boolean()) {
        type = plugin::SettingType::Boolean;
      } else if (option.value.is_number_integer()) {
        type = plugin::SettingType::Integer;
      } else if (option.value.is_number()) {
        type = plugin::SettingType::Number;
      } else if (option.value.is_string()) {
        type = plugin::SettingType::String;
      }
    }
    switch (type) {
      case plugin::SettingType::String:
        field.control = option.rule.values.empty() ? OptionControl::Text : OptionControl::Choice;
        field.choices = option.rule.values;
        break;
      case plugin::SettingType::Boolean:
        field.control = OptionControl::Switch;
        break;
      case plugin::SettingType::Integer:
      case plugin::SettingType::Number: {
        const bool integer = type == plugin::SettingType::Integer;
        field.control = integer ? OptionControl::Integer : OptionControl::Number;
        // A spin box needs bounds; an integer one holds an int.
        const double wide = integer ? static_cast<double>(std::numeric_limits<int>::max()) : 1e9;
        field.minimum = std::max(option.rule.min.value_or(-wide), -wide);
        field.maximum = std::min(option.rule.max.value_or(wide), wide);
        if (!integer) {
          // Enough decimals for the default and for the range's finest bound.
          int decimals = 2;
          for (double shown : {option.value.is_number() ? option.value.get<double>() : 0.0,
                               field.minimum, field.maximum}) {
            for (int d = decimals; d < 6; ++d) {
              const double scaled = shown * std::pow(10.0, d);
              if (std::abs(scaled - std::round(scaled)) < 1e-6) break;
              decimals = d + 1;
            }
          }
          field.decimals = decimals;
        }
        break;
      }
      default:
        field.control = OptionControl::Json;
        break;
    }
    fields.push_back(std::move(field));
  }
  return fields;
}

// ---- Destinations -----------------------------------------------------------------------------

std::string destinationForKind(std::string_view path, const plugin::ExportKind& kind,
                               std::span<const app::AvailableExportKind> kinds) {
  std::string name(path);
  while (name.size() > 1 && name.back() == '/') name.pop_back();
  if (name.empty() || name == "/") return std::string(path);
  if (kind.destination == plugin::ExportDestination::File) {
    for (const std::string& extension : kind.file.extensions) {
      if (endsWithNoCase(name, extension) && name.size() > extension.size()) return name;
    }
  }
  // The longest extension of any kind that ends the name goes (".pose.json" before ".json").
  std::size_t strip = 0;
  auto consider = [&](const std::string& extension) {
    if (extension.size() > strip && name.size() > extension.size() &&
        endsWithNoCase(name, extension) && name[name.size() - extension.size() - 1] != '/') {
      strip = extension.size();
    }
  };
  for (const app::AvailableExportKind& other : kinds) {
    for (const std::string& extension : other.kind.file.extensions) consider(extension);
  }
  for (const std::string& extension : kind.file.extensions) consider(extension);
  name.resize(name.size() - strip);
  if (kind.destination == plugin::ExportDestination::Folder) return name + "/";
  return name + (kind.file.extensions.empty() ? std::string() : kind.file.extensions.front());
}

std::string exportFileStem(std::string_view title) {
  std::string stem;
  bool gap = false;
  for (const char c : title) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isalnum(byte) != 0 || byte >= 0x80) {
      if (gap && !stem.empty()) stem += '-';
      gap = false;
      stem += static_cast<char>(byte < 0x80 ? std::tolower(byte) : byte);
    } else {
      gap = true;
    }
  }
  return stem.empty() ? std::string("export") : stem;
}

QString exportFileFilter(const plugin::ExportKind& kind) {
  QStringList patterns;
  for (const std::string& extension : kind.file.extensions)
    patterns << QStringLiteral("*") + QString::fromStdString(extension);
  return QStringLiteral("%1 (%2)").arg(QString::fromStdString(kind.file.name),
                                       patterns.join(QLatin1Char(' ')));
}

QString exportKindLabel(const plugin::ExportKind& kind) {
  const QString name = QString::fromStdString(kind.file.name);
  if (kind.destination == plugin::ExportDestination::Folder)
    return QCoreApplication::translate("ExportModel", "%1 (a folder)").arg(name);
  QStringList extensions;
  for (const std::string& extension : kind.file.extensions)
    extensions << QString::fromStdString(extension);
  return QStringLiteral("%1 (%2)").arg(name, extensions.join(QStringLiteral(", ")));
}

Result<app::ExportPlan> planChosenExport(plugin::PluginRegistry& registry,
                                         const app::AvailableExportKind& chosen,
                                         const std::string& destination,
                                         const nlohmann::ordered_json& options) {
  if (destination.empty())
    return Error{
        QCoreApplication::translate("ExportModel", "Choose where the export goes.").toStdString()};
  auto planned = app::planExport(registry, destination, options);
  if (!planned.ok()) return planned.error();
  app::ExportPlan plan = std::move(planned).value();
  if (plan.exporterId != chosen.exporterId || plan.kind.file.id != chosen.kind.file.id) {
    // Another exporter writes the same extension: the person chose this one.
    auto completed = plugin::completeExportOptions(chosen.kind, options);
    if (!completed.ok()) return completed.error();
    plan.exporterId = chosen.exporterId;
    plan.kind = chosen.kind;
    plan.options = std::move(completed).value();
  }
  if (const std::string problem = app::exportDestinationProblem(plan); !problem.empty())
    return Error{problem};
  return plan;
}

// ---- The run ----------------------------------------------------------------------------------

ExportRun::ExportRun(app::SessionOptions session, app::ExportPlan plan,
                     app::ExportSettings settings, ExportSource source, QObject* parent)
    : QObject(parent),
      session_(std::move(session)),
      plan_(std::move(plan)),
      settings_(std::move(settings)),
      source_(std::move(source)),
      progress_([this](std::size_t done, std::size_t total, double secondsLeft) {
        // Heard on the export's thread; said on the run's.
        QMetaObject::invokeMethod(
            this, [this, done, total, secondsLeft] { emit progressed(done, total, secondsLeft); },
            Qt::QueuedConnection);
      }) {}

ExportRun::~ExportRun() {
  progress_.cancel();
  if (thread_.joinable()) thread_.join();
}

void ExportRun::start() {
  if (running_ || result_) return;
  running_ = true;
  thread_ = std::thread([this] { work(); });
}

void ExportRun::cancel() {
  progress_.cancel();
}

void ExportRun::work() {
  // The export's own plugins: runExport keeps the registry (and the renderer and GL context it
  // makes) on this thread, apart from the views'.
  auto exported = [this]() -> Result<app::ExportResult> {
    std::unique_ptr<plugin::PluginRegistry> registry = app::loadPlugins(session_);
    if (progress_.cancelled()) return Error{"cancelled"};
    std::vector<Posture> frames = source_.frames(settings_.fps);
    if (progress_.cancelled()) return Error{"cancelled"};
    return app::runExport(std::move(registry), plan_, settings_, std::move(frames), progress_);
  };
  Result<app::ExportResult> result = exported();
  QMetaObject::invokeMethod(
      this,
      [this, result = std::move(result)]() mutable {
        if (thread_.joinable()) thread_.join();
        running_ = false;
        result_ = std::move(result);
        emit finished();
      },
      Qt::QueuedConnection);
}

QString exportOutcome(const Result<app::ExportResult>& result) {
  if (!result.ok()) {
    const QString why = QString::fromStdString(result.error().message);
    if (result.error().message == "cancelled")
      return QCoreApplication::translate("ExportModel",
                                         "The export was cancelled; nothing was written.");
    return QCoreApplication::translate("ExportModel", "The export failed; nothing was written:\n%1")
        .arg(why);
  }
  const app::ExportResult& done = result.value();
  const QString where = QDir::toNativeSeparators(QString::fromStdString(done.destination.string()));
  const QString seconds = QString::number(done.duration, 'f', 2);
  if (done.files.size() > 1) {
    return QCoreApplication::translate("ExportModel", "Wrote %1 frames (%2 s) as %3 files into %4.")
        .arg(done.frames)
        .arg(seconds)
        .arg(done.files.size())
        .arg(where);
  }
  return QCoreApplication::translate("ExportModel", "Wrote %1 frames (%2 s) to %3.")
      .arg(done.frames)
      .arg(seconds, where);
}

}  // namespace signwright::editor
