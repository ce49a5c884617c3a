#include "cli/ShellInterpreter.h"

#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "common/InputError.h"
#include "core/SharedState.h"
#include "relational/FactParser.h"

namespace relact::internal {

const char* const kShellHelp =
    "  (Timer t){ duration=2 }   add a fact; a fact naming an activity type starts it\n"
    "  (Timer t)!                remove a fact; removing an activity's fact stops it\n"
    "  ? (conv Timer t)          print the matching facts, or \"no\"; _ matches any symbol,\n"
    "                            ?X a variable: ? (conv _ t)\n"
    "  state                     print every fact\n"
    "  plugins                   activity types, the files that provide them, refused files\n"
    "  reload NAME               load a new build of a plugin (an activity type or file stem)\n"
    "  wait (conv Timer t) [S]   until a matching fact holds (printed), S kernel seconds pass\n"
    "                            (default 30) or Ctrl+C: for piped commands\n"
    "  hide (pose _)             leave matching fact changes out of the timeline (hide: list)\n"
    "  show (pose _)             print them again\n"
    "  help                      this text\n"
    "  quit, exit, Ctrl+D        stop the activities and leave (exit code 0)\n"
    "  Ctrl+C                    interrupt every activity (interruptHandler(2), usually ABORT);\n"
    "                            a second Ctrl+C within 2 s leaves (exit code 130)\n"
    "  Tab                       complete a command, an activity type or a symbol of the state\n"
    "  Up/Down, Ctrl+R           history (kept in $RELACT_HISTORY, default ~/.relact_history)\n"
    "  Lines starting with # are comments. Fact changes print as they happen: time, + or -, "
    "fact.\n";

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

/// "reload KOMO" → {"reload", "KOMO"}; the rest after the first word, trimmed.
std::pair<std::string, std::string> splitWord(const std::string& line) {
  const auto end = line.find_first_of(" \t");
  if (end == std::string::npos) return {line, {}};
  return {line.substr(0, end), trimmed(line.substr(end))};
}

}  // namespace

ShellInterpreter::ShellInterpreter(Kernel& kernel, TimelineFilter& filter,
                                   std::function<bool()> kernelRunning,
                                   std::function<void()> printKernelOutput, std::FILE* out,
                                   std::FILE* err)
    : kernel_(kernel),
      filter_(filter),
      kernelRunning_(std::move(kernelRunning)),
      printKernelOutput_(std::move(printKernelOutput)),
      out_(out),
      err_(err) {}

ShellInterpreter::Next ShellInterpreter::execute(const std::string& rawLine) {
  ++lineNumber_;
  const std::string line = trimmed(rawLine);
  Next next = Next::Continue;
  if (line.empty() || line[0] == '#') return next;
  if (line[0] == '(')
    changeFact(line);
  else if (line[0] == '?')
    query(trimmed(line.substr(1)));
  else
    next = runCommand(line);
  std::fflush(out_);
  return next;
}

ShellInterpreter::Next ShellInterpreter::runCommand(const std::string& line) {
  const auto [word, rest] = splitWord(line);
  if (word == "quit" || word == "exit") return Next::Quit;
  if (word == "reload")
    reload(rest);
  else if (word == "wait")
    waitFor(rest);
  else if (word == "hide")
    hide(rest);
  else if (word == "show")
    show(rest);
  else if (!rest.empty() && (word == "state" || word == "plugins" || word == "help"))
    error("'" + word + "' takes no argument (for matching facts use ? PATTERN)");
  else if (word == "state")
    printState();
  else if (word == "plugins")
    printPlugins();
  else if (word == "help")
    printHelp();
  else
    error("unknown command '" + word +
          "'; facts start with '(', queries with '?'; type help for the commands");
  return Next::Continue;
}

void ShellInterpreter::changeFact(const std::string& text) {
  Fact fact;
  try {
    fact = parseFact(text, "input");
  } catch (const InputError& e) {
    error(e.message());
    return;
  }
  if (fact.negated && !kernel_.isTrue(fact.tupleString()))
    std::fprintf(out_, "not in the state: %s\n", fact.tupleString().c_str());
  kernel_.addFact(text);
  waitForTick();
}

void ShellInterpreter::query(const std::string& pattern) {
  if (pattern.empty()) {
    error("'?' needs a pattern, e.g. ? (conv KOMO)");
    return;
  }
  std::vector<std::string> found;
  try {
    found = kernel_.query(pattern);
  } catch (const InputError& e) {
    error(e.message());
    return;
  }
  if (found.empty()) std::fputs("no\n", out_);
  for (const std::string& f : found) std::fprintf(out_, "%s\n", f.c_str());
}

void ShellInterpreter::printState() {
  const std::vector<std::string> facts = kernel_.facts();
  if (facts.empty()) std::fputs("(no facts)\n", out_);
  for (const std::string& f : facts) {
    // A fact another kernel shared (docs/sharing.md) names its origin.
    std::string origin = kernel_.factOrigin(f);
    if (origin.empty())
      std::fprintf(out_, "%s\n", f.c_str());
    else
      std::fprintf(out_, "%s    # from %s\n", f.c_str(), origin.c_str());
  }
}

void ShellInterpreter::printPlugins() {
  const std::vector<ActivityType> types = kernel_.pluginTypes();
  if (types.empty()) std::fputs("(no activity types loaded)\n", out_);
  for (const ActivityType& t : types)
    std::fprintf(out_, "%-20s %s\n", t.name.c_str(), t.file.c_str());
  for (const PluginError& e : kernel_.pluginRefusals())
    std::fprintf(out_, "refused: %s\n", e.what());
}

