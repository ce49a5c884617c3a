#include "cli/NewActivityCommand.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Kernel.h"
#include "relact/State.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

constexpr int kExitCreated = 0;
constexpr int kExitInvalid = 2;
constexpr const char* kTemplateDirVariable = "RELACT_TEMPLATE_DIR";

/// A refusal of the command: printed as "relact new-activity: <message>", exit code 2.
class NewActivityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- the name -----------------------------------------------------------------------------

const std::set<std::string>& cppKeywords() {
  static const std::set<std::string> words = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
      "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
      "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
      "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
      "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
      "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
      "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
      "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
      "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
  return words;
}

// Names CMake keeps for itself (the plugin's target has the activity's name).
const std::set<std::string>& cmakeReservedTargets() {
  static const std::set<std::string> names = {
      "all", "clean", "help", "install", "test", "package", "package_source", "edit_cache",
      "rebuild_cache", "list_install_components", "ALL_BUILD", "ZERO_CHECK", "RUN_TESTS",
      "INSTALL", "PACKAGE"};
  return names;
}

/// Why `name` cannot be an activity type (a C++ class, a fact symbol, a CMake target); empty
/// when it can.
std::string nameProblem(const std::string& name) {
  if (name.empty()) return "the NAME is empty";
  for (std::size_t i = 0; i < name.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(name[i]);
    bool ok = std::isalpha(c) || c == '_' || (i > 0 && std::isdigit(c));
    if (c >= 0x80 || !ok)
      return "'" + name + "' is not a C++ identifier (a letter or '_', then letters, digits " +
             "and '_'): '" + name[i] + "' at character " + std::to_string(i + 1);
  }
  if (name[0] == '_' || name.find("__") != std::string::npos)
    return "'" + name + "' is reserved in C++ (a leading '_' or a '__')";
  if (cppKeywords().count(name)) return "'" + name + "' is a C++ keyword";
  if (relact::isStateName(name))
    return "'" + name + "' is a state name: every (" + name + " X) state fact would start it";
  if (cmakeReservedTargets().count(name)) return "'" + name + "' is a target name CMake reserves";
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  if (lower.rfind("relact", 0) == 0)
    return "'" + name + "' starts with 'relact', which names relact's own targets";
  return {};
}

/// The file of the bundled plugin that provides activity type `name`; empty when none does. A
/// plugin of the same name would be refused next to it, and the bundled one would run instead.
std::string bundledTypeFile(const std::string& name) {
  KernelOptions options;
  options.logStream = nullptr;
  Kernel kernel(options);
  kernel.load(Scenario{});
  for (const ActivityType& type : kernel.pluginTypes())
    if (type.name == name) return type.file;
  return {};
}

// ---- the templates ------------------------------------------------------------------------

/// <prefix>/share/relact/templates next to <prefix>/bin/relact; the build tree has the same
/// layout. RELACT_TEMPLATE_DIR overrides it.
fs::path templateRoot() {
  const char* env = std::getenv(kTemplateDirVariable);
  if (env && *env) {
    std::error_code ec;
    if (!fs::is_directory(env, ec))
      throw NewActivityError(std::string(env) + ": no such folder (from " + kTemplateDirVariable +
                             ")");
    return env;
  }
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw NewActivityError("cannot find the relact executable: /proc/self/exe: " + ec.message());
  fs::path root = exe.parent_path().parent_path() / "share" / "relact" / "templates";
  if (!fs::is_directory(root, ec))
    throw NewActivityError(root.string() + ": no templates there (they are installed with relact; " +
                           "set " + kTemplateDirVariable + " to use another folder)");
  return root;
}

struct TemplateFile {
  fs::path source;    ///< the template file
  fs::path relative;  ///< its path in the new folder, placeholders replaced
  std::string raw;    ///< its contents as in the template
  std::string text;   ///< its contents, placeholders replaced
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw NewActivityError(path.string() + ": cannot read the template file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Replaces every @KEY@ in `text` by values[KEY]; an unknown @KEY@ (upper case letters and '_')
/// is an error naming `where`, line and column.
std::string substitute(const std::string& text, const std::map<std::string, std::string>& values,
                       const std::string& where) {
  std::string out;
  std::size_t line = 1, lineStart = 0, i = 0;
  while (i < text.size()) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
    if (text[i] != '@') {
      out += text[i++];
      continue;
    }
    std::size_t end = i + 1;
    while (end < text.size() && (std::isupper(static_cast<unsigned char>(text[end])) || text[end] == '_'))
      ++end;
    if (end == i + 1 || end >= text.size() || text[end] != '@') {
      out += text[i++];
      continue;
    }
    std::string key = text.substr(i + 1, end - i - 1);
    auto value = values.find(key);
    if (value == values.end())
      throw NewActivityError(where + ":" + std::to_string(line) + ":" +
                             std::to_string(i - lineStart + 1) + ": unknown placeholder @" + key +
                             "@ (known: @NAME@, @NAME_UPPER@)");
    out += value->second;
    i = end + 1;
  }
  return out;
}

/// Files of templates/common, then of templates/<variant> (a variant's file replaces a common one
/// of the same path), with placeholders replaced in names and contents.
std::vector<TemplateFile> loadTemplates(const fs::path& root, const std::string& variant,
                                        const std::map<std::string, std::string>& values) {
  std::map<fs::path, TemplateFile> files;
  for (const std::string part : {"common", variant.c_str()}) {
    fs::path folder = root / part;
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
      throw NewActivityError(folder.string() + ": the template folder is missing");
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (!entry.is_regular_file()) continue;
      fs::path relative = fs::relative(entry.path(), folder);
      TemplateFile file;
      file.source = entry.path();
      file.relative = substitute(relative.string(), values, entry.path().string());
      file.raw = readFile(entry.path());
      file.text = substitute(file.raw, values, entry.path().string());
      files[relative] = std::move(file);
    }
  }
  std::vector<TemplateFile> out;
  for (auto& [relative, file] : files) out.push_back(std::move(file));
  return out;
}

