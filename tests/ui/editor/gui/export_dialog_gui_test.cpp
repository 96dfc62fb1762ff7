// File > Export... driven through its real widgets under Xvfb (issue 22), with the zoo's exporter
// (its kinds "csv" and "ppm") loaded beside the real plugins: the posture written as CSV and read
// back, the path in the success message; a long drawn export cancelled with the Cancel button,
// after which nothing is left and the dialog is still open; Escape while exporting cancels rather
// than closes; the choices are kept when the dialog opens again. The dialog is also grabbed, before
// and during an export, to export-dialog.png and export-dialog-running.png, for people to look
// at: in the folder SIGNWRIGHT_TEST_SCREENSHOTS names, else in the scratch directory (removed
// afterwards).
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "folder_names.hpp"

#include "editor_fixture.hpp"
#include "export_dialog.hpp"
#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/number_format.hpp"

namespace signwright::test {
namespace {

namespace fs = std::filesystem;
using editor::ExportDialog;
using editor::ExportSubject;

using test::namesIn;

// Where the dialog's pictures go.
fs::path screenshotFolder() {
  if (const char* folder = std::getenv("SIGNWRIGHT_TEST_SCREENSHOTS"); folder != nullptr && *folder)
    return folder;
  return guiScratchDirectory();
}

class ExportDialogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(plugins_.isValid());
    ASSERT_TRUE(out_.isValid());
    for (const char* file : {"sw_zoo_csv_exporter.so", "sw_zoo_csv_exporter.json"}) {
      fs::copy_file(fs::path(SIGNWRIGHT_PLUGIN_ZOO_DIR) / file,
                    fs::path(plugins_.path().toStdString()) / file);
    }
    editor_ = std::make_unique<EditorWindow>(
        "export-lexicon.sqlite", std::vector<std::string>{plugins_.path().toStdString()});
  }
  void TearDown() override { editor_.reset(); }

  // File > Export..., found in the File menu as a person would.
  ExportDialog* openFromTheFileMenu() {
    QAction* file = nullptr;
    for (QAction* menu : editor_->window().menuBar()->actions()) {
      if (menu->menu() != nullptr &&
          menu->menu()->actions().contains(editor_->window().exportAction())) {
        file = menu;
      }
    }
    EXPECT_NE(file, nullptr);
    if (file == nullptr) return nullptr;
    EXPECT_EQ(file->text(), QStringLiteral("&File"));
    EXPECT_EQ(editor_->window().exportAction()->text(), QStringLiteral("&Export…"));
    editor_->window().exportAction()->trigger();
    ExportDialog* dialog = editor_->window().exportDialog();
    EXPECT_NE(dialog, nullptr);
    if (dialog == nullptr) return nullptr;
    EXPECT_TRUE(waitUntil([&] { return dialog->isVisible(); }));
    return dialog;
  }
  fs::path out(const std::string& name) const { return fs::path(out_.path().toStdString()) / name; }

  QTemporaryDir plugins_;
  QTemporaryDir out_;
  std::unique_ptr<EditorWindow> editor_;
};

TEST_F(ExportDialogTest, WritesThePostureAsCsvAndSaysWhere) {
  Posture bent = editor_->posture();
  bent[Dof::rForearm_bendA] = 47.5f;
  editor_->document().editPosture(bent, QStringLiteral("bend"));
  editor_->window().showPanel(editor::Panel::Hand);

  ExportDialog* dialog = openFromTheFileMenu();
  ASSERT_NE(dialog, nullptr);
  EXPECT_EQ(dialog->subject(), ExportSubject::Posture);       // what the Hand panel holds
  EXPECT_FALSE(dialog->destinationEdit()->text().isEmpty());  // a name is suggested
  ASSERT_TRUE(dialog->chooseFormat("csv"));
  EXPECT_TRUE(dialog->destinationEdit()->text().endsWith(QStringLiteral(".csv")))
      << dialog->destinationEdit()->text().toStdString();
  EXPECT_FALSE(dialog->optionsBox()->isVisible());  // the CSV kind has no options

  // A name without the extension gets the format's.
  dialog->destinationEdit()->setText(QString::fromStdString(out("bent").string()));
  QSignalSpy finished(dialog, &ExportDialog::exportFinished);
  QTest::mouseClick(dialog->exportButton(), Qt::LeftButton);
  ASSERT_TRUE(waitUntil([&] { return finished.count() == 1; }));
  EXPECT_TRUE(finished.front().front().toBool()) << dialog->outcomeLabel()->text().toStdString();
  const fs::path file = out("bent.csv");
  EXPECT_EQ(dialog->destinationEdit()->text().toStdString(), file.string());
  ASSERT_TRUE(fs::exists(file));
  std::ifstream in(file);
  std::string line;
  bool found = false;
  while (std::getline(in, line)) found = found || line == "rForearm.bendA," + formatFloat(47.5f);
  EXPECT_TRUE(found) << "no forearm line in " << file;
  EXPECT_NE(dialog->outcomeLabel()->text().indexOf(QString::fromStdString(file.string())), -1)
      << dialog->outcomeLabel()->text().toStdString();
  EXPECT_FALSE(dialog->progressBar()->isVisible());
  EXPECT_EQ(namesIn(out_.path().toStdString()), (std::vector<std::string>{"bent.csv"}));

  // A folder that does not exist: said before any work, nothing written.
  dialog->destinationEdit()->setText(QString::fromStdString(out("no/such/x.csv").string()));
  QTest::mouseClick(dialog->exportButton(), Qt::LeftButton);
  EXPECT_FALSE(dialog->exporting());
  EXPECT_NE(dialog->outcomeLabel()->text().indexOf(QStringLiteral("Nothing was exported")), -1)
      << dialog->outcomeLabel()->text().toStdString();
  EXPECT_EQ(finished.count(), 1);

  // Closed and opened again: the format and destination are kept.
  QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
  EXPECT_TRUE(waitUntil([&] { return !dialog->isVisible(); }));
  ExportDialog* again = openFromTheFileMenu();
  ASSERT_EQ(again, dialog);
  EXPECT_EQ(
      dialog->kinds()[static_cast<std::size_t>(dialog->formatBox()->currentIndex())].kind.file.id,
      "csv");
  EXPECT_EQ(dialog->destinationEdit()->text().toStdString(), out("no/such/x.csv").string());
  QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
}