bool ShellInterpreter::knownPlugin(const std::string& name) const {
  for (const ActivityType& t : kernel_.pluginTypes())
    if (t.name == name || std::filesystem::path(t.file).stem() == name || t.file == name)
      return true;
  return false;
}

void ShellInterpreter::reload(const std::string& name) {
  if (name.empty()) {
    error("reload needs an activity type or plugin file name (see plugins)");
    return;
  }
  if (!knownPlugin(name)) {
    error("reload: no loaded plugin provides '" + name + "' (see plugins)");
    return;
  }
  const std::uint64_t before = kernel_.reloads();
  kernel_.requestReload(name);
  // The kernel swaps the build in at a tick boundary; its log lines and, on refusal, an
  // (error plugin NAME) fact say how it went. Waiting here prints them before the next prompt.
  waitForTick();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (kernelRunning_() && kernel_.reloadPending() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  waitForTick();  // the refusal's error fact settles at the tick after the swap
  if (kernel_.reloadPending())
    std::fprintf(out_, "reload of %s is still pending\n", name.c_str());
  else if (kernel_.reloads() > before)
    std::fprintf(out_, "reloaded %s\n", name.c_str());
  else
    error("reload of " + name + " refused; the old build keeps running (see the log above)");
}

void ShellInterpreter::waitFor(const std::string& argument) {
  const auto close = argument.rfind(')');
  if (argument.empty() || argument[0] != '(' || close == std::string::npos) {
    error("wait needs a pattern in parentheses and optional seconds: wait (conv Timer t) 10");
    return;
  }
  const std::string pattern = argument.substr(0, close + 1);
  const std::string secondsText = trimmed(argument.substr(close + 1));
  double seconds = 30.0;
  try {
    std::size_t used = 0;
    if (!secondsText.empty()) seconds = std::stod(secondsText, &used);
    if (used != secondsText.size() || !(seconds >= 0)) throw std::invalid_argument(secondsText);
  } catch (const std::exception&) {
    error("wait: '" + secondsText + "' is not a number of seconds");
    return;
  }
  if (!parsePattern(pattern)) return;
  const double deadline = kernel_.time() + seconds;
  const std::uint64_t interrupts = kernel_.interruptsHandled();
  std::vector<std::string> found = kernel_.query(pattern);
  while (found.empty() && kernelRunning_() && kernel_.time() < deadline &&
         kernel_.interruptsHandled() == interrupts) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    printKernelOutput_();
    found = kernel_.query(pattern);
  }
  printKernelOutput_();
  for (const std::string& f : found) std::fprintf(out_, "%s\n", f.c_str());
  if (!found.empty()) return;
  if (kernel_.interruptsHandled() != interrupts)
    error("wait: interrupted");
  else
    error("wait: no " + pattern + " after " + secondsText + (secondsText.empty() ? "30" : "") +
          " s");
}

std::vector<std::string> ShellInterpreter::completions(const std::string& line, int start,
                                                       const std::string& word) const {
  std::set<std::string> words;
  const bool firstWord = line.find_first_not_of(" \t") >= static_cast<std::size_t>(start);
  if (firstWord) {
    words.insert({"state", "plugins", "reload", "wait", "hide", "show", "help", "quit", "exit"});
  } else {
    for (const ActivityType& t : kernel_.pluginTypes()) words.insert(t.name);
    for (const std::string& text : kernel_.facts())
      for (const std::string& symbol : parseFact(text, "state").symbols) words.insert(symbol);
  }
  std::vector<std::string> out;
  for (const std::string& w : words)
    if (w.compare(0, word.size(), word) == 0) out.push_back(w);
  return out;
}

std::optional<Fact> ShellInterpreter::parsePattern(const std::string& text) {
  try {
    return parseFact(withParentheses(text), "input");
  } catch (const InputError& e) {
    error(e.message());
    return std::nullopt;
  }
}

void ShellInterpreter::hide(const std::string& pattern) {
  if (pattern.empty()) {
    const std::vector<std::string> hidden = filter_.patterns();
    if (hidden.empty()) std::fputs("(the timeline shows every fact)\n", out_);
    for (const std::string& p : hidden) std::fprintf(out_, "hidden: %s\n", p.c_str());
    return;
  }
  if (auto p = parsePattern(pattern)) {
    const bool added = filter_.hide(*p);
    std::fprintf(out_, "%s: %s\n", added ? "hiding" : "hidden already", p->tupleString().c_str());
  }
}

void ShellInterpreter::show(const std::string& pattern) {
  if (pattern.empty()) {
    error("show needs a pattern that hide was given (type hide to list them)");
    return;
  }
  if (auto p = parsePattern(pattern)) {
    if (filter_.show(*p))
      std::fprintf(out_, "showing again: %s\n", p->tupleString().c_str());
    else
      error("show: " + p->tupleString() + " was not hidden (type hide to list them)");
  }
}

void ShellInterpreter::printHelp() {
  std::fputs(kShellHelp, out_);
}

void ShellInterpreter::waitForTick() {
  // time() is stored when a tick begins; two ticks later the one that saw the change is done.
  const double target = kernel_.time() + 2.0 * kernel_.dt() - 1e-9;
  while (kernelRunning_() && kernel_.time() < target)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  printKernelOutput_();
}

void ShellInterpreter::error(const std::string& message) {
  std::fflush(out_);
  std::fprintf(err_, "error: input:%d: %s\n", lineNumber_, message.c_str());
  std::fflush(err_);
}

}  // namespace relact::internal