bool isCppSource(const fs::path& path) {
  static const std::set<std::string> extensions = {".cpp", ".cc", ".h", ".hpp"};
  return extensions.count(path.extension().string()) > 0;
}

/// "file:line" where the templates' C++ code (comments aside) has `name` as a word, e.g. a member
/// (`log`) or a fact symbol (`hold`) that a class or activity of that name would clash with;
/// empty when it does not. Placeholders (@NAME@) are not words.
std::string templateUseOf(const std::string& name, const std::vector<TemplateFile>& files) {
  auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const TemplateFile& file : files) {
    if (!isCppSource(file.source)) continue;
    std::istringstream lines(file.raw);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
      line = line.substr(0, line.find("//"));
      for (std::size_t at = line.find(name); at != std::string::npos; at = line.find(name, at + 1)) {
        std::size_t end = at + name.size();
        bool word = (at == 0 || (!isWordChar(line[at - 1]) && line[at - 1] != '@')) &&
                    (end == line.size() || (!isWordChar(line[end]) && line[end] != '@'));
        if (word) return file.source.string() + ":" + std::to_string(number);
      }
    }
  }
  return {};
}

// ---- the new folder -----------------------------------------------------------------------

void writeFolder(const fs::path& dir, const std::vector<TemplateFile>& files) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw NewActivityError(dir.string() + ": cannot create the folder: " + ec.message());
  try {
    for (const TemplateFile& file : files) {
      fs::path target = dir / file.relative;
      fs::create_directories(target.parent_path());
      std::ofstream out(target, std::ios::binary);
      out << file.text;
      if (!out.flush()) throw NewActivityError(target.string() + ": cannot write the file");
    }
  } catch (...) {
    fs::remove_all(dir, ec);  // the folder did not exist before: leave nothing half-made
    throw;
  }
}

std::string upperCase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), ::toupper);
  return text;
}

/// "relact" when that name on PATH is this very executable, else this executable's full path:
/// the printed commands must work as they are.
std::string commandName() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    if (folder.empty()) continue;
    const fs::path candidate = fs::path(folder) / "relact";
    if (fs::exists(candidate, ec))
      return fs::equivalent(candidate, self, ec) ? "relact" : self.string();
  }
  return self.string();
}

void printNextSteps(const std::string& name, const fs::path& dir, bool threaded,
                    const std::vector<TemplateFile>& files) {
  std::printf("created %s: the %sactivity %s\n", dir.string().c_str(),
              threaded ? "threaded " : "", name.c_str());
  for (const TemplateFile& f : files) std::printf("  %s\n", (dir / f.relative).string().c_str());
  std::error_code ec;
  fs::path prefix = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path();
  const std::string d = dir.string();
  std::printf("next, against this relact (%s):\n", prefix.string().c_str());
  std::printf("  cmake -S %s -B %s/build -DCMAKE_PREFIX_PATH=%s\n", d.c_str(), d.c_str(),
              prefix.string().c_str());
  std::printf("  cmake --build %s/build && ctest --test-dir %s/build\n", d.c_str(), d.c_str());
  std::printf("  %s run %s/%s.yaml --plugin-path %s/build\n", commandName().c_str(), d.c_str(),
              name.c_str(), d.c_str());
  std::printf("or move it to plugins/%s/ in the relact source tree.\n", name.c_str());
}

int createActivity(const CommandLine& cl) {
  if (cl.positional.size() != 1)
    throw UsageError("'new-activity' needs exactly one NAME (the activity's type name)");
  const std::string name = cl.positional.front();
  if (std::string problem = nameProblem(name); !problem.empty())
    throw NewActivityError(problem + "; NAME must be usable as the C++ class and fact symbol");
  if (std::string file = bundledTypeFile(name); !file.empty())
    throw NewActivityError("'" + name + "' is a bundled activity type (" + file +
                           "): relact would refuse a second plugin of that name and run the " +
                           "bundled one; choose another NAME");
  const bool threaded = cl.hasSwitch("threaded");
  const fs::path dir = cl.value("dir", name);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec)))
    throw NewActivityError(dir.string() + ": already exists; choose another --dir");
  const std::map<std::string, std::string> values = {{"NAME", name},
                                                     {"NAME_UPPER", upperCase(name)}};
  std::vector<TemplateFile> files =
      loadTemplates(templateRoot(), threaded ? "threaded" : "plain", values);
  if (std::string use = templateUseOf(name, files); !use.empty())
    throw NewActivityError("'" + name + "' is a name the generated code uses itself (" + use +
                           "); choose another NAME");
  writeFolder(dir, files);
  printNextSteps(name, dir, threaded, files);
  return kExitCreated;
}

}  // namespace

int newActivityCommand(const CommandLine& cl) {
  try {
    return createActivity(cl);
  } catch (const NewActivityError& e) {
    std::fprintf(stderr, "relact new-activity: %s\n", e.what());
    return kExitInvalid;
  } catch (const fs::filesystem_error& e) {
    std::fprintf(stderr, "relact new-activity: %s\n", e.what());
    return kExitInvalid;
  }
}

}  // namespace relact::internal
