#include "signwright/plugin_host/plugin_registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <system_error>

#include <boost/dll/shared_library.hpp>

#include "signwright/plugin_host/elf_check.hpp"

namespace signwright::plugin {
namespace {

namespace fs = std::filesystem;
namespace dll = boost::dll;

using Library = std::shared_ptr<dll::shared_library>;

constexpr const char* kLibrarySuffix = ".so";
constexpr const char* kMetadataSuffix = ".json";

// Error messages are one line per problem; a state's reason is one line.
std::string oneLine(const std::string& message) {
  std::string line;
  for (char c : message) {
    if (c == '\n') {
      line += "; ";
    } else {
      line += c;
    }
  }
  return line;
}

std::optional<std::string> readFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) return std::nullopt;
  return text.str();
}

bool isRegularFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

}  // namespace

std::string_view stateName(PluginState state) {
  switch (state) {
    case PluginState::Found:
      return "found";
    case PluginState::Loaded:
      return "loaded";
    case PluginState::BadMetadata:
      return "bad-metadata";
    case PluginState::NotAPlugin:
      return "not-a-plugin";
    case PluginState::WrongAbi:
      return "wrong-abi";
    case PluginState::WrongInterface:
      return "wrong-interface";
    case PluginState::WrongInterfaceVersion:
      return "wrong-interface-version";
    case PluginState::MissingDependency:
      return "missing-dependency";
    case PluginState::DuplicateId:
      return "duplicate-id";
    case PluginState::FactoryFailed:
      return "factory-failed";
  }
  return "unknown";
}

struct PluginRegistry::Impl {
  struct Record {
    PluginInfo info;
    Library library;                           // set while loaded
    PluginFactory* factory = nullptr;          // valid while `library` is
    std::shared_ptr<PluginInterface> primary;  // the shared instance, while loaded
    std::size_t loadOrder = 0;                 // 1, 2, ... in the order plugins were loaded
  };

  std::vector<SearchDirectory> searchPath;
  std::vector<Record> records;
  std::size_t nextLoadOrder = 1;

  void refuse(Record& record, PluginState state, std::string reason) {
    record.primary.reset();
    record.factory = nullptr;
    record.library.reset();
    record.info.state = state;
    record.info.reason = oneLine(reason);
  }