TEST_F(ExportDialogTest, CancelStopsALongExportAndLeavesNothing) {
  editor_->window().showPanel(editor::Panel::Gesture);
  ExportDialog* dialog = openFromTheFileMenu();
  ASSERT_NE(dialog, nullptr);
  EXPECT_EQ(dialog->subject(), ExportSubject::Gesture);
  ASSERT_TRUE(dialog->chooseFormat("ppm"));
  EXPECT_TRUE(dialog->destinationEdit()->text().endsWith(QLatin1Char('/')));
  ASSERT_NE(dialog->optionControl("pattern"), nullptr);
  EXPECT_TRUE(dialog->optionsBox()->isVisible());
  dialog->fpsBox()->setValue(240.0);  // 481 frames over the default gesture's 2 s
  dialog->widthBox()->setValue(320);
  dialog->heightBox()->setValue(240);
  EXPECT_NE(dialog->subjectInfo()->text().indexOf(QStringLiteral("481 frames")), -1)
      << dialog->subjectInfo()->text().toStdString();
  dialog->destinationEdit()->setText(QString::fromStdString(out("frames").string()));

  const fs::path shot = screenshotFolder() / "export-dialog.png";
  ASSERT_TRUE(dialog->grab().save(QString::fromStdString(shot.string())));

  QSignalSpy finished(dialog, &ExportDialog::exportFinished);
  QTest::mouseClick(dialog->exportButton(), Qt::LeftButton);
  ASSERT_TRUE(dialog->exporting());
  EXPECT_EQ(dialog->cancelButton()->text(), QStringLiteral("Cancel"));
  EXPECT_FALSE(dialog->exportButton()->isEnabled());
  EXPECT_FALSE(dialog->formatBox()->isEnabled());
  ASSERT_TRUE(waitUntil([&] { return dialog->progressBar()->value() >= 2; }));
  EXPECT_EQ(dialog->progressBar()->maximum(), 481);
  ASSERT_TRUE(waitUntil([&] {
    return dialog->timeLeftLabel()->text().startsWith(QStringLiteral("About"));
  })) << dialog->timeLeftLabel()->text().toStdString();
  EXPECT_TRUE(dialog->grab().save(
      QString::fromStdString((screenshotFolder() / "export-dialog-running.png").string())));

  // Escape (the window's close) does not close the dialog mid-export: it cancels.
  QTest::keyClick(dialog, Qt::Key_Escape);
  ASSERT_TRUE(waitUntil([&] { return finished.count() == 1; }));
  EXPECT_FALSE(finished.front().front().toBool());
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_LT(dialog->progressBar()->value(), 481);
  EXPECT_NE(dialog->outcomeLabel()->text().indexOf(QStringLiteral("cancelled")), -1)
      << dialog->outcomeLabel()->text().toStdString();
  EXPECT_TRUE(namesIn(out_.path().toStdString()).empty());

  // Again, stopped with the Cancel button this time.
  QTest::mouseClick(dialog->exportButton(), Qt::LeftButton);
  ASSERT_TRUE(dialog->exporting());
  ASSERT_TRUE(waitUntil([&] { return dialog->progressBar()->value() >= 1; }));
  QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(waitUntil([&] { return finished.count() == 2; }));
  EXPECT_FALSE(finished.back().front().toBool());
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_FALSE(dialog->exporting());
  EXPECT_EQ(dialog->cancelButton()->text(), QStringLiteral("Close"));
  EXPECT_TRUE(namesIn(out_.path().toStdString()).empty());

  QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
  EXPECT_TRUE(waitUntil([&] { return !dialog->isVisible(); }));
}

TEST_F(ExportDialogTest, ClosingTheWindowMidExportCancelsIt) {
  editor_->window().showPanel(editor::Panel::Gesture);
  ExportDialog* dialog = openFromTheFileMenu();
  ASSERT_NE(dialog, nullptr);
  ASSERT_TRUE(dialog->chooseFormat("ppm"));
  dialog->fpsBox()->setValue(240.0);
  dialog->destinationEdit()->setText(QString::fromStdString(out("frames/").string()));
  QTest::mouseClick(dialog->exportButton(), Qt::LeftButton);
  ASSERT_TRUE(dialog->exporting());
  ASSERT_TRUE(waitUntil([&] { return dialog->progressBar()->value() >= 1; }));
  editor_.reset();  // the window goes, and with it the dialog and its run
  EXPECT_TRUE(namesIn(out_.path().toStdString()).empty());
}

}  // namespace
}  // namespace signwright::test
