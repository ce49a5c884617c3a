// `relact shell` end to end: the relact binary on a pseudo-terminal, driven by keys, and once
// with its commands piped in.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "PtyShell.h"

namespace fs = std::filesystem;
using relact::test::PtyShell;

namespace {

const std::string kRelact = RELACT_BINARY;
const std::string kSource = PROJECT_SOURCE_DIR;

#define EXPECT_LINE(shell, text)                                                 \
  REQUIRE_MESSAGE((shell).expectLine(text), "no line \"" << (text) << "\" in:\n" \
                                                         << (shell).screen())
#define EXPECT_TYPED_LINE(shell, text)                                            \
  REQUIRE_MESSAGE((shell).expectTypedLine(text), "the line being typed is not \"" \
                                                     << (text) << "\" in:\n"      \
                                                     << (shell).screen())
#define EXPECT_CONTAINING(shell, text)                                                      \
  REQUIRE_MESSAGE((shell).expectContaining(text), "no line with \"" << (text) << "\" in:\n" \
                                                                    << (shell).screen())

/// An empty folder of its own for one test: the history file and the output folder.
fs::path freshFolder(const std::string& name) {
  fs::path dir =
      fs::temp_directory_path() / ("relact_shell_tests_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::unique_ptr<PtyShell> launchShell(const std::string& scenario, const fs::path& dir,
                                      const std::vector<std::string>& flags = {},
                                      std::map<std::string, std::string> env = {}) {
  std::vector<std::string> args{"shell", scenario, "--out", (dir / "out").string()};
  args.insert(args.end(), flags.begin(), flags.end());
  env["RELACT_HISTORY"] = (dir / "history").string();
  return std::make_unique<PtyShell>(kRelact, args, kSource, env);
}

/// `relact shell scenario flags...` on a terminal, once it shows its prompt.
std::unique_ptr<PtyShell> startShell(const std::string& scenario, const fs::path& dir,
                                     const std::vector<std::string>& flags = {},
                                     std::map<std::string, std::string> env = {}) {
  auto shell = launchShell(scenario, dir, flags, std::move(env));
  EXPECT_LINE(*shell, "relact shell: type help for the commands, quit or Ctrl+D to leave");
  return shell;
}

/// Types a line once the prompt is there, as a person does (keys typed while a command runs
/// would be echoed by the terminal driver, not by readline).
void enter(PtyShell& shell, const std::string& line) {
  EXPECT_TYPED_LINE(shell, "relact> ");
  shell.type(line + "\r");
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The first ```text block after the heading "## Example session" in docs/shell.md.
std::vector<std::string> exampleSession() {
  std::istringstream doc(readText(kSource + "/docs/shell.md"));
  std::vector<std::string> lines;
  bool inSection = false, inBlock = false;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("## ", 0) == 0) inSection = line == "## Example session";
    if (!inSection) continue;
    if (line.rfind("```", 0) == 0) {
      if (inBlock) break;
      inBlock = true;
      continue;
    }
    if (inBlock) lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("docs/shell.md's example session replays: every line it shows appears, in order") {
  const std::vector<std::string> session = exampleSession();
  REQUIRE_MESSAGE(session.size() > 5, "docs/shell.md has no ## Example session block");
  const std::string command = "$ relact shell ";
  REQUIRE(session.front().rfind(command, 0) == 0);
  const fs::path dir = freshFolder("example");
  auto shell = launchShell(session.front().substr(command.size()), dir);
  const std::string prompt = "relact> ";
  for (std::size_t i = 1; i < session.size(); ++i) {
    const std::string& line = session[i];
    if (line.rfind(prompt, 0) != 0) {
      EXPECT_LINE(*shell, line);
      continue;
    }
    const std::string input = line.substr(prompt.size());
    if (input == "^C") {
      EXPECT_TYPED_LINE(*shell, prompt);
      shell->type("\x03");
      EXPECT_LINE(*shell, line);
    } else {
      enter(*shell, input);
    }
  }
  CHECK(shell->waitForExit() == 0);
}

TEST_CASE(
    "a typed fact starts an activity, its state fact prints and answers queries; removing "
    "the fact stops it") {
  const fs::path dir = freshFolder("facts");
  auto shell = startShell("tests/shell/data/timers.yaml", dir);
  enter(*shell, "(Timer t){ duration=1000 }");
  EXPECT_LINE(*shell, "+ (Timer t){ duration=1000 }");
  EXPECT_LINE(*shell, "+ (running Timer t)");
  enter(*shell, "? (running Timer _)");
  EXPECT_LINE(*shell, "relact> ? (running Timer _)");
  EXPECT_LINE(*shell, "(running Timer t)");
  enter(*shell, "state");
  EXPECT_LINE(*shell, "relact> state");
  EXPECT_LINE(*shell, "(Timer t){ duration=1000 }");
  EXPECT_LINE(*shell, "(ready)");
  EXPECT_LINE(*shell, "(running Timer t)");
  enter(*shell, "(Timer t)!");
  EXPECT_LINE(*shell, "- (running Timer t)");
  enter(*shell, "? (running Timer t)");
  EXPECT_LINE(*shell, "relact> ? (running Timer t)");
  EXPECT_LINE(*shell, "no");
  enter(*shell, "(Timer t)!");
  EXPECT_LINE(*shell, "not in the state: (Timer t)");
  enter(*shell, "quit");
  CHECK(shell->waitForExit() == 0);
}

TEST_CASE(
    "help, plugins and reload answer; an unknown command and a malformed fact are clear "
    "errors and the shell goes on; Tab completes; Ctrl+D leaves with 0") {
  const fs::path dir = freshFolder("errors");
  auto shell = startShell("tests/shell/data/timers.yaml", dir, {"--plugin-path", NOT_A_PLUGIN_DIR});
  enter(*shell, "help");
  EXPECT_CONTAINING(*shell, "? (conv Timer t)          print the matching facts");
  EXPECT_CONTAINING(*shell, "Ctrl+C                    interrupt every activity");
  enter(*shell, "plugins");
  EXPECT_CONTAINING(*shell, "relact> plugins");
  EXPECT_CONTAINING(*shell, "Timer.so");
  EXPECT_CONTAINING(*shell, "refused: plugin " NOT_A_PLUGIN_DIR "/README.so: ");
  enter(*shell, "frobnicate now");
  EXPECT_LINE(*shell,
              "error: input:3: unknown command 'frobnicate'; facts start with '(', queries with "
              "'?'; type help for the commands");
  enter(*shell, "(Timer t){ duration=");
  EXPECT_CONTAINING(
      *shell,
      "error: input:4: fact \"(Timer t){ duration=\": column 20: expected a parameter value");
  enter(*shell, "? (ready");
  EXPECT_CONTAINING(*shell, "error: input:5: fact \"(ready\"");
  enter(*shell, "reload NoSuchPlugin");
  EXPECT_LINE(*shell,
              "error: input:6: reload: no loaded plugin provides 'NoSuchPlugin' (see plugins)");
  enter(*shell, "reload Timer");
  EXPECT_CONTAINING(*shell, "info    plugins: reloaded ");
  EXPECT_LINE(*shell, "reloaded Timer");
  enter(*shell, "state now");
  EXPECT_CONTAINING(*shell, "error: input:8: 'state' takes no argument");
  enter(*shell, "? (ready)");
  EXPECT_LINE(*shell, "relact> ? (ready)");
  EXPECT_LINE(*shell, "(ready)");
  EXPECT_TYPED_LINE(*shell, "relact> ");
  shell->type("(Tim\t");  // Tab completes an activity type
  EXPECT_TYPED_LINE(*shell, "relact> (Timer ");
  shell->type("t){ duration=1000 }\r");
  EXPECT_LINE(*shell, "+ (running Timer t)");
  EXPECT_TYPED_LINE(*shell, "relact> ");
  shell->type("? (rea\t");  // and a symbol of the state
  EXPECT_TYPED_LINE(*shell, "relact> ? (ready ");
  shell->type("\x15sta\t\r");  // Ctrl+U clears the line; the command name completes
  EXPECT_LINE(*shell, "relact> state ");
  EXPECT_LINE(*shell, "(Timer t){ duration=1000 }");
  EXPECT_TYPED_LINE(*shell, "relact> ");
  shell->type("\x04");
  CHECK(shell->waitForExit() == 0);
}

TEST_CASE(
    "reload: a refused new build is an error and an (error plugin) fact; the old build "
    "keeps running") {
  const fs::path dir = freshFolder("reload");
  const fs::path plugins = dir / "plugins";
  fs::create_directories(plugins);
  fs::copy_file(TIMER_PLUGIN, plugins / "Timer.so");
  auto shell = startShell("tests/shell/data/timers.yaml", dir, {"--no-watch"},
                          {{"RELACT_PLUGIN_PATH", plugins.string()}});
  enter(*shell, "plugins");
  EXPECT_LINE(*shell, "Timer                " + (plugins / "Timer.so").string());
  { std::ofstream((plugins / "Timer.so").string(), std::ios::trunc) << "not a library any more\n"; }
  enter(*shell, "reload Timer");
  EXPECT_CONTAINING(*shell, "+ (error plugin Timer){ msg=");
  EXPECT_LINE(*shell,
              "error: input:2: reload of Timer refused; the old build keeps running (see the log "
              "above)");
  enter(*shell, "(Timer t){ duration=1000 }");
  EXPECT_LINE(*shell, "+ (running Timer t)");
  enter(*shell, "quit");
  CHECK(shell->waitForExit() == 0);
}

TEST_CASE("history: the up arrow brings back the previous line, also from the last session") {
  const fs::path dir = freshFolder("history");
  { std::ofstream(dir / "history") << "? (from the last session)\n"; }
  auto shell = startShell("tests/shell/data/timers.yaml", dir);
  EXPECT_TYPED_LINE(*shell, "relact> ");
  shell->type("\x1b[A\r");
  EXPECT_LINE(*shell, "relact> ? (from the last session)");
  EXPECT_LINE(*shell, "no");
  enter(*shell, "? (ready)");
  EXPECT_LINE(*shell, "(ready)");
  EXPECT_TYPED_LINE(*shell, "relact> ");
  shell->type("\x1b[A\r");
  EXPECT_LINE(*shell, "relact> ? (ready)");
  EXPECT_LINE(*shell, "(ready)");
  enter(*shell, "quit");
  REQUIRE(shell->waitForExit() == 0);
  CHECK(readText(dir / "history") == "? (from the last session)\n? (ready)\nquit\n");
}

TEST_CASE(
    "Ctrl+C interrupts every activity and the shell goes on; a second one within 2 s "
    "leaves with 130") {
  const fs::path dir = freshFolder("interrupt");
  auto shell = startShell("tests/shell/data/timers.yaml", dir);
  enter(*shell, "(Timer t){ duration=1000 }");
  EXPECT_LINE(*shell, "+ (running Timer t)");
  EXPECT_TYPED_LINE(*shell, "relact> ");
  shell->type("half a line");
  EXPECT_TYPED_LINE(*shell, "relact> half a line");
  shell->type("\x03");
  EXPECT_LINE(*shell, "relact> half a line^C");
  EXPECT_CONTAINING(*shell, "kernel: interrupt: calling interruptHandler(2) of 1 activity");
  EXPECT_LINE(*shell, "- (running Timer t)");
  EXPECT_LINE(*shell, "+ (abort Timer t)");
  enter(*shell, "? (abort Timer _)");  // the dropped half line is not part of it
  EXPECT_LINE(*shell, "relact> ? (abort Timer _)");
  EXPECT_LINE(*shell, "(abort Timer t)");
  EXPECT_TYPED_LINE(*shell, "relact> ");
  shell->type("\x03");
  CHECK(shell->waitForExit() == 130);
  CHECK(shell->screen().find("second interrupt within 2 s: shutting down") != std::string::npos);
}

TEST_CASE("piped commands: no prompt, no echo; answers and errors in order; exit 0 at the end") {
  const fs::path dir = freshFolder("piped");
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = "cd '" + kSource + "' && '" + kRelact +
                              "' shell tests/shell/data/timers.yaml --out '" + dir.string() +
                              "' < tests/shell/data/piped_commands.txt > '" + out.string() +
                              "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  std::vector<std::string> lines;
  std::istringstream stdoutText(readText(out));
  for (std::string l; std::getline(stdoutText, l);)
    lines.push_back(relact::test::withoutTimeStamp(l));
  const std::vector<std::string> expected = {
      "+ (ready)",
      "(ready)",  // ? (ready)
      "+ (Timer a){ duration=0 }",
      "+ (configure Timer a)",
      "- (configure Timer a)",
      "+ (running Timer a)",
      "- (running Timer a)",
      "+ (conv Timer a)",
      "+ (done a)",
      "(done a)",  // ? (done a)
      "+ (Timer b){ duration=1000 }",
      "+ (configure Timer b)",
      "- (configure Timer b)",
      "+ (running Timer b)",
      "(running Timer b)",  // ? (running Timer _)
      "- (Timer a){ duration=0 }",
      "- (conv Timer a)",
      "not in the state: (Timer a)",
      "(Timer b){ duration=1000 }",  // state
      "(done a)",
      "(ready)",
      "(running Timer b)",
      "no",                            // ? (nothing here)
      "hiding: (running Timer _)",     // hide says what it did
      "+ (Timer c){ duration=1000 }",  // (running Timer c) is hidden
      "+ (configure Timer c)",
      "- (configure Timer c)",
      "(running Timer c)",  // ? (running Timer c)
      "showing again: (running Timer _)",
  };
  CHECK(lines == expected);
  const std::string errors = readText(err);
  CHECK(errors.find("relact>") == std::string::npos);
  CHECK(errors.find("error: input:7: unknown command 'frobnicate'") != std::string::npos);
  CHECK(errors.find("error: input:8: fact \"(Timer b){ duration=\"") != std::string::npos);
  CHECK(errors.find("relact: stopped: stop requested") != std::string::npos);
}

TEST_CASE("piped commands: wait blocks until the fact holds, or gives up after its seconds") {
  const fs::path dir = freshFolder("wait");
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = "cd '" + kSource + "' && '" + kRelact +
                              "' shell tests/shell/data/timers.yaml --out '" + dir.string() +
                              "' < tests/shell/data/wait_commands.txt > '" + out.string() +
                              "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  const std::string text = readText(out);
  // The answer to wait comes after the timer converged, and the query after it sees the rule's
  // fact: the wait really waited.
  const auto conv = text.find("+ (conv Timer w)");
  const auto answer = text.find("\n(conv Timer w)\n");
  REQUIRE(conv != std::string::npos);
  REQUIRE(answer != std::string::npos);
  CHECK(conv < answer);
  CHECK(text.find("\n(done w)\n") > answer);
  const std::string errors = readText(err);
  CHECK(errors.find("error: input:5: wait: no (never) after 0.2 s") != std::string::npos);
  CHECK(errors.find("error: input:6: wait needs a pattern in parentheses") != std::string::npos);
}

TEST_CASE(
    "piped commands: the scenario's goal and fail facts are reported once; the shell goes on") {
  const fs::path dir = freshFolder("goal");
  const fs::path scenario = dir / "goal.yaml", commands = dir / "commands.txt";
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  std::ofstream(scenario.string()) << "name: shell_goal\nkernel: { rate_hz: 100 }\n"
                                      "goal: \"(reached ?X)\"\nfail: [\"(broken _)\"]\n";
  std::ofstream(commands.string()) << "(broken arm)\n(reached home)\n(reached away)\n"
                                      "? (reached away)\n";
  const std::string command = "'" + kRelact + "' shell '" + scenario.string() + "' --out '" +
                              dir.string() + "' < '" + commands.string() + "' > '" + out.string() +
                              "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  const std::string text = readText(out);
  const std::string goal =
      "shell: the scenario's goal (reached ?X) holds (the shell keeps running)\n";
  const std::string fail =
      "shell: the scenario's fail fact (broken _) holds (the shell keeps running)\n";
  const auto goalAt = text.find(goal);
  REQUIRE(goalAt != std::string::npos);
  CHECK(text.find(goal, goalAt + 1) == std::string::npos);  // once, not for (reached away)
  CHECK(text.find(fail) != std::string::npos);
  CHECK(text.find("+ (reached home)") < goalAt);    // the notice follows the fact
  CHECK(text.find("\n(reached away)\n") > goalAt);  // the kernel went on after the goal
}

#ifdef __SANITIZE_THREAD__
// ThreadSanitizer delivers an asynchronous signal only when the receiving thread next enters the
// C library, which a step spinning in plain code never does.
constexpr bool kSignalsReachASpinningThread = false;
#else
constexpr bool kSignalsReachASpinningThread = true;
#endif

TEST_CASE("a hung step does not block Ctrl+C in a shell: the second one exits 130" *
          doctest::skip(!kSignalsReachASpinningThread)) {
  const fs::path dir = freshFolder("hang");
  const fs::path scenario = dir / "hang.yaml", events = dir / "events.jsonl";
  std::ofstream(scenario.string()) << "kernel: { rate_hz: 100 }\n";
  auto shell = startShell(scenario.string(), dir,
                          {"--plugin-path", fs::path(FAULTY_PLUGIN).parent_path().string(),
                           "--events", events.string(), "--no-watch"});
  enter(*shell, "(Faulty f){ fault=\"loop\" after=5 }");
  EXPECT_LINE(*shell, "+ (running Faulty f)");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // inside the endless step now
  shell->type("\x03");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  shell->type("\x03");
  CHECK(shell->waitForExit(20) == 130);
  CHECK(shell->screen().find("activitySpinnerStep of (Faulty f) has not returned") !=
        std::string::npos);
  CHECK(readText(events).find("\"fact\": \"(running Faulty f)\"") != std::string::npos);
}