  // Records that answer to `name` (their id or one they provide), usable ones only.
  std::vector<std::size_t> candidates(std::string_view name) const {
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const PluginInfo& info = records[i].info;
      if (!info.metadata || info.state == PluginState::DuplicateId) continue;
      const auto& provides = info.metadata->provides;
      if (info.metadata->id == name ||
          std::find(provides.begin(), provides.end(), name) != provides.end()) {
        found.push_back(i);
      }
    }
    return found;
  }

  Record* loadedRecord(std::string_view name) {
    for (std::size_t i : candidates(name)) {
      if (records[i].info.state == PluginState::Loaded) return &records[i];
    }
    return nullptr;
  }

  // "no plugin 'x' was found" / "plugin 'x' is not loaded (state: reason)".
  Error notAvailable(std::string_view name) const {
    const auto found = candidates(name);
    if (found.empty()) return Error{"no plugin '" + std::string(name) + "' was found"};
    const PluginInfo& info = records[found.front()].info;
    std::string message =
        "plugin '" + std::string(name) + "' is not loaded (" + std::string(stateName(info.state));
    if (!info.reason.empty()) message += ": " + info.reason;
    return Error{message + ")"};
  }

  std::size_t inUse(const Record& record) const {
    if (!record.library) return 0;
    const auto libraryReferences = static_cast<std::size_t>(record.library.use_count());
    std::size_t objects = libraryReferences - 1;  // the record's own reference
    if (record.primary) {
      objects -= 1;  // the shared instance's deleter
      objects += static_cast<std::size_t>(record.primary.use_count()) - 1;
    }
    return objects;
  }

  void scan(const SearchDirectory& directory, std::vector<Record>& into) {
    std::error_code error;
    std::set<std::string> stems;
    for (fs::directory_iterator it(directory.path, error), end; !error && it != end;
         it.increment(error)) {
      const fs::path& path = it->path();
      const std::string extension = path.extension().string();
      if ((extension == kLibrarySuffix || extension == kMetadataSuffix) && isRegularFile(path)) {
        stems.insert(path.stem().string());
      }
    }
    for (const std::string& stem : stems) {
      Record record;
      PluginInfo& info = record.info;
      info.name = stem;
      info.library = directory.path / (stem + kLibrarySuffix);
      info.metadataFile = directory.path / (stem + kMetadataSuffix);
      info.origin = directory.origin;
      const std::string metadataName = stem + kMetadataSuffix;
      if (!isRegularFile(info.metadataFile)) {
        refuse(record, PluginState::BadMetadata,
               "no metadata file " + metadataName + " beside the library");
      } else if (!isRegularFile(info.library)) {
        refuse(record, PluginState::BadMetadata,
               "no library " + stem + kLibrarySuffix + " beside the metadata file");
      } else if (auto text = readFile(info.metadataFile); !text) {
        refuse(record, PluginState::BadMetadata, "metadata " + metadataName + ": cannot be read");
      } else if (auto metadata = parsePluginMetadata(*text); !metadata.ok()) {
        refuse(record, PluginState::BadMetadata,
               "metadata " + metadataName + ": " + metadata.error().message);
      } else {
        info.metadata = std::move(metadata).value();
      }
      into.push_back(std::move(record));
    }
  }

  void discover() {
    std::vector<Record> kept;  // loaded plugins stay as they are
    for (Record& record : records) {
      if (record.info.state == PluginState::Loaded) kept.push_back(std::move(record));
    }
    std::vector<Record> fresh;
    for (const SearchDirectory& directory : searchPath) {
      std::vector<Record> found;
      scan(directory, found);
      for (Record& record : found) {
        auto same = std::find_if(kept.begin(), kept.end(), [&](const Record& loaded) {
          return loaded.library && loaded.info.library == record.info.library;
        });
        if (same != kept.end()) {
          fresh.push_back(std::move(*same));
          kept.erase(same);
        } else {
          fresh.push_back(std::move(record));
        }
      }
    }
    for (Record& record : kept) fresh.push_back(std::move(record));
    records = std::move(fresh);

    // The first plugin with an id wins; later ones are never loaded.
    for (std::size_t i = 0; i < records.size(); ++i) {
      Record& record = records[i];
      if (!record.info.metadata || record.info.state == PluginState::Loaded) continue;
      for (std::size_t j = 0; j < records.size(); ++j) {
        const Record& other = records[j];
        if (j == i || !other.info.metadata || other.info.metadata->id != record.info.metadata->id ||
            other.info.state == PluginState::DuplicateId) {
          continue;
        }
        if (j < i || other.info.state == PluginState::Loaded) {
          refuse(record, PluginState::DuplicateId,
                 "id '" + record.info.metadata->id + "' is already taken by " +
                     other.info.library.string());
          break;
        }
      }
    }
  }

  // Loads records[index]: handshake, dependencies, factory. Dependencies were visited first.
  void load(std::size_t index, const std::optional<std::string>& cycle) {
    Record& record = records[index];
    PluginInfo& info = record.info;
    const PluginMetadata& metadata = *info.metadata;

    // A cut library would be mapped past its file's end (SIGBUS): refused before the loader.
    if (auto broken = elfStructureProblem(info.library)) {
      refuse(record, PluginState::NotAPlugin, "cannot be loaded: " + *broken);
      return;
    }
    auto library = std::make_shared<dll::shared_library>();
    boost::dll::fs::error_code error;
    ::dlerror();  // forget an earlier failure, so the one read below is this load's
    library->load(info.library, dll::load_mode::rtld_now | dll::load_mode::rtld_local, error);
    if (error || !library->is_loaded()) {
      const char* why = ::dlerror();
      refuse(record, PluginState::NotAPlugin,
             std::string("cannot be loaded: ") + (why != nullptr ? why : error.message()));
      return;
    }
    record.library = library;

    if (!library->has(kAbiVersionSymbol)) {
      refuse(record, PluginState::NotAPlugin,
             std::string("exports no ") + kAbiVersionSymbol + "(): not a Signwright plugin");
      return;
    }
    info.abiVersion = library->get<std::uint32_t()>(kAbiVersionSymbol)();
    if (info.abiVersion != kPluginAbiVersion) {
      refuse(record, PluginState::WrongAbi,
             "built for plugin ABI version " + std::to_string(info.abiVersion) +
                 "; this Signwright loads plugin ABI version " + std::to_string(kPluginAbiVersion));
      return;
    }
    if (!library->has(kInterfaceSymbol)) {
      refuse(record, PluginState::NotAPlugin,
             std::string("exports no ") + kInterfaceSymbol + "(): not a Signwright plugin");
      return;
    }
    const char* exported = library->get<const char*()>(kInterfaceSymbol)();
    info.interfaceId = exported != nullptr ? exported : "";
    const std::string_view expected = interfaceId(metadata.kind);
    if (info.interfaceId != expected) {
      const auto found = splitInterfaceId(info.interfaceId);
      const auto wanted = splitInterfaceId(expected);
      if (found && wanted && found->name == wanted->name) {
        refuse(record, PluginState::WrongInterfaceVersion,
               "implements " + info.interfaceId + "; this Signwright expects " +
                   std::string(expected));
      } else {
        refuse(record, PluginState::WrongInterface,
               "implements " +
                   (info.interfaceId.empty() ? std::string("no interface") : info.interfaceId) +
                   ", but its metadata says kind '" + std::string(kindName(metadata.kind)) +
                   "', which is " + std::string(expected));
      }
      return;
    }
    if (!library->has(kFactorySymbol)) {
      refuse(record, PluginState::NotAPlugin,
             std::string("exports no factory (") + kFactorySymbol + ")");
      return;
    }
    record.factory = &library->get_alias<PluginFactory>(kFactorySymbol);

    if (cycle) {
      refuse(record, PluginState::MissingDependency, "dependency cycle: " + *cycle);
      return;
    }
    for (const std::string& dependency : metadata.depends) {
      const auto found = candidates(dependency);
      if (found.empty()) {
        refuse(record, PluginState::MissingDependency,
               "needs '" + dependency + "', which was not found");
        return;
      }
      const bool loaded = std::any_of(found.begin(), found.end(), [&](std::size_t i) {
        return records[i].info.state == PluginState::Loaded;
      });
      if (!loaded) {
        refuse(record, PluginState::MissingDependency,
               "needs '" + dependency + "', which was refused (" +
                   std::string(stateName(records[found.front()].info.state)) + ")");
        return;
      }
    }

    PluginContext context;
    context.id = metadata.id;
    context.libraryPath = info.library.string();
    context.dataDirectory = (info.library.parent_path() / info.name).string();
    context.configuration = metadata.configuration;
    context.configurationRules = metadata.configurationRules;
    FactoryResult made = (*record.factory)(context);
    if (!made.ok() || !made.value()) {
      refuse(record, PluginState::FactoryFailed,
             "factory failed: " +
                 (made.ok() ? std::string("returned no object") : made.error().message));
      return;
    }
    record.primary =
        std::shared_ptr<PluginInterface>(made.value().release(), PluginDeleter{record.library});
    info.state = PluginState::Loaded;
    info.reason.clear();
    record.loadOrder = nextLoadOrder++;
  }

  void loadAll() {
    enum Mark : std::uint8_t { Unvisited, Visiting, Done };
    std::vector<Mark> marks(records.size(), Unvisited);
    std::vector<std::optional<std::string>> cycles(records.size());
    std::vector<std::size_t> stack;

    auto visit = [&](auto& self, std::size_t i) -> void {
      if (marks[i] == Done) return;
      if (marks[i] == Visiting) {
        // records[i] depends on itself through the plugins on the stack after it.
        const auto begin = std::find(stack.begin(), stack.end(), i);
        const std::vector<std::size_t> members(begin, stack.end());
        for (std::size_t k = 0; k < members.size(); ++k) {
          std::string path;
          for (std::size_t step = 0; step <= members.size(); ++step) {
            path += (step ? " -> " : "") +
                    records[members[(k + step) % members.size()]].info.metadata->id;
          }
          cycles[members[k]] = path;
        }
        return;
      }
      marks[i] = Visiting;
      stack.push_back(i);
      if (records[i].info.metadata) {
        for (const std::string& dependency : records[i].info.metadata->depends) {
          for (std::size_t candidate : candidates(dependency)) self(self, candidate);
        }
      }
      stack.pop_back();
      marks[i] = Done;
      if (records[i].info.state == PluginState::Found) load(i, cycles[i]);
    };
    for (std::size_t i = 0; i < records.size(); ++i) visit(visit, i);
  }

  void unloadEverything() {
    std::vector<Record*> loaded;
    for (Record& record : records) {
      if (record.library) loaded.push_back(&record);
    }
    // Dependents were loaded after their dependencies: let them go first.
    std::sort(loaded.begin(), loaded.end(),
              [](const Record* a, const Record* b) { return a->loadOrder > b->loadOrder; });
    for (Record* record : loaded) {
      record->primary.reset();
      record->factory = nullptr;
      record->library.reset();
    }
  }
};

