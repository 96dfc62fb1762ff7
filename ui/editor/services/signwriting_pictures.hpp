#pragma once
// SignWriting as pictures for the editor's widgets: the drawing library of the SignWriting plugin
// (plugins/notation/signwriting/draw: the Sutton fonts through FreeType) renders RGBA, which
// becomes a QImage. The fonts are found once, in the SignWriting plugin's data folder on the
// plugin search path; pictures are cached by text and height.

#include <QCache>
#include <QImage>
#include <QString>

#include <filesystem>
#include <memory>
#include <vector>

#include "signwright/kernel/result.hpp"

namespace signwright::signwriting {
class SuttonFonts;
}

namespace signwright::editor {

class SignWritingPictures {
 public:
  explicit SignWritingPictures(std::vector<std::filesystem::path> pluginDirectories);
  ~SignWritingPictures();
  SignWritingPictures(const SignWritingPictures&) = delete;
  SignWritingPictures& operator=(const SignWritingPictures&) = delete;

  // The FSW or SWU text (a sign or sign text) drawn at `scale` pixels per FSW unit, shrunk so
  // that it is at most `maxHeight` pixels high (0: no limit); the error says why not, for people
  // (the text's first problem with its offset, or the fonts that are missing).
  Result<QImage> picture(const QString& text, double scale = 1.0, int maxHeight = 0);

 private:
  std::vector<std::filesystem::path> pluginDirectories_;
  std::unique_ptr<signwriting::SuttonFonts> fonts_;
  QString fontProblem_;
  bool triedFonts_ = false;
  QCache<QString, QImage> cache_{200};
};

}  // namespace signwright::editor
