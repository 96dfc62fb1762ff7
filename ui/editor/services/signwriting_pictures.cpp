#include "signwriting_pictures.hpp"

#include <QCoreApplication>

#include <algorithm>

#include "signwright/notation/signwriting/drawing.hpp"

namespace signwright::editor {

namespace sw = signwright::signwriting;

SignWritingPictures::SignWritingPictures(std::vector<std::filesystem::path> pluginDirectories)
    : pluginDirectories_(std::move(pluginDirectories)) {}

SignWritingPictures::~SignWritingPictures() = default;

Result<QImage> SignWritingPictures::picture(const QString& text, double scale, int maxHeight) {
  const QString key = QString::number(scale) + QLatin1Char(' ') + QString::number(maxHeight) +
                      QLatin1Char(' ') + text;
  if (const QImage* cached = cache_.object(key)) return *cached;
  if (!triedFonts_) {
    triedFonts_ = true;
    auto folder = sw::findSuttonFonts(std::nullopt, pluginDirectories_);
    auto opened = folder ? sw::SuttonFonts::open(*folder) : Result<sw::SuttonFonts>(folder.error());
    if (opened) {
      fonts_ = std::make_unique<sw::SuttonFonts>(std::move(opened).value());
    } else {
      fontProblem_ = QString::fromStdString(opened.error().message);
    }
  }
  if (!fonts_) return Error{fontProblem_.toStdString()};
  const std::string utf8 = text.trimmed().toStdString();
  sw::SignText parsed;
  if (auto error = sw::parseText(utf8, parsed)) {
    return Error{QCoreApplication::translate("SignWritingPictures", "offset %1: %2")
                     .arg(error->offset)
                     .arg(QString::fromStdString(error->reason))
                     .toStdString()};
  }
  if (parsed.items.empty()) {
    return Error{
        QCoreApplication::translate("SignWritingPictures", "no SignWriting").toStdString()};
  }
  auto drawing = sw::layoutText(parsed, *fonts_);
  if (!drawing) return drawing.error();
  if (maxHeight > 0) scale = std::min(scale, maxHeight / drawing->height);
  const sw::RgbaPicture picture = sw::rasterise(*drawing, *fonts_, scale);
  QImage image(picture.width, picture.height, QImage::Format_RGBA8888);
  for (int row = 0; row < picture.height; ++row) {
    std::copy_n(picture.rgba.data() + static_cast<std::size_t>(row) * picture.width * 4,
                static_cast<std::size_t>(picture.width) * 4, image.scanLine(row));
  }
  cache_.insert(key, new QImage(image));
  return image;
}

}  // namespace signwright::editor
