#include "export_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>

#include "plugin_services.hpp"
#include "signwright/app/render_session.hpp"
#include "signwright/app/session.hpp"
#include "signwright/kernel/plugin/renderer.hpp"
#include "signwright/renderer_gl/camera_presets.hpp"

namespace signwright::editor {

namespace {

QString text(const std::string& value) {
  return QString::fromStdString(value);
}

// A spin box's or line edit's JSON value for an option.
nlohmann::ordered_json optionValue(const OptionField& field, const QWidget* control,
                                   QString* problem) {
  switch (field.control) {
    case OptionControl::Choice:
      return static_cast<const QComboBox*>(control)->currentData().toString().toStdString();
    case OptionControl::Text:
      return static_cast<const QLineEdit*>(control)->text().toStdString();
    case OptionControl::Integer:
      return static_cast<const QSpinBox*>(control)->value();
    case OptionControl::Number:
      return static_cast<const QDoubleSpinBox*>(control)->value();
    case OptionControl::Switch:
      return static_cast<const QCheckBox*>(control)->isChecked();
    case OptionControl::Json: {
      const std::string written = static_cast<const QLineEdit*>(control)->text().toStdString();
      auto parsed = nlohmann::ordered_json::parse(written, nullptr, false);
      if (parsed.is_discarded()) {
        *problem = ExportDialog::tr("Option %1: not JSON: %2").arg(text(field.name), text(written));
        return {};
      }
      return parsed;
    }
  }
  return {};
}

QWidget* makeControl(const OptionField& field, const nlohmann::ordered_json& value,
                     QWidget* parent) {
  switch (field.control) {
    case OptionControl::Choice: {
      auto* box = new QComboBox(parent);
      for (const std::string& choice : field.choices) box->addItem(text(choice), text(choice));
      if (value.is_string()) box->setCurrentIndex(box->findData(text(value.get<std::string>())));
      return box;
    }
    case OptionControl::Text: {
      auto* edit = new QLineEdit(parent);
      if (value.is_string()) edit->setText(text(value.get<std::string>()));
      return edit;
    }
    case OptionControl::Integer: {
      auto* box = new QSpinBox(parent);
      box->setRange(static_cast<int>(std::ceil(field.minimum)),
                    static_cast<int>(std::floor(field.maximum)));
      if (value.is_number()) box->setValue(static_cast<int>(std::lround(value.get<double>())));
      return box;
    }
    case OptionControl::Number: {
      auto* box = new QDoubleSpinBox(parent);
      box->setDecimals(field.decimals);
      box->setRange(field.minimum, field.maximum);
      if (value.is_number()) box->setValue(value.get<double>());
      return box;
    }
    case OptionControl::Switch: {
      auto* check = new QCheckBox(parent);
      check->setChecked(value.is_boolean() && value.get<bool>());
      return check;
    }
    case OptionControl::Json: {
      auto* edit = new QLineEdit(parent);
      edit->setText(text(value.dump()));
      return edit;
    }
  }
  return nullptr;
}

QString secondsLeftText(double seconds) {
  if (seconds < 0.0) return ExportDialog::tr("Estimating the time left…");
  const long whole = std::lround(std::ceil(seconds));
  if (whole < 60) return ExportDialog::tr("About %1 s left").arg(whole);
  return ExportDialog::tr("About %1 min %2 s left")
      .arg(whole / 60)
      .arg(whole % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

ExportDialog::ExportDialog(PluginServices* services, Context context, QWidget* parent)
    : QDialog(parent), services_(services), context_(std::move(context)) {
  if (services_ != nullptr) kinds_ = app::exportKinds(services_->registry());
  setObjectName(QStringLiteral("exportDialog"));

  auto* layout = new QVBoxLayout(this);

  whatBox_ = new QGroupBox(this);
  auto* what = new QFormLayout(whatBox_);
  subjectLabel_ = new QLabel(whatBox_);
  subject_ = new QComboBox(whatBox_);
  subject_->setObjectName(QStringLiteral("exportSubject"));
  for (ExportSubject subject : kExportSubjects)
    subject_->addItem(QString(), static_cast<int>(subject));
  subjectLabel_->setBuddy(subject_);
  what->addRow(subjectLabel_, subject_);
  subjectInfo_ = new QLabel(whatBox_);
  subjectInfo_->setWordWrap(true);
  what->addRow(QString(), subjectInfo_);
  layout->addWidget(whatBox_);

  formatBox_ = new QGroupBox(this);
  auto* format = new QFormLayout(formatBox_);
  formatLabel_ = new QLabel(formatBox_);
  format_ = new QComboBox(formatBox_);
  format_->setObjectName(QStringLiteral("exportFormat"));
  for (const app::AvailableExportKind& kind : kinds_) {
    format_->addItem(exportKindLabel(kind.kind));
    format_->setItemData(format_->count() - 1, text(kind.exporterId), Qt::ToolTipRole);
  }
  formatLabel_->setBuddy(format_);
  format->addRow(formatLabel_, format_);
  formatInfo_ = new QLabel(formatBox_);
  formatInfo_->setWordWrap(true);
  format->addRow(QString(), formatInfo_);
  destinationLabel_ = new QLabel(formatBox_);
  auto* destinationRow = new QHBoxLayout;
  destination_ = new QLineEdit(formatBox_);
  destination_->setObjectName(QStringLiteral("exportDestination"));
  destination_->setMinimumWidth(360);
  browse_ = new QPushButton(formatBox_);
  destinationRow->addWidget(destination_, 1);
  destinationRow->addWidget(browse_);
  destinationLabel_->setBuddy(destination_);
  format->addRow(destinationLabel_, destinationRow);
  layout->addWidget(formatBox_);

  optionsBox_ = new QGroupBox(this);
  optionsLayout_ = new QFormLayout(optionsBox_);
  layout->addWidget(optionsBox_);

  pictureBox_ = new QGroupBox(this);
  auto* picture = new QFormLayout(pictureBox_);
  // Numbers and short lists at their own width, not stretched across the dialog.
  picture->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  sizeLabel_ = new QLabel(pictureBox_);
  auto* sizeRow = new QHBoxLayout;
  width_ = new QSpinBox(pictureBox_);
  height_ = new QSpinBox(pictureBox_);
  for (QSpinBox* box : {width_, height_}) box->setRange(16, plugin::kMaxImageSize);
  width_->setValue(640);
  height_->setValue(480);
  byLabel_ = new QLabel(QStringLiteral("×"), pictureBox_);
  sizeRow->addWidget(width_);
  sizeRow->addWidget(byLabel_);
  sizeRow->addWidget(height_);
  sizeRow->addStretch(1);
  sizeLabel_->setBuddy(width_);
  picture->addRow(sizeLabel_, sizeRow);
  fpsLabel_ = new QLabel(pictureBox_);
  fps_ = new QDoubleSpinBox(pictureBox_);
  fps_->setDecimals(2);
  fps_->setRange(1.0, 240.0);
  fps_->setValue(30.0);
  fpsLabel_->setBuddy(fps_);
  picture->addRow(fpsLabel_, fps_);
  styleLabel_ = new QLabel(pictureBox_);
  style_ = new QComboBox(pictureBox_);
  if (services_ != nullptr) {
    for (const Choice& choice : services_->styles()) {
      style_->addItem(choice.name, choice.id);
      style_->setItemData(style_->count() - 1, choice.description, Qt::ToolTipRole);
    }
  }
  styleLabel_->setBuddy(style_);
  picture->addRow(styleLabel_, style_);
  cameraLabel_ = new QLabel(pictureBox_);
  camera_ = new QComboBox(pictureBox_);
  for (render::CameraPreset preset : render::kCameraPresets)
    camera_->addItem(QString(), static_cast<int>(preset));
  cameraLabel_->setBuddy(camera_);
  picture->addRow(cameraLabel_, camera_);
  layout->addWidget(pictureBox_);

  auto* progressRow = new QHBoxLayout;
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("exportProgress"));
  timeLeft_ = new QLabel(this);
  progressRow->addWidget(progress_, 1);
  progressRow->addWidget(timeLeft_);
  layout->addLayout(progressRow);
  outcome_ = new QLabel(this);
  outcome_->setObjectName(QStringLiteral("exportOutcome"));
  outcome_->setWordWrap(true);
  outcome_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(outcome_);

  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  export_ = new QPushButton(this);
  export_->setDefault(true);
  cancel_ = new QPushButton(this);
  buttons->addWidget(export_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);

  connect(subject_, &QComboBox::currentIndexChanged, this, &ExportDialog::refreshSubject);
  connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::formatChosen);
  connect(fps_, &QDoubleSpinBox::valueChanged, this, &ExportDialog::showSubjectInfo);
  connect(browse_, &QPushButton::clicked, this, &ExportDialog::chooseDestination);
  connect(export_, &QPushButton::clicked, this, &ExportDialog::startExport);
  connect(cancel_, &QPushButton::clicked, this, &ExportDialog::reject);

  setRunning(false);
  formatChosen();
  retranslate();
}

ExportDialog::~ExportDialog() {
  // The run cancels and waits for its thread as it goes.
  delete run_;
}

void ExportDialog::openFor(ExportSubject subject) {
  if (!exporting()) {
    if (!opened_) {
      // The first time the scene's look decides; later the dialog keeps the person's choices.
      opened_ = true;
      if (context_.scene) {
        const int style = style_->findData(text(context_.scene().renderStyle));
        if (style >= 0) style_->setCurrentIndex(style);
      }
    }
    const int index = subject_->findData(static_cast<int>(subject));
    if (index == subject_->currentIndex()) {
      refreshSubject();
    } else {
      subject_->setCurrentIndex(index);
    }
    if (destination_->text().isEmpty()) {
      // A name beside the person's documents, from what is exported.
      QString folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
      if (folder.isEmpty() || !QDir(folder).exists()) folder = QDir::homePath();
      const std::string title =
          source_ && source_->ok() ? source_->value().title : std::string("export");
      if (const app::AvailableExportKind* kind = currentKind()) {
        const std::string stem = (folder + QLatin1Char('/')).toStdString() + exportFileStem(title);
        destination_->setText(text(destinationForKind(stem, kind->kind, kinds_)));
      }
    }
  }
  open();
}

bool ExportDialog::exporting() const {
  return run_ != nullptr;
}

ExportSubject ExportDialog::subject() const {
  return static_cast<ExportSubject>(subject_->currentData().toInt());
}

bool ExportDialog::chooseFormat(const std::string& kindId) {
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    if (kinds_[i].kind.file.id == kindId) {
      format_->setCurrentIndex(static_cast<int>(i));
      return true;
    }
  }
  return false;
}

const app::AvailableExportKind* ExportDialog::currentKind() const {
  const int index = format_->currentIndex();
  if (index < 0 || static_cast<std::size_t>(index) >= kinds_.size()) return nullptr;
  return &kinds_[static_cast<std::size_t>(index)];
}

std::string ExportDialog::kindKey(const app::AvailableExportKind& kind) const {
  return kind.exporterId + "/" + kind.kind.file.id;
}

QWidget* ExportDialog::optionControl(const std::string& name) const {
  for (const OptionRow& row : optionRows_) {
    if (row.field.name == name) return row.control;
  }
  return nullptr;
}

void ExportDialog::refreshSubject() {
  if (!context_.source) {
    source_.emplace(Error{tr("There is nothing to export.").toStdString()});
  } else {
    source_.emplace(context_.source(subject()));
  }
  showSubjectInfo();
  setRunning(exporting());
}

void ExportDialog::showSubjectInfo() {
  if (!source_) return;
  if (!source_->ok()) {
    subjectInfo_->setText(text(source_->error().message));
    subjectInfo_->setStyleSheet(QStringLiteral("color: #b00020;"));
    return;
  }
  subjectInfo_->setStyleSheet(QString());
  const std::size_t frames = exportFrameCount(source_->value(), fps_->value());
  if (source_->value().track) {
    subjectInfo_->setText(tr("%1 s: %2 frames at %3 frames per second.")
                              .arg(source_->value().duration(), 0, 'f', 2)
                              .arg(frames)
                              .arg(fps_->value()));
  } else {
    subjectInfo_->setText(tr("The posture held still for a second: %1 frames.").arg(frames));
  }
}

void ExportDialog::showFormatInfo() {
  if (const app::AvailableExportKind* kind = currentKind()) {
    formatInfo_->setText(kind->kind.input == plugin::ExportInput::Frames
                             ? tr("Drawn frames: the avatar rendered at the size, in the style "
                                  "and from the camera below.")
                             : tr("Motion: the postures of each frame (the size and camera "
                                  "give image coordinates)."));
  } else {
    formatInfo_->setText(tr("No exporter plugin is loaded (see 'signwright plugins')."));
  }
}

void ExportDialog::formatChosen() {
  const app::AvailableExportKind* kind = currentKind();
  if (kind == nullptr) {
    optionsBox_->hide();
    setRunning(exporting());
    showFormatInfo();
    return;
  }
  if (!destination_->text().isEmpty()) {
    destination_->setText(
        text(destinationForKind(destination_->text().toStdString(), kind->kind, kinds_)));
  }
  buildOptions();
  setRunning(exporting());
  showFormatInfo();
}

void ExportDialog::keepOptionValues() {
  if (shownKind_.empty()) return;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (const OptionRow& row : optionRows_) {
    QString problem;
    nlohmann::ordered_json value = optionValue(row.field, row.control, &problem);
    if (problem.isEmpty()) values[row.field.name] = std::move(value);
  }
  optionValues_[shownKind_] = std::move(values);
}

void ExportDialog::buildOptions() {
  keepOptionValues();
  for (OptionRow& row : optionRows_) optionsLayout_->removeRow(row.control);
  optionRows_.clear();
  const app::AvailableExportKind* kind = currentKind();
  shownKind_ = kind != nullptr ? kindKey(*kind) : std::string();
  if (kind == nullptr) return;
  const auto kept = optionValues_.find(shownKind_);
  for (OptionField& field : optionFields(kind->kind)) {
    nlohmann::ordered_json value = field.value;
    if (kept != optionValues_.end() && kept->second.contains(field.name))
      value = kept->second[field.name];
    OptionRow row;
    row.control = makeControl(field, value, optionsBox_);
    row.control->setObjectName(text("option." + field.name));
    row.control->setToolTip(field.description);
    row.label = new QLabel(field.label + QLatin1Char(':'), optionsBox_);
    row.label->setToolTip(field.description);
    row.label->setBuddy(row.control);
    optionsLayout_->addRow(row.label, row.control);
    row.field = std::move(field);
    optionRows_.push_back(std::move(row));
  }
  optionsBox_->setVisible(!optionRows_.empty());
}

Result<nlohmann::ordered_json> ExportDialog::chosenOptions() const {
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
  for (const OptionRow& row : optionRows_) {
    QString problem;
    nlohmann::ordered_json value = optionValue(row.field, row.control, &problem);
    if (!problem.isEmpty()) return Error{problem.toStdString()};
    options[row.field.name] = std::move(value);
  }
  return options;
}

void ExportDialog::chooseDestination() {
  const app::AvailableExportKind* kind = currentKind();
  if (kind == nullptr) return;
  QString chosen;
  if (kind->kind.destination == plugin::ExportDestination::Folder) {
    chosen =
        QFileDialog::getExistingDirectory(this, tr("Export the frames into"), destination_->text());
    if (!chosen.isEmpty() && !chosen.endsWith(QLatin1Char('/'))) chosen += QLatin1Char('/');
  } else {
    chosen = QFileDialog::getSaveFileName(
        this, tr("Export to"), destination_->text(),
        exportFileFilter(kind->kind) + QStringLiteral(";;") + tr("All files (*)"));
  }
  if (chosen.isEmpty()) return;
  destination_->setText(text(destinationForKind(chosen.toStdString(), kind->kind, kinds_)));
}

void ExportDialog::say(const QString& message, bool problem) {
  outcome_->setText(message);
  outcome_->setStyleSheet(problem ? QStringLiteral("color: #b00020;") : QString());
}

void ExportDialog::startExport() {
  if (exporting()) return;
  const app::AvailableExportKind* kind = currentKind();
  if (kind == nullptr || services_ == nullptr) {
    say(tr("No exporter plugin is loaded (see 'signwright plugins')."), true);
    return;
  }
  refreshSubject();
  if (!source_->ok()) {
    say(text(source_->error().message), true);
    return;
  }
  auto options = chosenOptions();
  if (!options.ok()) {
    say(text(options.error().message), true);
    emit message(outcome_->text());
    return;
  }
  const std::string destination =
      destinationForKind(destination_->text().trimmed().toStdString(), kind->kind, kinds_);
  destination_->setText(text(destination));
  // Everything that can be said before the work is said now: the plan and the destination.
  auto plan = planChosenExport(services_->registry(), *kind, destination, options.value());
  if (!plan.ok()) {
    say(tr("Nothing was exported:\n%1").arg(text(plan.error().message)), true);
    emit message(outcome_->text());
    return;
  }

  app::ExportSettings settings;
  settings.title = source_->value().title;
  settings.fps = fps_->value();
  settings.width = width_->value();
  settings.height = height_->value();
  settings.camera = static_cast<render::CameraPreset>(camera_->currentData().toInt());
  settings.look.style = style_->currentData().toString().toStdString();
  if (context_.scene) {
    const SceneSettings scene = context_.scene();
    settings.look.background = {app::srgbToLinear(scene.background[0]),
                                app::srgbToLinear(scene.background[1]),
                                app::srgbToLinear(scene.background[2]), 1.0f};
    settings.look.room = scene.showRoom;
    // "<body model id>#<variant id>"
    if (const std::size_t hash = scene.character.find('#'); hash != std::string::npos) {
      settings.bodyModel = scene.character.substr(0, hash);
      settings.character = scene.character.substr(hash + 1);
    }
  }
  if (Status checked = app::checkExportSettings(services_->registry(), plan.value(), settings);
      !checked) {
    say(tr("Nothing was exported:\n%1").arg(text(checked.error().message)), true);
    emit message(outcome_->text());
    return;
  }
  app::SessionOptions session;
  session.pluginDirectories = services_->pluginDirectories();
  run_ = new ExportRun(std::move(session), std::move(plan).value(), std::move(settings),
                       source_->value(), this);
  connect(run_, &ExportRun::progressed, this, &ExportDialog::showProgress);
  connect(run_, &ExportRun::finished, this, &ExportDialog::runEnded);
  say(QString(), false);
  progress_->setRange(0, 0);  // busy until the frames are counted
  timeLeft_->setText(tr("Preparing the frames…"));
  setRunning(true);
  run_->start();
}

void ExportDialog::showProgress(std::size_t done, std::size_t total, double secondsLeft) {
  if (run_ == nullptr || total == 0) return;
  progress_->setRange(0, static_cast<int>(total));
  progress_->setValue(static_cast<int>(std::min(done, total)));
  // The first frames also start the renderer: the estimate waits for a twentieth of the frames
  // (at least three) so that it does not promise half an hour at the start.
  const bool settled = done >= std::max<std::size_t>(3, total / 20);
  timeLeft_->setText(run_->cancelled() ? tr("Cancelling…")
                                       : secondsLeftText(settled ? secondsLeft : -1.0));
}

void ExportDialog::runEnded() {
  ExportRun* run = run_;
  run_ = nullptr;
  const Result<app::ExportResult>& result = *run->result();
  const QString outcome = exportOutcome(result);
  say(outcome, !result.ok());
  timeLeft_->clear();
  setRunning(false);
  run->deleteLater();  // it is still emitting
  emit message(outcome);
  emit exportFinished(result.ok());
}

void ExportDialog::setRunning(bool running) {
  const bool ready = !kinds_.empty() && source_ && source_->ok();
  for (QWidget* part : {static_cast<QWidget*>(whatBox_), static_cast<QWidget*>(formatBox_),
                        static_cast<QWidget*>(optionsBox_), static_cast<QWidget*>(pictureBox_)})
    part->setEnabled(!running);
  export_->setEnabled(!running && ready);
  progress_->setVisible(running);
  // The render style only changes drawn frames.
  const app::AvailableExportKind* kind = currentKind();
  style_->setEnabled(kind != nullptr && kind->kind.input == plugin::ExportInput::Frames);
  timeLeft_->setVisible(running);
  cancel_->setText(running ? tr("Cancel") : tr("Close"));
  cancel_->setToolTip(running ? tr("Stops the export; nothing is left behind.") : QString());
}

void ExportDialog::reject() {
  if (run_ != nullptr) {
    run_->cancel();
    timeLeft_->setText(tr("Cancelling…"));
    return;
  }
  QDialog::reject();
}

void ExportDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(event);
}

