#pragma once
// What every GUI test and the editor benchmark run in: a private X server (Xvfb, started on a
// free display number and stopped by its pid), private XDG directories, and a QApplication with
// the editor's OpenGL format.
#include <sys/types.h>

#include <QString>

#include <filesystem>
#include <string>

namespace signwright::test {

// Sets the environment up on construction (scratch directory, XDG homes, Xvfb unless
// SIGNWRIGHT_TEST_DISPLAY names a display, DISPLAY and the xcb platform, Qt's default surface
// format) and takes it down again on destruction. Make it before the QApplication.
class GuiEnvironment {
 public:
  explicit GuiEnvironment(const char* who);
  ~GuiEnvironment();
  GuiEnvironment(const GuiEnvironment&) = delete;
  GuiEnvironment& operator=(const GuiEnvironment&) = delete;

  // False when the X server could not be started (the message went to stderr).
  bool ready() const { return ready_; }

 private:
  pid_t xvfb_ = -1;
  bool ready_ = false;
};

// The private directory (XDG data, config and cache homes live below it).
const std::filesystem::path& guiScratchDirectory();
// A fresh copy of the bundled default lexicon in the scratch directory, named `name`; empty (with
// the reason on stderr) when there is none.
std::filesystem::path copyOfDefaultLexicon(const std::string& name);
// The X display in use (":N").
QString guiDisplay();

}  // namespace signwright::test