PluginRegistry::PluginRegistry(std::vector<SearchDirectory> searchPath)
    : impl_(std::make_unique<Impl>()) {
  impl_->searchPath = std::move(searchPath);
}

PluginRegistry::~PluginRegistry() {
  impl_->unloadEverything();
}

void PluginRegistry::discover() {
  impl_->discover();
}

void PluginRegistry::loadAll() {
  impl_->loadAll();
}

const std::vector<SearchDirectory>& PluginRegistry::searchPath() const {
  return impl_->searchPath;
}

std::vector<PluginInfo> PluginRegistry::plugins() const {
  std::vector<PluginInfo> infos;
  infos.reserve(impl_->records.size());
  for (const auto& record : impl_->records) infos.push_back(record.info);
  return infos;
}

std::optional<PluginInfo> PluginRegistry::find(std::string_view idOrName) const {
  for (const auto& record : impl_->records) {
    const PluginInfo& info = record.info;
    if ((info.metadata && info.metadata->id == idOrName) || info.name == idOrName) return info;
  }
  return std::nullopt;
}

std::vector<std::string> PluginRegistry::loaded(PluginKind kind) const {
  std::vector<const Impl::Record*> matching;
  for (const auto& record : impl_->records) {
    if (record.info.state == PluginState::Loaded && record.info.metadata->kind == kind) {
      matching.push_back(&record);
    }
  }
  std::sort(matching.begin(), matching.end(),
            [](const auto* a, const auto* b) { return a->loadOrder < b->loadOrder; });
  std::vector<std::string> ids;
  for (const auto* record : matching) ids.push_back(record->info.metadata->id);
  return ids;
}

