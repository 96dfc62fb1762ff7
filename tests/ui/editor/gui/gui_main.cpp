// The GUI tests' main: sets up the private X server and directories (GuiEnvironment), runs the
// tests inside a QApplication and takes the environment down. Listing the tests (CTest's
// discovery) needs none of that.
#include <QApplication>

#include <cstring>

#include <gtest/gtest.h>

#include "gui_environment.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--gtest_list_tests", 18) == 0) return RUN_ALL_TESTS();
  }
  signwright::test::GuiEnvironment environment("signwright gui tests");
  if (!environment.ready()) return 1;
  int qtArgc = 1;
  QApplication application(qtArgc, argv);
  QApplication::setApplicationName(QStringLiteral("signwright"));
  QApplication::setOrganizationName(QStringLiteral("signwright"));
  return RUN_ALL_TESTS();
}
