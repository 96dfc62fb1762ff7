#pragma once
// File > Export...: the current posture, the gesture, the sign or the Write panel's text as a
// file other programs read, through the exporter plugins (export_model.hpp, app/export.hpp). The
// person chooses what, the format (each loaded exporter's kinds, with the kind's options as
// controls), the destination (its name follows the format), the size, frames per second, render
// style and camera. The plan and the destination are checked before any work; the export runs on
// a thread of its own with a progress bar, the time left and Cancel. The dialog lives as long as
// the window, so it keeps the last choices while the editor runs.

#include <QDialog>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "export_model.hpp"
#include "scene_settings.hpp"
#include "signwright/app/export.hpp"
#include "signwright/kernel/result.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace signwright::editor {

class PluginServices;

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  // What the dialog reads from the editor: a subject as it is now, and the scene's look.
  struct Context {
    std::function<Result<ExportSource>(ExportSubject)> source;
    std::function<SceneSettings()> scene;
  };

  // `services` may be null (no plugins: nothing can be exported, and the dialog says so).
  ExportDialog(PluginServices* services, Context context, QWidget* parent = nullptr);
  ~ExportDialog() override;

  // Shows the dialog (window-modal) on `subject`, what the current panel holds.
  void openFor(ExportSubject subject);
  // What the Export button does: checks the plan and the destination, then starts the export.
  void startExport();
  bool exporting() const;

  const std::vector<app::AvailableExportKind>& kinds() const { return kinds_; }
  // Chooses a format by its kind id ("mp4", "bvh"); false when no loaded exporter writes it.
  bool chooseFormat(const std::string& kindId);
  ExportSubject subject() const;

  QComboBox* subjectBox() const { return subject_; }
  QLabel* subjectInfo() const { return subjectInfo_; }
  QComboBox* formatBox() const { return format_; }
  QLineEdit* destinationEdit() const { return destination_; }
  QSpinBox* widthBox() const { return width_; }
  QSpinBox* heightBox() const { return height_; }
  QDoubleSpinBox* fpsBox() const { return fps_; }
  QComboBox* styleBox() const { return style_; }
  QComboBox* cameraBox() const { return camera_; }
  QGroupBox* optionsBox() const { return optionsBox_; }
  // The control of the current format's option `name`, null when it has none.
  QWidget* optionControl(const std::string& name) const;
  QPushButton* exportButton() const { return export_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* timeLeftLabel() const { return timeLeft_; }
  QLabel* outcomeLabel() const { return outcome_; }

 signals:
  // An export ended (or could not start): what it wrote, or why not.
  void message(const QString& text);
  void exportFinished(bool ok);

 protected:
  // Escape or the window's close button while exporting cancels the export (the dialog stays).
  void reject() override;
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void refreshSubject();
  void showSubjectInfo();
  void showFormatInfo();
  void formatChosen();
  void buildOptions();
  void keepOptionValues();
  Result<nlohmann::ordered_json> chosenOptions() const;
  void chooseDestination();
  const app::AvailableExportKind* currentKind() const;
  std::string kindKey(const app::AvailableExportKind& kind) const;
  void setRunning(bool running);
  void showProgress(std::size_t done, std::size_t total, double secondsLeft);
  void runEnded();
  void say(const QString& text, bool problem);

  PluginServices* services_;
  Context context_;
  std::vector<app::AvailableExportKind> kinds_;
  std::optional<Result<ExportSource>> source_;
  // Each format's option values as last set, by exporter and kind.
  std::map<std::string, nlohmann::ordered_json> optionValues_;
  struct OptionRow {
    OptionField field;
    QLabel* label = nullptr;
    QWidget* control = nullptr;
  };
  std::vector<OptionRow> optionRows_;
  std::string shownKind_;
  bool opened_ = false;
  ExportRun* run_ = nullptr;  // a child while it runs

  QGroupBox* whatBox_ = nullptr;
  QLabel* subjectLabel_ = nullptr;
  QComboBox* subject_ = nullptr;
  QLabel* subjectInfo_ = nullptr;
  QGroupBox* formatBox_ = nullptr;
  QLabel* formatLabel_ = nullptr;
  QComboBox* format_ = nullptr;
  QLabel* formatInfo_ = nullptr;
  QLabel* destinationLabel_ = nullptr;
  QLineEdit* destination_ = nullptr;
  QPushButton* browse_ = nullptr;
  QGroupBox* optionsBox_ = nullptr;
  QFormLayout* optionsLayout_ = nullptr;
  QGroupBox* pictureBox_ = nullptr;
  QLabel* sizeLabel_ = nullptr;
  QSpinBox* width_ = nullptr;
  QLabel* byLabel_ = nullptr;
  QSpinBox* height_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QLabel* styleLabel_ = nullptr;
  QComboBox* style_ = nullptr;
  QLabel* cameraLabel_ = nullptr;
  QComboBox* camera_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* timeLeft_ = nullptr;
  QLabel* outcome_ = nullptr;
  QPushButton* export_ = nullptr;
  QPushButton* cancel_ = nullptr;
};

}  // namespace signwright::editor
