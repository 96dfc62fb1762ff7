#pragma once
// The editor's plugins: it discovers and loads them once (the host's search path plus --plugins),
// picks the renderer, offers every body model variant as a character, and makes the objects the
// views need: one renderer per GL context, one body model per character (shared), and the mouse and
// keyboard input device.

#include <QString>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene_model.hpp"
#include "signwright/kernel/plugin/body_model.hpp"
#include "signwright/kernel/plugin/input_device.hpp"
#include "signwright/kernel/plugin/renderer.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::editor {

inline constexpr const char* kMouseKeyboardPluginId = "org.signwright.mouse-keyboard";

class PluginServices {
 public:
  // Discovers and loads the plugins of the search path with `pluginDirectories` (--plugins).
  explicit PluginServices(std::vector<std::string> pluginDirectories);
  ~PluginServices();
  PluginServices(const PluginServices&) = delete;
  PluginServices& operator=(const PluginServices&) = delete;

  plugin::PluginRegistry& registry() { return *registry_; }
  // The folders given with --plugins, searched before the search path: the session's plugins
  // are loaded again from them where a registry of its own is needed (an export's thread).
  const std::vector<std::string>& pluginDirectories() const { return pluginDirectories_; }

  // The renderer plugin the views use, "" when none loaded; why not, for people.
  const std::string& rendererId() const { return rendererId_; }
  QString rendererProblem() const;
  Result<plugin::PluginPtr<plugin::Renderer>> createRenderer();
  // The renderer the avatar views share: they draw in turn on the GUI thread, and a body posed
  // for one view's frame is not skinned again for the next view of the same posture (the two
  // hand views draw the same level of detail). It keeps GL objects per context, each view
  // releasing its own.
  Result<std::shared_ptr<plugin::Renderer>> viewRenderer();
  std::vector<Choice> styles() const { return styles_; }

  // "<body model id>#<variant id>" for every variant of every body model.
  std::vector<Choice> characters() const { return characters_; }
  // The body model of a character (the first one for "" or an unknown id); null when there is
  // none. Shared: body models hold no GL state.
  std::shared_ptr<plugin::BodyModel> bodyModel(const std::string& character);
  QString bodyModelProblem() const;
  // An avatar file (.vrm, .glb, .gltf) made a character through the avatar file plugin: its id
  // is "file:<absolute path>". A file that cannot be read or is not a humanoid fails with the
  // reason, and the characters stay as they were. Opening the same file again gives its id.
  Result<std::string> openAvatarFile(const std::filesystem::path& file);

  Result<plugin::PluginPtr<plugin::InputDevice>> createMouseKeyboard();

 private:
  std::vector<std::string> pluginDirectories_;
  std::unique_ptr<plugin::PluginRegistry> registry_;
  std::string rendererId_;
  std::vector<Choice> styles_;
  std::vector<Choice> characters_;
  std::map<std::string, std::shared_ptr<plugin::BodyModel>> bodyModels_;
  std::shared_ptr<plugin::Renderer> viewRenderer_;
};

}  // namespace signwright::editor
