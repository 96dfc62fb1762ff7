#include "gui_environment.hpp"

#include <signal.h>
#include <stdlib.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>

#include "offscreen_renderer.hpp"
#include "signwright/lexicon/user_lexicon.hpp"

namespace signwright::test {

namespace {

std::filesystem::path& scratch() {
  static std::filesystem::path directory;
  return directory;
}

QString& display() {
  static QString name;
  return name;
}

// Starts Xvfb on the first free display: Xvfb picks the number itself and writes it to the pipe
// given by -displayfd. Answers its pid, or -1.
pid_t startXvfb(std::string& displayName) {
  int ends[2];
  if (pipe(ends) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    // Xvfb ends with the program even when the program ends without tearing down (a crash, an
    // exit from a test).
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    close(ends[0]);
    // Xvfb's chatter (probing taken display numbers) goes to a log beside the other files.
    const std::string log = (scratch() / "xvfb.log").string();
    if (FILE* file = std::fopen(log.c_str(), "w")) dup2(fileno(file), STDERR_FILENO);
    const std::string fd = std::to_string(ends[1]);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1200x24", "-nolisten",
           "tcp", "-noreset", static_cast<char*>(nullptr));
    std::fprintf(stderr, "cannot run Xvfb (install xvfb)\n");
    _exit(127);
  }
  close(ends[1]);
  if (pid < 0) {
    close(ends[0]);
    return -1;
  }
  std::string number;
  char c = 0;
  while (read(ends[0], &c, 1) == 1 && c != '\n') number += c;
  close(ends[0]);
  if (number.empty()) {
    waitpid(pid, nullptr, 0);
    return -1;
  }
  displayName = ":" + number;
  return pid;
}

}  // namespace

GuiEnvironment::GuiEnvironment(const char* who) {
  char pattern[] = "/tmp/signwright-gui-XXXXXX";
  if (mkdtemp(pattern) == nullptr) {
    std::fprintf(stderr, "%s: mkdtemp: %s\n", who, std::strerror(errno));
    return;
  }
  scratch() = pattern;
  for (const char* variable : {"XDG_DATA_HOME", "XDG_CONFIG_HOME", "XDG_CACHE_HOME"}) {
    const auto directory = scratch() / variable;
    std::filesystem::create_directories(directory);
    setenv(variable, directory.c_str(), 1);
  }
  setenv("XDG_RUNTIME_DIR", scratch().c_str(), 1);

  std::string displayName;
  if (const char* given = std::getenv("SIGNWRIGHT_TEST_DISPLAY"); given != nullptr && *given) {
    displayName = given;
  } else {
    xvfb_ = startXvfb(displayName);
    if (xvfb_ < 0) {
      std::cerr << who << ": could not start Xvfb (see " << (scratch() / "xvfb.log").string()
                << ")\n";
      return;
    }
  }
  setenv("DISPLAY", displayName.c_str(), 1);
  setenv("QT_QPA_PLATFORM", "xcb", 1);
  unsetenv("WAYLAND_DISPLAY");
  display() = QString::fromStdString(displayName);

  editor::prepareEditorApplication();  // the editor's own GL and scaling settings
  ready_ = true;
}

GuiEnvironment::~GuiEnvironment() {
  if (xvfb_ > 0) {
    kill(xvfb_, SIGTERM);
    waitpid(xvfb_, nullptr, 0);
  }
  if (!scratch().empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(scratch(), ignored);
  }
}

const std::filesystem::path& guiScratchDirectory() {
  return scratch();
}

QString guiDisplay() {
  return display();
}

std::filesystem::path copyOfDefaultLexicon(const std::string& name) {
  const std::filesystem::path target = scratch() / name;
  std::filesystem::remove(target);
  auto ensured = lexicon::ensureLexiconAt(target);
  if (!ensured.ok()) {
    std::cerr << "no default lexicon: " << ensured.error().message << "\n";
    return {};
  }
  return target;
}

}  // namespace signwright::test