void ExportDialog::retranslate() {
  setWindowTitle(tr("Export"));
  whatBox_->setTitle(tr("What"));
  subjectLabel_->setText(tr("E&xport:"));
  static const char* kSubjects[] = {QT_TR_NOOP("the current posture"), QT_TR_NOOP("the gesture"),
                                    QT_TR_NOOP("the sign being composed"),
                                    QT_TR_NOOP("the text in the Write panel")};
  for (int i = 0; i < subject_->count(); ++i) subject_->setItemText(i, tr(kSubjects[i]));
  formatBox_->setTitle(tr("Format and destination"));
  formatLabel_->setText(tr("&Format:"));
  showFormatInfo();
  destinationLabel_->setText(tr("&Destination:"));
  destination_->setToolTip(
      tr("The file, or for a sequence of images the folder they go into; "
         "its extension follows the format."));
  browse_->setText(tr("C&hoose…"));
  optionsBox_->setTitle(tr("Options of the format"));
  pictureBox_->setTitle(tr("Picture and timing"));
  sizeLabel_->setText(tr("&Size (pixels):"));
  fpsLabel_->setText(tr("Frames &per second:"));
  styleLabel_->setText(tr("Render st&yle:"));
  cameraLabel_->setText(tr("&Camera:"));
  static const char* kCameras[] = {
      QT_TR_NOOP("front"), QT_TR_NOOP("side (from the signer's right)"),
      QT_TR_NOOP("three-quarter"), QT_TR_NOOP("the right hand"), QT_TR_NOOP("the left hand")};
  for (int i = 0; i < camera_->count(); ++i) camera_->setItemText(i, tr(kCameras[i]));
  export_->setText(tr("&Export"));
  progress_->setFormat(tr("%v of %m frames"));
  setRunning(exporting());
  showSubjectInfo();
}

}  // namespace signwright::editor
