#include "plugin_services.hpp"

#include <dlfcn.h>

#include <QCoreApplication>

#include <algorithm>

#include "signwright/app/avatar_choice.hpp"
#include "signwright/app/plugin_choice.hpp"
#include "signwright/app/session.hpp"

namespace signwright::editor {

using plugin::PluginKind;
using plugin::PluginState;

namespace {

QString text(const std::string& value) {
  return QString::fromStdString(value);
}

// A renderer plugin finds the windowing system's current GL context through the global symbol
// scope (glXGetCurrentContext). When the editor itself is a module loaded with RTLD_LOCAL, Qt's
// libGLX is loaded privately with it; promote it to the global scope so plugins can see it.
void shareGlxWithPlugins() {
  for (const char* library : {"libGLX.so.0", "libGL.so.1"}) {
    if (::dlopen(library, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL) != nullptr) return;
  }
}

// The session's plugins (app/session.hpp), loaded once GLX is visible to them.
std::unique_ptr<plugin::PluginRegistry> loadPluginsSharingGlx(
    std::vector<std::string> pluginDirectories) {
  shareGlxWithPlugins();
  return app::loadPlugins({std::nullopt, std::move(pluginDirectories)});
}

}  // namespace

PluginServices::PluginServices(std::vector<std::string> pluginDirectories)
    : pluginDirectories_(pluginDirectories),
      registry_(loadPluginsSharingGlx(std::move(pluginDirectories))) {
  // The renderer and the default character's body model by the plugin choice rule, as on the
  // command line: the chosen body model's characters come first.
  if (auto chosen = app::choosePlugin(*registry_, PluginKind::Renderer, std::nullopt)) {
    rendererId_ = *chosen;
    if (auto renderer = registry_->instance<plugin::Renderer>(rendererId_); renderer.ok()) {
      for (const plugin::RenderStyle& style : renderer.value()->styles()) {
        styles_.push_back({text(style.id), text(style.name), text(style.description)});
      }
    }
  }
  std::vector<std::string> bodyModels = registry_->loaded(PluginKind::BodyModel);
  if (auto chosen = app::choosePlugin(*registry_, PluginKind::BodyModel, std::nullopt)) {
    std::stable_partition(bodyModels.begin(), bodyModels.end(),
                          [&](const std::string& id) { return id == *chosen; });
  }
  for (const std::string& id : bodyModels) {
    auto model = registry_->instance<plugin::BodyModel>(id);
    if (!model.ok()) continue;
    const auto info = registry_->find(id);
    const QString pluginName =
        info && info->metadata ? text(info->metadata->description) : text(id);
    for (const plugin::CharacterVariant& variant : model.value()->variants()) {
      characters_.push_back(
          {text(id + "#" + variant.id), text(variant.name),
           text(variant.description) + QStringLiteral(" (") + pluginName + QStringLiteral(")")});
    }
  }
}

PluginServices::~PluginServices() {
  bodyModels_.clear();
}

QString PluginServices::rendererProblem() const {
  if (!rendererId_.empty()) return {};
  QStringList refused;
  for (const plugin::PluginInfo& info : registry_->plugins()) {
    if (info.metadata && info.metadata->kind == PluginKind::Renderer &&
        info.state != PluginState::Loaded) {
      refused << QStringLiteral("%1: %2").arg(text(info.metadata->id), text(info.reason));
    }
  }
  if (!refused.isEmpty()) {
    return QCoreApplication::translate("PluginServices", "No renderer could be loaded:\n%1")
        .arg(refused.join(QStringLiteral("\n")));
  }
  return QCoreApplication::translate(
      "PluginServices",
      "No renderer plugin was found on the plugin search path (see 'signwright plugins').");
}

Result<plugin::PluginPtr<plugin::Renderer>> PluginServices::createRenderer() {
  if (rendererId_.empty()) return Error{rendererProblem().toStdString()};
  return registry_->create<plugin::Renderer>(rendererId_);
}

Result<std::shared_ptr<plugin::Renderer>> PluginServices::viewRenderer() {
  if (!viewRenderer_) {
    auto made = createRenderer();
    if (!made.ok()) return made.error();
    viewRenderer_ = std::move(made).value();
  }
  return viewRenderer_;
}

std::shared_ptr<plugin::BodyModel> PluginServices::bodyModel(const std::string& character) {
  if (characters_.empty()) return nullptr;
  std::string chosen = characters_.front().id.toStdString();
  for (const Choice& choice : characters_) {
    if (choice.id.toStdString() == character) chosen = character;
  }
  if (auto found = bodyModels_.find(chosen); found != bodyModels_.end()) return found->second;
  const std::size_t hash = chosen.find('#');
  auto made = registry_->create<plugin::BodyModel>(chosen.substr(0, hash));
  if (!made.ok()) return nullptr;
  std::shared_ptr<plugin::BodyModel> model = std::move(made).value();
  if (!model->selectVariant(chosen.substr(hash + 1))) return nullptr;
  bodyModels_[chosen] = model;
  return model;
}

Result<std::string> PluginServices::openAvatarFile(const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(file, ec);
  if (ec) absolute = file;
  const std::string id = "file:" + absolute.string();
  if (bodyModels_.count(id) != 0) return id;
  app::AvatarChoice choice;
  choice.plugin = app::kAvatarFilePlugin;
  choice.file = absolute;
  choice.overrides = {{"file", absolute.string()}};
  auto made = app::makeAvatar(*registry_, choice);
  if (!made.ok()) return made.error();
  std::shared_ptr<plugin::BodyModel> model = std::move(made).value();
  const std::vector<plugin::CharacterVariant> variants = model->variants();
  Choice character{text(id), text(absolute.filename().string()), QString()};
  if (!variants.empty()) {
    character.name = text(variants.front().name);
    character.description = text(variants.front().description);
  }
  characters_.push_back(std::move(character));
  bodyModels_[id] = std::move(model);
  return id;
}

QString PluginServices::bodyModelProblem() const {
  if (!characters_.empty()) return {};
  return QCoreApplication::translate("PluginServices",
                                     "No avatar (body model plugin) was found on the plugin search "
                                     "path (see 'signwright plugins').");
}

Result<plugin::PluginPtr<plugin::InputDevice>> PluginServices::createMouseKeyboard() {
  const auto info = registry_->find(kMouseKeyboardPluginId);
  if (!info) {
    return Error{"the mouse and keyboard plugin (" + std::string(kMouseKeyboardPluginId) +
                 ") was not found on the plugin search path"};
  }
  if (info->state != PluginState::Loaded) {
    return Error{"the mouse and keyboard plugin was refused: " + info->reason};
  }
  return registry_->create<plugin::InputDevice>(kMouseKeyboardPluginId);
}

}  // namespace signwright::editor