Result<std::shared_ptr<PluginInterface>> PluginRegistry::instanceOf(std::string_view id,
                                                                    PluginKind kind) {
  Impl::Record* record = impl_->loadedRecord(id);
  if (record == nullptr) return impl_->notAvailable(id);
  if (record->info.metadata->kind != kind) {
    return Error{"plugin '" + std::string(id) + "' is a " +
                 std::string(kindName(record->info.metadata->kind)) + ", not a " +
                 std::string(kindName(kind))};
  }
  return record->primary;
}

Result<PluginPtr<PluginInterface>> PluginRegistry::createOf(
    std::string_view id, PluginKind kind, const nlohmann::ordered_json& overrides) {
  Impl::Record* record = impl_->loadedRecord(id);
  if (record == nullptr) return impl_->notAvailable(id);
  const PluginMetadata& metadata = *record->info.metadata;
  if (metadata.kind != kind) {
    return Error{"plugin '" + std::string(id) + "' is a " + std::string(kindName(metadata.kind)) +
                 ", not a " + std::string(kindName(kind))};
  }
  auto configuration = applyConfiguration(metadata, overrides);
  if (!configuration.ok()) return configuration.error();
  PluginContext context;
  context.id = metadata.id;
  context.libraryPath = record->info.library.string();
  context.dataDirectory = (record->info.library.parent_path() / record->info.name).string();
  context.configuration = std::move(configuration).value();
  context.configurationRules = metadata.configurationRules;
  FactoryResult made = (*record->factory)(context);
  if (!made.ok()) return Error{"plugin '" + metadata.id + "': " + made.error().message};
  if (!made.value()) return Error{"plugin '" + metadata.id + "': returned no object"};
  return PluginPtr<PluginInterface>(made.value().release(), PluginDeleter{record->library});
}

std::size_t PluginRegistry::objectsInUse(std::string_view id) const {
  for (const auto& record : impl_->records) {
    if (record.info.state == PluginState::Loaded && record.info.metadata->id == id) {
      return impl_->inUse(record);
    }
  }
  return 0;
}

Status PluginRegistry::unload(std::string_view id) {
  Impl::Record* record = nullptr;
  for (auto& candidate : impl_->records) {
    if (candidate.info.state == PluginState::Loaded && candidate.info.metadata->id == id) {
      record = &candidate;
    }
  }
  if (record == nullptr) return impl_->notAvailable(id);
  if (const std::size_t objects = impl_->inUse(*record); objects > 0) {
    return Error{"plugin '" + std::string(id) + "' is in use by " + std::to_string(objects) +
                 (objects == 1 ? " object" : " objects") + "; it stays loaded"};
  }
  const PluginMetadata& metadata = *record->info.metadata;
  for (const auto& other : impl_->records) {
    if (&other == record || other.info.state != PluginState::Loaded) continue;
    for (const std::string& dependency : other.info.metadata->depends) {
      const auto& provides = metadata.provides;
      if (dependency == metadata.id ||
          std::find(provides.begin(), provides.end(), dependency) != provides.end()) {
        return Error{"plugin '" + std::string(id) + "' is needed by '" + other.info.metadata->id +
                     "'; it stays loaded"};
      }
    }
  }
  record->primary.reset();
  record->factory = nullptr;
  record->library.reset();
  record->info.state = PluginState::Found;
  record->info.reason.clear();
  record->info.abiVersion = 0;
  record->info.interfaceId.clear();
  record->loadOrder = 0;
  return {};
}

}  // namespace signwright::plugin
